// The certifier against the sampled scan: a proof can never reach past a
// singular pose that sampling found. Over a region around the scan's first singular pose, the
// certified angle is below that pose's rotation angle, and the witness angle at most that plus
// the interval's width.
#include <gtest/gtest.h>

#include "hexaglide/certify/find_limit.hpp"
#include "hexaglide/workspace/singularity_scan.hpp"

namespace hexaglide {
namespace {

TEST(CertifyAgainstScan, TheCertifiedAngleNeverPassesTheScansFirstSingularPose) {
  const Robot robot;
  // A coarse scan (a fraction of a second): any singular pose it finds bounds the proof.
  SingularityScanOptions scan_options;
  scan_options.step = 60;
  scan_options.axes = 60;
  scan_options.refine = 2;
  const SingularityScan scan = scan_singularities(robot, scan_options);
  ASSERT_TRUE(scan.first_singular_angle.has_value());
  const Pose& q = scan.first_singular_pose;
  const double scan_angle = *scan.first_singular_angle;
  ASSERT_TRUE(is_singular_pose(robot, q));
  EXPECT_NEAR(rotation_angle(q), scan_angle, 1e-12);

  LimitOptions options;
  options.tolerance = 0.02;
  options.certify.region = CertifyRegion{{q[0] - 10.0, q[0] + 10.0}, {q[1] - 10.0, q[1] + 10.0}};
  options.certify.record_tiles = false;
  const LimitResult limit = find_certified_limit(robot, options);
  ASSERT_TRUE(limit.converged) << limit.note;
  ASSERT_TRUE(limit.certified_angle.has_value());
  ASSERT_TRUE(limit.witness.has_value());
  const double width = limit.witness->angle - *limit.certified_angle;
  EXPECT_LT(*limit.certified_angle, scan_angle);
  EXPECT_LE(limit.witness->angle, scan_angle + width);
  RecordProperty("scan_first_singular_angle", std::to_string(scan_angle));
  RecordProperty("certified_angle", std::to_string(*limit.certified_angle));
}

}  // namespace
}  // namespace hexaglide
