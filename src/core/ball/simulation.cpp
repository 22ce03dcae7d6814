// A ball scenario at 1 kHz: simulation.hpp.
#include "hexaglide/ball/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>

#include "hexaglide/model/units.hpp"

namespace hexaglide {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// CPU time of this thread (s): the controller's own time, without what the OS gave to other
/// processes meanwhile (a loaded machine would otherwise decide the worst step).
double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// The platform's motion rotated about C by R_error (the level error the controller does not see).
PlatformMotion with_error(PlatformMotion m, const Matrix3& R_error) {
  m.R_WP = R_error * m.R_WP;
  m.w_W = R_error * m.w_W;
  m.alpha_W = R_error * m.alpha_W;
  return m;
}

/// The tilt (B10's axes) of a pose's rates, for the filter of an uncontrolled run.
TiltMotion tilt_of(const PoseRates& r, const Pose& centre) {
  TiltMotion t;
  t.angle = platform_tilt(centre, Vector2(r.q[4] - centre[4], -(r.q[3] - centre[3])));
  t.rate = platform_tilt(centre, Vector2(r.q_dot[4], -r.q_dot[3]));
  t.acceleration = platform_tilt(centre, Vector2(r.q_ddot[4], -r.q_ddot[3]));
  return t;
}

/// The platform of an uncontrolled run at time t: along the trajectory, or at rest at the centre.
PoseRates uncontrolled_pose(const BallScenario& s, double t) {
  if (s.trajectory.samples() > 0) return s.trajectory.at(t);
  PoseRates r;
  r.q = s.controller.centre;
  return r;
}

}  // namespace

PlatformMotion tilting_platform(const Pose& centre, const TiltMotion& tilt, double s) {
  const Vector2 angle = tilt.angle + tilt.rate * s + tilt.acceleration * (s * s / 2);
  const Vector2 rate = world_tilt(centre, tilt.rate + tilt.acceleration * s);
  const Vector2 acceleration = world_tilt(centre, tilt.acceleration);
  Vector6 q_dot = Vector6::Zero(), q_ddot = Vector6::Zero();
  q_dot[3] = -rate.y();
  q_dot[4] = rate.x();
  q_ddot[3] = -acceleration.y();
  q_ddot[4] = acceleration.x();
  return platform_motion(tilted_pose(centre, angle), q_dot, q_ddot);
}

BallSimulation::BallSimulation(const Robot& robot, const BallScenario& scenario)
    : model_(robot),
      centre_(scenario.controller.centre),
      dt_(scenario.controller.tick),
      R_error_(rotation_from_rpy(scenario.level_error.x(), scenario.level_error.y(), 0.0)),
      kick_(scenario.kick),
      camera_(scenario.camera, scenario.controller.tick) {
  ball_.p_PQ = scenario.start_position;
  ball_.v_PQ = scenario.start_velocity;
  begin_tick();
}

void BallSimulation::begin_tick() {
  if (kick_ && time() >= kick_->time - 1e-9) {
    ball_.v_PQ += kick_->velocity;
    kick_.reset();
  }
  measurement_ = camera_.tick(k_, ball_.p_PQ);
}

BallSample BallSimulation::advance(const PlatformMotion& start, const PlatformMotion& middle,
                                   const PlatformMotion& end) {
  BallSample sample;
  sample.t = time();
  sample.ball = ball_;
  sample.estimate = sample.target = Vector2(kNaN, kNaN);
  const PlatformMotion start_W = with_error(start, R_error_);
  sample.pose = pose_from(start_W.p_WC, start_W.R_WP);
  sample.p_WB = ball_centre_W(model_, ball_, start_W);
  sample.tilt = std::acos(std::clamp(start_W.R_WP(2, 2), -1.0, 1.0));
  const BallRates rates =
      step_ball(model_, ball_, start_W, with_error(middle, R_error_), with_error(end, R_error_), dt_);
  sample.contact = rates.contact;
  event_ = ball_event(model_, sample.ball, rates.contact);
  ++k_;
  begin_tick();
  return sample;
}

BallSample BallSimulation::advance(const TiltMotion& tilt) {
  BallSample sample = advance(tilting_platform(centre_, tilt, 0.0), tilting_platform(centre_, tilt, dt_ / 2),
                              tilting_platform(centre_, tilt, dt_));
  tilt_.angle = tilt.angle + tilt.rate * dt_ + tilt.acceleration * (dt_ * dt_ / 2);
  tilt_.rate = tilt.rate + tilt.acceleration * dt_;
  tilt_.acceleration = tilt.acceleration;
  return sample;
}

BallSample BallSimulation::advance(const Vector2& tilt_acceleration) {
  TiltMotion tilt = tilt_;
  tilt.acceleration = tilt_acceleration;
  return advance(tilt);
}

BallRun run_ball_scenario(const Robot& robot, const BallScenario& scenario) {
  const BallControllerOptions& options = scenario.controller;
  const double dt = options.tick;
  const std::int64_t ticks = std::llround(scenario.duration / dt);

  BallSimulation plant(robot, scenario);
  std::optional<BallController> controller;
  std::optional<BallEstimator> estimator;  // uncontrolled runs: what the filter would see
  if (scenario.controlled) {
    controller.emplace(robot, options, scenario.camera);
  } else {
    estimator.emplace(plant.model(), options.estimator, scenario.camera.noise, dt,
                      plant.camera().latency_ticks() + 3 * plant.camera().frame_ticks() + 4);
  }

  BallRun run;
  run.samples.reserve(static_cast<std::size_t>(ticks) + 1);
  for (std::int64_t k = 0; k <= ticks; ++k) {
    const double t = plant.time();
    BallSample sample;
    if (controller) {
      const BallReference reference = scenario.target.at(t);
      const SliderHeights z = controller->set_points();
      const double before = thread_seconds();
      const BallCommand command = controller->step(k, reference, plant.measurement());
      const double step_time = thread_seconds() - before;
      run.held_ticks += command.held ? 1 : 0;
      sample = plant.advance(command.tilt);
      sample.target = reference.p;
      sample.z = z;
      sample.step_time = step_time;
      if (command.estimate.valid) sample.estimate = command.estimate.p;
    } else {
      const PoseRates r0 = uncontrolled_pose(scenario, t);
      estimator->correct(k, plant.measurement());
      const Vector2 estimate = estimator->estimate().valid ? estimator->estimate().p : Vector2(kNaN, kNaN);
      estimator->predict(tilt_of(r0, options.centre));
      const PoseRates r1 = uncontrolled_pose(scenario, t + dt / 2), r2 = uncontrolled_pose(scenario, t + dt);
      sample = plant.advance(platform_motion(r0.q, r0.q_dot, r0.q_ddot), platform_motion(r1.q, r1.q_dot, r1.q_ddot),
                             platform_motion(r2.q, r2.q_dot, r2.q_ddot));
      sample.estimate = estimate;
      sample.z = inverse_kinematics(robot, r0.q).z;
    }
    run.samples.push_back(sample);
    if (plant.event() != BallEvent::none) {
      run.stop = plant.event();
      run.stop_time = t;
      break;
    }
  }
  return run;
}

}  // namespace hexaglide
