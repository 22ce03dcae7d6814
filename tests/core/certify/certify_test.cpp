// The certifier: enclosures that contain the true determinant, pruning that keeps
// every workspace pose, certificates that dense sampling cannot break, witnesses that are of
// the other sign, a planted singular robot, bad options, budgets.
#include "hexaglide/certify/certify.hpp"

#include <cfenv>
#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "certify_reference.hpp"
#include "hexaglide/certify/box_model.hpp"
#include "hexaglide/certify/examine.hpp"
#include "hexaglide/certify/find_limit.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/workspace/pose_check.hpp"
#include "singular_segment_check.hpp"

namespace hexaglide {
namespace {

/// The thesis robot with the short bars' roots 211.5168... mm from the corners: there the
/// reference pose is a direct singularity (three singular values of Phi_q vanish at once).
RobotParameters planted_singular_parameters() {
  RobotParameters p;
  p.platform.short_bar_position = 211.51681903121948;
  return p;
}

Vector3 random_gibbs(std::mt19937_64& rng, double max_angle) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Vector3 u(normal(rng), normal(rng), normal(rng));
  u.normalize();
  return std::tan(0.5 * max_angle * std::cbrt(unit(rng))) * u;
}

/// A box of half sizes h (mm) and hg around (x, y, g).
PoseBox box_around(double x, double y, const Vector3& g, double h, double hg) {
  return {{x - h, x + h}, {y - h, y + h}, {{{g[0] - hg, g[0] + hg}, {g[1] - hg, g[1] + hg}, {g[2] - hg, g[2] + hg}}}};
}

/// A point of the box: fractions t (each in [0, 1]) of its five ranges.
std::array<double, 5> point_in(const PoseBox& b, const std::array<double, 5>& t) {
  const Range* r[5] = {&b.x, &b.y, &b.g[0], &b.g[1], &b.g[2]};
  std::array<double, 5> p{};
  for (int k = 0; k < 5; ++k) p[k] = r[k]->lower + t[k] * r[k]->width();
  return p;
}

/// The box's corners and `extra` random points.
std::vector<std::array<double, 5>> points_of(const PoseBox& b, std::mt19937_64& rng, int extra) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::array<double, 5>> pts;
  for (int c = 0; c < 32; ++c) {
    std::array<double, 5> t{};
    for (int k = 0; k < 5; ++k) t[k] = (c >> k) & 1;
    pts.push_back(point_in(b, t));
  }
  for (int s = 0; s < extra; ++s) pts.push_back(point_in(b, {unit(rng), unit(rng), unit(rng), unit(rng), unit(rng)}));
  return pts;
}

long double long_det_at(const Robot& robot, const std::array<double, 5>& p) {
  return long_det_phi_q(robot, p[0], p[1], LongVector3(p[2], p[3], p[4]));
}

/// The first height (grid of 10 mm from the floor to the rails' top) at which the pose with C at
/// (x, y) and orientation g passes check_pose, if any.
std::optional<Pose> workspace_pose(const Robot& robot, double x, double y, const Vector3& g,
                                   const PoseCheckOptions& options = {}) {
  for (double z = 2.5; z < robot.rail_top(); z += 10.0) {
    const Pose q = pose_from_gibbs(x, y, z, g);
    if (check_pose(robot, q, options).inside()) return q;
  }
  return std::nullopt;
}

/// The thesis robot certified over the whole base at `max_angle`.
CertifyResult thesis_robot_at(double max_angle) {
  CertifyOptions o;
  o.max_angle = max_angle;
  return certify_no_direct_singularity(Robot(), o);
}

CertifyOptions small_options(double max_angle, const CertifyRegion& region) {
  CertifyOptions o;
  o.max_angle = max_angle;
  o.region = region;
  o.time_limit = 60.0;
  o.samples = 2000;
  return o;
}

TEST(CertifyGibbs, CayleyRotationIsTheAxisAngleRotation) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 1000; ++k) {
    const Vector3 g = random_gibbs(rng, 3.0);
    const double angle = 2.0 * std::atan(g.norm());
    const Matrix3 R = rotation_from_gibbs(g);
    const Matrix3 expected = Eigen::AngleAxisd(angle, g.normalized()).toRotationMatrix();
    ASSERT_LT((R - expected).norm(), 1e-12);
    ASSERT_LT((R.transpose() * R - Matrix3::Identity()).norm(), 1e-13);
    ASSERT_NEAR(rotation_angle_of_gibbs(g), angle, 1e-13);
    ASSERT_LT((gibbs_from_rotation(R) - g).norm(), 1e-12 * (1.0 + g.squaredNorm()));
  }
}

