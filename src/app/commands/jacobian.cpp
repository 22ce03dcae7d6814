#include "commands/jacobian.hpp"

#include <cstdio>
#include <ostream>

#include "hexaglide/jacobian.hpp"
#include "output/report_format.hpp"

namespace hexaglide::app {

ExitStatus run_jacobian(const JacobianOptions& options, Context& ctx) {
  const IkResult ik = inverse_kinematics(ctx.robot, options.pose);
  if (!ik.reachable()) {
    ctx.err << "Pose unreachable: " << describe_faults(ik) << '\n';
    return ExitStatus::no_solution;
  }
  const std::optional<JacobianAnalysis> a = analyse_jacobian(ctx.robot, ik);
  if (!a) {
    ctx.err << "Pose unreachable: a bar is horizontal (an inverse singularity), where Jac is undefined\n";
    return ExitStatus::no_solution;
  }
  if (ctx.common.json) {
    nlohmann::json j{{"pose", to_json(options.pose)},
                     {"jacobian", to_json(a->jac)},
                     {"det_phi_q", a->det_phi_q},
                     {"condition_number", a->condition_number},
                     {"files", ctx.output.written()}};
    ctx.out << j.dump(2) << '\n';
    return ExitStatus::ok;
  }
  char det[64];
  std::snprintf(det, sizeof det, "%.6g", a->det_phi_q);
  ctx.out << "Pose " << describe_pose(options.pose) << "\n"
          << "Jac =\n"
          << format_matrix(a->jac) << "det(Phi_q) = " << det << "\n"
          << "condition number = " << fixed(a->condition_number, 4)
          << " (scaled: the rotational columns divided by the joint radius, " << fixed(ctx.robot.joint_radius(), 4)
          << " mm)\n";
  return ExitStatus::ok;
}

}  // namespace hexaglide::app
