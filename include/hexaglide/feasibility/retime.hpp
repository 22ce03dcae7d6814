#pragma once
/// Time-optimal retiming of a pose trajectory's path (docs/model.md "Retiming"): the fastest
/// motion along the same geometric path, from rest to rest, within the slider speed,
/// acceleration and force limits, by reachability analysis (TOPP-RA: Pham and Pham, "A new
/// approach to time-optimal path parameterization based on reachability analysis", IEEE
/// T-RO 2018), then re-checked: the result's rows every millisecond go through the feasibility
/// check exactly as `check` reads them from retimed.csv, and where a sample fails the grid is
/// refined and the bounds near it lowered, until every sample holds.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hexaglide/feasibility/trajectory_check.hpp"

namespace hexaglide {

/// The largest path speed ds/dt a retiming gives (the original motion a million times faster).
inline constexpr double kMaxPathSpeed = 1e6;

/// Why a path was not retimed.
enum class RetimeFault : std::uint8_t {
  none,
  impassable,  ///< a limit of the pose alone (workspace, condition, joints, distances) is broken
  stuck,       ///< no speed passes there: even at rest the force limit cannot be met
  unresolved,  ///< after max_refinements the re-check still finds a violation (`recheck` says where)
  too_long,    ///< the result would last longer than RetimeOptions::max_duration (fault_use: s)
};

struct RetimeOptions {
  /// Rounds of refinement after a failed re-check.
  int max_refinements = 16;
  /// The time step of the result and its re-check (s).
  double step = kCheckStep;
  /// The longest result (s) sampled: an hour, 3.6 million rows at 1 ms held in memory (200 MB).
  double max_duration = 3600.0;
  /// false: the grid's answer and its samples alone (no re-check, no refinement), for timing it.
  bool recheck = true;
};

/// The limits a retiming enforces on the path speed, in the order of `speed_allowed_by`.
inline constexpr std::array<Limit, 3> kRetimedLimits{Limit::slider_speed, Limit::slider_acceleration, Limit::force};

/// The result of retime().
struct Retimed {
  RetimeFault fault = RetimeFault::none;
  /// For a fault: where on the path (s, the original trajectory's time) and which limit.
  double fault_s = 0.0;
  Limit fault_limit = Limit::reach;
  LimitUse fault_use;

  /// The grid (s, the original time) and the path speed ds/dt the result has at it.
  std::vector<double> s, s_dot;
  /// At each grid point, the largest path speed each of kRetimedLimits alone allows there
  /// (+infinity where it allows any, or is not set).
  std::array<std::vector<double>, kRetimedLimits.size()> speed_allowed_by;
  /// At each grid point, a bit per Limit (1 << Limit) that is active in the result there.
  std::vector<std::uint16_t> binding_at;
  /// The limits active somewhere.
  CheckedLimits binding{};

  double original_duration = 0.0;
  /// The time-optimal answer on the rows' grid (s), before the re-check: the motion at the
  /// bounds, its acceleration jumping where the binding limit changes.
  double grid_duration = 0.0;
  /// The result's (s): that motion averaged over 9 ms (8 ms longer), so that no jump in its
  /// acceleration makes the check's spline overshoot, and slowed where the re-check failed.
  double duration = 0.0;
  int refinements = 0;  ///< rounds of refinement it took

  /// The result every `step` from 0 (and at its end): time, pose.
  std::vector<double> t;
  std::vector<Pose> q;
  /// The feasibility check of those rows (what `check` finds in the file they are written to).
  FeasibilityRecord recheck;

  bool retimed() const { return fault == RetimeFault::none; }
};

/// Whether the robot sets a limit a retiming can enforce (one of kRetimedLimits): without one,
/// no motion is the fastest.
bool can_retime(const Robot& robot);

/// Retimes the path of the pose trajectory (t, q) (at least 2 rows, t strictly increasing,
/// finite), interpolated as the feasibility check interpolates it (s is the original time),
/// within `evaluator`'s robot's limits. Precondition: can_retime(evaluator.robot()). Where no
/// limit bounds the path speed (the path stands still), the speed is capped at kMaxPathSpeed.
/// The forces use the robot's full
/// dynamics, rail friction included: viscous friction through a tangent bound of sqrt(x) and
/// Coulomb friction at its full value, both on the side where they make the force larger, so
/// that every grid point's answer is a true bound.
Retimed retime(const LimitEvaluator& evaluator, std::span<const double> t, std::span<const Pose> q,
               const RetimeOptions& options = {});

}  // namespace hexaglide
