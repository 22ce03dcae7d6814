// The reference ball controller (docs/ball.md "The reference controller: what it is and why", "Measured"): its design
// pieces (Riccati, discretisation, blend, camera, filter), the figures, and closed-loop runs on the thesis' robot with
// the default steel ball and camera.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "ball_rig.hpp"
#include "central_difference.hpp"
#include "hexaglide/ball/figures.hpp"
#include "hexaglide/ball/lqr.hpp"
#include "hexaglide/ball/simulation.hpp"

namespace hexaglide {
namespace {

using testing::BallRig;
using testing::matches_central_difference;
using testing::PerEntry;

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(BallLqr, DoublingSolvesTheRiccatiEquationAsPlainIterationDoes) {
  // A small system where the plain Riccati iteration converges in a few thousand steps.
  Eigen::MatrixXd A(2, 2), B(2, 1), Q(2, 2), R(1, 1);
  A << 1, 0.1, 0, 1;
  B << 0.005, 0.1;
  Q << 1, 0, 0, 0.5;
  R << 0.2;
  const DiscreteLqr lqr = design_discrete_lqr(A, B, Q, R);
  Eigen::MatrixXd P = Q;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::MatrixXd K = (R + B.transpose() * P * B).inverse() * B.transpose() * P * A;
    P = A.transpose() * P * A - A.transpose() * P * B * K + Q;
  }
  EXPECT_LT((lqr.P - P).cwiseAbs().maxCoeff(), 1e-9 * P.cwiseAbs().maxCoeff());
  EXPECT_LT(lqr.residual, 1e-12);
  EXPECT_LT(lqr.iterations, 30);
}

TEST(BallLqr, TheControllersAxisDesignIsStableAndSolved) {
  const BallRig rig;
  const BallControllerOptions options;
  const double b = 9810 / 1.4, l = 20.0;  // the steel ball on a face at the joints' plane
  const AxisModel m = discrete_axis_model(b, l, options.tick);
  const LqiWeights& w = options.weights;
  const Eigen::MatrixXd Q =
      Eigen::VectorXd((Eigen::VectorXd(5) << w.integral, w.position, w.velocity, w.tilt, w.tilt_rate).finished())
          .asDiagonal();
  const DiscreteLqr lqr = design_discrete_lqr(m.A, m.B, Q, Eigen::MatrixXd::Constant(1, 1, w.tilt_acceleration));
  EXPECT_LT(lqr.residual, 1e-9);
  const Eigen::MatrixXd closed = m.A - m.B * lqr.K;
  const Eigen::VectorXcd poles = closed.eigenvalues();
  for (Eigen::Index i = 0; i < poles.size(); ++i) EXPECT_LT(std::abs(poles[i]), 1.0) << poles[i];
  // And it is the controller's own gain.
  const BallController controller = rig.controller(options);
  EXPECT_LT((controller.gain() - lqr.K).cwiseAbs().maxCoeff(), 1e-9 * lqr.K.cwiseAbs().maxCoeff());
}

TEST(BallLqr, AxisModelIsTheExactDiscretisationOfTheChain) {
  const double b = 7000, l = 20, t = 0.01;
  const AxisModel m = discrete_axis_model(b, l, t);
  // x = (integral, p, v, theta, w): theta reaches v through b, p and the integral by integration.
  EXPECT_NEAR(m.A(1, 2), t, 1e-15);
  EXPECT_NEAR(m.A(2, 3), b * t, 1e-12);
  EXPECT_NEAR(m.A(1, 3), b * t * t / 2, 1e-12);
  EXPECT_NEAR(m.A(0, 4), b * std::pow(t, 4) / 24, 1e-12);
  EXPECT_NEAR(m.B(4), t, 1e-15);
  EXPECT_NEAR(m.B(3), t * t / 2, 1e-15);
  EXPECT_NEAR(m.B(2), b * std::pow(t, 3) / 6 - l * t, 1e-12);
  EXPECT_NEAR(m.B(0), b * std::pow(t, 5) / 120 - l * t * t * t / 6, 1e-12);
}

TEST(ReferenceBlend, SmoothStepsDerivativesAreItsDerivativesAndVanishAtTheEnds) {
  // s and its first three derivatives, against the first four derivatives.
  const auto values = [](double tau) { return Eigen::Vector4d(Eigen::Vector4d::Map(smooth_step(tau).data())); };
  for (double tau : {0.1, 0.37, 0.5, 0.81}) {
    const double h = 1e-5;
    const Eigen::Vector4d derivatives = Eigen::Vector4d::Map(smooth_step(tau).data() + 1);
    EXPECT_TRUE(matches_central_difference(values, tau, h, derivatives, PerEntry{1e-5}));
  }
  const auto end = smooth_step(1.0 - 1e-12), start = smooth_step(1e-12);
  for (int k = 1; k < 4; ++k) {
    EXPECT_NEAR(end[k], 0.0, 1e-6);
    EXPECT_NEAR(start[k], 0.0, 1e-6);
  }
  EXPECT_NEAR(end[0], 1.0, 1e-9);
}

TEST(ReferenceBlend, StartsAtTheBallAndEndsOnTheRawReference) {
  ReferenceBlend blend;
  blend.start = 2.0;
  blend.duration = 0.8;
  blend.from_position = Vector2(-90, 50);
  blend.from_velocity = Vector2(50, -20);
  const BallPath path = BallPath::circle(100, 4);  // a raw reference that moves and curves
  const BallReference at_start = blend.applied_to(path.at(2.0), 2.0);
  EXPECT_LT((at_start.p - Vector2(-90, 50)).norm(), 1e-12);
  EXPECT_LT((at_start.v - Vector2(50, -20)).norm(), 1e-12);
  EXPECT_LT(at_start.a.norm(), 1e-9);
  EXPECT_LT(at_start.jerk.norm(), 1e-9);
  const BallReference at_end = blend.applied_to(path.at(2.8), 2.8);
  EXPECT_EQ(at_end.p, path.at(2.8).p);
  // In between, each derivative is the derivative of the one before (central differences), the
  // reference lies on the segment from the braked ball b = p0 + v0 T (tau - int s) to the raw
  // reference, at the share s(tau) of it.
  const double h = 1e-6;
  const auto blended = [&](double t) { return blend.applied_to(path.at(t), t); };
  for (double t : {2.05, 2.3, 2.61}) {
    const BallReference r = blended(t);
    EXPECT_TRUE(matches_central_difference([&](double u) { return blended(u).p; }, t, h, r.v, 1e-5 * (1 + r.v.norm())));
    EXPECT_TRUE(matches_central_difference([&](double u) { return blended(u).v; }, t, h, r.a, 1e-5 * (1 + r.a.norm())));
    EXPECT_TRUE(
        matches_central_difference([&](double u) { return blended(u).a; }, t, h, r.jerk, 1e-4 * (1 + r.jerk.norm())));
    EXPECT_TRUE(matches_central_difference([&](double u) { return blended(u).jerk; }, t, h, r.snap,
                                           1e-3 * (1 + r.snap.norm())));
    const double tau = (t - 2.0) / 0.8, s = smooth_step(tau)[0];
    const Vector2 b = blend.from_position + blend.from_velocity * 0.8 * (tau - smooth_step_integral(tau));
    EXPECT_LT((r.p - ((1 - s) * b + s * path.at(t).p)).norm(), 1e-9) << t;
  }
}

TEST(ReferenceBlend, SmoothStepIntegralIsTheIntegralOfTheStep) {
  // Simpson's rule on 1000 intervals is exact to rounding for a polynomial of degree 7 to 1e-12.
  for (double tau : {0.25, 0.5, 0.9, 1.0}) {
    const int n = 1000;
    double sum = smooth_step(0)[0] + smooth_step(tau)[0];
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * smooth_step(tau * i / n)[0];
    EXPECT_NEAR(smooth_step_integral(tau), sum * tau / (3 * n), 1e-12) << tau;
  }
  EXPECT_DOUBLE_EQ(smooth_step_integral(1.0), 0.5);
  EXPECT_DOUBLE_EQ(smooth_step_integral(3.0), 2.5);
}

TEST(BallPath, ExtremeTimesFindTheSplinesOvershootBetweenItsSamples) {
  // Rows all on x >= -137 whose natural spline reaches x = -150.9 at t = 2 (between the two
  // middle rows), and a wiggly path: the extreme times' lowest and highest component along
  // each normal are those of a dense sampling (to its resolution), never inside them.
  const std::vector<double> t1{0, 1, 3, 4};
  const std::vector<Vector2> p1{{-100, 0}, {-137, 0}, {-137, 0}, {-100, 0}};
  std::vector<double> t2;
  std::vector<Vector2> p2;
  for (int k = 0; k <= 30; ++k) {
    t2.push_back(0.3 * k + 0.01 * k * k);
    p2.emplace_back(60 * std::sin(1.7 * t2.back()), 30 * std::cos(1.1 * t2.back()));
  }
  const std::vector<Vector2> normals{{1, 0}, {-0.5, 0.8660254037844386}, {-0.5, -0.8660254037844386}};
  for (const auto& [t, p] : {std::pair{t1, p1}, std::pair{t2, p2}}) {
    const BallPath path = BallPath::sampled(t, p);
    const std::vector<double> times = path.extreme_times(normals);
    for (const Vector2& n : normals) {
      double low = 1e300, high = -1e300;
      for (double time : times) {
        low = std::min(low, n.dot(path.position(time)));
        high = std::max(high, n.dot(path.position(time)));
      }
      double dense_low = 1e300, dense_high = -1e300;
      const int samples = 200000;
      for (int i = 0; i <= samples; ++i) {
        const double time = t.front() + (t.back() - t.front()) * i / samples;
        dense_low = std::min(dense_low, n.dot(path.position(time)));
        dense_high = std::max(dense_high, n.dot(path.position(time)));
      }
      EXPECT_LE(low, dense_low + 1e-9);
      EXPECT_GE(high, dense_high - 1e-9);
      EXPECT_NEAR(low, dense_low, 1e-4);
      EXPECT_NEAR(high, dense_high, 1e-4);
    }
  }
  const BallPath overshoot = BallPath::sampled(t1, p1);
  double lowest_x = 1e300;
  for (double time : overshoot.extreme_times(normals)) lowest_x = std::min(lowest_x, overshoot.position(time).x());
  // By hand: by symmetry the second derivatives at the middle rows are one m, with
  // 2 (1 + 2) m + 2 m = 6 (0 + 37), m = 27.75; at t = 2, the middle of the 2 s segment, the
  // spline is -137 + 2 (1/8 - 1/2) m 2^2 / 6 = -150.875.
  EXPECT_NEAR(lowest_x, -150.875, 1e-9);
  EXPECT_NEAR(overshoot.position(2.0).x(), -150.875, 1e-9);
}

TEST(BallPath, ItsDerivativesAreThoseOfItsPosition) {
  std::vector<double> t;
  std::vector<Vector2> p;
  for (int k = 0; k <= 40; ++k) {
    t.push_back(0.25 * k);
    p.emplace_back(60 * std::sin(0.7 * t.back()), 30 * std::cos(0.4 * t.back()));
  }
  const BallPath paths[] = {BallPath::circle(100, 4), BallPath::figure_eight(80, 6), BallPath::sampled(t, p)};
  for (const BallPath& path : paths) {
    for (double time : {0.3, 1.1, 2.71}) {
      const double h = 1e-4;
      const BallReference r = path.at(time);
      Vector2 BallReference::*const value[4] = {&BallReference::p, &BallReference::v, &BallReference::a,
                                                &BallReference::jerk};
      Vector2 BallReference::*const next[4] = {&BallReference::v, &BallReference::a, &BallReference::jerk,
                                               &BallReference::snap};
      const int orders = path.kind() == BallPath::Kind::sampled ? 2 : 4;  // a cubic's jerk is piecewise constant
      for (int k = 0; k < orders; ++k) {
        const auto kth = [&](double t) { return path.at(t).*value[k]; };
        const Vector2& derivative = r.*next[k];
        EXPECT_TRUE(matches_central_difference(kth, time, h, derivative, 1e-5 * (1 + derivative.norm())))
            << "order " << k + 1;
      }
      EXPECT_LT((path.position(time) - r.p).norm(), 1e-12);
    }
  }
  const BallPath& sampled = paths[2];
  EXPECT_LT((sampled.at(t[17]).p - p[17]).norm(), 1e-12);
  EXPECT_EQ(sampled.at(-1).p, p.front());
  EXPECT_EQ(sampled.at(100).p, p.back());
  EXPECT_LT((paths[0].at(0).p - Vector2(100, 0)).norm(), 1e-12);
  EXPECT_LT(paths[1].at(1.5).p.y(), 1e-12);  // the figure eight crosses the x axis at its lobes' tips
  EXPECT_NEAR(paths[1].at(1.5).p.x(), 80, 1e-12);
}

TEST(BallCamera, SixtyFramesASecondArriveTwoFramesLateWithTheirNoise) {
  CameraOptions options;
  BallCamera camera(options, 0.001);
  EXPECT_EQ(camera.latency_ticks(), 33);
  int frames = 0;
  double sum = 0, sum2 = 0;
  std::int64_t first_delivery = -1;
  for (std::int64_t k = 0; k < 10000; ++k) {
    const std::optional<BallMeasurement> m = camera.tick(k, Vector2(5, -7));
    if (!m) continue;
    if (first_delivery < 0) first_delivery = k;
    EXPECT_EQ(k - m->tick, 33);
    ++frames;
    sum += m->p_PQ.x() - 5;
    sum2 += std::pow(m->p_PQ.x() - 5, 2);
  }
  EXPECT_EQ(first_delivery, 33);
  EXPECT_NEAR(frames, 600 - 2, 1);  // 60 a second, the last two still in flight
  EXPECT_NEAR(sum / frames, 0.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum2 / frames), 0.5, 0.05);
}

