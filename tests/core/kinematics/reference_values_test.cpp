// Known values of the thesis and docs/model.md: derived points, IK, the Fig. 5.2 Jacobian, and
// det(Phi_q) and the scaled condition numbers from docs/model.md's independent implementation.
#include <cmath>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "central_difference.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "thesis_geometry_check.hpp"
#include "thesis_values.hpp"

namespace hexaglide {
namespace {

TEST(RobotGeometry, EveryDerivedPointMatchesGeometryTables) { thesis::expect_thesis_geometry(Robot()); }

TEST(InverseKinematics, ReferencePoseGivesThesisHeight) {
  const Robot robot;
  const IkResult ik = inverse_kinematics(robot, reference_pose());
  ASSERT_TRUE(ik.reachable());
  for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(ik.z[i], thesis::kReferenceHeight, 5e-5) << "leg " << i + 1;
}

TEST(InverseKinematics, FarPoseNamesNoIntersection) {
  const Robot robot;
  Pose q = reference_pose();
  q[0] = 2000.0;
  const IkResult ik = inverse_kinematics(robot, q);
  EXPECT_FALSE(ik.reachable());
  EXPECT_FALSE(ik.intersects());
  EXPECT_EQ(ik.faults[3], LegFault::no_intersection);
  EXPECT_TRUE(ik.z.allFinite());
}

TEST(InverseKinematics, RailLimitsAreFaults) {
  const Robot robot;
  Pose high = reference_pose();
  high[2] = 1200.0;  // z_i = 1200 + 757.6 > 1800
  for (LegFault f : inverse_kinematics(robot, high).faults) EXPECT_EQ(f, LegFault::above_rail);
  Pose low = reference_pose();
  low[2] = -500.0;  // z_i = -500 + 757.6 < 300
  for (LegFault f : inverse_kinematics(robot, low).faults) EXPECT_EQ(f, LegFault::below_rail);
}

TEST(Jacobian, ReproducesThesisFigure5_2) {
  const std::optional<Matrix6> jinv = inverse_jacobian(Robot(), thesis::fig_5_2_pose());
  ASSERT_TRUE(jinv.has_value());
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c)
      EXPECT_NEAR((*jinv)(r, c), thesis::kFig5_2Jac[r][c], 1e-4) << "Jac(" << r + 1 << "," << c + 1 << ")";
}

// docs/model.md "Singularities": the figures of an independent implementation, to the digits it
// prints (half a unit of the last one).
TEST(Jacobian, DeterminantAndConditionNumbersAreGeometryMdsFigures) {
  const Robot robot;
  const std::optional<JacobianAnalysis> a = analyse_jacobian(robot, thesis::fig_5_2_pose());
  ASSERT_TRUE(a.has_value());
  EXPECT_NEAR(a->det_phi_q, thesis::kFig5_2DetPhiQ, 5.0);
  EXPECT_NEAR(a->scaled_det_phi_q, thesis::kFig5_2ScaledDetPhiQ, 5e-7);
  EXPECT_NEAR(a->condition_number, thesis::kFig5_2Condition, 5e-7);
  const std::optional<JacobianAnalysis> ref = analyse_jacobian(robot, reference_pose());
  ASSERT_TRUE(ref.has_value());
  EXPECT_NEAR(ref->condition_number, thesis::kReferenceCondition, 5e-7);
  // At the reference pose every bar has the same n_z, so Jac and Phi_q differ by a scalar and
  // have the same condition number.
  EXPECT_NEAR(ref->phi_q_condition_number, thesis::kReferenceCondition, 5e-7);
}

// det(Phi_q) again, from central differences of IK alone (no Jacobian code): with
// dz/dq = -Jinv blockdiag(I, E), det E = cos ry and Jinv = -diag(1/n_z) Phi_q (docs/model.md),
// det(Phi_q) = det(dz/dq) prod(n_z) / cos(ry), where n_z = -(z_i - B_i,z) / l comes from IK.
TEST(Jacobian, DeterminantAgreesWithFiniteDifferencesOfIk) {
  const Robot robot;
  for (const Pose& q : {reference_pose(), thesis::fig_5_2_pose(), Pose(-60, 120, 700, -0.2, 0.3, 0.4)}) {
    const IkResult ik = inverse_kinematics(robot, q);
    ASSERT_TRUE(ik.reachable());
    constexpr double h = 1e-5;
    const Matrix6 dz_dq =
        testing::central_difference([&](const Vector6& p) { return inverse_kinematics(robot, Pose(p)).z; }, q, h);
    double prod_n_z = 1.0;
    for (int i = 0; i < kLegs; ++i) prod_n_z *= -(ik.z[i] - ik.p_WB[i].z()) / robot.bar_length(0);
    const double det_fd = dz_dq.determinant() * prod_n_z / std::cos(q[4]);
    const std::optional<JacobianAnalysis> a = analyse_jacobian(robot, ik);
    ASSERT_TRUE(a.has_value());
    EXPECT_NEAR(a->det_phi_q, det_fd, 1e-6 * std::abs(det_fd)) << q.transpose();
    const double s2 = robot.joint_radius();
    EXPECT_NEAR(a->scaled_det_phi_q, det_fd / (s2 * s2 * s2), 1e-6 * std::abs(det_fd) / (s2 * s2 * s2));
  }
}

TEST(Jacobian, PhiLambdaIsTheBarsVerticalComponent) {
  const Robot robot;
  const IkResult ik = inverse_kinematics(robot, thesis::fig_5_2_pose());
  const std::optional<JacobianAnalysis> a = analyse_jacobian(robot, ik);
  ASSERT_TRUE(a.has_value());
  for (int i = 0; i < kLegs; ++i) {
    // n_i points from the slider down to its joint: n_z = (B_z - z_i) / l < 0.
    EXPECT_NEAR(a->phi_lambda[i], (ik.p_WB[i].z() - ik.z[i]) / robot.bar_length(0), 1e-12) << "leg " << i + 1;
    // Each row of Jac is that of Phi_q divided by a_i^T n_i = -n_z (docs/model.md).
    EXPECT_LE((a->jinv.row(i) * -a->phi_lambda[i] - a->phi_q.row(i)).norm(), 1e-12 * a->phi_q.row(i).norm());
  }
}

TEST(Jacobian, UndefinedWhereALegCannotReach) {
  const Robot robot;
  Pose q = reference_pose();
  q[0] = 2000.0;
  EXPECT_FALSE(inverse_jacobian(robot, q).has_value());
  EXPECT_FALSE(analyse_jacobian(robot, q).has_value());
}

}  // namespace
}  // namespace hexaglide
