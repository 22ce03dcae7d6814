#include "commands/kinematics/fk.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hexaglide/render/renderer.hpp"
#include "hexaglide/workspace/pose_check.hpp"
#include "io/report_format.hpp"
#include "output/pictures.hpp"

namespace hexaglide::app {

std::optional<OptionError> find_fk_solver_error(const FkOptions& solver) {
  if (auto e = check_positive("tolerance", solver.tolerance, kMaxFkTolerance)) return e;
  return check_count("max-iterations", solver.max_iterations, 1, kMaxFkIterations);
}

std::optional<OptionError> find_fk_option_error(const FkCommandOptions& options) {
  return find_fk_solver_error(options.solver);
}

void check_initial_pose(const Robot& robot, const FkOptions& solver) {
  const IkResult ik = inverse_kinematics(robot, solver.initial_pose);
  if (!ik.intersects())
    throw InputError("the initial pose " + format_vector(solver.initial_pose, 4) +
                     " is unreachable: " + describe_faults(ik));
}

namespace {

/// The readings on the rails, "300.0 to 1800.0 mm", or leg by leg where the legs' differ.
std::string rail_range_text(const Robot& robot) {
  const auto range = [](const Leg& leg) {
    return fixed(leg.lowest_reading, 1) + " to " + fixed(leg.highest_reading, 1) + " mm";
  };
  const std::string first = range(robot.leg(0));
  std::string each;
  bool differ = false;
  for (int i = 0; i < kLegs; ++i) {
    differ = differ || range(robot.leg(i)) != first;
    each += (i == 0 ? "" : ", ") + std::to_string(i + 1) + ": " + range(robot.leg(i));
  }
  return differ ? each : first;
}

/// Warns, in one line, about heights outside the rails: the solve goes on, the user should know.
void warn_off_rail(const Robot& robot, const SliderHeights& z, std::ostream& err) {
  std::string off;
  int count = 0;
  for (int i = 0; i < kLegs; ++i) {
    if (robot.leg(i).on_rail(z[i])) continue;
    (off += count++ == 0 ? "" : ", ") += std::to_string(i + 1) + " (" + fixed(z[i], 4) + " mm)";
  }
  if (count > 0)
    err << "warning: " << (count == 1 ? "actuator " : "actuators ") << off << (count == 1 ? " is" : " are")
        << " outside the rails (" << rail_range_text(robot) << "); solving anyway\n";
}

const char* method_name(FkMethod m) { return m == FkMethod::newton ? "Newton" : "seed (the thesis' method)"; }

/// One curve of fk_error.png: the errors against the iteration number. An error of exactly 0
/// cannot stand on a log axis: it is drawn at `floor`, and the legend says so.
render::Series error_series(const FkResult& r, FkMethod method, double floor) {
  render::Series s;
  s.name = method_name(method);
  bool clamped = false;
  for (std::size_t k = 0; k < r.errors.size(); ++k) {
    s.x.push_back(static_cast<double>(k));
    clamped |= r.errors[k] <= 0.0;
    s.y.push_back(r.errors[k] > 0.0 ? r.errors[k] : floor);
  }
  s.name += r.converged() ? ", converged in " + std::to_string(r.iterations)
                          : std::string(", not converged after ") + std::to_string(r.iterations);
  s.name += r.iterations == 1 ? " step" : " steps";
  if (clamped) s.name += " (error 0 drawn at " + format_error(floor) + ")";
  return s;
}

/// fk_error.png (thesis Fig. 4.2) and, when it converged, fk_3d.png.
void write_fk_pictures(const FkCommandOptions& options, const FkResult& result, Context& ctx) {
  std::vector<std::pair<FkMethod, FkResult>> runs{{options.solver.method, result}};
  if (options.compare) {
    FkOptions other = options.solver;
    other.method = other.method == FkMethod::newton ? FkMethod::seed : FkMethod::newton;
    runs.emplace_back(other.method, forward_kinematics(ctx.robot, options.actuators, other));
  }
  double smallest = options.solver.tolerance > 0 ? options.solver.tolerance : 1e-12;
  for (const auto& [method, r] : runs)
    for (double e : r.errors)
      if (e > 0.0 && std::isfinite(e)) smallest = std::min(smallest, e);
  const double floor = smallest / 10.0;

  render::Plot plot;
  plot.title = "fk: error against iteration for zb = " + short_heights(options.actuators);
  plot.x_label = "iteration";
  plot.y_label = "error ||z(q) - zb|| (mm)";
  plot.log_y = true;
  plot.legend = render::Plot::Corner::clearest;  // the curves fall from either corner
  for (const auto& [method, r] : runs) plot.series.push_back(error_series(r, method, floor));
  if (options.solver.tolerance > 0) {
    std::size_t longest = 0;
    for (const auto& run : runs) longest = std::max(longest, run.second.errors.size());
    render::Series tol;
    tol.name = "tolerance " + format_error(options.solver.tolerance) + " mm";
    tol.x = {0.0, static_cast<double>(longest > 1 ? longest - 1 : 1)};
    tol.y = {options.solver.tolerance, options.solver.tolerance};
    tol.colour = render::Rgb{150, 150, 150};
    tol.markers = false;
    plot.series.push_back(tol);
  }
  render::Renderer& r = renderer(ctx);
  write_png(ctx, "fk_error.png", r.draw_plot(plot));

  // The robot is drawn only where it can be: at a solution inside the workspace.
  if (!result.converged()) {
    ctx.err << "note: fk_3d.png not written: forward kinematics did not converge, so there is no pose to draw\n";
    return;
  }
  const PoseCheck check = check_pose(ctx.robot, result.pose);
  if (!check.inside()) {
    ctx.err << "note: fk_3d.png not written: the pose found is outside the workspace\n";
    return;
  }
  write_robot_picture(ctx, "fk_3d.png", result.pose, check.ik, render::View::perspective,
                      std::string("fk: the pose found by ") + method_name(options.solver.method) + " in " +
                          std::to_string(result.iterations) + (result.iterations == 1 ? " step" : " steps"));
}

/// "No pose has these heights" with its proof, when there is one: two sliders too far apart
/// for any pose; empty otherwise. Sliders off their rails prove nothing (a pose with them may
/// exist: the same heights converge at the default tolerance), so the solver's status is said.
std::string no_pose_reason(const Robot& robot, const SliderHeights& z) {
  if (const std::optional<SliderConflict> c = find_slider_conflict(robot, z))
    return "sliders " + std::to_string(c->leg_a + 1) + " and " + std::to_string(c->leg_b + 1) + " are " +
           fixed(c->distance, 1) + " mm apart, more than the " + fixed(c->span, 1) +
           " mm two bars and the platform between their joints can span";
  return {};
}

/// The one line that says why forward kinematics gave no pose.
void report_failure(const Robot& robot, const FkCommandOptions& options, const FkResult& result, std::ostream& err) {
  if (const std::string why = no_pose_reason(robot, options.actuators); !why.empty()) {
    err << "No pose has these heights: " << why << '\n';
    return;
  }
  err << "Forward kinematics failed: " << describe(result.status) << " (error "
      << (result.errors.empty() ? std::string("unknown") : format_error(result.errors.back())) << " mm after "
      << result.iterations << " iterations; last pose " << format_vector(result.pose, 4) << ")";
  if (result.status == FkStatus::stagnated)
    err << "; a tolerance of at least " << format_error(fk_precision_floor(robot, options.actuators))
        << " mm can be met";
  err << '\n';
}

}  // namespace

ExitStatus run_fk(const FkCommandOptions& options, Context& ctx) {
  throw_if_invalid(find_fk_option_error(options));
  check_initial_pose(ctx.robot, options.solver);
  warn_off_rail(ctx.robot, options.actuators, ctx.err);
  // Heights that no pose has are said so at once, not after a hopeless iteration.
  FkResult result;
  if (find_slider_conflict(ctx.robot, options.actuators)) {
    result.pose = options.solver.initial_pose;
    result.status = FkStatus::no_descent;
    result.errors = {(inverse_kinematics(ctx.robot, result.pose).z - options.actuators).norm()};
  } else {
    result = forward_kinematics(ctx.robot, options.actuators, options.solver);
  }
  if (!ctx.common.json) {
    for (std::size_t k = 0; k < result.errors.size(); ++k)
      ctx.out << "iteration " << k << ": error = " << format_error(result.errors[k]) << " mm\n";
    if (result.converged())
      ctx.out << "Converged in " << result.iterations << (result.iterations == 1 ? " iteration" : " iterations")
              << " (tolerance " << format_error(options.solver.tolerance) << " mm).\n"
              << "Pose " << describe_pose(result.pose) << '\n';
  }
  // Whether the pose found is one the robot can take (status 0 either way: FK did its job).
  std::optional<std::string> unreachable;
  if (!result.converged()) {
    unreachable = "forward kinematics did not converge";
  } else if (const PoseCheck check = check_pose(ctx.robot, result.pose); !check.inside()) {
    unreachable = unreachable_reason(check);
    ctx.err << "warning: the pose found is outside the workspace: " << *unreachable << '\n';
  }
  if (!ctx.common.no_images) write_fk_pictures(options, result, ctx);
  if (ctx.common.json) {
    nlohmann::json j{{"pose", to_json(result.pose)},
                     {"actuators", to_json(options.actuators)},
                     {"iterations", result.iterations},
                     {"errors", result.errors},
                     {"converged", result.converged()},
                     {"reachable", !unreachable},
                     {"unreachable_reason", unreachable ? nlohmann::json(*unreachable) : nlohmann::json()},
                     {"files", ctx.output.written()}};
    ctx.out << j.dump(2) << '\n';
  }
  if (result.converged()) return ExitStatus::ok;
  report_failure(ctx.robot, options, result, ctx.err);
  return ExitStatus::no_solution;
}

}  // namespace hexaglide::app
