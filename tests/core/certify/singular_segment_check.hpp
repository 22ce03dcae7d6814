#pragma once
// An independent check of a proven singular segment (CertifySegment), for the certifier's
// tests: its ends' det(Phi_q) signs by the long-double determinant of certify_reference.hpp, as
// Gibbs points and as the roll-pitch-yaw poses written; its ends and eleven poses along it
// (the middle among them) in the workspace by the one pose check; its angle bound.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "certify_reference.hpp"
#include "hexaglide/certify/certify.hpp"
#include "hexaglide/workspace/pose_check.hpp"

namespace hexaglide {

inline long double long_det_at_gibbs(const Robot& robot, const Pose& q, const Vector3& g) {
  return long_det_phi_q(robot, q[0], q[1], LongVector3(g.x(), g.y(), g.z()));
}

inline long double long_det_of_pose(const Robot& robot, const Pose& q) {
  return long_det_at_gibbs(robot, q, gibbs_from_rotation(platform_rotation(q)));
}

inline void expect_singular_segment(const Robot& robot, const CertifySegment& s, double max_angle,
                                    const PoseCheckOptions& options = {}) {
  // Opposite signs at the ends, each inside the certifier's enclosure.
  const long double d_from = long_det_at_gibbs(robot, s.from, s.gibbs_from);
  const long double d_to = long_det_at_gibbs(robot, s.to, s.gibbs_to);
  EXPECT_LT(d_from * d_to, 0.0L) << "det " << static_cast<double>(d_from) << " and " << static_cast<double>(d_to);
  EXPECT_TRUE(s.det_from.upper < 0.0 || s.det_from.lower > 0.0);
  EXPECT_TRUE(s.det_to.upper < 0.0 || s.det_to.lower > 0.0);
  EXPECT_LE(static_cast<long double>(s.det_from.lower), d_from);
  EXPECT_GE(static_cast<long double>(s.det_from.upper), d_from);
  EXPECT_LE(static_cast<long double>(s.det_to.lower), d_to);
  EXPECT_GE(static_cast<long double>(s.det_to.upper), d_to);
  // The poses as written (roll-pitch-yaw) have the same signs.
  EXPECT_GT(long_det_of_pose(robot, s.from) * d_from, 0.0L);
  EXPECT_GT(long_det_of_pose(robot, s.to) * d_to, 0.0L);
  // One height; the ends, the middle and the poses between in the workspace.
  EXPECT_EQ(s.from[2], s.to[2]);
  for (int k = 0; k <= 10; ++k) {
    const double t = k / 10.0;
    const Vector3 g = s.gibbs_from + t * (s.gibbs_to - s.gibbs_from);
    const Pose q =
        pose_from_gibbs(s.from[0] + t * (s.to[0] - s.from[0]), s.from[1] + t * (s.to[1] - s.from[1]), s.from[2], g);
    EXPECT_TRUE(check_pose(robot, q, options).inside()) << "at t = " << t;
  }
  // The angle bound: the larger end's, within the limit.
  const double larger = std::max(rotation_angle_of_gibbs(s.gibbs_from), rotation_angle_of_gibbs(s.gibbs_to));
  EXPECT_GE(s.angle, larger);
  EXPECT_NEAR(s.angle, larger, 1e-14);
  EXPECT_LE(s.angle, max_angle);
  EXPECT_NEAR(Eigen::AngleAxisd(platform_rotation(s.from)).angle(), rotation_angle_of_gibbs(s.gibbs_from), 1e-12);
}

}  // namespace hexaglide