TEST(CertifyEnclosure, ReferenceAgreesWithTheProjectsDeterminant) {
  // The long-double evaluation of the tests is the det of analyse_jacobian.
  const Robot robot;
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> xy(-400, 400);
  int checked = 0;
  while (checked < 300) {
    const double x = xy(rng), y = xy(rng);
    const Vector3 g = random_gibbs(rng, 0.6);
    const std::optional<JacobianAnalysis> a = analyse_jacobian(robot, pose_from_gibbs(x, y, 500, g));
    if (!a) continue;
    ++checked;
    const double expected = static_cast<double>(long_det_phi_q(robot, x, y, LongVector3(g.x(), g.y(), g.z())));
    ASSERT_NEAR(a->det_phi_q, expected, 1e-9 * std::abs(a->det_phi_q) + 1e-3);
  }
}

TEST(CertifyEnclosure, ContainsTheDeterminantEverywhereInTheBox) {
  const Robot robot;
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> xy(-600, 600), unit(0, 1);
  int boxes = 0;
  while (boxes < 150) {
    const Vector3 g = random_gibbs(rng, 0.8);
    const double x = xy(rng), y = xy(rng);
    const double h = std::pow(10.0, -9.0 + 10.7 * unit(rng));  // 1e-9 to 50 mm
    const PoseBox box = box_around(x, y, g, h, h / 500.0);
    const Range e = det_phi_q_enclosure(robot, box);
    ++boxes;
    for (const auto& p : points_of(box, rng, 40)) {
      const long double d = long_det_at(robot, p);
      ASSERT_LE(static_cast<long double>(e.lower), d) << "box " << boxes;
      ASSERT_GE(static_cast<long double>(e.upper), d) << "box " << boxes;
    }
  }
}

TEST(CertifyEnclosure, ContainsTheDeterminantAcrossASignChange) {
  // Boxes around a witness, which lies next to the singular surface: some hold both signs.
  const Robot robot;
  const CertifyResult r = thesis_robot_at(0.5);
  ASSERT_EQ(r.answer, CertifyAnswer::singular);
  const Vector3 g = r.witness->gibbs;
  std::mt19937_64 rng(14);
  int straddling = 0;
  for (double h : {1e-4, 1e-3, 1e-2, 0.1, 1.0, 5.0}) {
    const PoseBox box = box_around(r.witness->pose[0], r.witness->pose[1], g, h, h / 500.0);
    const Range e = det_phi_q_enclosure(robot, box);
    bool positive = false, negative = false;
    for (const auto& p : points_of(box, rng, 200)) {
      const long double d = long_det_at(robot, p);
      ASSERT_LE(static_cast<long double>(e.lower), d) << "half size " << h;
      ASSERT_GE(static_cast<long double>(e.upper), d) << "half size " << h;
      positive = positive || d > 0;
      negative = negative || d < 0;
    }
    if (positive && negative) {
      ++straddling;
      EXPECT_TRUE(e.contains(0.0));
    }
  }
  EXPECT_GE(straddling, 3);
}

TEST(CertifyEnclosure, ThinAtAPoint) {
  const Robot robot;
  const Vector3 g(0.02, -0.05, 0.01);
  const Range e = det_phi_q_enclosure(robot, box_around(150, -80, g, 0.0, 0.0));
  const long double d = long_det_phi_q(robot, 150, -80, LongVector3(g.x(), g.y(), g.z()));
  EXPECT_LE(static_cast<long double>(e.lower), d);
  EXPECT_GE(static_cast<long double>(e.upper), d);
  EXPECT_GT(e.width(), 0.0);  // rounded outward: not a point
  EXPECT_LT(e.width(), 1e-9 * std::abs(static_cast<double>(d)));
}

