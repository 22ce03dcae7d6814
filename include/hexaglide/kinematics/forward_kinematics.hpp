#pragma once
/// Forward kinematics (thesis section 4.2, docs/model.md "Forward kinematics").
#include <optional>
#include <string_view>
#include <vector>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide {

enum class FkMethod {
  newton,  ///< Newton with the analytic derivative, backtracking to stay where IK is real
  seed,    ///< the thesis' iteration: forward-difference Jacobian (step 1e-6), step / 1.5
};

/// How a solve ended. Every comparison is written so that a NaN takes the failing branch: no
/// status but `converged` is ever reported for a residual that is not a number.
enum class FkStatus {
  converged,            ///< the residual norm reached the tolerance
  max_iterations,       ///< the iteration limit came first
  direct_singularity,   ///< the scaled Phi_q at the iterate has a reciprocal condition number
                        ///< below kDirectSingularityReciprocalCondition (jacobian.hpp)
  inverse_singularity,  ///< a bar is horizontal at the iterate: Jac (Jinv) is undefined there
  angle_singularity,    ///< ry = +-pi/2 at the iterate: the roll-pitch-yaw rates are undefined
                        ///< (gimbal lock; |cos ry| below kAngleSingularityCosine)
  no_descent,           ///< no step along the Newton direction lowers the residual inside the
                        ///< reachable region (backtracking exhausted), above the precision floor
  stagnated,            ///< the residual stopped falling at the precision double arithmetic
                        ///< reaches (fk_precision_floor), above the tolerance: ask for less
  diverged,             ///< the residual norm is not finite: its square overflows for heights
                        ///< (target or iterate) beyond about 1e154 mm
  unreachable_start,    ///< the initial pose has a leg with no real intersection
  non_finite_input,     ///< a target height or the initial pose is NaN or infinite
  invalid_options,      ///< the tolerance is not a finite number >= 0, or the iteration limit
                        ///< is negative
};

/// |cos ry| below this is an angle singularity of the roll-pitch-yaw coordinates.
inline constexpr double kAngleSingularityCosine = 1e-9;

/// The thesis' forward-kinematics example (its Fig. 4.2; docs/model.md "Forward kinematics"):
/// z_b = [1410 1540.9 1510.3 1019.1 931 1297.9] mm. Stated here once, for the menu's default,
/// the tests and the benchmarks.
SliderHeights thesis_example_heights();

/// A short English phrase for a status, e.g. "did not converge within the iteration limit".
std::string_view describe(FkStatus status);

/// The smallest residual norm (mm) double arithmetic can be trusted to reach for these
/// target heights: a few units in the last place of every height, summed over the six legs.
/// A tolerance below it ends as `stagnated` rather than `converged`.
double fk_precision_floor(const Robot& robot, const SliderHeights& z_target);

/// Two sliders farther apart than any pose allows: no platform joint pair can span them.
struct SliderConflict {
  int leg_a = 0, leg_b = 0;  ///< 0-based legs
  double distance = 0.0;     ///< |S_a - S_b| (mm), the sliders on their rails at the heights
  double span = 0.0;         ///< l_a + l_b + |B'_a - B'_b| (mm), the most two bars and the plate reach
};

/// A proof that no pose has the heights `z`, when a pair of sliders is farther apart than two
/// bars and the plate between their joints can reach (a necessary condition, cheap); nothing
/// when every pair passes (a pose may still not exist). No allocation.
std::optional<SliderConflict> find_slider_conflict(const Robot& robot, const SliderHeights& z);

struct FkOptions {
  FkMethod method = FkMethod::newton;
  /// Stop when || z(q) - z_target ||_2 <= tolerance (mm). Must be finite and >= 0 (else
  /// invalid_options); below fk_precision_floor the solve can only stagnate.
  double tolerance = 1e-9;
  /// Steps allowed at the most (>= 0, else invalid_options).
  int max_iterations = 100;
  /// Where the iteration starts: the reference pose unless told otherwise.
  Pose initial_pose = reference_pose();
};

struct FkResult {
  /// The solution when converged; otherwise the last iterate (the initial pose, as given, for
  /// invalid_options, non_finite_input and unreachable_start).
  Pose pose = reference_pose();
  FkStatus status = FkStatus::max_iterations;
  /// Steps taken.
  int iterations = 0;
  /// Residual norm (mm) at the start pose, then after each step: iterations + 1 values, never
  /// NaN (+infinity only as the last value of a `diverged` solve); empty for invalid_options,
  /// non_finite_input and unreachable_start.
  std::vector<double> errors;
  /// The inverse kinematics of `pose` when converged (the solve's last evaluation, kept so that
  /// a caller's check_pose of the pose need not repeat it); unspecified otherwise.
  IkResult ik;

  bool converged() const { return status == FkStatus::converged; }
};

/// Solves IK(q) = z_target for q, writing into `out`. Any input is accepted: what cannot be
/// solved is a status. Allocates nothing when out.errors.capacity() > options.max_iterations
/// (reserve once and reuse `out` in a loop).
void solve_forward_kinematics(const Robot& robot, const SliderHeights& z_target, const FkOptions& options,
                              FkResult& out);

/// The same, returning a fresh result (allocates its error history: room for at most a
/// thousand steps at first, more only as they are taken).
FkResult forward_kinematics(const Robot& robot, const SliderHeights& z_target, const FkOptions& options = {});

}  // namespace hexaglide
