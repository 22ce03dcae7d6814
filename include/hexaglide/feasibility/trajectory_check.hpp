#pragma once
/// The feasibility check of a pose trajectory (docs/model.md "Feasibility of a trajectory"):
/// every limit of limits.hpp at every row and between rows, at most kCheckStep apart, on the
/// motion the rows stand for: at each row the velocity and acceleration are divided differences
/// of the rows about it (means of the motion's own, so that they never exceed what the motion
/// does: no ringing, no invented zero at the ends), and between rows the cubic whose
/// acceleration runs linearly from one row's to the next's. Streams: rows go in, judged samples
/// come out, in constant memory whatever the trajectory's length.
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
/// the ceil((t_k+1 - t_k) / max_step) - 1 equally spaced times, with the motion's pose and its
/// first and second time derivatives there (docs/model.md "Feasibility of a trajectory"). A
/// row's estimates need the rows next to it (the first and last, the four next to them), so a
/// sample comes out a few rows after its own. No allocation when the samples are taken as
/// they become ready (rows kept wait for them otherwise).
class TrajectorySampler {
 public:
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
  /// Adds the next row. Preconditions: t after the previous row's; q finite; no push after
  /// finish().
  void push(double t, const Pose& q);
  /// No more rows: the samples up to the last row become ready. Precondition: at least 2
  /// rows pushed.
  void finish();
  /// The next ready sample; false when none is ready (push more rows, or finish()).
  bool next(Sample& sample);
  /// Samples given so far.
  std::size_t samples() const { return samples_; }

 private:
  /// Rows kept when the samples are taken as they come: enough for the estimates of an end
  /// row and of the interval being sampled.
  static constexpr std::size_t kWindow = 12;
  /// A row's velocity and acceleration (docs/model.md "Feasibility of a trajectory").
  struct Estimate {
    Vector6 velocity = Vector6::Zero(), acceleration = Vector6::Zero();
  };
  /// The estimate at local row k, computed from the rows kept. Precondition: ready(k).
  Estimate estimate(std::size_t k) const;
  /// Whether every row the estimate at local row k needs has come.
  bool ready(std::size_t k) const;
  void drop_done_rows();

  double max_step_;
  std::vector<double> t_;
  std::vector<Vector6> q_;
  std::size_t first_row_ = 0;  ///< the global number of local row 0
  std::size_t piece_ = 0;      ///< the next interval (local) to sample
  std::size_t step_ = 0;       ///< the next sample on that interval
  Estimate start_, end_;       ///< the row estimates of the interval being sampled
  bool finished_ = false, last_given_ = false;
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
  /// Judges the next ready sample into the record; false when none is ready. No allocation.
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