TEST(CertifyWorkspacePruning, PrunesOnlyBoxesWithoutAWorkspacePose) {
  const Robot robot;
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> xy(-900, 900), unit(0, 1);
  for (double min_bar : {0.0, 0.35}) {
    PoseCheckOptions options;
    options.min_bar_angle = min_bar;
    const double max_angle = 0.4;
    int pruned = 0, kept_with_pose = 0;
    for (int k = 0; k < 1500; ++k) {
      const double h = 2.0 + 120.0 * unit(rng);
      const PoseBox box = box_around(xy(rng), xy(rng), random_gibbs(rng, 0.5), h, h / 400.0);
      if (box_may_hold_workspace_pose(robot, box, max_angle, min_bar)) continue;
      if (++pruned > 250) continue;  // enough: each check below scans the heights
      for (int s = 0; s < 6; ++s) {
        const auto p = point_in(box, {unit(rng), unit(rng), unit(rng), unit(rng), unit(rng)});
        const Vector3 g(p[2], p[3], p[4]);
        if (rotation_angle_of_gibbs(g) > max_angle) continue;
        ASSERT_FALSE(workspace_pose(robot, p[0], p[1], g, options)) << "a pruned box holds a workspace pose";
      }
    }
    // And a thin box around a workspace pose is never pruned.
    for (int k = 0; k < 400; ++k) {
      const Vector3 g = random_gibbs(rng, max_angle);
      const double x = xy(rng) / 2, y = xy(rng) / 2;
      if (!workspace_pose(robot, x, y, g, options)) continue;
      ++kept_with_pose;
      ASSERT_TRUE(box_may_hold_workspace_pose(robot, box_around(x, y, g, 1e-9, 1e-12), max_angle, min_bar));
    }
    EXPECT_GT(pruned, 300) << "the test must see pruned boxes";
    EXPECT_GT(kept_with_pose, 50);
  }
}

TEST(Certify, DenseSamplingFindsNoSingularPoseInACertifiedRegion) {
  const Robot robot;
  const CertifyRegion region{{100, 200}, {-50, 50}};
  const double angle = 0.3;
  const CertifyResult r = certify_no_direct_singularity(robot, small_options(angle, region));
  ASSERT_EQ(r.answer, CertifyAnswer::certified) << r.note;
  EXPECT_EQ(r.reference_sign, -1);
  EXPECT_FALSE(r.witness);
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> ux(100, 200), uy(-50, 50), uz(0, 1800);
  int inside = 0;
  for (int k = 0; k < 40000; ++k) {
    const Pose q = pose_from_gibbs(ux(rng), uy(rng), uz(rng), random_gibbs(rng, angle));
    const PoseCheck c = check_pose(robot, q);
    if (!c.inside()) continue;
    ++inside;
    const std::optional<JacobianAnalysis> a = analyse_jacobian(robot, c.ik);
    ASSERT_TRUE(a);
    ASSERT_LT(a->det_phi_q, 0.0) << "a pose of the other sign in a certified region";
  }
  EXPECT_GT(inside, 3000);
}

TEST(Certify, CertifiedRegionStaysCertifiedWhenShrunk) {
  const Robot robot;
  const CertifyRegion region{{-150, 150}, {-100, 100}};
  ASSERT_EQ(certify_no_direct_singularity(robot, small_options(0.25, region)).answer, CertifyAnswer::certified);
  for (const CertifyRegion& part :
       {CertifyRegion{{-150, 0}, {-100, 0}}, CertifyRegion{{0, 150}, {0, 100}}, CertifyRegion{{-20, 30}, {-70, 90}}})
    for (double angle : {0.25, 0.2, 0.05})
      EXPECT_EQ(certify_no_direct_singularity(robot, small_options(angle, part)).answer, CertifyAnswer::certified)
          << "angle " << angle;
}

/// Checks that w is a witness of the other sign than the thesis robot's reference (negative).
void expect_witness(const Robot& robot, const CertifyWitness& w, double max_angle,
                    const PoseCheckOptions& options = {}) {
  EXPECT_FALSE(w.is_reference);
  EXPECT_TRUE(check_pose(robot, w.pose, options).inside());
  const Eigen::AngleAxisd aa(platform_rotation(w.pose));
  EXPECT_LE(aa.angle(), max_angle);
  EXPECT_NEAR(aa.angle(), w.angle, 1e-9);
  EXPECT_GT(w.det_phi_q.lower, 0.0);  // rigorously of the other sign
  const std::optional<JacobianAnalysis> a = analyse_jacobian(robot, w.pose);
  ASSERT_TRUE(a);
  EXPECT_GT(a->det_phi_q, 0.0);
  // The long-double det of the pose as written lies in the witness' enclosure.
  const Vector3 g = gibbs_from_rotation(platform_rotation(w.pose));
  const long double d = long_det_phi_q(robot, w.pose[0], w.pose[1], LongVector3(g.x(), g.y(), g.z()));
  EXPECT_LE(static_cast<long double>(w.det_phi_q.lower), d);
  EXPECT_GE(static_cast<long double>(w.det_phi_q.upper), d);
}

