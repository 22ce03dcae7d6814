#include "commands/kinematics/jacobian.hpp"

#include <cmath>
#include <ostream>

#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/workspace/pose_check.hpp"
#include "io/report_format.hpp"

namespace hexaglide::app {

ExitStatus run_jacobian(const JacobianOptions& options, Context& ctx) {
  // The rule Python's jacobian shares (io/report_format.hpp).
  const PoseJacobian j = jacobian_at_pose(ctx.robot, options.pose);
  if (!j.analysis) {
    ctx.err << "Pose unreachable: " << j.unreachable << '\n';
    return ExitStatus::no_solution;
  }
  const std::optional<JacobianAnalysis>& a = j.analysis;
  // The robot file's limit (max_condition_number; kNearDirectSingularityCondition by default).
  const double near = ctx.robot.parameters().limits.max_condition_number;
  if (!(a->phi_q_condition_number <= near))
    ctx.err << "warning: the pose is close to a direct singularity: the scaled Phi_q has condition number "
            << (std::isfinite(a->phi_q_condition_number) ? fixed(a->phi_q_condition_number, 1)
                                                         : std::string("infinite"))
            << " (above " << shortest(near) << ")\n";
  if (ctx.common.json) {
    nlohmann::json j{{"pose", to_json(options.pose)},
                     {"jacobian", to_json(a->jinv)},
                     {"det_phi_q", a->det_phi_q},
                     {"condition_number", finite_or_null(a->condition_number)},
                     {"files", ctx.output.written()}};
    ctx.out << j.dump(2) << '\n';
    return ExitStatus::ok;
  }
  ctx.out << "Pose " << describe_pose(options.pose) << "\n"
          << "Jac =\n"
          << format_matrix(a->jinv) << "det(Phi_q) = " << significant(a->det_phi_q) << "\n"
          << "condition number = "
          << (std::isfinite(a->condition_number) ? fixed(a->condition_number, 4) : std::string("infinite (singular)"))
          << " (scaled: the rotational columns divided by the joint radius, " << fixed(ctx.robot.joint_radius(), 4)
          << " mm)\n";
  return ExitStatus::ok;
}

}  // namespace hexaglide::app
