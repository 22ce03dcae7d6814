#include "commands/workspace/singularities.hpp"

#include <cmath>
#include <numbers>
#include <ostream>
#include <string>

#include "commands/workspace/workspace.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/workspace/singularity_scan.hpp"
#include "io/report_format.hpp"

namespace hexaglide::app {

namespace {

std::string degrees(double rad) { return fixed(rad * 180.0 / std::numbers::pi, 2) + " deg"; }

/// A pose as it can be typed back (`--pose x,y,z,rx,ry,rz`): every value in full, since a
/// singular pose found on the edge of the workspace stays there only to the last digit.
std::string typed_pose(const Pose& q) {
  std::string s;
  for (int k = 0; k < 6; ++k) (s += k == 0 ? "" : ",") += shortest(q[k]);
  return s;
}

/// A condition number: 4 decimals while it is moderate, 4 significant digits once it is huge.
std::string condition_text(double value) {
  if (!std::isfinite(value)) return "infinite";
  return value < 1e5 ? fixed(value, 4) : significant(value, 4);
}

std::string figure_line(const std::string& name, const std::string& value, const Pose& q) {
  return "  " + name + " = " + value + " (rotation " + fixed(rotation_angle(q), 4) + " rad) at\n    " +
         describe_pose(q) + "\n";
}

}  // namespace

std::optional<OptionError> find_singularities_option_error(const SingularitiesOptions& options) {
  if (auto e = check_positive("max-angle", options.scan.max_angle, kMaxScanAngle)) return e;
  return check_positive("step", options.scan.step, kMaxWorkspaceStep);
}

ExitStatus run_singularities(const SingularitiesOptions& options, Context& ctx) {
  throw_if_invalid(find_singularities_option_error(options));
  check_grid_step(ctx.robot, options.scan.step);
  if (const std::optional<std::string> why = find_scan_option_error(ctx.robot, options.scan)) throw InputError(*why);
  const SingularityScan s = scan_singularities(ctx.robot, options.scan);
  if (s.empty) {
    ctx.err << "No position is in the workspace at the level orientation: nothing to scan\n";
    return ExitStatus::no_solution;
  }
  if (ctx.common.json) {
    ctx.out << nlohmann::json{{"max_angle", options.scan.max_angle},
                              {"worst_condition",
                               {{"value", finite_or_null(s.worst_condition.value)},
                                {"pose", to_json(s.worst_condition.pose)}}},
                              {"min_abs_det_phi_q",
                               {{"value", s.min_abs_det.value}, {"pose", to_json(s.min_abs_det.pose)}}},
                              {"claim_holds", s.claim_holds},
                              {"first_singular_angle",
                               s.first_singular_angle ? nlohmann::json(*s.first_singular_angle) : nlohmann::json()},
                              {"samples", s.samples}}
                   .dump(2)
            << '\n';
    return ExitStatus::ok;
  }
  const std::string condition = condition_text(s.worst_condition.value);
  ctx.out << "Singularity scan: rotations up to " << fixed(options.scan.max_angle, 4) << " rad ("
          << degrees(options.scan.max_angle) << ") about any axis, positions of the workspace on a "
          << shortest(options.scan.step) << " mm grid\n"
          << "  " << s.samples << " poses evaluated (" << s.orientations << " orientations: " << s.options.axes
          << " rotation axes, shells of rotation at most " << degrees(s.options.angle_spacing)
          << " apart, then refined)\n"
          << "  measured on Phi_q with its rotational columns divided by s_2 = " << fixed(ctx.robot.joint_radius(), 4)
          << " mm (unit-free); singular: its reciprocal condition number below "
          << shortest(kDirectSingularityReciprocalCondition) << "\n"
          << "Worst found with a rotation up to " << fixed(options.scan.max_angle, 4) << " rad:\n"
          << figure_line("largest condition number", condition, s.worst_condition.pose)
          << figure_line("smallest |det|", format_error(s.min_abs_det.value), s.min_abs_det.pose);
  ctx.out << "The thesis' claim (no singularity within " << fixed(options.scan.max_angle, 4) << " rad): "
          << (s.claim_holds ? "holds on every pose sampled (a sampled scan cannot prove it: see certify)"
                            : "does not hold")
          << "\n";
  if (s.first_singular_angle)
    ctx.out << "First singular angle found: " << fixed(*s.first_singular_angle, 4) << " rad ("
            << degrees(*s.first_singular_angle) << "), searched up to " << fixed(s.searched_angle, 4)
            << " rad; the singular pose (inside the workspace):\n    --pose " << typed_pose(s.first_singular_pose)
            << "\n";
  else
    ctx.out << "No singular pose found with a rotation up to " << fixed(s.searched_angle, 4) << " rad ("
            << degrees(s.searched_angle) << ")\n";
  return ExitStatus::ok;
}

}  // namespace hexaglide::app
