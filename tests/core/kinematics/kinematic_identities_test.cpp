// Analytic identities: Jac against finite differences, the RPY round trip, the robot's
// three-fold and mirror symmetry.
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "central_difference.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "moved_pose.hpp"
#include "random_poses.hpp"

namespace hexaglide {
namespace {

using testing::central_difference;
using testing::matches_central_difference;
using testing::matches_derivative;
using testing::PerEntry;

// lambda_dot = Jac (v_C, omega_W) with lambda_i = -z_i (docs/model.md): each column of Jac
// against a central difference of -z along that twist direction, at 1,000 random poses.
TEST(Jacobian, MatchesFiniteDifferencesOfSliderHeights) {
  const Robot robot;
  std::mt19937_64 rng(52);
  constexpr double h = 1e-6;
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const Pose q = random_reachable_pose(robot, rng, std::numbers::pi / 6);
    const std::optional<Matrix6> jinv = inverse_jacobian(robot, q);
    ASSERT_TRUE(jinv.has_value());
    for (int j = 0; j < 6; ++j) {
      const Vector6 e = Vector6::Unit(j);
      const Vector6 fd =
          central_difference([&](double s) { return Vector6(-inverse_kinematics(robot, moved(q, e, s)).z); }, 0.0, h);
      const auto column = jinv->col(j);
      worst = std::max(worst, ((fd - column).cwiseAbs().array() / (1.0 + column.cwiseAbs().array())).maxCoeff());
      ASSERT_TRUE(matches_derivative(fd, column, PerEntry{1e-4}))
          << "pose " << q.transpose() << " Jac column " << j + 1;
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

// The derivative FK uses, in pose coordinates (RPY rates), against central differences.
TEST(Jacobian, SliderHeightDerivativeMatchesFiniteDifferences) {
  const Robot robot;
  std::mt19937_64 rng(7);
  constexpr double h = 1e-6;
  for (int k = 0; k < 200; ++k) {
    const Pose q = random_reachable_pose(robot, rng, std::numbers::pi / 6);
    const Matrix6 d = slider_height_derivative(*inverse_jacobian(robot, q), q);
    const auto heights = [&](const Vector6& p) { return inverse_kinematics(robot, Pose(p)).z; };
    ASSERT_TRUE(matches_central_difference(heights, q, h, d, PerEntry{1e-4}));
  }
}

TEST(Pose, RpyRoundTrip) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> a(-std::numbers::pi, std::numbers::pi),
      b(-std::numbers::pi / 2 + 1e-3, std::numbers::pi / 2 - 1e-3);
  for (int k = 0; k < 10000; ++k) {
    const Vector3 rpy(a(rng), b(rng), a(rng));
    const Matrix3 R = rotation_from_rpy(rpy[0], rpy[1], rpy[2]);
    ASSERT_NEAR((R * R.transpose() - Matrix3::Identity()).norm(), 0.0, 1e-14);
    ASSERT_NEAR(R.determinant(), 1.0, 1e-14);
    ASSERT_LE((rpy_from_rotation(R) - rpy).norm(), 1e-9) << rpy.transpose();
  }
}

TEST(Pose, RotationIsRxRyRz) {
  const Matrix3 expected = (Eigen::AngleAxisd(0.3, Vector3::UnitX()) * Eigen::AngleAxisd(-0.2, Vector3::UnitY()) *
                            Eigen::AngleAxisd(1.1, Vector3::UnitZ()))
                               .toRotationMatrix();
  EXPECT_LE((rotation_from_rpy(0.3, -0.2, 1.1) - expected).norm(), 1e-15);
}

// Rotating the whole robot by 120 deg about the world z axis maps rail i and joint i onto
// rail i+2 and joint i+2: the pose (Rz p, Rz R Rz^T) has leg i's height at leg i+2.
TEST(Symmetry, ThreeFold) {
  const Robot robot;
  std::mt19937_64 rng(11);
  const Matrix3 Rz = Eigen::AngleAxisd(2 * std::numbers::pi / 3, Vector3::UnitZ()).toRotationMatrix();
  for (int k = 0; k < 1000; ++k) {
    const Pose q = random_reachable_pose(robot, rng, std::numbers::pi / 6);
    const Pose turned = pose_from(Rz * q.head<3>(), Rz * platform_rotation(q) * Rz.transpose());
    const Vector6 z = inverse_kinematics(robot, q).z, zt = inverse_kinematics(robot, turned).z;
    for (int i = 0; i < 6; ++i) ASSERT_NEAR(zt[(i + 2) % 6], z[i], 1e-9);
  }
}

// Mirroring in the xz plane swaps legs 1<->2, 3<->6, 4<->5; (x, y, z, rx, ry, rz) becomes
// (x, -y, z, -rx, ry, -rz).
TEST(Symmetry, Mirror) {
  const Robot robot;
  const int mirror[6] = {1, 0, 5, 4, 3, 2};
  std::mt19937_64 rng(13);
  for (int k = 0; k < 1000; ++k) {
    const Pose q = random_reachable_pose(robot, rng, std::numbers::pi / 6);
    Pose m = q;
    m[1] = -q[1];
    m[3] = -q[3];
    m[5] = -q[5];
    const Vector6 z = inverse_kinematics(robot, q).z, zm = inverse_kinematics(robot, m).z;
    for (int i = 0; i < 6; ++i) ASSERT_NEAR(zm[mirror[i]], z[i], 1e-9);
  }
}

// Phi_Lambda becomes singular exactly where the IK radicand reaches 0 (docs/model.md).
TEST(Singularity, InverseSingularityAtTheReachBoundary) {
  const Robot robot;
  Pose q = reference_pose();
  // Move along +x until leg 4's bar is horizontal: bisect on the radicand's sign.
  double lo = 0.0, hi = 1500.0;
  for (int k = 0; k < 200; ++k) {
    q[0] = 0.5 * (lo + hi);
    (inverse_kinematics(robot, q).radicand.minCoeff() > 0.0 ? lo : hi) = q[0];
  }
  q[0] = lo;
  const std::optional<JacobianAnalysis> a = analyse_jacobian(robot, q);
  ASSERT_TRUE(a.has_value());
  EXPECT_LT(a->phi_lambda.cwiseAbs().minCoeff(), 1e-6);
  EXPECT_GT(a->condition_number, 1e6);
}

}  // namespace
}  // namespace hexaglide
