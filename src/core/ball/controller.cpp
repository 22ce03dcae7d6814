// The reference ball controller: controller.hpp; the model is docs/ball_model.md B10.
#include "hexaglide/ball/controller.hpp"

#include <algorithm>
#include <cmath>

#include "hexaglide/ball/lqr.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/model/units.hpp"

namespace hexaglide {
namespace {

/// Share of each slider limit the tilt limits are designed to use: the rest covers what the
/// design's grid and its linearisation do not see.
constexpr double kLimitShare = 0.9;
/// Samples per side of the tilt box checked at construction.
constexpr int kBoxGrid = 9;
/// A target that moves by more than this from where its own motion predicted (mm), or whose
/// velocity does (mm/s), has jumped: the jump is blended in.
constexpr double kJumpDistance = 0.5;
constexpr double kJumpSpeed = 20.0;

/// max |d^k s / d tau^k| of smooth_step over [0, 1], k = 0..4 (the first peaks at 35/16, the
/// fourth at the ends, 840).
const std::array<double, 5>& smooth_step_peaks() {
  static const std::array<double, 5> peaks = [] {
    std::array<double, 5> p{};
    for (int i = 0; i <= 4000; ++i) {
      const std::array<double, 5> s = smooth_step(i / 4000.0);
      for (int k = 0; k < 5; ++k) p[k] = std::max(p[k], std::abs(s[k]));
    }
    return p;
  }();
  return peaks;
}

/// d z / d (theta_x, theta_y) at the pose `centre` tilted by `angle`: 6 x 2 (mm/rad), or
/// nothing where Jac is undefined.
std::optional<Eigen::Matrix<double, 6, 2>> tilt_sensitivity(const Robot& robot, const Pose& centre,
                                                            const Vector2& angle) {
  const Pose q = tilted_pose(centre, angle);
  const std::optional<Matrix6> jac = inverse_jacobian(robot, q);
  if (!jac) return std::nullopt;
  const Matrix6 dz_dq = slider_height_derivative(*jac, q);
  // (ry, -rx) change by world_tilt(centre, angle), linear in angle.
  Eigen::Matrix<double, 6, 2> S;
  for (int a = 0; a < 2; ++a) {
    const Vector2 w = world_tilt(centre, Vector2::Unit(a));
    S.col(a) = dz_dq.col(4) * w.x() - dz_dq.col(3) * w.y();
  }
  return S;
}

/// The tilt box's grid points: angle (i, j) of kBoxGrid x kBoxGrid up to +-half_width.
Vector2 box_point(int i, int j, double half_width) {
  const double step = 2.0 * half_width / (kBoxGrid - 1);
  return Vector2(-half_width + i * step, -half_width + j * step);
}

/// Per axis: limits the tilt acceleration so that after the tick the tilt rate is within
/// +-rate_max, the acceleration within +-acc_max, and the tilt can still be stopped within
/// +-tilt_max at acc_max (then it stays stoppable: the set is invariant under full braking).
/// Returns the new rate.
double limited_rate(double angle, double rate, double wanted_rate, double tilt_max, double rate_max, double acc_max,
                    double dt) {
  double lo = std::max(rate - acc_max * dt, -rate_max);
  double hi = std::min(rate + acc_max * dt, rate_max);
  // The rate w after the tick moves the tilt by (rate + w) dt / 2; braking from w takes
  // w^2 / (2 acc_max): w^2 + acc_max dt w <= 2 acc_max (room - rate dt / 2).
  const auto brake_bound = [&](double room, double r) {
    const double disc = acc_max * acc_max * dt * dt + 8.0 * acc_max * (room - r * dt / 2);
    return disc >= 0.0 ? (-acc_max * dt + std::sqrt(disc)) / 2.0 : -acc_max * dt / 2.0;
  };
  hi = std::min(hi, brake_bound(tilt_max - angle, rate));
  lo = std::max(lo, -brake_bound(tilt_max + angle, -rate));
  // lo > hi happens only through rounding at the edge; braking hardest is then the answer.
  if (lo > hi) return rate > 0.0 ? std::max(rate - acc_max * dt, -rate_max) : std::min(rate + acc_max * dt, rate_max);
  return std::clamp(wanted_rate, lo, hi);
}

}  // namespace

Vector2 world_tilt(const Pose& centre, const Vector2& angle) {
  // B10 is written in the platform's axes, which the yaw rz turns about z from the world's; rx
  // and ry tilt about the world's (R = Rx Ry Rz, docs/model.md), so the plate's in-plane
  // gravity is Rz(-rz) g (ry, -rx) to first order.
  const double c = std::cos(centre[5]), s = std::sin(centre[5]);
  return Vector2(c * angle.x() - s * angle.y(), s * angle.x() + c * angle.y());
}

Vector2 platform_tilt(const Pose& centre, const Vector2& world) {
  const double c = std::cos(centre[5]), s = std::sin(centre[5]);
  return Vector2(c * world.x() + s * world.y(), -s * world.x() + c * world.y());
}

Pose tilted_pose(const Pose& centre, const Vector2& angle) {
  const Vector2 w = world_tilt(centre, angle);
  Pose q = centre;
  q[3] = centre[3] - w.y();
  q[4] = centre[4] + w.x();
  return q;
}

std::optional<TiltBoxFault> find_tilt_box_fault(const Robot& robot, const BallControllerOptions& options) {
  const double half = options.max_tilt / std::sqrt(2.0);
  PoseCheckOptions check_options;
  check_options.reject_singular = true;
  const double limit = kNearDirectSingularityCondition / options.singularity_margin;
  for (int i = 0; i < kBoxGrid; ++i) {
    for (int j = 0; j < kBoxGrid; ++j) {
      const Pose q = tilted_pose(options.centre, box_point(i, j, half));
      TiltBoxFault fault;
      fault.pose = q;
      fault.check = check_pose(robot, q, check_options);
      fault.condition_limit = limit;
      if (!fault.check.inside()) return fault;
      const std::optional<JacobianAnalysis> analysis = analyse_jacobian(robot, fault.check.ik);
      fault.condition = analysis ? analysis->phi_q_condition_number : INFINITY;
      if (!(fault.condition <= limit)) return fault;
    }
  }
  return std::nullopt;
}

BallController::BallController(const Robot& robot, const BallControllerOptions& options, const CameraOptions& camera)
    : robot_(robot),
      options_(options),
      estimator_(
          BallModel(robot), options.estimator, camera.noise, options.tick,
          BallCamera(camera, options.tick).latency_ticks() + 3 * BallCamera(camera, options.tick).frame_ticks() + 4) {
  const BallModel model(robot);
  const double k = model.inertia_ratio(), r = model.radius();
  b_ = -model.gravity_W().z() / (1.0 + k);  // B10
  l_ = (model.face_height() + r + k * r) / (1.0 + k);

  const AxisModel axis = discrete_axis_model(b_, l_, options.tick);
  const LqiWeights& w = options.weights;
  Eigen::MatrixXd Q =
      Eigen::VectorXd((Eigen::VectorXd(5) << w.integral, w.position, w.velocity, w.tilt, w.tilt_rate).finished())
          .asDiagonal();
  const DiscreteLqr lqr = design_discrete_lqr(axis.A, axis.B, Q, Eigen::MatrixXd::Constant(1, 1, w.tilt_acceleration));
  K_ = lqr.K;

  // The slider limits in tilt coordinates: |dz_i/dt| <= sum_a |S_ia| |theta_a_dot| and
  // |d2z_i/dt2| <= sum_a |S_ia| |theta_a_ddot| + (curvature) |theta_dot|^2, bounded over the box.
  max_axis_tilt_ = options.max_tilt / std::sqrt(2.0);
  double s_max = 0.0, curvature = 0.0;
  const double h = 1e-4;
  for (int i = 0; i < kBoxGrid; ++i) {
    for (int j = 0; j < kBoxGrid; ++j) {
      const Vector2 angle = box_point(i, j, max_axis_tilt_);
      const auto S = tilt_sensitivity(robot, options.centre, angle);
      const auto Sx = tilt_sensitivity(robot, options.centre, angle + Vector2(h, 0));
      const auto Sy = tilt_sensitivity(robot, options.centre, angle + Vector2(0, h));
      if (!S || !Sx || !Sy) continue;  // find_tilt_box_fault rules this out
      for (int leg = 0; leg < kLegs; ++leg) {
        s_max = std::max(s_max, S->row(leg).cwiseAbs().sum());
        const double hessian = ((*Sx - *S).row(leg).cwiseAbs().sum() + (*Sy - *S).row(leg).cwiseAbs().sum()) / h;
        curvature = std::max(curvature, hessian);
      }
    }
  }
  s_max = std::max(s_max, 1e-9);
  max_tilt_rate_ = kLimitShare * options.max_slider_speed / s_max;
  // Keep the curvature term within half of the acceleration limit.
  const double acc_budget = kLimitShare * options.max_slider_acceleration;
  if (curvature * max_tilt_rate_ * max_tilt_rate_ > acc_budget / 2)
    max_tilt_rate_ = std::sqrt(acc_budget / 2 / curvature);
  max_tilt_acceleration_ = (acc_budget - curvature * max_tilt_rate_ * max_tilt_rate_) / s_max;
  smooth_step_peaks();  // computed now, not in the first step
  reset();
}

ReferenceBlend BallController::plan_blend(double t, const BallReference& from, const BallReference& target) const {
  // The blend is sized by what it adds to the path: closing the gap |e0| and braking the ball's
  // own speed |v0| need acceleration, jerk and snap of at most (S_k |e0| + k S_k-1 |v0| T) / T^k,
  // and through B10 tilt, tilt rate and tilt acceleration of those over b. The gap in speed
  // between the ball and a moving path is not in the bound: sized by it, a hand-over to a path
  // that starts at 222 mm/s (the figure eight) lasts 2.2 s, and the path runs 90 mm away from
  // the ball meanwhile; a short hand-over lets the tilt limits (limited_rate) shape that
  // acceleration instead, which is as fast as the ball can follow (docs/ball.md "The reference controller").
  const std::array<double, 5>& S = smooth_step_peaks();
  const double e = (from.p - target.p).norm(), v = from.v.norm(), share = options_.blend_share;
  const double limits[3] = {share * b_ * max_axis_tilt_, share * b_ * max_tilt_rate_,
                            share * b_ * max_tilt_acceleration_};
  ReferenceBlend blend;
  blend.start = t;
  blend.from_position = from.p;
  blend.from_velocity = from.v;
  const auto fits = [&](double T) {
    for (int k = 2; k <= 4; ++k)
      if ((S[k] * e + k * S[k - 1] * v * T) / std::pow(T, k) > limits[k - 2]) return false;
    return true;
  };
  double T = options_.min_blend_time;
  while (!fits(T) && T < 60.0) T *= 1.02;
  blend.duration = T;
  return blend;
}

Pose BallController::pose_at(const Vector2& angle) const { return tilted_pose(options_.centre, angle); }

void BallController::reset() {
  estimator_.reset();
  blend_ = ReferenceBlend{};
  tracking_ = false;
  angle_.setZero();
  rate_.setZero();
  integral_.setZero();
  pose_ = pose_at(angle_);
  z_ = inverse_kinematics(robot_, pose_).z;
}

BallCommand BallController::step(std::int64_t k, const BallReference& target,
                                 const std::optional<BallMeasurement>& measurement) {
  const double dt = options_.tick;
  estimator_.correct(k, measurement);
  BallCommand c;
  c.estimate = estimator_.estimate();
  const BallEstimate& e = c.estimate;

  // LQI on the error from the reference trajectory, with the feed-forward that keeps the
  // model B10 on it: b theta_ff - l theta_ff_ddot + bias = r_ddot.
  Vector2 wanted_acceleration;
  const double t = tick_time(k, dt);
  if (e.valid) {
    // A jump of the target (or the first sight of the ball) is blended in from where the
    // reference was (or the ball is), so that the LQI never sees a step.
    if (!tracking_) {
      BallReference ball;
      ball.p = e.p;
      ball.v = e.v;
      blend_ = plan_blend(t, ball, target);
      tracking_ = true;
    } else {
      const BallReference& last = last_target_;
      const Vector2 predicted = last.p + last.v * dt + last.a * (dt * dt / 2);
      if ((target.p - predicted).norm() > kJumpDistance || (target.v - last.v - last.a * dt).norm() > kJumpSpeed)
        blend_ = plan_blend(t, last_reference_, target);
    }
    c.reference = blend_.applied_to(target, t);
    last_target_ = target;
    last_reference_ = c.reference;
  }
  const BallReference& ref = c.reference;
  if (e.valid) {
    const Vector2 acc_ff = ref.snap / b_;
    const Vector2 angle_ff = (ref.a + l_ * acc_ff - e.bias) / b_;
    const Vector2 rate_ff = ref.jerk / b_;
    const Vector2 position_error = e.p - ref.p;
    for (int a = 0; a < 2; ++a) {
      Eigen::Matrix<double, 5, 1> x;
      x << integral_[a], position_error[a], e.v[a] - ref.v[a], angle_[a] - angle_ff[a], rate_[a] - rate_ff[a];
      wanted_acceleration[a] = acc_ff[a] - K_.dot(x);
    }
  } else {
    // Nothing seen yet: keep the plate level and still (only the tilt part of the feedback).
    for (int a = 0; a < 2; ++a) wanted_acceleration[a] = -(K_(0, 3) * angle_[a] + K_(0, 4) * rate_[a]);
  }

  Vector2 new_rate;
  for (int a = 0; a < 2; ++a) {
    const double wanted = rate_[a] + wanted_acceleration[a] * dt;
    new_rate[a] = limited_rate(angle_[a], rate_[a], wanted, max_axis_tilt_, max_tilt_rate_, max_tilt_acceleration_, dt);
    if (std::abs(new_rate[a] - wanted) > 1e-12) c.limited = true;
  }
  c.tilt.angle = angle_;
  c.tilt.rate = rate_;
  c.tilt.acceleration = (new_rate - rate_) / dt;
  const Vector2 new_angle = angle_ + (rate_ + new_rate) * (dt / 2);

  PoseCheckOptions check_options;
  check_options.reject_singular = true;
  const PoseCheck check = check_pose(robot_, pose_at(new_angle), check_options);
  if (check.inside()) {
    angle_ = new_angle;
    rate_ = new_rate;
    pose_ = pose_at(angle_);
    z_ = check.ik.z;
  } else {
    // Never met inside the checked tilt box; should it be: stay where the platform is.
    c.held = true;
    c.tilt.rate.setZero();
    c.tilt.acceleration.setZero();
    rate_.setZero();
  }
  if (e.valid && !c.limited && (e.p - ref.p).norm() < options_.integral_zone) integral_ += (e.p - ref.p) * dt;
  estimator_.predict(c.tilt);
  c.pose = pose_;
  c.z = z_;
  return c;
}

}  // namespace hexaglide
