// The ball's equations (docs/ball_model.md) against known answers on synthetic plate motions,
// against an independent Newton-Euler solve in the world frame, and RK4's order.
#include "hexaglide/ball/ball.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "central_difference.hpp"

namespace hexaglide {
namespace {

using testing::central_difference;
using testing::matches_central_difference;

constexpr double kG = 9.81;           // m/s^2
constexpr double kGmm = kG * 1000.0;  // mm/s^2

/// A face far larger than any motion below: the synthetic tests are not about the edges.
std::array<Vector2, 3> huge_face() {
  const double c = 1e7;
  return {Vector2(c, 0), Vector2(c * std::cos(2 * std::numbers::pi / 3), c * std::sin(2 * std::numbers::pi / 3)),
          Vector2(c * std::cos(4 * std::numbers::pi / 3), c * std::sin(4 * std::numbers::pi / 3))};
}

BallParameters steel() { return BallParameters{}; }

BallParameters shell() {
  BallParameters b;
  b.inertia_ratio = 2.0 / 3.0;
  b.mass = 0.0027;
  return b;
}

BallModel synthetic(const BallParameters& b = steel(), double face_height = 0.0, double gravity = kG) {
  return BallModel(b, face_height, huge_face(), gravity);
}

PlatformMotion still(const Matrix3& R, const Vector3& p = Vector3(0, 0, 400)) {
  PlatformMotion m;
  m.p_WC = p;
  m.R_WP = R;
  return m;
}

Matrix3 rot(const Vector3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

/// Integrates `seconds` with step dt on a platform given as a function of time.
template <class Motion>
BallState integrate(const BallModel& model, BallState s, Motion&& motion, double t0, double seconds, double dt) {
  const int steps = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < steps; ++i) {
    const double t = t0 + i * dt;
    step_ball(model, s, motion(t), motion(t + dt / 2), motion(t + dt), dt);
  }
  return s;
}

TEST(BallModel, FixedInclineAcceleratesTheBallAtGSinAlphaOverOnePlusK) {
  for (const BallParameters& b : {steel(), shell()}) {
    const BallModel model = synthetic(b);
    for (double alpha : {0.01, 0.1, 0.5}) {
      const Vector3 axis(0.3, 1.0, 0.0);
      const PlatformMotion plate = still(rot(axis, alpha));
      BallState s;
      s.p_PQ = Vector2(40, -25);
      const BallRates rates = ball_rates(model, s, plate);
      const double expected = kGmm * std::sin(alpha) / (1.0 + b.inertia_ratio);
      EXPECT_NEAR(rates.a_PQ.norm(), expected, 1e-9 * expected) << "alpha " << alpha;
      // Down the slope: along the plane's projection of g.
      const Vector3 g_P = plate.R_WP.transpose() * model.gravity_W();
      EXPECT_NEAR(rates.a_PQ.normalized().dot(g_P.head<2>().normalized()), 1.0, 1e-12);
      // 5/7 g sin(alpha) for a solid ball, in the world too.
      if (b.inertia_ratio == 0.4) {
        EXPECT_NEAR(ball_acceleration_W(model, s, rates, plate).norm(), 5.0 / 7.0 * kGmm * std::sin(alpha),
                    1e-9 * kGmm);
      }
    }
  }
}

TEST(BallModel, TranslatingPlateGivesGMinusAOverOnePlusK) {
  const BallModel model = synthetic();
  const double k = 0.4;
  const Vector3 a(1200.0, -3400.0, 2500.0);
  for (const Matrix3& R : {Matrix3(Matrix3::Identity()), rot(Vector3(1, 2, 0), 0.2)}) {
    PlatformMotion plate = still(R);
    plate.a_WC = a;
    plate.v_WC = Vector3(100, 50, -20);  // a velocity changes nothing
    BallState s;
    s.p_PQ = Vector2(-30, 70);
    s.v_PQ = Vector2::Zero();
    const BallRates rates = ball_rates(model, s, plate);
    const Vector3 g_minus_a_P = R.transpose() * (model.gravity_W() - a);
    const Vector2 expected = g_minus_a_P.head<2>() / (1.0 + k);
    EXPECT_NEAR((rates.a_PQ - expected).norm(), 0.0, 1e-9 * expected.norm());
    // The normal force is m (a - g) . n.
    EXPECT_NEAR(rates.contact.normal_force, 0.263e-3 * -g_minus_a_P.z(), 1e-12);
  }
}

/// A level plate turning at Omega about the vertical through C.
PlatformMotion turntable(double Omega, double t, const Matrix3& tilt = Matrix3::Identity()) {
  PlatformMotion m;
  m.p_WC = Vector3(0, 0, 400);
  m.R_WP = tilt * rot(Vector3::UnitZ(), Omega * t);
  m.w_W = tilt * Vector3(0, 0, Omega);
  return m;
}

TEST(BallModel, OnATurntableTheBallCirclesAtKOverOnePlusKOmega) {
  for (const BallParameters& b : {steel(), shell()}) {
    const BallModel model = synthetic(b);
    const double k = b.inertia_ratio, Omega = 2.0, T = 10.0, dt = 1e-3;
    const auto motion = [&](double t) { return turntable(Omega, t); };
    BallState s;
    s.p_PQ = Vector2(50, 0);  // at rest on the plate: it starts moving with it
    const Vector3 v0 = ball_velocity_W(model, s, motion(0));
    double turned = 0.0;
    Vector3 v_prev = v0;
    for (int i = 0; i < static_cast<int>(T / dt); ++i) {
      const double t = i * dt;
      step_ball(model, s, motion(t), motion(t + dt / 2), motion(t + dt), dt);
      const Vector3 v = ball_velocity_W(model, s, motion(t + dt));
      turned += std::atan2(v_prev.cross(v).z(), v_prev.dot(v));
      v_prev = v;
    }
    const double nu = k / (1.0 + k) * Omega;  // 2/7 Omega for the solid ball
    EXPECT_NEAR(turned, nu * T, 1e-8) << "k " << k;
    EXPECT_NEAR(v_prev.norm(), v0.norm(), 1e-8 * v0.norm());
  }
}

TEST(BallModel, OnATiltedTurntableTheBallDriftsAcrossTheSlopeAtGSinThetaOverKOmega) {
  // Weltner, Am. J. Phys. 47 (1979): the centre of the ball's circles drifts horizontally,
  // perpendicular to the slope, at g sin(theta) / (k Omega).
  for (const BallParameters& b : {steel(), shell()}) {
    const BallModel model = synthetic(b);
    const double k = b.inertia_ratio, Omega = 4 * std::numbers::pi, theta = 0.004, dt = 5e-4;
    const Matrix3 tilt = rot(Vector3::UnitX(), theta);
    const auto motion = [&](double t) { return turntable(Omega, t, tilt); };
    BallState s;  // at the centre, at rest in the world
    const double nu = k / (1.0 + k) * Omega;
    const double period = 2 * std::numbers::pi / nu;
    const Vector3 start = ball_centre_W(model, s, motion(0));
    s = integrate(model, s, motion, 0.0, 2 * period, dt);
    const Vector3 drift = (ball_centre_W(model, s, motion(2 * period)) - start) / (2 * period);
    const double expected = kGmm * std::sin(theta) / (k * Omega);
    EXPECT_NEAR(drift.norm(), expected, 1e-5 * expected) << "k " << k;
    // Across the slope: perpendicular to the downhill direction (the plane's fall line).
    const Vector3 n = tilt.col(2);
    const Vector3 downhill = (model.gravity_W() - model.gravity_W().dot(n) * n).normalized();
    EXPECT_NEAR(drift.normalized().dot(downhill), 0.0, 1e-5);
    EXPECT_NEAR(drift.z(), 0.0, 1e-5 * expected);
  }
}

TEST(BallModel, TiltingAboutAnAxisThroughTheContactLeavesTheCentreStillAtThatInstant) {
  // Gravity off, a level plate at rest starting to turn about an axis in its face through the
  // contact point: the plate's point under the ball does not accelerate, nor does the centre.
  for (double h : {0.0, 12.0}) {
    const BallModel model = synthetic(steel(), h, 0.0);
    BallState s;
    s.p_PQ = Vector2(60, -35);
    PlatformMotion plate = still(Matrix3::Identity());
    plate.alpha_W = Vector3(3.0, -1.5, 0.0);  // in the face's plane
    const Vector3 p_CQ(s.p_PQ.x(), s.p_PQ.y(), h);
    plate.a_WC = -plate.alpha_W.cross(p_CQ);
    const BallRates rates = ball_rates(model, s, plate);
    EXPECT_LT(ball_acceleration_W(model, s, rates, plate).norm(), 1e-10);
    EXPECT_GT(rates.a_PQ.norm(), 1.0);  // while the contact point does move over the plate
  }
}

TEST(BallModel, EnergyIsConservedOnAStillPlateAndDecreasesWithRollingResistance) {
  const PlatformMotion plate = still(rot(Vector3(1, 0.4, 0), 0.08));
  const auto motion = [&](double) { return plate; };
  BallState start;
  start.p_PQ = Vector2(10, 20);
  start.v_PQ = Vector2(300, -150);
  start.spin = 4.0;
  const BallModel model = synthetic();
  const double e0 = ball_energy(model, start, plate);
  const BallState end = integrate(model, start, motion, 0.0, 10.0, 1e-3);
  EXPECT_NEAR(ball_energy(model, end, plate), e0, 1e-9 * std::abs(e0));

  BallParameters resisting = steel();
  resisting.rolling_resistance = 0.002;
  const BallModel lossy = synthetic(resisting);
  BallState s = start;
  double previous = ball_energy(lossy, s, plate);
  for (int i = 0; i < 100; ++i) {
    s = integrate(lossy, s, motion, 0.0, 0.1, 1e-3);
    const double e = ball_energy(lossy, s, plate);
    EXPECT_LT(e, previous) << "after " << (i + 1) * 0.1 << " s";
    previous = e;
  }
  EXPECT_LT(previous, e0 - 1e-3);
}

TEST(BallModel, RollingResistanceDeceleratesAFreeBallAtCrrGOverOnePlusK) {
  BallParameters b = steel();
  b.rolling_resistance = 0.01;
  const BallModel model = synthetic(b);
  BallState s;
  s.v_PQ = Vector2(300, 400);
  const BallRates rates = ball_rates(model, s, still(Matrix3::Identity()));
  // Full strength well above the 0.1 mm/s where it fades out (B9).
  const double fade = 500.0 / std::sqrt(500.0 * 500.0 + kRollingResistanceSpeedScale * kRollingResistanceSpeedScale);
  EXPECT_NEAR(rates.a_PQ.norm(), 0.01 * kGmm / 1.4 * fade, 1e-9);
  EXPECT_NEAR(rates.a_PQ.normalized().dot(-s.v_PQ.normalized()), 1.0, 1e-12);
}

/// A platform wobbling in all six coordinates.
PlatformMotion wobble(double t) {
  Pose q(30 * std::sin(t), 20 * std::cos(2 * t), 400 + 10 * std::sin(5 * t), 0.2 * std::sin(3 * t),
         0.15 * std::cos(2 * t), 0.3 * std::sin(1.5 * t));
  Vector6 q_dot, q_ddot;
  q_dot << 30 * std::cos(t), -40 * std::sin(2 * t), 50 * std::cos(5 * t), 0.6 * std::cos(3 * t), -0.3 * std::sin(2 * t),
      0.45 * std::cos(1.5 * t);
  q_ddot << -30 * std::sin(t), -80 * std::cos(2 * t), -250 * std::sin(5 * t), -1.8 * std::sin(3 * t),
      -0.6 * std::cos(2 * t), -0.675 * std::sin(1.5 * t);
  return platform_motion(q, q_dot, q_ddot);
}

TEST(BallModel, PlatformMotionsAngularAccelerationIsTheDerivativeOfItsAngularVelocity) {
  for (double t : {0.0, 0.3, 1.7}) {
    const double h = 1e-5;
    EXPECT_TRUE(matches_central_difference([](double s) { return wobble(s).w_W; }, t, h, wobble(t).alpha_W, 1e-7));
    // And w is R_dot R^T.
    const Matrix3 R_dot = central_difference([](double s) { return wobble(s).R_WP; }, t, h);
    const Matrix3 W = R_dot * wobble(t).R_WP.transpose();
    EXPECT_LT((Vector3(W(2, 1), W(0, 2), W(1, 0)) - wobble(t).w_W).norm(), 1e-7);
  }
}

TEST(BallModel, RungeKuttaIsOfFourthOrder) {
  const BallModel model = synthetic(steel(), 8.0);
  BallState start;
  start.p_PQ = Vector2(20, -10);
  start.v_PQ = Vector2(80, 40);
  start.spin = 2.0;
  const BallState reference = integrate(model, start, wobble, 0.0, 1.0, 1.0 / 3200);
  double errors[3];
  int j = 0;
  for (double dt : {1.0 / 25, 1.0 / 50, 1.0 / 100}) {
    const BallState s = integrate(model, start, wobble, 0.0, 1.0, dt);
    errors[j++] = (s.p_PQ - reference.p_PQ).norm() + (s.v_PQ - reference.v_PQ).norm();
  }
  EXPECT_NEAR(errors[0] / errors[1], 16.0, 3.0);
  EXPECT_NEAR(errors[1] / errors[2], 16.0, 2.0);
}

TEST(BallModel, ContactIsLostWhenThePlateAcceleratesDownFasterThanG) {
  const BallModel model = synthetic();
  // Downwards acceleration growing at 2 g per second: it passes g at t = 0.5 s.
  const auto motion = [](double t) {
    PlatformMotion m = still(Matrix3::Identity());
    m.a_WC = Vector3(0, 0, -2 * kGmm * t);
    m.v_WC = Vector3(0, 0, -kGmm * t * t);
    return m;
  };
  BallState s;
  const double dt = 1e-3;
  double lost_at = -1;
  for (int i = 0; i < 1000; ++i) {
    const double t = i * dt;
    const BallRates rates = step_ball(model, s, motion(t), motion(t + dt / 2), motion(t + dt), dt);
    if (ball_event(model, s, rates.contact) == BallEvent::contact_lost) {
      lost_at = t;
      break;
    }
    EXPECT_GT(rates.contact.normal_force, 0.0);
  }
  EXPECT_NEAR(lost_at, 0.5, 1.5e-3);
  // Faster than g from the start: lost at once, and said so.
  PlatformMotion falling = still(Matrix3::Identity());
  falling.a_WC = Vector3(0, 0, -1.01 * kGmm);
  const BallRates rates = ball_rates(model, BallState{}, falling);
  EXPECT_LT(rates.contact.normal_force, 0.0);
  EXPECT_EQ(ball_event(model, BallState{}, rates.contact), BallEvent::contact_lost);
  EXPECT_EQ(describe(BallEvent::contact_lost), "contact lost");
}

TEST(BallModel, TheBallSlipsWhenThePlateIsPushedSidewaysHarderThanMuGOnePlusKOverK) {
  // |F_t| = m a k / (1 + k) for a level plate accelerating at a: slips past a = mu g (1 + k) / k.
  const BallModel model = synthetic();
  const double limit = 0.3 * kGmm * 1.4 / 0.4;
  for (double f : {0.99, 1.01}) {
    PlatformMotion plate = still(Matrix3::Identity());
    plate.a_WC = Vector3(f * limit, 0, 0);
    const BallRates rates = ball_rates(model, BallState{}, plate);
    EXPECT_NEAR(rates.contact.friction_use, f, 1e-12);
    EXPECT_EQ(ball_event(model, BallState{}, rates.contact), f > 1 ? BallEvent::slipped : BallEvent::none);
  }
}

TEST(BallModel, TheBallLeavesTheRobotsPlateOverAnEdge) {
  const Robot robot;
  const BallModel model(robot);
  EXPECT_NEAR(model.distance_inside_face(Vector2::Zero()), robot.parameters().platform.circumradius / 2, 1e-9);
  // Rolling at 100 mm/s towards the edge opposite corner 0 (x = -h1/2) from the centre.
  BallState s;
  s.v_PQ = Vector2(-100, 0);
  const PlatformMotion plate = platform_at_rest(reference_pose());
  double left_at = -1;
  for (int i = 0; i < 3000 && left_at < 0; ++i) {
    const BallRates rates = step_ball(model, s, plate, plate, plate, 1e-3);
    if (ball_event(model, s, rates.contact) == BallEvent::left_plate) left_at = (i + 1) * 1e-3;
  }
  EXPECT_NEAR(left_at, robot.parameters().platform.circumradius / 2 / 100, 1e-3);
  EXPECT_NEAR(ball_centre_W(model, BallState{}, plate).z(), 400 + 20, 1e-12);
}

/// The same instant solved independently: Newton-Euler for the ball in the world with the
/// contact force as an unknown and the rolling constraint differentiated once (9 equations:
/// m a_B - F = m g, I w_B_dot + r n x F = 0, a_B + r n x w_B_dot = [the plate's side]).
struct WorldSolution {
  Vector3 a_B, w_B_dot, F;
};

WorldSolution solve_in_world(const BallModel& model, const BallState& s, const PlatformMotion& p) {
  const double m = model.mass(), r = model.radius(), I = model.inertia_ratio() * m * r * r;
  const Vector3 n = p.R_WP.col(2);
  const Vector3 rho = p.R_WP * Vector3(s.p_PQ.x(), s.p_PQ.y(), model.face_height());  // C to Q
  const Vector3 rho_dot = p.w_W.cross(rho) + p.R_WP * Vector3(s.v_PQ.x(), s.v_PQ.y(), 0);
  const Vector3 v_B = p.v_WC + p.w_W.cross(rho + r * n) + p.R_WP * Vector3(s.v_PQ.x(), s.v_PQ.y(), 0);
  // The ball's angular velocity: tangential part from no slip, normal part the spin.
  const Vector3 slip_free = v_B - (p.v_WC + p.w_W.cross(rho));
  const Vector3 w_B = n.cross(slip_free) / r + s.spin * n;
  const auto cross = [](const Vector3& v) {
    Matrix3 c;
    c << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return c;
  };
  Eigen::Matrix<double, 9, 9> M = Eigen::Matrix<double, 9, 9>::Zero();
  Eigen::Matrix<double, 9, 1> b;
  M.block<3, 3>(0, 0) = m * Matrix3::Identity();
  M.block<3, 3>(0, 6) = -Matrix3::Identity();
  b.segment<3>(0) = m * model.gravity_W();
  M.block<3, 3>(3, 3) = I * Matrix3::Identity();
  M.block<3, 3>(3, 6) = r * cross(n);
  b.segment<3>(3).setZero();
  M.block<3, 3>(6, 0) = Matrix3::Identity();
  M.block<3, 3>(6, 3) = r * cross(n);
  b.segment<3>(6) = p.a_WC + p.alpha_W.cross(rho) + p.w_W.cross(rho_dot) + r * w_B.cross(p.w_W.cross(n));
  const Eigen::Matrix<double, 9, 1> x = M.fullPivLu().solve(b);
  return {x.segment<3>(0), x.segment<3>(3), x.segment<3>(6) / 1000.0};
}

TEST(BallModel, AgreesWithNewtonEulerSolvedInTheWorldAtRandomStatesAndMotions) {
  std::mt19937_64 rng(20240610);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto v3 = [&](double scale) -> Vector3 { return Vector3(u(rng), u(rng), u(rng)) * scale; };
  for (int trial = 0; trial < 1000; ++trial) {
    BallParameters b = trial % 2 ? steel() : shell();
    const BallModel model = synthetic(b, trial % 3 == 0 ? 0.0 : 15.0);
    PlatformMotion p;
    p.p_WC = v3(200) + Vector3(0, 0, 500);
    p.R_WP = rot(v3(1), 0.6 * u(rng));
    p.v_WC = v3(300);
    p.w_W = v3(2);
    p.a_WC = v3(3000);
    p.alpha_W = v3(20);
    BallState s;
    s.p_PQ = Vector2(u(rng), u(rng)) * 150;
    s.v_PQ = Vector2(u(rng), u(rng)) * 400;
    s.spin = 10 * u(rng);
    const BallRates rates = ball_rates(model, s, p);
    const WorldSolution world = solve_in_world(model, s, p);
    const Vector3 a_B = ball_acceleration_W(model, s, rates, p);
    ASSERT_LT((a_B - world.a_B).norm(), 1e-8 * (1 + world.a_B.norm())) << "trial " << trial;
    const Vector3 n = p.R_WP.col(2);
    const Vector3 w_B = ball_angular_velocity_W(model, s, p);
    const double spin_rate = world.w_B_dot.dot(n) + w_B.dot(p.w_W.cross(n));
    ASSERT_NEAR(rates.spin_rate, spin_rate, 1e-8 * (1 + std::abs(spin_rate))) << "trial " << trial;
    ASSERT_NEAR(rates.contact.normal_force, world.F.dot(n), 1e-10) << "trial " << trial;
    const Vector3 F_P = p.R_WP.transpose() * world.F;
    ASSERT_LT((rates.contact.tangential_force_P - F_P.head<2>()).norm(), 1e-10) << "trial " << trial;
  }
}

TEST(PoseTrajectorySpline, FollowsASmoothMotionWithItsRatesAndRestsOutsideIt) {
  std::vector<double> t;
  std::vector<Pose> q;
  for (int i = 0; i <= 200; ++i) {
    const double ti = 0.5 + i * 0.01;
    t.push_back(ti);
    q.emplace_back(100 * std::sin(ti), 0, 400, 0.1 * std::sin(2 * ti), 0, 0);
  }
  const PoseTrajectorySpline s = differentiate_pose_trajectory(t, q);
  for (double ti : {0.8, 1.234, 2.0}) {
    const PoseRates r = s.at(ti);
    EXPECT_NEAR(r.q[0], 100 * std::sin(ti), 1e-4);
    EXPECT_NEAR(r.q_dot[0], 100 * std::cos(ti), 1e-3);
    EXPECT_NEAR(r.q_ddot[0], -100 * std::sin(ti), 0.05);
    EXPECT_NEAR(r.q_ddot[3], -0.4 * std::sin(2 * ti), 1e-3);
  }
  const PoseRates before = s.at(0.0), after = s.at(10.0);
  EXPECT_EQ(before.q, q.front());
  EXPECT_EQ(after.q, q.back());
  EXPECT_EQ(after.q_dot, Vector6::Zero());
  // The samples themselves are met exactly.
  EXPECT_NEAR(s.at(t[57]).q[3], q[57][3], 1e-15);
}

}  // namespace
}  // namespace hexaglide
