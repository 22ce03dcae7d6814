#include "hexaglide/feasibility/trajectory_check.hpp"

#include <cmath>

#include "hexaglide/ball/platform_motion.hpp"
#include "numerics/row_estimates.hpp"

namespace hexaglide {

TrajectorySampler::TrajectorySampler(double max_step) : max_step_(max_step) {
  t_.reserve(kWindow);
  q_.reserve(kWindow);
}

void TrajectorySampler::push(double t, const Pose& q) {
  drop_done_rows();
  t_.push_back(t);
  q_.push_back(q);
}

void TrajectorySampler::finish() { finished_ = true; }

bool TrajectorySampler::ready(std::size_t k) const {
  if (finished_) return true;
  // The first row's velocity follows the trend of the three inner rows after it.
  if (first_row_ + k == 0) return t_.size() >= 5;
  return k + 1 < t_.size();
}

TrajectorySampler::Estimate TrajectorySampler::estimate(std::size_t k) const {
  const std::size_t n = first_row_ + t_.size();  // every row, once finished
  const auto inner = [&](std::size_t j) {
    Estimate e;
    e.velocity = detail::inner_velocity<Vector6>(t_[j - 1], t_[j], t_[j + 1], q_[j - 1], q_[j], q_[j + 1]);
    e.acceleration = detail::inner_acceleration<Vector6>(t_[j - 1], t_[j], t_[j + 1], q_[j - 1], q_[j], q_[j + 1]);
    return e;
  };
  Estimate e;
  if (finished_ && n == 2) {
    e.velocity = (q_[1] - q_[0]) / (t_[1] - t_[0]);
    return e;
  }
  // The end rows take the nearest inner row's acceleration; their velocity follows its trend
  // (row_estimates.hpp, docs/model.md).
  const bool few = finished_ && n < 5;
  if (first_row_ + k == 0) {
    const Vector6 m1 = inner(1).acceleration;
    e.acceleration = m1;
    const Vector6 trend = few ? m1
                              : detail::acceleration_trend<Vector6>(t_[0], t_[1], t_[2], t_[3], m1,
                                                                    inner(2).acceleration, inner(3).acceleration);
    e.velocity = detail::end_row_velocity<Vector6>(t_[0], t_[1], q_[0], q_[1], trend, m1, inner(1).velocity,
                                                   detail::EndSpeed::no_faster_than_rows);
    return e;
  }
  if (finished_ && first_row_ + k + 1 == n) {
    const Vector6 m1 = inner(k - 1).acceleration;
    e.acceleration = m1;
    const Vector6 trend =
        few ? m1
            : detail::acceleration_trend<Vector6>(t_[k], t_[k - 1], t_[k - 2], t_[k - 3], m1, inner(k - 2).acceleration,
                                                  inner(k - 3).acceleration);
    e.velocity = detail::end_row_velocity<Vector6>(t_[k], t_[k - 1], q_[k], q_[k - 1], trend, m1, inner(k - 1).velocity,
                                                   detail::EndSpeed::no_faster_than_rows);
    return e;
  }
  return inner(k);
}

void TrajectorySampler::drop_done_rows() {
  // The interval being sampled keeps its start estimate; the rows before it are needed only
  // by the estimates of the rows up to three after (and the last row's, four back).
  if (piece_ <= 4) return;
  const std::size_t done = piece_ - 4;
  t_.erase(t_.begin(), t_.begin() + static_cast<std::ptrdiff_t>(done));
  q_.erase(q_.begin(), q_.begin() + static_cast<std::ptrdiff_t>(done));
  first_row_ += done;
  piece_ -= done;
}

bool TrajectorySampler::next(Sample& s) {
  if (piece_ + 1 < t_.size()) {
    if (step_ == 0) {
      if (!ready(piece_) || !ready(piece_ + 1)) return false;
      start_ = estimate(piece_);
      end_ = estimate(piece_ + 1);
    }
    const double t0 = t_[piece_], t1 = t_[piece_ + 1], h = t1 - t0;
    // The pieces of this interval: at most max_step long (the 1e-9 keeps a row spacing of
    // exactly max_step, in rounding, from getting a second sample).
    const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(h / max_step_ - 1e-9)));
    s.row = first_row_ + piece_;
    s.at_row = step_ == 0;
    if (s.at_row) {
      s.t = t0;
      s.q = Pose(q_[piece_]);
      s.q_dot = start_.velocity;
      s.q_ddot = start_.acceleration;
    } else {
      s.t = t0 + static_cast<double>(step_) * (h / static_cast<double>(pieces));
      Vector6 value;
      detail::motion_between_rows<Vector6>(t0, t1, q_[piece_], q_[piece_ + 1], start_, end_, s.t, value, s.q_dot,
                                           s.q_ddot);
      s.q = Pose(value);
    }
    if (++step_ == pieces) {
      step_ = 0;
      ++piece_;
    }
    ++samples_;
    return true;
  }
  if (!finished_ || last_given_ || t_.empty()) return false;
  const std::size_t last = t_.size() - 1;
  const Estimate e = estimate(last);
  s.t = t_[last];
  s.q = Pose(q_[last]);
  s.q_dot = e.velocity;
  s.q_ddot = e.acceleration;
  s.row = first_row_ + last;
  s.at_row = true;
  last_given_ = true;
  ++samples_;
  return true;
}

void FeasibilityRecord::add(double t, const LimitUses& uses) {
  ++samples_;
  bool violated = false;
  for (int k = 0; k < kLimitCount; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (!checked_[i]) continue;
    const LimitUse& u = uses[i];
    if (!(u.use > worst_[i].use)) continue;  // NaN included: not defined at this instant
    worst_[i] = {u.use, t, u};
  }
  for (int k = 0; k < kLimitCount; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (!checked_[i] || !exceeds(limit_at(k), uses[i].use)) continue;
    violated = true;
    if (!first_) first_ = Violation{t, limit_at(k), uses[i]};
    break;
  }
  if (violated) ++violating_;
}

TrajectoryChecker::TrajectoryChecker(const LimitEvaluator& evaluator, double max_step)
    : evaluator_(evaluator), sampler_(max_step), record_(evaluator.checked()) {}

bool TrajectoryChecker::next(TrajectorySampler::Sample& sample, LimitUses& uses) {
  if (!sampler_.next(sample)) return false;
  const SampleMotion m = sample_motion(sample);
  uses = evaluator_.uses(sample.q, m.R_WP, m.twist, m.acceleration);
  record_.add(sample.t, uses);
  return true;
}

SampleMotion sample_motion(const TrajectorySampler::Sample& sample) {
  const PlatformMotion m = platform_motion(sample.q, sample.q_dot, sample.q_ddot);
  SampleMotion out;
  out.R_WP = m.R_WP;
  out.twist << m.v_WC, m.w_W;
  out.acceleration << m.a_WC, m.alpha_W;
  return out;
}

}  // namespace hexaglide