TEST(BallEstimator, PredictsOverTheLatencyWithTheTiltHistory) {
  // The ball rolls on a still plate tilted by 0.02 rad about y: x_ddot = b sin(0.02) exactly
  // (B10's b theta up to the sine). A noise-free camera 100 ms late; the estimate at tick k
  // must be the ball at k, not where the camera saw it.
  CameraOptions options;
  options.noise = 0;
  options.latency_frames = 6;
  BallRig rig(options);
  BallEstimator estimator(rig.model, EstimatorOptions{}, 0.0, rig.kTick, 200);
  const double theta = 0.02;
  const PlatformMotion plate = platform_at_rest(Pose(0, 0, 400, 0, theta, 0));
  BallState ball;
  ball.p_PQ = Vector2(-100, 0);
  TiltMotion tilt;
  tilt.angle = Vector2(theta, 0);
  double error = 0, delay_error = 0;
  for (std::int64_t k = 0; k < 1000; ++k) {
    const std::optional<BallMeasurement> m = rig.camera.tick(k, ball.p_PQ);
    estimator.correct(k, m);
    if (k >= 900) {
      error = std::max(error, (estimator.estimate().p - ball.p_PQ).norm());
      if (m) delay_error = std::max(delay_error, (m->p_PQ - ball.p_PQ).norm());
    }
    estimator.predict(tilt);
    step_ball(rig.model, ball, plate, plate, plate, rig.kTick);
  }
  EXPECT_GT(delay_error, 10.0);  // the camera's picture is 100 ms old: the ball was far from it
  EXPECT_LT(error, 0.05);
}

