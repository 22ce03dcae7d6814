// The kinematics of the machine as built (docs/model.md "The machine as built") on perturbed
// robots: IK against the test's own intersection of the bar's sphere with the rail's line in
// long double, the IK-FK round trip, the Jacobian against central differences, and a robot file
// that spells out the symmetric legs computing exactly the default robot's numbers.
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "central_difference.hpp"
#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "moved_pose.hpp"
#include "perturbed_robot.hpp"
#include "random_poses.hpp"

namespace hexaglide {
namespace {

using testing::central_difference;
using testing::matches_derivative;
using testing::PerEntry;
using LongVector3 = Eigen::Matrix<long double, 3, 1>;

/// Perturbed robots from the spec's scales up to tilts at the limit of 0.2 rad (a hard edge).
std::vector<RobotParameters> perturbed_robots() {
  std::vector<RobotParameters> out;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) out.push_back(test::perturbed_robot_parameters(seed));
  test::PerturbationScales steep;
  steep.rail_tilt = 0.14;  // each slope up to 0.14: tilts up to 0.195 rad
  for (std::uint32_t seed = 11; seed <= 12; ++seed)
    out.push_back(test::perturbed_robot_parameters(seed, {}, 1.0, steep));
  return out;
}

/// Leg i's reading at pose q, as the test computes it: the upper t with |P + t a - B| = l on the
/// rail's line (a unit), in long double, then P_z + t + o.
long double oracle_reading(const Robot& robot, const Pose& q, int i) {
  const Leg& leg = robot.leg(i);
  const Matrix3 R = platform_rotation(q);
  const LongVector3 B = q.head<3>().cast<long double>() + R.cast<long double>() * leg.joint_P.cast<long double>();
  const LongVector3 a = leg.rail_direction_W.cast<long double>().normalized();
  const LongVector3 w = B - leg.rail_point_W.cast<long double>();
  // t^2 - 2 (a.w) t + |w|^2 - l^2 = 0.
  const long double half_b = a.dot(w), c = w.squaredNorm() - static_cast<long double>(leg.bar_length) * leg.bar_length;
  return leg.rail_point_W.z() + half_b + std::sqrt(half_b * half_b - c) + leg.encoder_offset;
}

TEST(AsBuiltKinematics, ReadingsAreTheUpperIntersectionOfEachBarsSphereWithItsRail) {
  for (const RobotParameters& p : perturbed_robots()) {
    const Robot robot(p);
    std::mt19937_64 rng(5);
    for (int k = 0; k < 300; ++k) {
      const Pose q = random_reachable_pose(robot, rng, 0.5);
      const IkResult ik = inverse_kinematics(robot, q);
      for (int i = 0; i < kLegs; ++i)
        ASSERT_NEAR(ik.z[i], static_cast<double>(oracle_reading(robot, q, i)), 1e-9) << "leg " << i + 1;
    }
  }
}

TEST(AsBuiltKinematics, TheSliderPointIsABarLengthFromItsJointAndOnItsRail) {
  for (const RobotParameters& p : perturbed_robots()) {
    const Robot robot(p);
    std::mt19937_64 rng(6);
    for (int k = 0; k < 100; ++k) {
      const IkResult ik = inverse_kinematics(robot, random_reachable_pose(robot, rng, 0.5));
      for (int i = 0; i < kLegs; ++i) {
        const Leg& leg = robot.leg(i);
        const Vector3 s = slider_point_W(robot, ik, i);
        EXPECT_NEAR((ik.p_WB[static_cast<std::size_t>(i)] - s).norm(), leg.bar_length, 1e-9);
        EXPECT_NEAR(leg.rail_direction_W.cross(s - leg.rail_point_W).norm(), 0.0, 1e-9);
      }
    }
  }
}

TEST(AsBuiltKinematics, ForwardKinematicsOfTheReadingsReturnsThePoseTo1e9Mm) {
  FkOptions options;
  options.tolerance = 1e-10;
  for (const RobotParameters& p : perturbed_robots()) {
    const Robot robot(p);
    std::mt19937_64 rng(7);
    for (int k = 0; k < 100; ++k) {
      // From a start 5 mm and 0.02 rad off (redrawn until it reaches the rails too): the round
      // trip's precision, not the choice of an assembly mode.
      const Vector6 off = (Vector6() << 5.0, -5.0, 5.0, 0.02, -0.02, 0.02).finished();
      Pose q;
      do q = random_reachable_pose(robot, rng, std::numbers::pi / 6);
      while (!inverse_kinematics(robot, Pose(q + off)).intersects());
      options.initial_pose = Pose(q + off);
      const FkResult fk = forward_kinematics(robot, inverse_kinematics(robot, q).z, options);
      ASSERT_EQ(fk.status, FkStatus::converged) << q.transpose();
      EXPECT_LE((fk.pose.head<3>() - q.head<3>()).norm(), 1e-9) << q.transpose();
      EXPECT_LE((fk.pose.tail<3>() - q.tail<3>()).norm() * robot.joint_radius(), 1e-9) << q.transpose();
    }
  }
}

TEST(AsBuiltKinematics, JacobianMatchesCentralDifferencesOfTheReadings) {
  for (const RobotParameters& p : perturbed_robots()) {
    const Robot robot(p);
    std::mt19937_64 rng(8);
    for (int k = 0; k < 100; ++k) {
      const Pose q = random_reachable_pose(robot, rng, std::numbers::pi / 6);
      const std::optional<Matrix6> jinv = inverse_jacobian(robot, q);
      ASSERT_TRUE(jinv.has_value());
      for (int j = 0; j < 6; ++j) {
        const Vector6 fd = central_difference(
            [&](double s) { return Vector6(-inverse_kinematics(robot, moved(q, Vector6::Unit(j), s)).z); }, 0.0, 1e-6);
        ASSERT_TRUE(matches_derivative(fd, jinv->col(j), PerEntry{1e-4}))
            << "pose " << q.transpose() << " column " << j;
      }
    }
  }
}

TEST(AsBuiltKinematics, SpelledOutSymmetricLegsComputeTheDefaultRobotsNumbersToTheBit) {
  const Robot nominal;
  RobotParameters p;
  for (int i = 0; i < kLegs; ++i) {
    const Leg& leg = nominal.leg(i);
    p.leg_overrides[static_cast<std::size_t>(i)] = {
        leg.rail_point_W, Vector3(0, 0, 1), leg.bar_length, leg.joint_P, 0.0, 0.0, 0.0, 0.0, 0.0};
  }
  const Robot spelled(p);
  ASSERT_TRUE(spelled.has_symmetric_legs());
  std::mt19937_64 rng(9);
  for (int k = 0; k < 200; ++k) {
    const Pose q = random_reachable_pose(nominal, rng, 0.5);
    EXPECT_EQ(inverse_kinematics(spelled, q).z, inverse_kinematics(nominal, q).z);
    EXPECT_EQ(*inverse_jacobian(spelled, q), *inverse_jacobian(nominal, q));
    const SliderHeights z = inverse_kinematics(nominal, q).z;
    EXPECT_EQ(forward_kinematics(spelled, z).pose, forward_kinematics(nominal, z).pose);
  }
}

TEST(AsBuiltKinematics, ATiltedRailOrAnOffsetChangesTheReadingsByTheirOwnGeometry) {
  // An encoder offset adds itself to its leg's reading only.
  RobotParameters p;
  p.leg_overrides[2].encoder_offset = 3.25;
  const Pose q(40, -30, 450, 0.1, 0.05, -0.1);
  const Vector6 change = inverse_kinematics(Robot(p), q).z - inverse_kinematics(Robot(), q).z;
  EXPECT_EQ(change, (Vector6() << 0, 0, 3.25, 0, 0, 0).finished());
  // A rail 0.19 rad off vertical: its leg's reading moves and matches the oracle; the others keep theirs.
  RobotParameters t;
  t.leg_overrides[4].rail_direction = Vector3(std::tan(0.19), 0.0, 1.0);
  const Robot tilted(t);
  const IkResult ik = inverse_kinematics(tilted, q);
  EXPECT_GT(std::abs(ik.z[4] - inverse_kinematics(Robot(), q).z[4]), 1.0);
  EXPECT_NEAR(ik.z[4], static_cast<double>(oracle_reading(tilted, q, 4)), 1e-9);
  for (int i : {0, 1, 2, 3, 5}) EXPECT_EQ(ik.z[i], inverse_kinematics(Robot(), q).z[i]);
}

}  // namespace
}  // namespace hexaglide
