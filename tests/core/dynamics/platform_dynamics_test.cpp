// The platform's rigid-body model: inertia, the actuators' wrench, Newton-Euler both ways,
// against independent formulations (bar by bar, the plate's moments by quadrature, Euler's
// torque-free equations).
#include "hexaglide/dynamics/platform_dynamics.hpp"

#include <random>

#include <gtest/gtest.h>

#include "hexaglide/kinematics/jacobian.hpp"
#include "random_poses.hpp"

namespace hexaglide {
namespace {

TEST(PlatformDynamics, InertiaIsThatOfTheThinTriangularPlate) {
  // Second moments of the plate by the edge-midpoint rule (exact for quadratics): I_xx =
  // m/A int y^2, I_yy = m/A int x^2, I_zz = I_xx + I_yy; the triangle is centred at C.
  const Robot robot;
  const auto& k = robot.corners_P();
  const Vector3 mid[3] = {(k[0] + k[1]) / 2, (k[1] + k[2]) / 2, (k[2] + k[0]) / 2};
  double x2 = 0, y2 = 0;
  for (const Vector3& p : mid) {
    x2 += p.x() * p.x() / 3;
    y2 += p.y() * p.y() / 3;
  }
  const double m = robot.parameters().platform.mass;
  const Matrix3 tensor = platform_inertia_P(robot);
  const Vector3 I = tensor.diagonal();
  EXPECT_NEAR(I.x(), m * y2, 1e-9 * I.x());
  EXPECT_NEAR(I.y(), m * x2, 1e-9 * I.y());
  EXPECT_NEAR(I.z(), m * (x2 + y2), 1e-9 * I.z());
  EXPECT_EQ(Matrix3(tensor - Matrix3(I.asDiagonal())), Matrix3::Zero()) << "the plate's axes are principal";
  // b = 477.1515 mm, m = 3 kg: m b^2 / 24 = 28459.3 kg mm^2.
  EXPECT_NEAR(I.x(), 3.0 * 477.1515 * 477.1515 / 24.0, 0.1);
}

TEST(PlatformDynamics, WrenchIsTheSumOfTheBarForces) {
  // Bar i pushes the platform at B_i with tau_i n_i / (a_i^T n_i) (docs/model.md); its moment about
  // C is (B_i - C) x f_i.
  const Robot robot;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> force(-50.0, 50.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Pose q = random_reachable_pose(robot, rng, 0.4);
    const IkResult ik = inverse_kinematics(robot, q);
    Vector6 tau;
    for (int i = 0; i < kLegs; ++i) tau[i] = force(rng);
    Vector3 F = Vector3::Zero(), M = Vector3::Zero();
    for (int i = 0; i < kLegs; ++i) {
      const Vector3 s(robot.rail_feet_W()[i].x(), robot.rail_feet_W()[i].y(), ik.z[i]);
      const Vector3 n = (ik.p_WB[i] - s).normalized();
      const Vector3 f = tau[i] * n / Vector3(0, 0, -1).dot(n);
      F += f;
      M += (ik.p_WB[i] - ik.p_WC).cross(f);
    }
    const std::optional<Vector6> sigma = actuator_wrench(robot, ik, tau);
    ASSERT_TRUE(sigma);
    EXPECT_LE((sigma->head<3>() - F).norm(), 1e-10 * (1 + F.norm()));
    EXPECT_LE((sigma->tail<3>() - M).norm(), 1e-10 * (1 + M.norm()));
    // And back: the forces of that wrench.
    const std::optional<Vector6> back = actuator_forces_for_wrench(robot, ik, *sigma);
    ASSERT_TRUE(back);
    EXPECT_LE((*back - tau).norm(), 1e-8 * tau.norm());
  }
}

TEST(PlatformDynamics, HoldingForcesAtTheReferencePoseAreMinusMgOverSix) {
  const Robot robot;
  const std::optional<Vector6> tau = holding_forces(robot, reference_pose());
  ASSERT_TRUE(tau);
  for (int i = 0; i < kLegs; ++i) EXPECT_NEAR((*tau)[i], -3.0 * 9.81 / 6.0, 1e-12);
  // Tilted, they differ, but still hold: the wrench is m g up and no moment.
  const Pose q(50, -30, 450, 0.2, -0.1, 0.3);
  const std::optional<Vector6> tilted = holding_forces(robot, q);
  ASSERT_TRUE(tilted);
  const Vector6 sigma = *actuator_wrench(robot, inverse_kinematics(robot, q), *tilted);
  EXPECT_LE((sigma - (Vector6() << 0, 0, 3.0 * 9.81, 0, 0, 0).finished()).norm(), 1e-10);
}

TEST(PlatformDynamics, NewtonEulerForwardAndInverseAgree) {
  const Robot robot;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Matrix3 R = platform_rotation(random_reachable_pose(robot, rng, 0.6));
    const Vector3 w(u(rng), u(rng), u(rng));
    Vector6 sigma;
    for (int k = 0; k < 6; ++k) sigma[k] = 40.0 * u(rng) * (k < 3 ? 1.0 : 200.0);
    const Vector6 a = platform_acceleration(robot, R, w, sigma);
    EXPECT_LE((wrench_for_acceleration(robot, R, w, a) - sigma).norm(), 1e-10 * sigma.norm());
  }
}

TEST(PlatformDynamics, TorqueFreeAxisymmetricPlateFollowsEulersEquations) {
  // I = diag(A, A, 2A): w_P_dot = (-w_y w_z, w_x w_z, 0) with no moment; gravity alone.
  const Robot robot;
  const Matrix3 R = platform_rotation(Pose(0, 0, 400, 0.3, -0.2, 0.5));
  const Vector3 w_P(0.7, -0.4, 1.3);
  const double m = robot.parameters().platform.mass;
  Vector6 sigma = Vector6::Zero();
  sigma[2] = 2.0;  // N
  const Vector6 a = platform_acceleration(robot, R, R * w_P, sigma);
  EXPECT_NEAR(a[0], 0.0, 1e-12);
  EXPECT_NEAR(a[2], 2.0 * 1000.0 / m - 9810.0, 1e-9) << "mm/s^2: 2 N on 3 kg against gravity";
  const Vector3 expected_P(-w_P.y() * w_P.z(), w_P.x() * w_P.z(), 0.0);
  EXPECT_LE((R.transpose() * a.tail<3>() - expected_P).norm(), 1e-12);
}

TEST(PlatformDynamics, UnitsOfAMomentAndOfEnergy) {
  // 1 N mm about the platform's z axis turns it at 1000 / I_zz rad/s^2.
  const Robot robot;
  Vector6 sigma = Vector6::Zero();
  sigma[5] = 1.0;
  const Vector6 a = platform_acceleration(robot, Matrix3::Identity(), Vector3::Zero(), sigma);
  EXPECT_NEAR(a[5], 1000.0 / platform_inertia_P(robot)(2, 2), 1e-15);
  PlatformState s = PlatformState::at_rest(reference_pose());
  s.v_WC = Vector3(1000.0, 0, 0);  // 1 m/s
  EXPECT_NEAR(kinetic_energy(robot, s), 0.5 * 3.0 * 1.0, 1e-12) << "J";
  EXPECT_NEAR(potential_energy(robot, s), 3.0 * 9.81 * 0.4, 1e-12) << "J at z = 0.4 m";
}

TEST(PlatformDynamics, StateKeepsPoseAndTwist) {
  const Pose q(10, -20, 420, 0.1, -0.2, 0.3);
  PlatformState s = PlatformState::at_rest(q);
  EXPECT_LE((s.pose() - q).norm(), 1e-13);
  s.w_W = Vector3(0.1, 0.2, 0.3);
  EXPECT_LE((s.R_WP() * s.w_P() - s.w_W).norm(), 1e-15);
  EXPECT_EQ(s.twist().tail<3>(), s.w_W);
}

}  // namespace
}  // namespace hexaglide
