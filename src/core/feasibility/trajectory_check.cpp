#include "hexaglide/feasibility/trajectory_check.hpp"

#include <cmath>

#include "hexaglide/ball/platform_motion.hpp"
#include "numerics/natural_spline.hpp"

namespace hexaglide {

TrajectorySampler::TrajectorySampler(double max_step) : max_step_(max_step) {
  t_.reserve(kBlockRows + 2 * kMarginRows + 1);
  q_.reserve(kBlockRows + 2 * kMarginRows + 1);
}

void TrajectorySampler::push(double t, const Pose& q) {
  t_.push_back(t);
  q_.push_back(q);
  // Enough rows after the next piece for its spline to be the whole trajectory's.
  if (!solved_ && t_.size() >= piece_ + kBlockRows + kMarginRows) {
    solve();
    ready_ = t_.size() - kMarginRows;
  }
}

void TrajectorySampler::finish() {
  finished_ = true;
  solve();
  ready_ = t_.size() - 1;
}

void TrajectorySampler::solve() {
  m_ = detail::natural_spline_second_derivatives<Vector6>(t_, q_);
  solved_ = true;
}

void TrajectorySampler::drop_done_rows() {
  if (piece_ <= kMarginRows) return;
  const std::size_t done = piece_ - kMarginRows;
  t_.erase(t_.begin(), t_.begin() + static_cast<std::ptrdiff_t>(done));
  q_.erase(q_.begin(), q_.begin() + static_cast<std::ptrdiff_t>(done));
  first_row_ += done;
  piece_ -= done;
}

bool TrajectorySampler::next(Sample& s) {
  if (!solved_) return false;
  Vector6 third;
  if (piece_ < ready_) {
    const double h = t_[piece_ + 1] - t_[piece_];
    // The pieces of this interval: at most max_step long (the 1e-9 keeps a row spacing of
    // exactly max_step, in rounding, from getting a second sample).
    const auto pieces = static_cast<std::size_t>(std::max(1.0, std::ceil(h / max_step_ - 1e-9)));
    s.t = step_ == 0 ? t_[piece_] : t_[piece_] + static_cast<double>(step_) * (h / static_cast<double>(pieces));
    detail::natural_spline_on_piece<Vector6>(t_, q_, m_, piece_, s.t, s.q, s.q_dot, s.q_ddot, third);
    s.row = first_row_ + piece_;
    s.at_row = step_ == 0;
    if (++step_ == pieces) {
      step_ = 0;
      ++piece_;
    }
    ++samples_;
    return true;
  }
  if (finished_) {
    if (last_given_) return false;
    const std::size_t last = t_.size() - 1;
    s.t = t_[last];
    detail::natural_spline_on_piece<Vector6>(t_, q_, m_, last - 1, s.t, s.q, s.q_dot, s.q_ddot, third);
    s.q = Pose(q_[last]);  // the row itself, not its value through the spline's rounding
    s.row = first_row_ + last;
    s.at_row = true;
    last_given_ = true;
    ++samples_;
    return true;
  }
  drop_done_rows();
  solved_ = false;
  if (t_.size() >= piece_ + kBlockRows + kMarginRows) {
    solve();
    ready_ = t_.size() - kMarginRows;
    return next(s);
  }
  return false;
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