TEST(Certify, FindsAWitnessOfTheOtherSign) {
  const Robot robot;
  const CertifyResult r = thesis_robot_at(0.5);
  ASSERT_EQ(r.answer, CertifyAnswer::singular);
  ASSERT_TRUE(r.witness);
  expect_witness(robot, *r.witness, 0.5);
  // Polished: close to the singularity (the thesis' pi/6 claim fails by a wide margin).
  EXPECT_LT(r.witness->angle, 0.36);
  EXPECT_LT(std::abs(r.witness->scaled_det_phi_q), 0.05);
  // The proof: a segment of the workspace across the sign change, at no larger an angle.
  ASSERT_TRUE(r.singular_segment);
  expect_singular_segment(robot, *r.singular_segment, 0.5);
  EXPECT_LE(r.singular_segment->angle, r.witness->angle);
}

TEST(Certify, SingularSegmentLiesBelowTheScansFirstSingularAngle) {
  // The descent along det = 0 follows the workspace's edge where a bar turns horizontal, to
  // below the angle of the first singular pose the sampled scan finds (0.3332 rad).
  const Robot robot;
  const CertifyResult r = thesis_robot_at(0.5);
  ASSERT_TRUE(r.singular_segment);
  EXPECT_LT(r.singular_segment->angle, 0.3332);
  EXPECT_GT(r.singular_segment->angle, 0.332);  // certify --find-limit proves everything below free
  // A bar of the segment is almost horizontal: the edge it was found along.
  const IkResult ik = inverse_kinematics(robot, r.singular_segment->from);
  double flattest = 1e9;
  for (int i = 0; i < kLegs; ++i) flattest = std::min(flattest, ik.z[i] - ik.p_WB[i].z());
  EXPECT_LT(flattest, 1.0);
}

TEST(Certify, BranchAndBoundFindsAWitnessWithoutSampling) {
  const Robot robot;
  CertifyOptions o = small_options(0.4, CertifyRegion{{-491, -451}, {23, 63}});
  o.samples = 0;
  const CertifyResult r = certify_no_direct_singularity(robot, o);
  ASSERT_EQ(r.answer, CertifyAnswer::singular);
  expect_witness(robot, *r.witness, 0.4);
  EXPECT_GT(r.stats.boxes, 0);
  EXPECT_TRUE(o.region->x.contains(r.witness->pose[0]) && o.region->y.contains(r.witness->pose[1]));
}

TEST(Certify, MinBarAngleRestrictsTheWorkspace) {
  // The first singularities of this region have a bar almost horizontal: keeping every bar
  // 0.2 rad from horizontal removes them; at 0.1 the witness keeps its bars that steep.
  const Robot robot;
  CertifyOptions o = small_options(0.4, CertifyRegion{{-491, -451}, {23, 63}});
  o.samples = 0;
  o.min_bar_angle = 0.1;
  const CertifyResult r = certify_no_direct_singularity(robot, o);
  ASSERT_EQ(r.answer, CertifyAnswer::singular);
  PoseCheckOptions po;
  po.min_bar_angle = 0.1;
  expect_witness(robot, *r.witness, 0.4, po);
  o.min_bar_angle = 0.2;
  EXPECT_EQ(certify_no_direct_singularity(robot, o).answer, CertifyAnswer::certified);
}

