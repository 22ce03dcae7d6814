// The joints' angles and the bars' clearances (docs/model.md "Joints and collisions"): the
// segment distance against a brute-force search and exact cases, the angles against a
// computation of their own, and the robot's three-fold symmetry.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "hexaglide/workspace/clearances.hpp"
#include "hexaglide/workspace/joint_angles.hpp"

namespace hexaglide {
namespace {

TEST(SegmentDistance, ExactCases) {
  const Vector3 o = Vector3::Zero(), x = Vector3::UnitX(), y = Vector3::UnitY(), z = Vector3::UnitZ();
  EXPECT_DOUBLE_EQ(segment_distance(-x, x, -y + 2 * z, y + 2 * z), 2.0) << "skew, crossing over";
  EXPECT_DOUBLE_EQ(segment_distance(-x, x, -y, y), 0.0) << "crossing";
  EXPECT_DOUBLE_EQ(segment_distance(o, x, 3 * x, 4 * x), 2.0) << "collinear, apart";
  EXPECT_DOUBLE_EQ(segment_distance(o, 2 * x, x + y, 3 * x + y), 1.0) << "parallel, overlapping";
  EXPECT_DOUBLE_EQ(segment_distance(o, x, 2 * x + y, 3 * x + y), std::sqrt(2.0)) << "parallel, end to end";
  EXPECT_DOUBLE_EQ(segment_distance(o, o, 3 * y, 3 * y + x), 3.0) << "a point and a segment";
  EXPECT_DOUBLE_EQ(segment_distance(z, z, 4 * z, 4 * z), 3.0) << "two points";
  EXPECT_DOUBLE_EQ(segment_distance(o, x, 2 * x + y, 2 * x - y), 1.0) << "an end against the middle";
}

// Random segments against the best of a fine grid of point pairs (an upper bound within half
// a grid cell of the distance) refined by ternary search in both parameters.
TEST(SegmentDistance, MatchesABruteForceSearch) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  const auto point = [&] { return Vector3(u(rng), u(rng), u(rng)); };
  for (int k = 0; k < 200; ++k) {
    const Vector3 p0 = point(), p1 = point(), q0 = point(), q1 = k % 10 == 0 ? q0 + 1e-3 * (p1 - p0) : point();
    const auto at = [&](double s, double t) { return ((p0 + s * (p1 - p0)) - (q0 + t * (q1 - q0))).norm(); };
    double best = std::numeric_limits<double>::infinity();
    double bs = 0, bt = 0;
    constexpr int n = 200;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j)
        if (const double d = at(double(i) / n, double(j) / n); d < best) {
          best = d;
          bs = double(i) / n;
          bt = double(j) / n;
        }
    // The distance is convex in (s, t): coordinate descent from the grid's best converges.
    for (int round = 0; round < 60; ++round) {
      for (double* v : {&bs, &bt}) {
        double lo = std::max(0.0, *v - 0.02), hi = std::min(1.0, *v + 0.02);
        for (int it = 0; it < 60; ++it) {
          const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
          double a = *v, b = *v;
          *v = m1;
          a = at(bs, bt);
          *v = m2;
          b = at(bs, bt);
          (a < b ? hi : lo) = a < b ? m2 : m1;
        }
        *v = 0.5 * (lo + hi);
      }
    }
    const double brute = std::min(best, at(bs, bt)), d = segment_distance(p0, p1, q0, q1);
    EXPECT_LE(d, brute + 1e-9) << k;
    EXPECT_NEAR(d, brute, 1e-6) << k;
  }
}

