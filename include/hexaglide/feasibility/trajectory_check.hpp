#pragma once
/// The feasibility check of a pose trajectory (docs/model.md "Feasibility of a trajectory"):
/// every limit of limits.hpp at every row and between rows, on the trajectory interpolated as
/// the ball command interpolates it (a natural cubic spline of each pose coordinate), at most
/// kCheckStep apart. Streams: rows go in, judged samples come out, in constant memory
/// whatever the trajectory's length.
#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "hexaglide/feasibility/limits.hpp"

namespace hexaglide {

/// The largest time step between the samples of the check (s): 1 ms, the controller's period.
inline constexpr double kCheckStep = 1e-3;

/// The samples of a trajectory given row by row: each row, and between two rows t_k, t_k+1
/// the ceil((t_k+1 - t_k) / max_step) - 1 equally spaced times, with the spline's pose and
/// its first and second time derivatives there. The spline through all rows is solved in
/// blocks of kBlockRows rows overlapping by kMarginRows on each side: a natural spline's
/// second derivatives feel a change kMarginRows rows away by (2 - sqrt 3)^64 ~ 1e-37 of it, so
/// the blocks give the whole spline's values to rounding.
class TrajectorySampler {
 public:
  static constexpr std::size_t kBlockRows = 4096;
  static constexpr std::size_t kMarginRows = 64;

  /// One instant of the trajectory.
  struct Sample {
    double t = 0.0;
    Pose q;
    Vector6 q_dot = Vector6::Zero();   ///< pose coordinates per s
    Vector6 q_ddot = Vector6::Zero();  ///< per s^2
    std::size_t row = 0;               ///< the row (0-based) at or before t
    bool at_row = false;               ///< t is that row's time
  };

  explicit TrajectorySampler(double max_step = kCheckStep);
  /// Adds the next row. Preconditions: t after the previous row's; q finite (a NaN would
  /// spread through its block's spline); no push after finish().
  void push(double t, const Pose& q);
  /// No more rows: the samples up to the last row become ready. Precondition: at least 2
  /// rows pushed.
  void finish();
  /// The next ready sample; false when none is ready (push more rows, or finish()).
  bool next(Sample& sample);
  /// Samples given so far.
  std::size_t samples() const { return samples_; }

 private:
  void solve();
  void drop_done_rows();

  double max_step_;
  std::vector<double> t_;
  std::vector<Vector6> q_, m_;
  std::size_t first_row_ = 0;  ///< the global number of row t_[0]
  std::size_t piece_ = 0;      ///< the next piece (local) to sample
  std::size_t step_ = 0;       ///< the next sample on that piece
  std::size_t ready_ = 0;      ///< pieces [0, ready_) have their final spline
  bool solved_ = false, finished_ = false, last_given_ = false;
  std::size_t samples_ = 0;
};

/// A limit broken at one instant.
struct Violation {
  double t = 0.0;
  Limit limit = Limit::reach;
  LimitUse use;
};

/// A limit's largest use over the trajectory, and where.
struct WorstUse {
  double use = -std::numeric_limits<double>::infinity();
  double t = std::numeric_limits<double>::quiet_NaN();
  LimitUse at;  ///< the figures at that instant
};

/// What the check found: the first violation and each checked limit's worst use.
class FeasibilityRecord {
 public:
  FeasibilityRecord() = default;
  explicit FeasibilityRecord(const CheckedLimits& checked) : checked_(checked) {}
  /// Takes in the uses at time t (after the previous one's). No allocation.
  void add(double t, const LimitUses& uses);
  bool feasible() const { return !first_; }
  const std::optional<Violation>& first_violation() const { return first_; }
  const std::array<WorstUse, kLimitCount>& worst() const { return worst_; }
  const CheckedLimits& checked() const { return checked_; }
  std::size_t samples() const { return samples_; }
  std::size_t violating_samples() const { return violating_; }

 private:
  CheckedLimits checked_{};
  std::optional<Violation> first_;
  std::array<WorstUse, kLimitCount> worst_{};
  std::size_t samples_ = 0, violating_ = 0;
};

/// The sampler, the limits and the record together: rows in, judged samples out.
class TrajectoryChecker {
 public:
  /// `evaluator` must outlive the checker.
  explicit TrajectoryChecker(const LimitEvaluator& evaluator, double max_step = kCheckStep);
  void push(double t, const Pose& q) { sampler_.push(t, q); }
  void finish() { sampler_.finish(); }
  /// Judges the next ready sample into the record; false when none is ready. Allocates only
  /// when a block of the spline is solved.
  bool next(TrajectorySampler::Sample& sample, LimitUses& uses);
  const FeasibilityRecord& record() const { return record_; }

 private:
  const LimitEvaluator& evaluator_;
  TrajectorySampler sampler_;
  FeasibilityRecord record_;
};

/// The rotation, twist (v_WC, w_W) and acceleration (a_WC, alpha_W) of a sample
/// (platform_motion.hpp).
struct SampleMotion {
  Matrix3 R_WP;
  Vector6 twist, acceleration;
};
SampleMotion sample_motion(const TrajectorySampler::Sample& sample);

}  // namespace hexaglide
