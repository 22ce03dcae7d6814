#include "command_fk.hpp"

#include <ostream>
#include <string>

#include "report_format.hpp"

namespace hexaglide::app {

Vector6 thesis_example_actuators() {
  Vector6 z;
  z << 1410.0, 1540.9, 1510.3, 1019.1, 931.0, 1297.9;
  return z;
}

void check_initial_pose(const Robot& robot, const FkOptions& solver) {
  const IkResult ik = inverse_kinematics(robot, solver.initial_pose);
  if (!ik.intersects())
    throw InputError("the initial pose " + format_vector(solver.initial_pose, 4) +
                     " is unreachable: " + describe_faults(ik));
}

namespace {

/// Warns, in one line, about heights outside the rails: the solve goes on, the user should know.
void warn_off_rail(const Robot& robot, const Vector6& z, std::ostream& err) {
  std::string off;
  int count = 0;
  for (int i = 0; i < kLegs; ++i) {
    if (z[i] >= robot.rail_bottom() && z[i] <= robot.rail_top()) continue;
    (off += count++ == 0 ? "" : ", ") += std::to_string(i + 1) + " (" + fixed(z[i], 4) + " mm)";
  }
  if (count > 0)
    err << "warning: " << (count == 1 ? "actuator " : "actuators ") << off << (count == 1 ? " is" : " are")
        << " outside the rails (" << fixed(robot.rail_bottom(), 1) << " to " << fixed(robot.rail_top(), 1)
        << " mm); solving anyway\n";
}

}  // namespace

ExitStatus run_fk(const FkCommandOptions& options, Context& ctx) {
  check_initial_pose(ctx.robot, options.solver);
  warn_off_rail(ctx.robot, options.actuators, ctx.err);
  const FkResult result = forward_kinematics(ctx.robot, options.actuators, options.solver);
  // The pictures fk_error.png and fk_3d.png belong here, once the renderer exists (issue:
  // renderer); until then say so rather than pretend.
  if (!ctx.common.no_images) ctx.err << "note: the fk pictures (fk_error.png, fk_3d.png) are not built yet\n";
  if (ctx.common.json) {
    nlohmann::json j{{"pose", to_json(result.pose)},
                     {"actuators", to_json(options.actuators)},
                     {"iterations", result.iterations},
                     {"errors", result.errors},
                     {"converged", result.converged()},
                     {"files", ctx.output.written()}};
    ctx.out << j.dump(2) << '\n';
  } else {
    for (std::size_t k = 0; k < result.errors.size(); ++k)
      ctx.out << "iteration " << k << ": error = " << format_error(result.errors[k]) << " mm\n";
    if (result.converged())
      ctx.out << "Converged in " << result.iterations << (result.iterations == 1 ? " iteration" : " iterations")
              << " (tolerance " << format_error(options.solver.tolerance) << " mm).\n"
              << "Pose " << describe_pose(result.pose) << '\n';
  }
  if (result.converged()) return ExitStatus::ok;
  ctx.err << "Forward kinematics failed: " << describe(result.status) << " (error "
          << (result.errors.empty() ? std::string("unknown") : format_error(result.errors.back())) << " mm after "
          << result.iterations << " iterations; last pose " << format_vector(result.pose, 4) << ")\n";
  return ExitStatus::no_solution;
}

}  // namespace hexaglide::app