TEST(Certify, PlantedSingularReferencePoseIsAnsweredSingular) {
  const Robot robot(planted_singular_parameters());
  // The planted geometry: at the reference pose, in the workspace, Phi_q is singular.
  const PoseCheck c = check_pose(robot, reference_pose());
  ASSERT_TRUE(c.inside());
  const std::optional<JacobianAnalysis> a = analyse_jacobian(robot, c.ik);
  ASSERT_TRUE(a);
  EXPECT_LT(std::abs(a->scaled_det_phi_q), 1e-12);
  EXPECT_GT(a->phi_q_condition_number, 1e12);
  // det changes sign right next to it (a cubic zero): poses of both signs within 0.5 mm.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> d(-0.5, 0.5);
  bool positive = false, negative = false;
  for (int k = 0; k < 200; ++k) {
    const long double v = long_det_phi_q(robot, d(rng), d(rng), LongVector3(d(rng), d(rng), d(rng)) * 1e-3L);
    positive = positive || v > 0;
    negative = negative || v < 0;
  }
  EXPECT_TRUE(positive && negative);

  CertifyOptions o;
  o.max_angle = 0.05;
  o.time_limit = 30;
  const CertifyResult r = certify_no_direct_singularity(robot, o);
  ASSERT_EQ(r.answer, CertifyAnswer::singular) << r.note;
  ASSERT_TRUE(r.witness);
  EXPECT_TRUE(r.witness->is_reference);
  EXPECT_EQ(r.reference_sign, 0);
  EXPECT_TRUE(r.witness->det_phi_q.contains(0.0));
  EXPECT_TRUE(check_pose(robot, r.witness->pose).inside());
  EXPECT_EQ(r.witness->pose, reference_pose());
  // The proof: a segment beside it whose ends have opposite signs.
  ASSERT_TRUE(r.singular_segment);
  expect_singular_segment(robot, *r.singular_segment, 0.05);
  EXPECT_LT(std::abs(r.singular_segment->from[0]) + std::abs(r.singular_segment->from[1]), 2.0);

  // Without the reference pose in the region there is no sign to certify against.
  o.region = CertifyRegion{{100, 120}, {100, 120}};
  EXPECT_EQ(certify_no_direct_singularity(robot, o).answer, CertifyAnswer::unknown);
}

TEST(Certify, BadOptionsAreRefusedWithTheReason) {
  const Robot robot;
  const auto error_of = [](const CertifyOptions& o) { return find_certify_option_error(o).value_or(""); };
  for (double angle : {0.0, -0.1, std::numbers::pi, 4.0, std::nan("")}) {
    CertifyOptions o;
    o.max_angle = angle;
    EXPECT_NE(error_of(o).find("rotation-angle limit"), std::string::npos) << angle;
    EXPECT_THROW(certify_no_direct_singularity(robot, o), std::invalid_argument);
  }
  CertifyOptions o;
  o.region = CertifyRegion{{10, -10}, {0, 5}};
  EXPECT_NE(error_of(o).find("x range is inverted"), std::string::npos);
  o.region = CertifyRegion{{0, 5}, {3, 3}};
  EXPECT_NE(error_of(o).find("y range is empty"), std::string::npos);
  o.region = CertifyRegion{{0, std::nan("")}, {0, 1}};
  EXPECT_NE(error_of(o).find("finite"), std::string::npos);
  o = CertifyOptions{};
  o.max_boxes = 0;
  EXPECT_NE(error_of(o).find("box budget"), std::string::npos);
  o = CertifyOptions{};
  o.time_limit = 0;
  EXPECT_NE(error_of(o).find("time limit"), std::string::npos);
  o = CertifyOptions{};
  o.min_bar_angle = std::numbers::pi / 2;
  EXPECT_NE(error_of(o).find("minimum bar angle"), std::string::npos);
  EXPECT_EQ(error_of(CertifyOptions{}), "");
}

TEST(Certify, OutOfBudgetIsUnknownWithTheBoxesLeft) {
  const Robot robot;
  CertifyOptions o;
  o.max_angle = 0.2;
  o.samples = 0;
  o.max_boxes = 5;
  const CertifyResult r = certify_no_direct_singularity(robot, o);
  EXPECT_EQ(r.answer, CertifyAnswer::unknown);
  EXPECT_TRUE(r.out_of_budget);
  EXPECT_EQ(r.stats.boxes, 5);
  EXPECT_GT(r.stats.unexamined, 0);
  EXPECT_TRUE(std::any_of(r.tiles.begin(), r.tiles.end(),
                          [](const CertifyTile& t) { return t.verdict == TileVerdict::unexamined; }));
}

TEST(Certify, SameAnswerAndBoxesEveryRunAndTheRoundingModeRestored) {
  const Robot robot;
  const CertifyOptions o = small_options(0.3, CertifyRegion{{-300, -200}, {0, 100}});
  const CertifyResult a = certify_no_direct_singularity(robot, o);
  const CertifyResult b = certify_no_direct_singularity(robot, o);
  EXPECT_EQ(a.answer, CertifyAnswer::certified);
  EXPECT_EQ(a.stats.boxes, b.stats.boxes);
  EXPECT_EQ(a.tiles.size(), b.tiles.size());
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
  // The tiles cover the region: their projections' union has its area (no box lost).
  double certified_or_outside = 0;
  for (const CertifyTile& t : a.tiles) certified_or_outside += t.x.width() * t.y.width();
  EXPECT_GE(certified_or_outside, 100.0 * 100.0 * (1 - 1e-12));
}

