#include "hexaglide/forward_kinematics.hpp"

#include <Eigen/LU>

#include "hexaglide/inverse_kinematics.hpp"
#include "hexaglide/jacobian.hpp"

namespace hexaglide {

SliderHeights thesis_example_heights() { return {1410.0, 1540.9, 1510.3, 1019.1, 931.0, 1297.9}; }

std::string_view describe(FkStatus status) {
  switch (status) {
    case FkStatus::converged: return "converged";
    case FkStatus::max_iterations: return "did not converge within the iteration limit";
    case FkStatus::singular: return "the Jacobian is singular (a direct singularity)";
    case FkStatus::no_descent: return "no step lowers the error inside the reachable region";
    case FkStatus::non_finite_input: return "the slider heights or the initial pose are not finite";
    case FkStatus::unreachable_start: return "the initial pose is unreachable (a bar cannot reach its rail)";
  }
  return "unknown status";
}

namespace {

/// Backtracking halves a step at most this many times (2^-40 of a step is below any tolerance).
constexpr int kMaxHalvings = 40;
/// The thesis' step reduction `escala` (eq. 4.9).
constexpr double kSeedScale = 1.5;
/// The thesis' method: forward-difference step (mm, rad), geometry.md.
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

}  // namespace

void solve_forward_kinematics(const Robot& robot, const SliderHeights& z_target, const FkOptions& options,
                              FkResult& out) {
  out.errors.clear();
  out.iterations = 0;
  out.pose = options.initial_pose;
  if (!z_target.allFinite() || !options.initial_pose.allFinite()) {
    out.status = FkStatus::non_finite_input;
    return;
  }
  IkResult ik = inverse_kinematics(robot, out.pose);
  if (!ik.intersects()) {
    out.status = FkStatus::unreachable_start;
    return;
  }
  double error = (ik.z - z_target).norm();
  out.errors.push_back(error);
  while (error > options.tolerance) {
    if (out.iterations >= options.max_iterations) {
      out.status = FkStatus::max_iterations;
      return;
    }
    const Vector6 residual = ik.z - z_target;
    Matrix6 derivative;
    if (options.method == FkMethod::newton) {
      const std::optional<Matrix6> jac = inverse_jacobian(robot, ik);
      if (!jac) {
        out.status = FkStatus::singular;
        return;
      }
      derivative = slider_height_derivative(*jac, out.pose);
    } else {
      derivative = slider_height_difference(robot, out.pose, ik.z);
    }
    const Eigen::PartialPivLU<Matrix6> lu(derivative);
    if (!(std::abs(lu.determinant()) > 0.0)) {
      out.status = FkStatus::singular;
      return;
    }
    Vector6 step = -lu.solve(residual);
    if (!step.allFinite()) {
      out.status = FkStatus::singular;
      return;
    }
    if (options.method == FkMethod::seed) {
      // The thesis takes the damped step as it is (eq. 4.9), wherever it lands.
      step /= kSeedScale;
      out.pose += step;
      ik = inverse_kinematics(robot, out.pose);
      if (!ik.intersects()) {
        out.status = FkStatus::no_descent;
        return;
      }
      error = (ik.z - z_target).norm();
    } else {
      // Newton step, halved until it stays where IK is real and lowers the error.
      int halvings = 0;
      for (;; ++halvings) {
        if (halvings > kMaxHalvings) {
          out.status = FkStatus::no_descent;
          return;
        }
        const Pose trial(out.pose + step);
        IkResult trial_ik = inverse_kinematics(robot, trial);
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
    }
    ++out.iterations;
    out.errors.push_back(error);
  }
  out.status = FkStatus::converged;
}

FkResult forward_kinematics(const Robot& robot, const SliderHeights& z_target, const FkOptions& options) {
  FkResult out;
  out.errors.reserve(static_cast<std::size_t>(std::max(options.max_iterations, 0)) + 1);
  solve_forward_kinematics(robot, z_target, options, out);
  return out;
}

}  // namespace hexaglide
