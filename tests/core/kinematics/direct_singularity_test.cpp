// at_direct_singularity (jacobian.hpp) gives exactly the answer of the reciprocal-condition
// estimate it stands in for, far from direct singularities (where its bound decides) and at
// and around them (where the bound gives way to the estimate); and the bound forward
// kinematics takes from its own Newton LU (lu_bounds.hpp, derivative_proves_regular) never
// calls a pose regular that the estimate calls singular. At 10,000 seeded random poses and
// along segments that cross a direct singularity (det(Phi_q) changes sign), sampled ever
// closer to the crossing.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "hexaglide/kinematics/jacobian.hpp"
#include "lu_bounds.hpp"
#include "random_poses.hpp"

namespace hexaglide {
namespace {

bool estimate_says_singular(const Robot& robot, const IkResult& ik) {
  return !(phi_q_reciprocal_condition(robot, ik) >= kDirectSingularityReciprocalCondition);
}

double det_phi_q(const Robot& robot, const Pose& q) { return analyse_jacobian(robot, q)->det_phi_q; }

/// derivative_proves_regular from the LU forward kinematics makes at the pose of `ik`.
bool newton_lu_proves_regular(const Robot& robot, const IkResult& ik, const Pose& q) {
  Matrix6 d = slider_height_derivative(*inverse_jacobian(robot, ik), q);
  d.rightCols<3>() /= robot.joint_radius();
  return detail::derivative_proves_regular(robot, ik, Eigen::PartialPivLU<Matrix6>(d));
}

TEST(DirectSingularity, AgreesWithTheEstimateAtRandomPoses) {
  const Robot robot;
  std::mt19937_64 rng(20260612);
  int proved = 0;
  for (int k = 0; k < 10000; ++k) {
    const Pose q = random_reachable_pose(robot, rng, 0.8);
    const IkResult ik = inverse_kinematics(robot, q);
    const bool singular = estimate_says_singular(robot, ik);
    ASSERT_EQ(at_direct_singularity(robot, ik), singular) << k;
    proved += newton_lu_proves_regular(robot, ik, q);
    ASSERT_FALSE(singular && newton_lu_proves_regular(robot, ik, q)) << k;
  }
  EXPECT_GT(proved, 9000) << "the Newton LU settles most poses by itself";
}

TEST(DirectSingularity, AgreesWithTheEstimateAcrossASingularity) {
  const Robot robot;
  std::mt19937_64 rng(7);
  int crossings = 0, singular = 0, regular_near = 0;
  for (int attempt = 0; attempt < 20000 && crossings < 20; ++attempt) {
    const Pose a = random_reachable_pose(robot, rng, 1.0), b = random_reachable_pose(robot, rng, 1.0);
    const auto analysable = [&](const Pose& q) { return analyse_jacobian(robot, q).has_value(); };
    if (!(det_phi_q(robot, a) * det_phi_q(robot, b) < 0.0)) continue;
    // Bisect to the sign change, staying where every bar reaches its rail.
    double lo = 0.0, hi = 1.0;
    const auto at = [&](double s) { return Pose(a + s * (b - a)); };
    bool ok = true;
    for (int i = 0; i < 80 && ok; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (!analysable(at(mid)))
        ok = false;
      else if (det_phi_q(robot, at(mid)) * det_phi_q(robot, a) > 0.0)
        lo = mid;
      else
        hi = mid;
    }
    if (!ok) continue;
    ++crossings;
    for (int e = 0; e <= 16; ++e) {
      for (const double side : {-1.0, 1.0}) {
        const IkResult ik = inverse_kinematics(robot, at(lo + side * std::pow(10.0, -e)));
        if (!ik.intersects() || !analyse_jacobian(robot, ik)) continue;
        const bool expected = estimate_says_singular(robot, ik);
        ASSERT_EQ(at_direct_singularity(robot, ik), expected) << "crossing " << crossings << ", 1e-" << e;
        const Pose q = at(lo + side * std::pow(10.0, -e));
        if ((ik.radicand.array() > 0.0).all()) {
          ASSERT_FALSE(expected && newton_lu_proves_regular(robot, ik, q)) << "crossing " << crossings << ", 1e-" << e;
        }
        singular += expected;
        const double r = phi_q_reciprocal_condition(robot, ik);
        regular_near += !expected && r < 1e-6;  // where the bound cannot decide alone
      }
    }
  }
  EXPECT_GE(crossings, 5);
  EXPECT_GT(singular, 0) << "the singular side is reached";
  EXPECT_GT(regular_near, 0) << "regular poses close enough for the estimate to decide";
}

}  // namespace
}  // namespace hexaglide
