// Known values of the thesis and geometry.md: derived points, IK, the Fig. 5.2 Jacobian.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "hexaglide/jacobian.hpp"

namespace hexaglide {
namespace {

TEST(RobotGeometry, RailFeetMatchGeometryTable) {
  const double expected[6][2] = {{523.3392, -656.8500}, {523.3392, 656.8500}, {307.1792, 781.6500},
                                 {-830.5184, 124.8000}, {-830.5184, -124.8000}, {307.1792, -781.6500}};
  const Robot robot;
  for (int i = 0; i < kLegs; ++i) {
    EXPECT_NEAR(robot.rail_feet_W()[i].x(), expected[i][0], 5e-5) << "rail " << i + 1;
    EXPECT_NEAR(robot.rail_feet_W()[i].y(), expected[i][1], 5e-5) << "rail " << i + 1;
    EXPECT_DOUBLE_EQ(robot.rail_feet_W()[i].z(), 300.0);
  }
}

TEST(RobotGeometry, PlatformJointsMatchGeometryTable) {
  const double expected[6][3] = {{244.6871, -66.6589, -15.2390}, {244.6871, 66.6589, 15.2390},
                                 {-64.6153, 245.2346, 104.7610}, {-180.0718, 178.5758, 135.2390},
                                 {-180.0718, -178.5758, 224.7610}, {-64.6153, -245.2346, 255.2390}};
  const Robot robot;
  for (int i = 0; i < kLegs; ++i) {
    const Vector3& b = robot.joints_P()[i];
    EXPECT_NEAR(b.x(), expected[i][0], 5e-5) << "leg " << i + 1;
    EXPECT_NEAR(b.y(), expected[i][1], 5e-5) << "leg " << i + 1;
    EXPECT_DOUBLE_EQ(b.z(), 0.0);
    double phi = std::atan2(b.y(), b.x()) * 180.0 / std::numbers::pi;
    if (phi < -90.0) phi += 360.0;
    EXPECT_NEAR(phi, expected[i][2], 5e-5) << "leg " << i + 1;
  }
  EXPECT_NEAR(robot.joint_radius(), 253.6043, 5e-5);
  EXPECT_NEAR(robot.short_bar_roots_P()[0].norm(), 225.5263, 5e-5);
  EXPECT_NEAR(robot.platform_side(), 477.1515, 5e-5);
  EXPECT_NEAR(robot.parameters().platform.circumradius, 275.483575, 1e-6);
}

TEST(InverseKinematics, ReferencePoseGivesThesisHeight) {
  const Robot robot;
  const IkResult ik = inverse_kinematics(robot, reference_pose());
  ASSERT_TRUE(ik.reachable());
  for (int i = 0; i < kLegs; ++i) EXPECT_NEAR(ik.z[i], 1157.6460, 5e-5) << "leg " << i + 1;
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
  const double expected[6][6] = {
      {-0.1107, 0.9838, -1.0000, 90.5164, 248.3758, 234.3241},
      {-0.0911, -0.5784, -1.0000, -38.4510, 241.6493, -136.2622},
      {-0.1983, -0.5418, -1.0000, -145.9492, -88.9346, 77.1289},
      {1.6683, 0.2547, -1.0000, -177.3944, -31.1172, -303.8644},
      {1.6312, 0.1345, -1.0000, 166.6647, -325.7180, 228.0381},
      {-0.2377, 0.9258, -1.0000, 325.9025, -35.4751, -110.2951}};
  const Robot robot;
  Pose q;
  q << 200, 100, 400, std::numbers::pi / 6, 0, 0;
  const std::optional<Matrix6> jac = inverse_jacobian(robot, q);
  ASSERT_TRUE(jac.has_value());
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) EXPECT_NEAR((*jac)(r, c), expected[r][c], 1e-4) << "Jac(" << r + 1 << "," << c + 1 << ")";
}

TEST(Jacobian, AnalysisIsConsistentWithJac) {
  const Robot robot;
  Pose q;
  q << 200, 100, 400, std::numbers::pi / 6, 0, 0;
  const std::optional<JacobianAnalysis> a = analyse_jacobian(robot, q);
  ASSERT_TRUE(a.has_value());
  // Jac = -diag(1/n_z) Phi_q and Phi_Lambda = diag(n_z) (geometry.md).
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(a->jac(r, c) * -a->phi_lambda[r], a->phi_q(r, c), 1e-9);
  EXPECT_NEAR(a->det_phi_q, a->phi_q.determinant(), 1e-9 * std::abs(a->det_phi_q));
  EXPECT_GE(a->condition_number, 1.0);
  EXPECT_TRUE(std::isfinite(a->condition_number));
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