TEST(BallFigures, StepHoldAndPathFiguresOfSyntheticRuns) {
  // A first-order approach e^(-t / tau) to a 100 mm step: 2% at tau ln 50, no overshoot.
  BallScenario scenario;
  scenario.duration = 5.0;
  scenario.target = BallPath::point(Vector2(100, 0));
  BallRun run;
  const double tau = 0.3;
  for (int k = 0; k <= 5000; ++k) {
    BallSample s;
    s.t = k * 0.001;
    s.target = Vector2(100, 0);
    s.ball.p_PQ = Vector2(100 - 100 * std::exp(-s.t / tau), 0);
    s.contact.normal_force = 2.5;
    run.samples.push_back(s);
  }
  BallFigures f = ball_figures(run, scenario);
  ASSERT_TRUE(f.settling_time && f.overshoot && f.rms_error);
  EXPECT_NEAR(*f.settling_time, tau * std::log(50.0), 1e-3);
  EXPECT_EQ(*f.overshoot, 0.0);
  EXPECT_LE(*f.peak_error, 2.0);
  EXPECT_FALSE(f.path_rms_error);
  EXPECT_DOUBLE_EQ(f.min_normal_force, 2.5);
  // 8% past the target, then back.
  run.samples[2000].ball.p_PQ.x() = 108;
  f = ball_figures(run, scenario);
  EXPECT_NEAR(*f.overshoot, 8.0, 1e-9);
  EXPECT_NEAR(*f.settling_time, 2.001, 1e-9);

  // A ball 0.15 s behind a circle: that lag, and the RMS error of being behind.
  BallScenario circle;
  circle.duration = 8.0;
  circle.target = BallPath::circle(100, 4);
  BallRun behind;
  for (int k = 0; k <= 8000; ++k) {
    BallSample s;
    s.t = k * 0.001;
    s.target = circle.target.at(s.t).p;
    s.ball.p_PQ = circle.target.at(s.t - 0.15).p;
    behind.samples.push_back(s);
  }
  f = ball_figures(behind, circle);
  ASSERT_TRUE(f.path_lag && f.path_rms_error);
  EXPECT_NEAR(*f.path_lag, 0.15, 1e-4);
  EXPECT_NEAR(*f.path_rms_error, 2 * 100 * std::sin(std::numbers::pi * 0.15 / 4), 1e-6);
  EXPECT_FALSE(f.settling_time);
}

