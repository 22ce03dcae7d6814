#include "commands/kinematics/fk_all.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "io/report_format.hpp"
#include "output/pictures.hpp"
#include "output/progress_line.hpp"

namespace hexaglide::app {

namespace {

/// How far a mode is from the Newton pose: C's distance (mm) and the angle of the rotation
/// between their orientations (rad).
struct Distance {
  double position = 0.0, angle = 0.0;
};

Distance distance_between(const AssemblyMode& m, const Pose& newton) {
  return {(m.pose.position() - newton.position()).norm(),
          Eigen::AngleAxisd(m.R_WP.transpose() * platform_rotation(newton)).angle()};
}

struct Row {
  AssemblyMode mode;
  std::optional<Distance> from_newton;
  /// The pose Newton's method reaches (within rounding of the proven one: solution_at).
  bool newtons = false;
};

std::string condition_text(double c) { return std::isfinite(c) ? significant(c, 4) : std::string("inf"); }

std::string distance_text(const std::optional<Distance>& d) {
  return d ? fixed(d->position, 4) + " mm, " + fixed(d->angle, 4) + " rad" : std::string("-");
}

void write_picture(Context& ctx, const FkAllOptions& options, const std::vector<Row>& rows,
                   const AssemblyModes& modes) {
  render::RobotPanels figure;
  figure.title = "fk --all: every assembly mode of the heights " + short_heights(options.actuators);
  figure.subtitle = std::to_string(rows.size()) + (rows.size() == 1 ? " pose has" : " poses have") + " these heights" +
                    (modes.complete ? " (proven complete)" : " (search not complete)") +
                    "; the reachable ones drawn, in the same view and scale";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const AssemblyMode& m = rows[k].mode;
    if (m.check.inside()) {
      std::string caption = short_pose(m.pose);
      if (rows[k].newtons) caption += ": Newton's";
      figure.panels.push_back({m.pose, m.check.ik, caption});
    } else {
      figure.notes.push_back("mode " + std::to_string(k + 1) + " " + short_pose(m.pose) +
                             ", not drawn: " + unreachable_reason(m.check));
    }
  }
  if (figure.panels.empty()) {
    ctx.err << "note: fk_all.png not written: no mode is reachable\n";
    return;
  }
  // Panels are numbered in the order drawn; the reachable modes come first, so these agree.
  write_png(ctx, "fk_all.png", renderer(ctx).draw_robot_panels(ctx.robot, figure));
}

}  // namespace

ExitStatus run_fk_all(const FkAllOptions& options, Context& ctx) {
  if (std::optional<std::string> e = find_assembly_mode_error(options.actuators, options.search))
    throw InputError("--actuators: " + *e);
  const FkResult newton = forward_kinematics(ctx.robot, options.actuators, FkOptions{});
  const AssemblyModes modes = [&] {
    ProgressLine line(ctx);  // erased before the report
    return all_assembly_modes(ctx.robot, options.actuators, options.search, line.sink());
  }();
  const std::optional<std::size_t> newtons = newton.converged() ? solution_at(modes, newton.pose) : std::nullopt;
  std::vector<Row> rows;
  for (std::size_t k = 0; k < modes.solutions.size(); ++k) {
    const AssemblyMode& m = modes.solutions[k];
    rows.push_back({m, newton.converged() ? std::optional<Distance>(distance_between(m, newton.pose)) : std::nullopt,
                    newtons == k});
  }
  // Reachable first, then nearest to the Newton pose.
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    if (a.mode.check.inside() != b.mode.check.inside()) return a.mode.check.inside();
    const double da = a.from_newton ? a.from_newton->position : 0.0, db = b.from_newton ? b.from_newton->position : 0.0;
    return da < db;
  });
  const auto reachable = std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.mode.check.inside(); });
  if (!ctx.common.json) {
    ctx.out << "Every pose with the slider heights " << format_vector(options.actuators, 4) << " (mm): " << rows.size()
            << (rows.size() == 1 ? " assembly mode, " : " assembly modes, ") << reachable << " reachable\n";
    if (modes.complete)
      ctx.out << "Complete: every other box of the domain is excluded (" << modes.boxes << " boxes, "
              << fixed(modes.seconds, 2) << " s), so no other pose has these heights\n";
    else
      ctx.out << "NOT complete: " << modes.note << " (" << modes.boxes << " boxes, " << fixed(modes.seconds, 2)
              << " s): other poses may have these heights\n";
    if (!rows.empty()) {
      ctx.out << " mode  reachable  [x, y, z, rx, ry, rz] (mm, rad)                          condition  from Newton\n";
      for (std::size_t k = 0; k < rows.size(); ++k) {
        const AssemblyMode& m = rows[k].mode;
        char head[48];
        std::snprintf(head, sizeof head, "%5zu  %-9s  ", k + 1, m.check.inside() ? "yes" : "no");
        ctx.out << head << format_vector(m.pose, 4) << "  " << condition_text(m.condition_number) << "  "
                << distance_text(rows[k].from_newton) << "\n";
        if (!m.check.inside()) ctx.out << "       unreachable: " << unreachable_reason(m.check) << "\n";
      }
    }
    if (newton.converged()) {
      const auto it = std::find_if(rows.begin(), rows.end(), [](const Row& r) { return r.newtons; });
      if (it != rows.end())
        ctx.out << "Newton's solution (fk from the reference pose) is mode " << (it - rows.begin() + 1) << "\n";
    } else {
      ctx.out << "Newton's iteration from the reference pose did not converge: " << describe(newton.status) << "\n";
    }
  }
  if (!ctx.common.no_images && !rows.empty()) write_picture(ctx, options, rows, modes);
  if (ctx.common.json) {
    nlohmann::json solutions = nlohmann::json::array();
    for (const Row& r : rows) {
      const AssemblyMode& m = r.mode;
      solutions.push_back(
          {{"pose", to_json(m.pose)},
           {"reachable", m.check.inside()},
           {"unreachable_reason", m.check.inside() ? nlohmann::json() : nlohmann::json(unreachable_reason(m.check))},
           {"condition_number", finite_or_null(m.condition_number)},
           {"residual", m.residual},
           {"distance_from_newton",
            r.from_newton ? nlohmann::json{{"position", r.from_newton->position}, {"angle", r.from_newton->angle}}
                          : nlohmann::json()}});
    }
    nlohmann::json j{{"actuators", to_json(options.actuators)},
                     {"solutions", solutions},
                     {"complete", modes.complete},
                     {"note", modes.note.empty() ? nlohmann::json() : nlohmann::json(modes.note)},
                     {"undecided_boxes", modes.undecided_boxes},
                     {"boxes", modes.boxes},
                     {"seconds", modes.seconds},
                     {"files", ctx.output.written()}};
    ctx.out << j.dump(2) << '\n';
  }
  if (modes.complete && rows.empty()) {
    ctx.err << "No pose has these heights (proven: every box of the domain is excluded)\n";
    return ExitStatus::no_solution;
  }
  return ExitStatus::ok;
}

}  // namespace hexaglide::app
