// The certifier against the sampled scan: a proof can never reach past a
// singular pose that sampling found. Over a region around the scan's first singular pose, the
// certified angle is below that pose's rotation angle, the witness angle at most that plus the
// tolerance asked for, and the witness is of the other sign by an independent determinant
// (certify_reference.hpp).
#include <gtest/gtest.h>

#include "certify_reference.hpp"
#include "hexaglide/certify/find_limit.hpp"
#include "hexaglide/workspace/singularity_scan.hpp"
#include "singular_segment_check.hpp"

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
  EXPECT_LT(*limit.certified_angle, scan_angle);
  // The scan's pose is singular, so a proven singular segment lies at most the tolerance
  // above it: the bisection stops once [certified, singular angle] is that narrow.
  ASSERT_TRUE(limit.singular_segment.has_value());
  EXPECT_LE(limit.singular_segment->angle, scan_angle + options.tolerance);
  expect_singular_segment(robot, *limit.singular_segment, scan_angle + options.tolerance);
  // The witness' sign, by the long-double determinant (not the certifier's intervals): the
  // opposite of the reference pose's.
  const Vector3& g = limit.witness->gibbs;
  const long double reference = long_det_phi_q(robot, 0.0L, 0.0L, LongVector3::Zero());
  const long double at_witness =
      long_det_phi_q(robot, limit.witness->pose[0], limit.witness->pose[1], LongVector3(g.x(), g.y(), g.z()));
  ASSERT_NE(reference, 0.0L);
  EXPECT_LT(reference * at_witness, 0.0L)
      << "reference det " << static_cast<double>(reference) << ", witness det " << static_cast<double>(at_witness);
  EXPECT_NEAR(rotation_angle_of_gibbs(g), limit.witness->angle, 1e-12);
  RecordProperty("scan_first_singular_angle", std::to_string(scan_angle));
  RecordProperty("certified_angle", std::to_string(*limit.certified_angle));
}

TEST(CertifyAgainstScan, JustAboveTheScansFirstSingularPoseNothingIsCertified) {
  // The find-limit tests only certify below a witness, which a certifier that certifies
  // everything would pass too. Here the limit is just above the angle of a pose that the scan
  // found singular (and that the pose check refuses as such), in a small region around it, with
  // the random samples off so that the branch and bound itself must see it: CERTIFIED would be
  // a false proof.
  const Robot robot;
  SingularityScanOptions scan_options;
  scan_options.step = 60;
  scan_options.axes = 60;
  scan_options.refine = 2;
  const SingularityScan scan = scan_singularities(robot, scan_options);
  ASSERT_TRUE(scan.first_singular_angle.has_value());
  const Pose& q = scan.first_singular_pose;
  ASSERT_TRUE(is_singular_pose(robot, q));
  const double angle = rotation_angle(q);

  CertifyOptions o;
  o.max_angle = angle + 0.005;
  o.region = CertifyRegion{{q[0] - 5.0, q[0] + 5.0}, {q[1] - 5.0, q[1] + 5.0}};
  o.samples = 0;
  o.time_limit = 60.0;
  o.record_tiles = false;
  const CertifyResult r = certify_no_direct_singularity(robot, o);
  EXPECT_NE(r.answer, CertifyAnswer::certified)
      << "certified up to " << o.max_angle << " rad around a singular pose at " << angle << " rad";
  EXPECT_EQ(r.stats.samples, 0);
  if (r.answer == CertifyAnswer::singular) {
    ASSERT_TRUE(r.witness);
    ASSERT_TRUE(r.singular_segment);
    expect_singular_segment(robot, *r.singular_segment, o.max_angle);
    EXPECT_LE(r.witness->angle, o.max_angle);
    const Vector3& g = r.witness->gibbs;
    const long double reference = long_det_phi_q(robot, 0.0L, 0.0L, LongVector3::Zero());
    EXPECT_LT(
        reference * long_det_phi_q(robot, r.witness->pose[0], r.witness->pose[1], LongVector3(g.x(), g.y(), g.z())),
        0.0L);
  }
}

}  // namespace
}  // namespace hexaglide