TEST(JointAngles, AreZeroAtTheReferencePoseAndEqualUnderATranslation) {
  const Robot robot;
  const JointAngles zero = joint_angles(robot, inverse_kinematics(robot, reference_pose()), Matrix3::Identity());
  EXPECT_LT(zero.slider.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(zero.platform.cwiseAbs().maxCoeff(), 1e-12);
  const Pose moved(120, -80, 500, 0, 0, 0);
  const JointAngles a = joint_angles(robot, inverse_kinematics(robot, moved), Matrix3::Identity());
  EXPECT_GT(a.slider.minCoeff(), 0.01);
  EXPECT_LT((a.slider - a.platform).cwiseAbs().maxCoeff(), 1e-15) << "the platform has not turned";
}

// Against acos of the dot products of directions built here, at a tilted, turned pose.
TEST(JointAngles, MatchAnIndependentComputation) {
  const Robot robot;
  const Pose q(40, -30, 450, 0.2, -0.15, 0.3);
  const IkResult ik = inverse_kinematics(robot, q), ref = inverse_kinematics(robot, reference_pose());
  const Matrix3 R = platform_rotation(q);
  const JointAngles a = joint_angles(robot, ik, R);
  for (int i = 0; i < kLegs; ++i) {
    const Vector3 g = robot.rail_feet_W()[i];
    const Vector3 u = (ik.p_WB[i] - Vector3(g.x(), g.y(), ik.z[i])).normalized();
    const Vector3 u0 = (ref.p_WB[i] - Vector3(g.x(), g.y(), ref.z[i])).normalized();
    EXPECT_NEAR(a.slider[i], std::acos(std::clamp(u.dot(u0), -1.0, 1.0)), 1e-9) << "leg " << i + 1;
    EXPECT_NEAR(a.platform[i], std::acos(std::clamp(u.dot(R * u0), -1.0, 1.0)), 1e-9) << "leg " << i + 1;
  }
  EXPECT_GT(a.platform.maxCoeff(), 0.1) << "the platform's rotation shows in its joints";
}

// A turn of 120 degrees about the vertical maps the corner pairs 1-2, 3-4, 5-6 onto each other:
// their clearances and the joints' angles agree at the reference pose and at a raised one.
TEST(Clearances, FollowTheRobotsSymmetryAndPickTheClosestPair) {
  const Robot robot;
  for (const Pose& q : {reference_pose(), Pose(0, 0, 600, 0, 0, 0)}) {
    const IkResult ik = inverse_kinematics(robot, q);
    const auto bar = [&](int i, int j) {
      const auto s = [&](int k) {
        const Vector3 g = robot.rail_feet_W()[k];
        return Vector3(g.x(), g.y(), ik.z[k]);
      };
      return segment_distance(s(i), ik.p_WB[i], s(j), ik.p_WB[j]);
    };
    EXPECT_NEAR(bar(0, 1), bar(2, 3), 1e-9);
    EXPECT_NEAR(bar(0, 1), bar(4, 5), 1e-9);
    const Clearances c = clearances(robot, ik);
    double least = std::numeric_limits<double>::infinity();
    for (int i = 0; i < kLegs; ++i)
      for (int j = i + 1; j < kLegs; ++j) least = std::min(least, bar(i, j));
    EXPECT_EQ(c.bar_bar.distance, least);
    EXPECT_EQ(bar(c.bar_bar.first - 1, c.bar_bar.second - 1), least);
    EXPECT_LT(c.bar_rail.distance, robot.parameters().base_radius);
    EXPECT_NE(c.bar_rail.first, c.bar_rail.second) << "a bar's own rail is not a collision";
    // The turns map 1 -> 3 -> 5 and 2 -> 4 -> 6, the mirror in the x-z plane 1 <-> 2: all six
    // joints turn alike.
    const JointAngles a = joint_angles(robot, ik, Matrix3::Identity());
    for (int i = 1; i < kLegs; ++i) {
      EXPECT_NEAR(a.slider[i], a.slider[0], 1e-12) << "leg " << i + 1;
      EXPECT_NEAR(a.platform[i], a.platform[0], 1e-12) << "leg " << i + 1;
    }
  }
}

}  // namespace
}  // namespace hexaglide