// The controller on the thesis' robot with the default steel ball and camera (docs/ball.md
// "Measured"). Each run is 10 s of simulated time at 1 kHz.

/// No limit of the controller is exceeded in `run` (tilt, slider speed and acceleration), and
/// the pose check never refused a pose.
void expect_within_limits(const BallRun& run, const BallScenario& scenario) {
  const BallFigures f = ball_figures(run, scenario);
  const BallControllerOptions& o = scenario.controller;
  EXPECT_LE(f.peak_tilt, o.max_tilt);
  EXPECT_LE(f.peak_slider_speed, o.max_slider_speed);
  EXPECT_LE(f.peak_slider_acceleration, o.max_slider_acceleration);
  EXPECT_EQ(run.held_ticks, 0);
  EXPECT_GT(f.min_normal_force, 0.0);
  EXPECT_LT(f.max_friction_use, 1.0);
}

TEST(BallController, AHundredMillimetreStepSettlesWithin2PercentIn1Point5SWithLittleOvershoot) {
  const Robot robot;
  for (const Vector2& target : {Vector2(100, 0), Vector2(-60, 80)}) {
    BallScenario scenario;
    scenario.target = BallPath::point(target);
    const BallRun run = run_ball_scenario(robot, scenario);
    ASSERT_EQ(run.stop, BallEvent::none);
    const BallFigures f = ball_figures(run, scenario);
    ASSERT_TRUE(f.settling_time && f.overshoot && f.rms_error);
    EXPECT_LE(*f.settling_time, 1.5);
    EXPECT_LE(*f.overshoot, 10.0);
    EXPECT_LT(*f.rms_error, 1.0);
    expect_within_limits(run, scenario);
  }
}

