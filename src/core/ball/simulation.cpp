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

PlatformMotion tilting_platform(const Pose& centre, const TiltMotion& tilt, double s, const Matrix3& R_error) {
  const Vector2 angle = tilt.angle + tilt.rate * s + tilt.acceleration * (s * s / 2);
  const Vector2 rate = world_tilt(centre, tilt.rate + tilt.acceleration * s);
  const Vector2 acceleration = world_tilt(centre, tilt.acceleration);
  Vector6 q_dot = Vector6::Zero(), q_ddot = Vector6::Zero();
  q_dot[3] = -rate.y();
  q_dot[4] = rate.x();
  q_ddot[3] = -acceleration.y();
  q_ddot[4] = acceleration.x();
  return with_error(platform_motion(tilted_pose(centre, angle), q_dot, q_ddot), R_error);
}

BallRun run_ball_scenario(const Robot& robot, const BallScenario& scenario) {
  const BallModel model(robot);
  const BallControllerOptions& options = scenario.controller;
  const double dt = options.tick;
  const std::int64_t ticks = std::llround(scenario.duration / dt);
  const Matrix3 R_error = rotation_from_rpy(scenario.level_error.x(), scenario.level_error.y(), 0.0);

  BallCamera camera(scenario.camera, dt);
  std::optional<BallController> controller;
  std::optional<BallEstimator> estimator;  // uncontrolled runs: what the filter would see
  if (scenario.controlled) {
    controller.emplace(robot, options, scenario.camera);
  } else {
    estimator.emplace(model, options.estimator, scenario.camera.noise, dt,
                      camera.latency_ticks() + 3 * camera.frame_ticks() + 4);
  }

  BallRun run;
  run.samples.reserve(static_cast<std::size_t>(ticks) + 1);
  BallState ball;
  ball.p_PQ = scenario.start_position;
  ball.v_PQ = scenario.start_velocity;
  bool kicked = false;
  for (std::int64_t k = 0; k <= ticks; ++k) {
    const double t = tick_time(k, dt);
    if (scenario.kick && !kicked && t >= scenario.kick->time - 1e-9) {
      ball.v_PQ += scenario.kick->velocity;
      kicked = true;
    }
    BallSample sample;
    sample.t = t;
    sample.ball = ball;
    const std::optional<BallMeasurement> measurement = camera.tick(k, ball.p_PQ);
    PlatformMotion start, middle, end;
    if (controller) {
      const BallReference reference = scenario.target.at(t);
      sample.target = reference.p;
      sample.z = controller->set_points();
      const double before = thread_seconds();
      const BallCommand command = controller->step(k, reference, measurement);
      sample.step_time = thread_seconds() - before;
      run.held_ticks += command.held ? 1 : 0;
      sample.estimate = command.estimate.valid ? command.estimate.p : Vector2(kNaN, kNaN);
      start = tilting_platform(options.centre, command.tilt, 0.0, R_error);
      middle = tilting_platform(options.centre, command.tilt, dt / 2, R_error);
      end = tilting_platform(options.centre, command.tilt, dt, R_error);
    } else {
      const PoseRates r0 = uncontrolled_pose(scenario, t);
      estimator->correct(k, measurement);
      sample.estimate = estimator->estimate().valid ? estimator->estimate().p : Vector2(kNaN, kNaN);
      estimator->predict(tilt_of(r0, options.centre));
      sample.target = Vector2(kNaN, kNaN);
      sample.z = inverse_kinematics(robot, r0.q).z;
      const PoseRates r1 = uncontrolled_pose(scenario, t + dt / 2), r2 = uncontrolled_pose(scenario, t + dt);
      start = with_error(platform_motion(r0.q, r0.q_dot, r0.q_ddot), R_error);
      middle = with_error(platform_motion(r1.q, r1.q_dot, r1.q_ddot), R_error);
      end = with_error(platform_motion(r2.q, r2.q_dot, r2.q_ddot), R_error);
    }
    sample.pose = pose_from(start.p_WC, start.R_WP);
    sample.p_WB = ball_centre_W(model, ball, start);
    sample.tilt = std::acos(std::clamp(start.R_WP(2, 2), -1.0, 1.0));
    const BallRates rates = step_ball(model, ball, start, middle, end, dt);
    sample.contact = rates.contact;
    const BallEvent event = ball_event(model, sample.ball, rates.contact);
    run.samples.push_back(sample);
    if (event != BallEvent::none) {
      run.stop = event;
      run.stop_time = t;
      break;
    }
  }
  return run;
}

}  // namespace hexaglide