/// certify_no_direct_singularity with the caller's rounding mode set to `mode`; the mode is
/// read back before it is restored to nearest.
CertifyResult certify_rounding(const Robot& robot, const CertifyOptions& o, int mode, int& mode_after) {
  std::fesetround(mode);
  CertifyResult r = certify_no_direct_singularity(robot, o);
  mode_after = std::fegetround();
  std::fesetround(FE_TONEAREST);
  return r;
}

TEST(Certify, TheCallersRoundingModeChangesNoVerdict) {
  // The interval arithmetic needs the FPU to round upward, and the certifier sets that itself
  // around every computation: whatever mode the caller left, each box gets the same verdict
  // (so the same counts) and the caller gets the mode back. One thread: the counts of a
  // singular answer depend on which worker finds the witness first.
  const Robot robot;
  CertifyOptions certified = small_options(0.3, CertifyRegion{{-300, -200}, {0, 100}});
  CertifyOptions singular = small_options(0.4, CertifyRegion{{-491, -451}, {23, 63}});
  for (CertifyOptions* o : {&certified, &singular}) {
    o->samples = 0;
    o->threads = 1;
    o->record_tiles = false;
  }
  for (const CertifyOptions* p : {&certified, &singular}) {
    const CertifyOptions& o = *p;
    int after = 0;
    const CertifyResult nearest = certify_rounding(robot, o, FE_TONEAREST, after);
    EXPECT_EQ(after, FE_TONEAREST);
    EXPECT_EQ(nearest.answer, p == &certified ? CertifyAnswer::certified : CertifyAnswer::singular);
    for (int mode : {FE_DOWNWARD, FE_UPWARD, FE_TOWARDZERO}) {
      const CertifyResult r = certify_rounding(robot, o, mode, after);
      EXPECT_EQ(after, mode) << "the caller's rounding mode was not restored";
      EXPECT_EQ(r.answer, nearest.answer) << "mode " << mode;
      EXPECT_EQ(r.reference_sign, nearest.reference_sign) << "mode " << mode;
      EXPECT_EQ(r.stats.boxes, nearest.stats.boxes) << "mode " << mode;
      EXPECT_EQ(r.stats.outside, nearest.stats.outside) << "mode " << mode;
      EXPECT_EQ(r.stats.certified, nearest.stats.certified) << "mode " << mode;
      EXPECT_EQ(r.stats.by_regularity, nearest.stats.by_regularity) << "mode " << mode;
      EXPECT_EQ(r.stats.by_mean_value, nearest.stats.by_mean_value) << "mode " << mode;
    }
  }
}

TEST(FindLimit, BracketsTheFirstSingularAngleOfARegion) {
  const Robot robot;
  LimitOptions o;
  o.certify.region = CertifyRegion{{-480, -460}, {30, 50}};
  o.certify.time_limit = 60;
  o.tolerance = 0.08;  // a certification closer to the limit takes seconds, not a test's time
  const LimitResult r = find_certified_limit(robot, o);
  ASSERT_TRUE(r.converged) << r.note;
  ASSERT_TRUE(r.certified_angle);
  ASSERT_TRUE(r.witness);
  ASSERT_TRUE(r.singular_segment);
  EXPECT_LT(*r.certified_angle, r.singular_segment->angle);
  EXPECT_LE(r.singular_segment->angle - *r.certified_angle, 0.08);
  expect_witness(robot, *r.witness, r.witness->angle + 1e-12);
  expect_singular_segment(robot, *r.singular_segment, r.singular_segment->angle);
  EXPECT_TRUE(o.certify.region->x.contains(r.singular_segment->from[0]) &&
              o.certify.region->y.contains(r.singular_segment->to[1]));
  EXPECT_EQ(r.last.answer, CertifyAnswer::certified);
  EXPECT_EQ(r.last.max_angle, *r.certified_angle);
  EXPECT_THROW(find_certified_limit(robot, LimitOptions{CertifyOptions{}, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace hexaglide