TEST(BallController, TracksACircleOfRadius100mmIn4sWithin5mmRms) {
  const Robot robot;
  BallScenario scenario;
  scenario.target = BallPath::circle(100, 4);
  const BallRun run = run_ball_scenario(robot, scenario);
  ASSERT_EQ(run.stop, BallEvent::none);
  const BallFigures f = ball_figures(run, scenario);
  ASSERT_TRUE(f.path_rms_error && f.path_lag);
  EXPECT_LE(*f.path_rms_error, 5.0);
  EXPECT_LT(std::abs(*f.path_lag), 0.02);
  expect_within_limits(run, scenario);
}

/// The largest ball-target distance of `run` from time `from` on (mm).
double peak_error_from(const BallRun& run, double from) {
  double peak = 0.0;
  for (const BallSample& s : run.samples)
    if (s.t >= from - 1e-9) peak = std::max(peak, (s.ball.p_PQ - s.target).norm());
  return peak;
}

// The hand-over from the ball at rest to a path that moves off (issue targets, docs/ball.md
// "Measured"): the distance never grows much beyond where it started, and the ball is on the
// path within 5 mm from 2.5 s on.
TEST(BallController, AFigureEightStartingAtTheBallStaysWithin50mmOfItsTarget) {
  const Robot robot;
  BallScenario scenario;
  scenario.target = BallPath::figure_eight(100, 4);
  const BallRun run = run_ball_scenario(robot, scenario);
  ASSERT_EQ(run.stop, BallEvent::none);
  const BallFigures f = ball_figures(run, scenario);
  ASSERT_TRUE(f.peak_error_whole_run);
  EXPECT_EQ(*f.peak_error_whole_run, peak_error_from(run, 0.0));
  EXPECT_LE(*f.peak_error_whole_run, 50.0);
  EXPECT_LT(peak_error_from(run, 2.5), 5.0);
  expect_within_limits(run, scenario);
}

