#include "commands/design/sweep_design.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include "commands/ball/ball.hpp"
#include "commands/dynamics/id.hpp"
#include "commands/workspace/workspace.hpp"
#include "exit_status.hpp"
#include "hexaglide/ball/figures.hpp"
#include "hexaglide/dynamics/actuator_sizing.hpp"
#include "hexaglide/workspace/workspace.hpp"
#include "io/report_format.hpp"
#include "io/robot_file.hpp"

namespace hexaglide::app {
namespace {

std::string cell(double value) { return shortest(value); }
std::string cell(const std::optional<double>& value) { return value ? shortest(*value) : std::string(); }

/// Appends `why` to the row's error, "; " between reasons.
void add_error(DesignRow& row, const std::string& why) { row.error += (row.error.empty() ? "" : "; ") + why; }

void workspace_cells(const Robot& robot, const WorkspaceFigures& w, DesignRow& row) {
  try {
    check_grid_step(robot, w.step);
  } catch (const InputError& e) {
    row.cells.resize(row.cells.size() + 2 * w.orientations.size());
    add_error(row, std::string("workspace: ") + e.what());
    return;
  }
  for (const Vector3& rpy : w.orientations) {
    try {
      const Workspace ws = compute_workspace(robot, rpy, w.step);
      row.cells.push_back(cell(ws.volume));
      row.cells.push_back(std::to_string(ws.points));
    } catch (const std::domain_error& e) {
      // A robot the workspace cannot treat at this orientation (workspace.hpp): said, not computed.
      row.cells.resize(row.cells.size() + 2);
      add_error(row, std::string("workspace: ") + e.what());
    }
  }
}

void singularity_cells(const Robot& robot, const SingularityScanOptions& options, DesignRow& row) {
  if (const auto why = find_scan_option_error(robot, options)) {
    row.cells.emplace_back();
    add_error(row, "singularities: " + *why);
    return;
  }
  const SingularityScan s = scan_singularities(robot, options);
  row.cells.push_back(cell(s.first_singular_angle));
  if (s.empty) add_error(row, "singularities: no position is in the workspace at the level orientation");
}

void certify_cells(const Robot& robot, const LimitOptions& options, DesignRow& row) {
  std::optional<std::string> why = find_certify_option_error(options.certify);
  if (!why) why = find_certify_robot_error(robot);
  if (why) {
    row.cells.emplace_back();
    add_error(row, "certify: " + *why);
    return;
  }
  const LimitResult r = find_certified_limit(robot, options);
  row.cells.push_back(cell(r.certified_angle));
  if (!r.certified_angle) add_error(row, "certify: no angle certified" + (r.note.empty() ? "" : " (" + r.note + ")"));
}

void id_cells(const Robot& robot, const IdFigures& id, DesignRow& row) {
  IdLoads motion;
  try {
    motion = id_loads(robot, id.trajectory, id.file);
  } catch (const InputError& e) {
    motion.failure = e.what();
  }
  if (!motion.failure.empty()) {
    row.cells.resize(row.cells.size() + 3);
    add_error(row, "id: " + motion.failure);
    return;
  }
  const std::array<ActuatorSizing, kLegs> s = actuator_sizing(robot, id.trajectory.t, motion.loads);
  const auto largest = [&s](double ActuatorSizing::*member) {
    double m = 0;
    for (const ActuatorSizing& a : s) m = std::max(m, a.*member);
    return m;
  };
  row.cells.push_back(cell(largest(&ActuatorSizing::peak_force)));
  row.cells.push_back(cell(largest(&ActuatorSizing::rms_force)));
  row.cells.push_back(cell(largest(&ActuatorSizing::peak_speed)));
}

void ball_cells(const Robot& robot, const BallOptions& options, DesignRow& row) {
  constexpr std::size_t kCells = 5;
  BallSetUp set_up;
  try {
    set_up = ball_scenario(options, robot);
  } catch (const InputError& e) {
    set_up.failure = e.what();
  }
  if (!set_up.failure.empty()) {
    row.cells.resize(row.cells.size() + kCells);
    add_error(row, "ball: " + set_up.failure);
    return;
  }
  const BallRun run = run_ball_scenario(robot, set_up.scenario);
  const BallFigures f = ball_figures(run, set_up.scenario);
  row.cells.push_back(cell(f.settling_time));
  row.cells.push_back(cell(f.rms_error));
  row.cells.push_back(cell(f.path_rms_error));
  row.cells.push_back(cell(f.peak_tilt));
  row.cells.push_back(cell(f.peak_slider_speed));
  if (run.stop != BallEvent::none) add_error(row, "ball: " + std::string(describe(run.stop)));
}

}  // namespace

DesignRow compute_design(const SweepSpec& spec, std::size_t index) {
  DesignRow row;
  std::optional<Robot> robot;
  try {
    robot.emplace(robot_parameters_from_json(design_json(spec, spec.designs[index]), "robot"));
  } catch (const InputError& e) {
    row.cells.resize(figure_columns(spec).size());
    row.error = "no robot: " + without_source(e.what());
    return row;
  }
  const auto start = std::chrono::steady_clock::now();
  if (spec.workspace) workspace_cells(*robot, *spec.workspace, row);
  if (spec.singularities) singularity_cells(*robot, *spec.singularities, row);
  if (spec.certify) certify_cells(*robot, *spec.certify, row);
  if (spec.id) id_cells(*robot, *spec.id, row);
  if (spec.ball) ball_cells(*robot, *spec.ball, row);
  row.figure_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

}  // namespace hexaglide::app
