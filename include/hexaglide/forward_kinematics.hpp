#pragma once
/// Forward kinematics (thesis section 4.2, geometry.md "Forward kinematics").
#include <string_view>
#include <vector>

#include "hexaglide/pose.hpp"
#include "hexaglide/robot.hpp"

namespace hexaglide {

enum class FkMethod {
  newton,  ///< Newton with the analytic derivative, backtracking to stay where IK is real
  seed,    ///< the thesis' iteration: forward-difference Jacobian (step 1e-6), step / 1.5
};

enum class FkStatus {
  converged,          ///< the residual norm reached the tolerance
  max_iterations,     ///< the iteration limit came first
  singular,           ///< the derivative could not be inverted (a direct singularity)
  no_descent,         ///< no step along the Newton direction lowers the residual inside the
                      ///< reachable region (backtracking exhausted)
  unreachable_start,  ///< the initial pose has a leg with no real intersection
  non_finite_input,   ///< a target height or the initial pose is NaN or infinite
};

/// The thesis' forward-kinematics example (its Fig. 4.2; geometry.md "Forward kinematics"):
/// z_b = [1410 1540.9 1510.3 1019.1 931 1297.9] mm. Stated here once, for the menu's default,
/// the tests and the benchmarks.
SliderHeights thesis_example_heights();

/// A short English phrase for a status, e.g. "did not converge within the iteration limit".
std::string_view describe(FkStatus status);

struct FkOptions {
  FkMethod method = FkMethod::newton;
  /// Stop when || z(q) - z_target ||_2 <= tolerance (mm).
  double tolerance = 1e-9;
  /// Steps allowed at the most.
  int max_iterations = 100;
  /// Where the iteration starts: the reference pose unless told otherwise.
  Pose initial_pose = reference_pose();
};

struct FkResult {
  Pose pose = reference_pose();
  FkStatus status = FkStatus::max_iterations;
  /// Steps taken.
  int iterations = 0;
  /// Residual norm (mm) at the start pose, then after each step: iterations + 1 values.
  std::vector<double> errors;

  bool converged() const { return status == FkStatus::converged; }
};

/// Solves IK(q) = z_target for q, writing into `out`. Preconditions: options.tolerance >= 0
/// and options.max_iterations >= 0 (the app checks them at its boundary). Allocates nothing when
/// out.errors.capacity() > options.max_iterations (reserve once and reuse `out` in a loop).
void solve_forward_kinematics(const Robot& robot, const SliderHeights& z_target, const FkOptions& options,
                              FkResult& out);

/// The same, returning a fresh result (allocates its error history).
FkResult forward_kinematics(const Robot& robot, const SliderHeights& z_target, const FkOptions& options = {});

}  // namespace hexaglide