TEST(BallController, ACircleStartingAwayFromTheBallIsReachedWithoutRunningAway) {
  const Robot robot;
  // The circle by its formula, and the same circle as a CSV path sampled every 50 ms.
  std::vector<double> t;
  std::vector<Vector2> p;
  for (int k = 0; k <= 200; ++k) {
    t.push_back(0.05 * k);
    p.push_back(BallPath::circle(100, 4).at(0.05 * k).p);
  }
  for (const BallPath& path : {BallPath::circle(100, 4), BallPath::sampled(t, p)}) {
    BallScenario scenario;
    scenario.target = path;
    const BallRun run = run_ball_scenario(robot, scenario);
    ASSERT_EQ(run.stop, BallEvent::none);
    const BallFigures f = ball_figures(run, scenario);
    ASSERT_TRUE(f.peak_error_whole_run);
    EXPECT_LE(*f.peak_error_whole_run, 110.0);
    EXPECT_LT(peak_error_from(run, 2.5), 5.0);
    // The distance starts at the circle's radius: it never grows by more than the ball's own
    // lag behind a reference that moves only towards the path.
    EXPECT_NEAR(run.samples.front().target.norm(), 100.0, 1e-9);
    expect_within_limits(run, scenario);
  }
}

TEST(BallController, APlatformHalfADegreeOffLevelLeavesNoSteadyStateError) {
  const Robot robot;
  BallScenario scenario;
  scenario.duration = 12;
  scenario.level_error = Vector2(0.5 * kDeg * 0.6, 0.5 * kDeg * 0.8);  // 0.5 deg about a diagonal
  scenario.target = BallPath::point(Vector2(40, -30));
  scenario.start_position = Vector2(40, -30);
  const BallRun run = run_ball_scenario(robot, scenario);
  ASSERT_EQ(run.stop, BallEvent::none);
  // The mean error over the last 4 s is what is left once the noise averages out.
  Vector2 mean = Vector2::Zero();
  const std::size_t from = run.samples.size() - 4000;
  for (std::size_t k = from; k < run.samples.size(); ++k) mean += run.samples[k].ball.p_PQ - Vector2(40, -30);
  mean /= 4000.0;
  EXPECT_LT(mean.norm(), 0.1);
  // Uncorrected, the slope would carry the ball away: the tilt it holds is the level error.
  const Pose& q = run.samples.back().pose;
  EXPECT_LT(tilt_angle(q), 0.1 * kDeg);
  expect_within_limits(run, scenario);
}

