// Inverse dynamics: the differentiation of sampled poses (exact for quadratics, second order on
// any spacing, the angular velocity from the rotations) and the forces against analytic ones.
#include "hexaglide/dynamics/inverse_dynamics.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "hexaglide/kinematics/jacobian.hpp"
#include "smooth_motion.hpp"

namespace hexaglide {
namespace {

using testing::SmoothMotion;

/// n times from 0 to `duration`, uniform or jittered by up to 40% of a step (seeded).
std::vector<double> times(int n, double duration, bool jitter) {
  std::vector<double> t(static_cast<std::size_t>(n));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  const double h = duration / (n - 1);
  for (int k = 0; k < n; ++k) t[k] = h * k + (jitter && k > 0 && k < n - 1 ? u(rng) * h : 0.0);
  return t;
}

struct Differentiated {
  std::vector<Vector6> twist, acceleration;
};

Differentiated differentiate(const std::vector<double>& t, const std::vector<Pose>& q) {
  Differentiated d;
  d.twist.resize(t.size());
  d.acceleration.resize(t.size());
  std::vector<Matrix3> R(t.size());
  differentiate_trajectory(t, q, R, TrajectoryMotion{d.twist, d.acceleration});
  return d;
}

double apply(const DerivativeStencil& s, const std::vector<double>& t, double (*f)(double)) {
  double sum = 0.0;
  for (int j = 0; j < s.size; ++j) sum += s.w[j] * f(t[s.first + j]);
  return sum;
}

TEST(InverseDynamics, StencilsAreExactForQuadraticsAndCubicsOnAnySpacing) {
  const std::vector<double> t = times(9, 1.0, true);
  const auto f = [](double x) { return 3.0 - 2.0 * x + 5.0 * x * x; };
  const auto cubic = [](double x) { return 1.0 + x - 4.0 * x * x + 7.0 * x * x * x; };
  for (int k = 0; k < 9; ++k) {
    const DerivativeStencil d1 = first_derivative_stencil(t, k), d2 = second_derivative_stencil(t, k);
    EXPECT_EQ(d1.size, 3);
    EXPECT_EQ(d2.size, 4);
    EXPECT_NEAR(apply(d1, t, f), -2.0 + 10.0 * t[k], 1e-10) << "k = " << k;
    EXPECT_NEAR(apply(d2, t, cubic), -8.0 + 42.0 * t[k], 1e-8) << "k = " << k;
    EXPECT_LE(d1.first, k);
    EXPECT_GE(d1.first + 2, k);
  }
  EXPECT_EQ(first_derivative_stencil(t, 0).first, 0) << "one-sided at the start";
  EXPECT_EQ(first_derivative_stencil(t, 4).first, 3) << "central inside";
  EXPECT_EQ(first_derivative_stencil(t, 8).first, 6) << "one-sided at the end";
  // Uniform times: the textbook central weights.
  const std::vector<double> u = times(6, 0.5, false);
  const DerivativeStencil c1 = first_derivative_stencil(u, 2), c2 = second_derivative_stencil(u, 2);
  EXPECT_NEAR(c1.w[0], -5.0, 1e-12);
  EXPECT_NEAR(c1.w[1], 0.0, 1e-12);
  EXPECT_NEAR(c1.w[2], 5.0, 1e-12);
  EXPECT_NEAR(c2.w[0], 100.0, 1e-9);
  EXPECT_NEAR(c2.w[1], -200.0, 1e-9);
  EXPECT_NEAR(c2.w[2], 100.0, 1e-9);
  EXPECT_NEAR(c2.w[3], 0.0, 1e-9);
  // Three samples: the parabola's second derivative.
  const std::vector<double> three{0.0, 0.1, 0.3};
  EXPECT_NEAR(apply(second_derivative_stencil(three, 1), three, f), 10.0, 1e-9);
}

TEST(InverseDynamics, DifferentiationIsSecondOrderOnUniformAndJitteredTimes) {
  const SmoothMotion motion;
  for (const bool jitter : {false, true}) {
    double previous_v = 0, previous_a = 0;
    for (const int n : {101, 201, 401}) {
      const std::vector<double> t = times(n, 1.0, jitter);
      std::vector<Pose> q;
      for (double x : t) q.push_back(motion.pose(x));
      const Differentiated d = differentiate(t, q);
      double ev = 0, ea = 0;
      for (int k = 0; k < n; ++k) {
        ev = std::max(ev, (d.twist[k] - motion.twist(t[k])).cwiseQuotient(Vector6(1, 1, 1, 0.01, 0.01, 0.01)).norm());
        ea = std::max(
            ea,
            (d.acceleration[k] - motion.acceleration(t[k])).cwiseQuotient(Vector6(1, 1, 1, 0.01, 0.01, 0.01)).norm());
      }
      if (previous_v > 0) {
        EXPECT_GT(previous_v / ev, 3.0) << "twist, jitter " << jitter << ", n " << n;
        EXPECT_LT(previous_v / ev, 5.5) << "twist, jitter " << jitter << ", n " << n;
        EXPECT_GT(previous_a / ea, 3.0) << "acceleration, jitter " << jitter << ", n " << n;
        EXPECT_LT(previous_a / ea, 5.5) << "acceleration, jitter " << jitter << ", n " << n;
      }
      previous_v = ev;
      previous_a = ea;
    }
  }
}

TEST(InverseDynamics, AngularVelocityComesFromTheRotationsNotTheAngles) {
  // A constant rotation rate about a tilted axis: R(t) = exp(t [w]x) R0. Its RPY angles are
  // far from linear in t, but the rotations give w exactly up to the stencil's second order.
  const Vector3 w = Vector3(0.3, -0.5, 0.8);
  const Matrix3 R0 = platform_rotation(Pose(0, 0, 400, 0.1, 0.2, -0.1));
  std::vector<double> t = times(51, 1.0, true);
  std::vector<Pose> q;
  for (double x : t) q.push_back(pose_from(Vector3(0, 0, 400), Eigen::AngleAxisd(w.norm() * x, w.normalized()) * R0));
  const Differentiated d = differentiate(t, q);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_LE((d.twist[k].tail<3>() - w).norm(), 2e-3 * w.norm()) << "k = " << k;
    EXPECT_LE(d.acceleration[k].tail<3>().norm(), 1e-2) << "k = " << k;
  }
}

TEST(InverseDynamics, PureVerticalSinusoidNeedsTheAnalyticForces) {
  // z = 400 + A sin(omega t): every bar keeps its direction, the six forces are equal and
  // tau_i = -m (g + z_ddot) / 6, z_ddot = -A omega^2 sin(omega t) (mm/s^2 -> m/s^2).
  const Robot robot;
  const double A = 50.0, omega = 2.0 * std::numbers::pi * 1.5, m = 3.0, g = 9.81;
  const std::vector<double> t = times(1001, 1.0, false);
  std::vector<Pose> q;
  for (double x : t) q.push_back(Pose(0, 0, 400 + A * std::sin(omega * x), 0, 0, 0));
  const Differentiated d = differentiate(t, q);
  double worst = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double z_ddot = -A * omega * omega * std::sin(omega * t[k]);
    const double expected = -m * (g + z_ddot / 1000.0) / 6.0;
    const std::optional<ActuatorLoads> loads = actuator_loads(robot, q[k], d.twist[k], d.acceleration[k]);
    ASSERT_TRUE(loads);
    for (int i = 0; i < kLegs; ++i) worst = std::max(worst, std::abs(loads->forces[i] - expected));
    // The exact motion gives the exact forces.
    Vector6 twist = Vector6::Zero(), acc = Vector6::Zero();
    twist[2] = A * omega * std::cos(omega * t[k]);
    acc[2] = z_ddot;
    const std::optional<ActuatorLoads> exact = actuator_loads(robot, q[k], twist, acc);
    for (int i = 0; i < kLegs; ++i) {
      EXPECT_NEAR(exact->forces[i], expected, 1e-10);
      EXPECT_NEAR(exact->slider_velocity[i], -twist[2], 1e-10) << "lambda grows as the slider goes down";
    }
  }
  // Peak acceleration 4441 mm/s^2 (0.45 g): the sampled forces are within 1e-3 N of 2.2 N swings.
  EXPECT_LT(worst, 1e-3);
}

TEST(InverseDynamics, SliderPowerIsForceTimesSliderSpeedInWatts) {
  ActuatorLoads loads{Vector6::Constant(-10.0), Vector6::Constant(200.0), Vector6::Zero()};  // N, mm/s, mm/s^2
  EXPECT_NEAR(loads.power()[0], -2.0, 1e-15) << "W: the slider moves down while pushed up";
}

TEST(InverseDynamics, FaultsAreNamed) {
  const Robot robot;
  InverseDynamicsFault fault = InverseDynamicsFault::none;
  EXPECT_FALSE(actuator_loads(robot, Pose(0, 0, 400, 0, 0, 3.0), Vector6::Zero(), Vector6::Zero(), &fault));
  EXPECT_EQ(fault, InverseDynamicsFault::jacobian_undefined);
  EXPECT_TRUE(actuator_loads(robot, reference_pose(), Vector6::Zero(), Vector6::Zero(), &fault));
  EXPECT_EQ(fault, InverseDynamicsFault::none);
}

}  // namespace
}  // namespace hexaglide
