#pragma once
/// Time-optimal retiming of a pose trajectory's path (docs/model.md "Retiming"): the fastest
/// motion along the same geometric path within the slider speed, acceleration, force and
/// motor torque limits, starting and ending no faster than the input (at rest where it is at
/// rest), by reachability analysis (TOPP-RA: Pham and Pham, "A new approach to time-optimal
/// path parameterization based on reachability analysis", IEEE T-RO 2018) on a grid of at
/// least kMinRetimeIntervals intervals, every limit holding at both ends of every interval.
/// The result's rows (each input row's pose, and between them at most a millisecond apart) then
/// go through the feasibility check exactly as `check` reads them from retimed.csv; where a
/// sample fails, the grid is refined there and the motion computed again.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hexaglide/feasibility/trajectory_check.hpp"

namespace hexaglide {

/// The largest path speed ds/dt a retiming gives (the original motion a million times faster).
inline constexpr double kMaxPathSpeed = 1e6;

/// The fewest intervals of the retiming's grid: a path of a few rows is cut finer, so that the
/// grid's answer is within a fraction of a per cent of the continuous optimum.
inline constexpr std::size_t kMinRetimeIntervals = 1000;

/// Why a path was not retimed.
enum class RetimeFault : std::uint8_t {
  none,
  impassable,  ///< a limit of the pose alone (workspace, condition, joints, distances) is broken
  stuck,       ///< no speed passes there: even at rest a force or torque limit cannot be met
  unresolved,  ///< after max_refinements the re-check still finds a violation (`recheck` says where)
  too_long,    ///< the result would last longer than RetimeOptions::max_duration (fault_use: s)
};

struct RetimeOptions {
  /// Rounds of refinement after a failed re-check.
  int max_refinements = 8;
  /// The longest step between the result's rows (s).
  double step = kCheckStep;
  /// The longest result (s) sampled: an hour, 3.6 million rows at 1 ms held in memory (200 MB).
  double max_duration = 3600.0;
  /// false: the grid's answer and its rows alone (no re-check, no refinement), for timing it.
  bool recheck = true;
  /// Fill Retimed::speed_allowed_by (for a picture of the result).
  bool speeds_allowed = false;
};

/// The limits a retiming enforces on the path speed, in the order of `speed_allowed_by`.
inline constexpr std::array<Limit, 4> kRetimedLimits{Limit::slider_speed, Limit::slider_acceleration, Limit::force,
                                                     Limit::motor_torque};

/// The result of retime().
struct Retimed {
  RetimeFault fault = RetimeFault::none;
  /// For a fault: where on the path (s, the original trajectory's time) and which limit.
  double fault_s = 0.0;
  Limit fault_limit = Limit::reach;
  LimitUse fault_use;

  /// The grid (s, the original time) and the path speed ds/dt the result has at it.
  std::vector<double> s, s_dot;
  /// With RetimeOptions::speeds_allowed, at each grid point the largest path speed each of
  /// kRetimedLimits alone allows there (+infinity where it allows any, or is not set; on a grid
  /// of more than 1,000 points only at about 500 of them, NaN at the others); else NaN.
  std::array<std::vector<double>, kRetimedLimits.size()> speed_allowed_by;
  /// At each grid point, a bit per Limit (1 << Limit) that is active in the result there.
  std::vector<std::uint16_t> binding_at;
  /// The limits active somewhere.
  CheckedLimits binding{};

  double original_duration = 0.0;
  /// The time-optimal answer on the grid (s).
  double grid_duration = 0.0;
  /// The result's duration (s): the grid's answer, sampled exactly (equal to it to rounding).
  double duration = 0.0;
  /// Whether the input is at rest at its start and end (its end row's velocity at most a
  /// ten-thousandth of the fastest row's, or 1e-6, in the path's metric; docs/model.md
  /// "Retiming"): the result then starts (ends) with every slider still; else no faster than
  /// the input there.
  bool starts_at_rest = false, ends_at_rest = false;
  int refinements = 0;  ///< rounds of refinement it took

  /// The result's rows: time and pose, the first and last the path's ends, and every input row
  /// among them (at the time the result passes it).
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
/// finite), within `evaluator`'s robot's limits. The path q(s), s the original time, is the C1
/// cubic through the rows with the check's row velocities (docs/model.md "Retiming"). Where
/// no limit bounds the path speed (the path stands still), the speed is capped at
/// kMaxPathSpeed. The forces use the robot's full dynamics, rail friction included, evaluated
/// at each grid point's own speed. Precondition: can_retime(evaluator.robot()).
Retimed retime(const LimitEvaluator& evaluator, std::span<const double> t, std::span<const Pose> q,
               const RetimeOptions& options = {});

}  // namespace hexaglide