TEST(BallController, RecoversFromAKick) {
  const Robot robot;
  BallScenario scenario;
  scenario.kick = BallKick{3.0, Vector2(200, 100)};
  const BallRun run = run_ball_scenario(robot, scenario);
  ASSERT_EQ(run.stop, BallEvent::none);
  const BallFigures f = ball_figures(run, scenario);
  ASSERT_TRUE(f.recovery_time && f.peak_excursion && f.rms_error);
  EXPECT_LT(*f.recovery_time, 3.0);
  EXPECT_GT(*f.peak_excursion, 20.0);
  EXPECT_LT(*f.rms_error, 1.0);  // the hold, the kick's disturbance left out
  expect_within_limits(run, scenario);
}

// B10's axes are the plate's: a tilt about them, turned into the world's by the centre's yaw,
// pulls the ball along that axis of the plate (the in-plane gravity R^T g of the real rotation,
// to first order in the angle).
TEST(BallController, ATiltPullsTheBallAlongThePlatesAxisWhateverTheYaw) {
  const double g = 9810.0, a = 1e-4;
  for (double yaw : {0.0, 0.4, -0.9, 2.5}) {
    Pose centre = reference_pose();
    centre[5] = yaw;
    for (const Vector2& angle : {Vector2(a, 0), Vector2(0, a), Vector2(-0.6 * a, 0.8 * a)}) {
      const Pose q = tilted_pose(centre, angle);
      const Vector3 g_P = rotation_from_rpy(q[3], q[4], q[5]).transpose() * Vector3(0, 0, -g);
      EXPECT_LT((g_P.head<2>() / g - angle).norm(), 1e-3 * a) << "yaw " << yaw << " angle " << angle.transpose();
      EXPECT_LT((platform_tilt(centre, world_tilt(centre, angle)) - angle).norm(), 1e-15);
    }
  }
}

TEST(BallController, AStepSettlesAsWellAboutAYawedCentre) {
  const Robot robot;
  for (double yaw : {0.25, -0.25}) {
    BallScenario scenario;
    scenario.controller.centre[5] = yaw;
    ASSERT_FALSE(find_tilt_box_fault(robot, scenario.controller)) << yaw;
    scenario.target = BallPath::point(Vector2(100, 0));
    const BallRun run = run_ball_scenario(robot, scenario);
    ASSERT_EQ(run.stop, BallEvent::none) << yaw;
    const BallFigures f = ball_figures(run, scenario);
    ASSERT_TRUE(f.settling_time && f.overshoot && f.rms_error) << yaw;
    EXPECT_LE(*f.settling_time, 1.5) << yaw;
    EXPECT_LE(*f.overshoot, 10.0) << yaw;
    EXPECT_LT(*f.rms_error, 1.0) << yaw;
    expect_within_limits(run, scenario);
  }
}

TEST(BallController, TheTiltBoxIsCheckedAgainstTheWorkspaceAndSingularities) {
  const Robot robot;
  EXPECT_FALSE(find_tilt_box_fault(robot, BallControllerOptions{}));
  BallControllerOptions low;
  low.centre = Pose(0, 0, 20, 0, 0, 0);  // tilting there puts a corner below the floor
  const std::optional<TiltBoxFault> fault = find_tilt_box_fault(robot, low);
  ASSERT_TRUE(fault);
  EXPECT_EQ(fault->check.fault, PoseFault::below_floor);
  BallControllerOptions strict;
  strict.singularity_margin = 100;  // condition number 1 is impossible
  const std::optional<TiltBoxFault> conditioning = find_tilt_box_fault(robot, strict);
  ASSERT_TRUE(conditioning);
  EXPECT_TRUE(conditioning->check.inside());
  EXPECT_GT(conditioning->condition, conditioning->condition_limit);
}

}  // namespace
}  // namespace hexaglide
