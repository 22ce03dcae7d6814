#include "hexaglide/kinematics/forward_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "lu_bounds.hpp"

namespace hexaglide {

SliderHeights thesis_example_heights() { return {1410.0, 1540.9, 1510.3, 1019.1, 931.0, 1297.9}; }

std::string_view describe(FkStatus status) {
  switch (status) {
    case FkStatus::converged: return "converged";
    case FkStatus::max_iterations: return "did not converge within the iteration limit";
    case FkStatus::direct_singularity: return "the iterate reached a direct singularity (Phi_q cannot be inverted)";
    case FkStatus::inverse_singularity:
      return "a bar turned horizontal at the iterate (an inverse singularity, where Jac is undefined)";
    case FkStatus::angle_singularity:
      return "the iterate reached ry = +-pi/2, where the roll-pitch-yaw angles are singular";
    case FkStatus::no_descent: return "no step lowers the error inside the reachable region";
    case FkStatus::stagnated:
      return "the iteration stagnated: the error stopped falling at the precision of double arithmetic, above the "
             "tolerance";
    case FkStatus::diverged:
      return "the error is beyond the range of double arithmetic (heights beyond about 1e154 mm)";
    case FkStatus::non_finite_input: return "the slider heights or the initial pose are not finite";
    case FkStatus::unreachable_start: return "the initial pose is unreachable (a bar cannot reach its rail)";
    case FkStatus::invalid_options: return "the tolerance must be a finite number >= 0 and the iteration limit >= 0";
  }
  return "unknown status";
}

double fk_precision_floor(const Robot& robot, const SliderHeights& z_target) {
  // Each height is a sum of terms of the size of the bar and the heights themselves; a few
  // units in their last place per leg, and sqrt(6) legs in the norm.
  const double scale = robot.longest_bar_length() + z_target.cwiseAbs().maxCoeff();
  return 16.0 * std::numeric_limits<double>::epsilon() * scale * std::sqrt(6.0);
}

std::optional<SliderConflict> find_slider_conflict(const Robot& robot, const SliderHeights& z) {
  const auto slider = [&](int i) { return robot.leg(i).slider_point_W(z[i]); };
  for (int a = 0; a < kLegs; ++a)
    for (int b = a + 1; b < kLegs; ++b) {
      const double distance = (slider(a) - slider(b)).norm();
      const double span =
          robot.bar_length(a) + robot.bar_length(b) + (robot.joints_P()[a] - robot.joints_P()[b]).norm();
      if (!(distance <= span)) return SliderConflict{a, b, distance, span};
    }
  return std::nullopt;
}

namespace {

/// Backtracking halves a step at most this many times (2^-40 of a step is below any tolerance).
constexpr int kMaxHalvings = 40;
/// The thesis' step reduction `escala` (eq. 4.9).
constexpr double kSeedScale = 1.5;
/// The thesis' method: forward-difference step (mm, rad), docs/model.md.
constexpr double kSeedDifferenceStep = 1e-6;

/// d z / d q by forward differences of IK (thesis eq. 4.8), one column per pose coordinate.
Matrix6 slider_height_difference(const Robot& robot, const Pose& q, const SliderHeights& z) {
  Matrix6 d;
  for (int j = 0; j < 6; ++j) {
    Pose qj = q;
    qj[j] += kSeedDifferenceStep;
    d.col(j) = (inverse_kinematics(robot, qj).z - z) / kSeedDifferenceStep;
  }
  return d;
}

/// Why the derivative at an iterate cannot be formed, judged on the analytic matrices
/// (docs/model.md "Singularities") whatever the method: a horizontal bar, or ry = +-pi/2;
/// converged when it can. (Direct singularities, where it cannot be inverted, come next.)
FkStatus parametrisation_singularity(const IkResult& ik, const Pose& q) {
  if (!(ik.radicand.array() > 0.0).all()) return FkStatus::inverse_singularity;
  if (!(std::abs(std::cos(q[4])) >= kAngleSingularityCosine)) return FkStatus::angle_singularity;
  return FkStatus::converged;
}

/// The LU of a derivative dz/dq whose rotational columns are scaled by s_2, so that it is unit-free.
Eigen::PartialPivLU<Matrix6> scaled_lu(const Matrix6& derivative, double s2) {
  Matrix6 scaled = derivative;
  scaled.rightCols<3>() /= s2;
  return Eigen::PartialPivLU<Matrix6>(scaled);
}

/// The Newton step -(dz/dq)^-1 r with dz/dq = -Jinv blockdiag(I, E) (jacobian.hpp), from the
/// scaled_lu of the derivative.
Vector6 newton_step(const Eigen::PartialPivLU<Matrix6>& lu, const Vector6& residual, double s2) {
  Vector6 step = -lu.solve(residual);
  step.tail<3>() /= s2;
  return step;
}

}  // namespace

void solve_forward_kinematics(const Robot& robot, const SliderHeights& z_target, const FkOptions& options,
                              FkResult& out) {
  out.errors.clear();
  out.iterations = 0;
  out.pose = options.initial_pose;
  if (!(std::isfinite(options.tolerance) && options.tolerance >= 0.0) || options.max_iterations < 0) {
    out.status = FkStatus::invalid_options;
    return;
  }
  if (!z_target.allFinite() || !options.initial_pose.allFinite()) {
    out.status = FkStatus::non_finite_input;
    return;
  }
  IkResult ik = inverse_kinematics(robot, out.pose);
  if (!ik.intersects()) {
    out.status = FkStatus::unreachable_start;
    return;
  }
  const double floor = fk_precision_floor(robot, z_target);
  const double s2 = robot.joint_radius();
  double error = (ik.z - z_target).norm();
  out.errors.push_back(error);
  for (;;) {
    if (!std::isfinite(error)) {
      out.status = FkStatus::diverged;
      return;
    }
    if (error <= options.tolerance) break;
    if (out.iterations >= options.max_iterations) {
      out.status = FkStatus::max_iterations;
      return;
    }
    if (const FkStatus singular = parametrisation_singularity(ik, out.pose); singular != FkStatus::converged) {
      out.status = singular;
      return;
    }
    const Vector6 residual = ik.z - z_target;
    // Jinv is defined here (every radicand > 0, and IK intersects at every iterate).
    const bool newton = options.method == FkMethod::newton;
    const Eigen::PartialPivLU<Matrix6> lu =
        scaled_lu(newton ? slider_height_derivative(*inverse_jacobian(robot, ik), out.pose)
                         : slider_height_difference(robot, out.pose, ik.z),
                  s2);
    // The same test for both methods, on the analytic Phi_q; Newton's own LU settles it
    // without a second one when the iterate is far from a direct singularity.
    if (!(newton && detail::derivative_proves_regular(robot, ik, lu)) && at_direct_singularity(robot, ik)) {
      out.status = FkStatus::direct_singularity;
      return;
    }
    Vector6 step = newton_step(lu, residual, s2);
    if (!step.allFinite()) {
      out.status = FkStatus::direct_singularity;
      return;
    }
    if (options.method == FkMethod::seed) {
      // The thesis takes the damped step as it is (eq. 4.9), wherever it lands.
      out.pose += step / kSeedScale;
      ik = inverse_kinematics(robot, out.pose);
      if (!ik.intersects()) {
        out.status = FkStatus::no_descent;
        return;
      }
      const double previous = error;
      error = (ik.z - z_target).norm();
      ++out.iterations;
      out.errors.push_back(error);
      // Near the solution the error falls by 3 a step; once it stops falling at the floor,
      // more steps only move it about in the last digits.
      if (!(error < previous) && previous <= floor && error > options.tolerance) {
        out.status = FkStatus::stagnated;
        return;
      }
      continue;
    }
    // Newton step, halved until it stays where IK is real and lowers the error.
    int halvings = 0;
    for (;; ++halvings) {
      if (halvings > kMaxHalvings) {
        out.status = error <= floor ? FkStatus::stagnated : FkStatus::no_descent;
        return;
      }
      const Pose trial(out.pose + step);
      const IkResult trial_ik = inverse_kinematics(robot, trial);
      if (trial_ik.intersects()) {
        const double trial_error = (trial_ik.z - z_target).norm();
        if (trial_error < error) {
          out.pose = trial;
          ik = trial_ik;
          error = trial_error;
          break;
        }
      }
      step *= 0.5;
    }
    ++out.iterations;
    out.errors.push_back(error);
  }
  out.ik = ik;
  out.status = FkStatus::converged;
}

FkResult forward_kinematics(const Robot& robot, const SliderHeights& z_target, const FkOptions& options) {
  FkResult out;
  // A huge iteration limit must not reserve gigabytes up front: the history grows as steps are taken.
  out.errors.reserve(static_cast<std::size_t>(std::clamp(options.max_iterations, 0, 1000)) + 1);
  solve_forward_kinematics(robot, z_target, options, out);
  return out;
}

}  // namespace hexaglide
