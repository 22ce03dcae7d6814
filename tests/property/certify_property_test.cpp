// certify_no_direct_singularity against a singularity the test proves itself: a region of the
// (x, y) plane around a known singular segment of the thesis' robot (or one of its five twins
// under the robot's symmetries), with a rotation-angle limit a little above the segment's, is
// never certified. The known segment is checked here with the test's own formulas (inverse
// kinematics, the workspace conditions and det(Phi_q) in long double): its ends are in the
// workspace, within the angle, and det(Phi_q) has opposite signs at them, so a direct
// singularity lies between them. When the certifier answers SINGULAR, its own segment is
// checked the same way. The robot as built too (docs/model.md "The machine as built"): each
// leg's rail point, bar length, platform joint and encoder offset drawn here, its singular
// segment near the known one found by the test's own per-leg formulas (the known segment's
// bar made as flat again, then a scan and a bisection on the sign of det(Phi_q) along the
// segment's line), and a region around it just above its angle is never certified either. A
// robot with a tilted rail is refused (the certifier's boxes leave the height out). Breakage
// tried: the certifier's boxes with the thesis' bar length on every leg; it then answers
// SINGULAR with a segment whose ends have one sign by the test's formulas (caught by the
// proof's check, not by a CERTIFIED answer).
#include <rapidcheck.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "generated_values.hpp"
#include "hexaglide/certify/certify.hpp"
#include "long_rotation.hpp"
#include "property_cases.hpp"

namespace hexaglide {
namespace {

using property::kSanitized;

/// A pose in the certifier's coordinates: C and the Gibbs vector g = tan(theta/2) u.
struct GibbsPose {
  LongVector3 c, g;
};

LongVector3 gibbs_of(const LongMatrix3& R) {
  return LongVector3(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1)) / (1 + R.trace());
}

long double angle_of(const LongVector3& g) { return 2 * std::atan(g.norm()); }

/// The legs as the test's formulas use them: vertical rail i through P_i (its lower end at
/// P_i,z, h_g long), bar length l_i, platform joint B'_i. The thesis' robot's, or the values
/// drawn for a robot as built (never read back from the Robot's legs).
struct LegGeometry {
  std::array<Vector3, kLegs> rail, joint;
  std::array<long double, kLegs> l{};
  explicit LegGeometry(const Robot& thesis) {
    for (int i = 0; i < kLegs; ++i) {
      rail[i] = thesis.rail_feet_W()[i];
      joint[i] = thesis.joints_P()[i];
      l[i] = thesis.bar_length(0);
    }
  }
};

/// What the test computes at a pose, by its own formulas (docs/model.md "Inverse kinematics",
/// "Workspace for a fixed orientation", "Singularities", "The machine as built").
struct Figures {
  bool in_workspace = false;
  long double det = 0;                    ///< det(Phi_q), rows [n_i^T, (n_i x (C - B_i))^T], n_i from slider to joint
  std::array<long double, kLegs> rise{};  ///< each bar's rise from its joint to its slider (mm)
};

Figures figures_at(const Robot& robot, const LegGeometry& legs, const GibbsPose& q) {
  const LongMatrix3 R = long_rotation_from_gibbs(q.g);
  Figures out;
  out.in_workspace = true;
  Eigen::Matrix<long double, 6, 6> phi;
  for (int i = 0; i < kLegs; ++i) {
    const long double l = legs.l[i];
    const LongVector3 b = q.c + R * legs.joint[i].cast<long double>();
    const long double dx = legs.rail[i].x() - b.x(), dy = legs.rail[i].y() - b.y();
    const long double radicand = l * l - dx * dx - dy * dy;
    if (radicand < 0) return {};  // the bar does not reach its rail
    out.rise[i] = std::sqrt(radicand);
    const LongVector3 s(legs.rail[i].x(), legs.rail[i].y(), b.z() + out.rise[i]);
    out.in_workspace =
        out.in_workspace && s.z() >= legs.rail[i].z() && s.z() <= legs.rail[i].z() + robot.parameters().rail_length;
    const LongVector3 n = (b - s) / l;
    phi.block<1, 3>(i, 0) = n.transpose();
    phi.block<1, 3>(i, 3) = n.cross(q.c - b).transpose();
  }
  // The fifteen platform points inside the base prism (the hexagon's half-planes) and above
  // the floor.
  std::vector<Vector3> points(robot.corners_P().begin(), robot.corners_P().end());
  points.insert(points.end(), robot.short_bar_roots_P().begin(), robot.short_bar_roots_P().end());
  points.insert(points.end(), legs.joint.begin(), legs.joint.end());
  const auto& v = robot.base_vertices_W();
  for (const Vector3& p : points) {
    const LongVector3 w = q.c + R * p.cast<long double>();
    out.in_workspace = out.in_workspace && w.z() > 0 && w.z() <= robot.rail_top();
    for (int k = 0; k < kLegs; ++k) {
      const Vector3 &a = v[k], &b = v[(k + 1) % kLegs];
      // The hexagon is counter-clockwise: inside is on the left of each side.
      const long double left = (b.x() - a.x()) * (w.y() - a.y()) - (b.y() - a.y()) * (w.x() - a.x());
      out.in_workspace = out.in_workspace && left >= 0;
    }
  }
  out.det = phi.determinant();
  return out;
}

/// A singular segment of the thesis' robot found by `certify --max-angle 0.3335 --region
/// -480,-460,32,52` (its ends, every digit): det(Phi_q) from -1464.9 to +0.112 mm^3, the largest
/// rotation angle 0.332774 rad, one bar 0.05 mm from horizontal.
constexpr std::array<long double, 6> kFrom{-470.63252503525916L,     41.875394141532816L,   572.8469332678613L,
                                           -0.00039308686773487046L, -0.16198172248748333L, 0.044332300805858565L};
constexpr std::array<long double, 6> kTo{-470.6325316476653L,     41.87539984968398L,    572.8469332678613L,
                                         -0.0003930891200162304L, -0.16198172628509153L, 0.04433230932660009L};

/// The known segment's end under symmetry `twin`: a third of a turn about z `twin % 3` times,
/// then the mirror y -> -y when twin >= 3 (both map the rails and joints onto themselves,
/// the legs permuted), so the image is a singular segment too (checked, not assumed).
GibbsPose twin_of(const std::array<long double, 6>& end, int twin) {
  const long double a = 2 * std::numbers::pi_v<long double> / 3 * (twin % 3);
  LongMatrix3 T;
  T << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  if (twin >= 3) T = LongVector3(1, -1, 1).asDiagonal() * T;
  const LongVector3 c(end[0], end[1], end[2]), g(end[3], end[4], end[5]);
  return {T * c, gibbs_of(T * long_rotation_from_gibbs(g) * T.transpose())};
}

TEST(CertifyProperty, TheKnownSingularSegmentAndItsTwinsAreSingularByTheTestsOwnFormulas) {
  const Robot robot;
  const LegGeometry legs(robot);
  for (int twin = 0; twin < 6; ++twin) {
    const GibbsPose from = twin_of(kFrom, twin), to = twin_of(kTo, twin);
    const Figures a = figures_at(robot, legs, from), b = figures_at(robot, legs, to);
    EXPECT_TRUE(a.in_workspace && b.in_workspace) << twin;
    EXPECT_LT(a.det * b.det, 0) << twin << ": " << static_cast<double>(a.det) << ", " << static_cast<double>(b.det);
    EXPECT_LT(std::max(angle_of(from.g), angle_of(to.g)), 0.33278L) << twin;
    EXPECT_LT((from.c - to.c).norm(), 1e-4L) << twin;
  }
}

using property::unit;

TEST(CertifyProperty, ARegionAroundAKnownSingularityJustAboveTheLimitIsNeverCertified) {
  const Robot robot;
  property::check_cases(kSanitized ? 2 : 16, [&] {
    const int twin = property::pick(6);
    const GibbsPose from = twin_of(kFrom, twin), to = twin_of(kTo, twin);
    // A square of side 2w, w from 0.005 to 0.05 mm, with the segment 20 to 80 % of the way
    // across; the limit 0.8 to 1.4e-3 rad above the certified angle of docs/commands.md "certify" (0.33199 rad),
    // so above the segment's 0.33277.
    const double w = 0.005 * std::pow(10.0, unit());
    const double fx = 0.2 + 0.6 * unit(), fy = 0.2 + 0.6 * unit();
    const double max_angle = 0.3328 + 6e-4 * unit();
    // Without the random witnesses first, half the time: the branch and bound alone must not
    // certify either.
    const bool sampled = property::pick(2) == 0;
    const double x = static_cast<double>(from.c.x()), y = static_cast<double>(from.c.y());
    CertifyOptions o;
    o.max_angle = max_angle;
    o.region = CertifyRegion{{x - 2 * w * fx, x + 2 * w * (1 - fx)}, {y - 2 * w * fy, y + 2 * w * (1 - fy)}};
    o.threads = 1;
    o.time_limit = 60.0;
    o.record_tiles = false;
    if (!sampled) o.samples = 0;
    RC_LOG() << "twin " << twin << ", region x [" << o.region->x.lower << ", " << o.region->x.upper << "], y ["
             << o.region->y.lower << ", " << o.region->y.upper << "], max angle " << max_angle
             << (sampled ? "" : ", no random witnesses");
    // The precondition, by the test's own formulas: the known segment lies in this set.
    RC_PRE(o.region->x.contains(x) && o.region->y.contains(y) && o.region->x.contains(double(to.c.x())) &&
           o.region->y.contains(double(to.c.y())));
    RC_PRE(std::max(angle_of(from.g), angle_of(to.g)) < max_angle);
    const CertifyResult r = certify_no_direct_singularity(robot, o);
    RC_TAG(std::string(describe(r.answer)) + (sampled ? "" : ", no random witnesses"));
    RC_LOG() << describe(r.answer) << ": " << r.note << " (" << r.stats.boxes << " boxes, " << r.seconds << " s)";
    RC_ASSERT(r.answer != CertifyAnswer::certified);
    if (r.answer != CertifyAnswer::singular) return;
    // Its proof, checked by the test's formulas.
    RC_ASSERT(r.singular_segment.has_value());
    const CertifySegment& s = *r.singular_segment;
    const GibbsPose a{s.from.position().cast<long double>(), s.gibbs_from.cast<long double>()};
    const GibbsPose b{s.to.position().cast<long double>(), s.gibbs_to.cast<long double>()};
    const Figures fa = figures_at(robot, LegGeometry(robot), a), fb = figures_at(robot, LegGeometry(robot), b);
    RC_ASSERT(fa.in_workspace);
    RC_ASSERT(fb.in_workspace);
    RC_ASSERT(fa.det * fb.det < 0);
    RC_ASSERT(std::max(angle_of(a.g), angle_of(b.g)) <= static_cast<long double>(max_angle));
    for (const GibbsPose* e : {&a, &b}) {
      RC_ASSERT(o.region->x.contains(static_cast<double>(e->c.x())));
      RC_ASSERT(o.region->y.contains(static_cast<double>(e->c.y())));
    }
  });
}

/// A robot as built with vertical rails (the certifier's; docs/model.md "The machine as built"):
/// each rail's point up to 0.4 mm off its foot per coordinate, each bar within 0.1 mm of 1000,
/// each platform joint up to 0.4 mm off (z' too), each encoder offset within 3 mm (which the
/// certifier, working on poses, must not be moved by). The Robot, and the test's own geometry
/// of the values drawn.
std::pair<Robot, LegGeometry> robot_as_built_with_vertical_rails() {
  const Robot thesis;
  RobotParameters p = thesis.parameters();
  LegGeometry legs(thesis);
  for (int i = 0; i < kLegs; ++i) {
    LegOverrides& o = p.leg_overrides[static_cast<std::size_t>(i)];
    o.rail_point = thesis.rail_feet_W()[i] +
                   Vector3(property::within(-0.4, 0.4), property::within(-0.4, 0.4), property::within(-0.4, 0.4));
    o.bar_length = 1000.0 + property::within(-0.1, 0.1);
    o.platform_joint = thesis.joints_P()[i] +
                       Vector3(property::within(-0.4, 0.4), property::within(-0.4, 0.4), property::within(-0.4, 0.4));
    o.encoder_offset = property::within(-3.0, 3.0);
    legs.rail[i] = *o.rail_point;
    legs.joint[i] = *o.platform_joint;
    legs.l[i] = *o.bar_length;
  }
  return {Robot(p), legs};
}

/// A singular segment of the robot `legs` near the known one (of the thesis' robot), by the
/// test's formulas alone: the known segment moved horizontally so that its flattest bar rises
/// as high above horizontal as it does on the thesis' robot, then points along its line
/// scanned outwards from its first end, by doubling steps, for one inside the workspace whose
/// det(Phi_q) has the other sign, the sign change then bisected in long double down to 1e-6 mm
/// of joint motion. Nothing when no such point is inside the workspace within 2^20 lengths.
std::optional<std::pair<GibbsPose, GibbsPose>> singular_segment_of(const Robot& robot, const LegGeometry& legs,
                                                                   const GibbsPose& from, const GibbsPose& to) {
  const Robot nominal;
  const Figures known = figures_at(nominal, LegGeometry(nominal), from);
  const int flat = static_cast<int>(std::min_element(known.rise.begin(), known.rise.end()) - known.rise.begin());
  // The flat bar's joint as far from its rail as the rise wants: C moved along the joint's
  // horizontal offset from the rail.
  const LongMatrix3 R = long_rotation_from_gibbs(from.g);
  const LongVector3 b = from.c + R * legs.joint[flat].cast<long double>();
  LongVector3 away(b.x() - legs.rail[flat].x(), b.y() - legs.rail[flat].y(), 0);
  const long double reach = away.norm(), l = legs.l[flat], rise = known.rise[flat];
  away /= reach;
  const LongVector3 shift = (std::sqrt((l - rise) * (l + rise)) - reach) * away;
  const GibbsPose a0{from.c + shift, from.g}, a1{to.c + shift, to.g};
  const auto along = [&](long double t) { return GibbsPose{a0.c + t * (a1.c - a0.c), a0.g + t * (a1.g - a0.g)}; };
  const Figures start = figures_at(robot, legs, a0);
  if (!start.in_workspace || start.det == 0) return std::nullopt;
  for (const long double direction : {1.0L, -1.0L}) {
    long double inside = 0;  // the last t scanned inside the workspace with start's sign
    for (int k = 0; k <= 20; ++k) {
      const long double t = direction * std::ldexp(1.0L, k);
      const Figures f = figures_at(robot, legs, along(t));
      if (!f.in_workspace) break;
      if (f.det * start.det > 0) {
        inside = t;
        continue;
      }
      long double lo = inside, hi = t;  // signs start's and the other
      for (int it = 0; it < 200; ++it) {
        const GibbsPose p = along(lo), q = along(hi);
        if ((p.c - q.c).norm() + 2 * 253.6 * (p.g - q.g).norm() < 1e-6L) break;
        const long double mid = (lo + hi) / 2;
        const Figures m = figures_at(robot, legs, along(mid));
        if (!m.in_workspace || m.det == 0) return std::nullopt;
        (m.det * start.det > 0 ? lo : hi) = mid;
      }
      return std::pair<GibbsPose, GibbsPose>(along(lo), along(hi));
    }
  }
  return std::nullopt;
}

TEST(CertifyProperty, AsBuiltRobotARegionAroundItsSingularityJustAboveItsAngleIsNeverCertified) {
  property::check_cases(kSanitized ? 1 : 6, [&] {
    const auto [robot, legs] = robot_as_built_with_vertical_rails();
    const int twin = property::pick(6);
    const std::optional<std::pair<GibbsPose, GibbsPose>> segment =
        singular_segment_of(robot, legs, twin_of(kFrom, twin), twin_of(kTo, twin));
    RC_PRE(segment.has_value());
    const GibbsPose &from = segment->first, &to = segment->second;
    const Figures a = figures_at(robot, legs, from), b = figures_at(robot, legs, to);
    RC_ASSERT(a.in_workspace && b.in_workspace && a.det * b.det < 0);  // the oracle's own claim, rechecked
    const long double angle = std::max(angle_of(from.g), angle_of(to.g));
    RC_TAG(angle < 0.33199L ? "below the thesis' robot's certified angle" : "above it");
    // A square of side 2w, w from 0.005 to 0.05 mm, with the segment 20 to 80 % of the way
    // across; the limit 3e-5 to 6.3e-4 rad above the segment's angle.
    const double w = 0.005 * std::pow(10.0, unit());
    const double fx = 0.2 + 0.6 * unit(), fy = 0.2 + 0.6 * unit();
    const double max_angle = static_cast<double>(angle) + 3e-5 + 6e-4 * unit();
    const double x = static_cast<double>(from.c.x()), y = static_cast<double>(from.c.y());
    CertifyOptions o;
    o.max_angle = max_angle;
    o.region = CertifyRegion{{x - 2 * w * fx, x + 2 * w * (1 - fx)}, {y - 2 * w * fy, y + 2 * w * (1 - fy)}};
    o.threads = 1;
    o.time_limit = 60.0;
    o.record_tiles = false;
    if (property::pick(2) == 0) o.samples = 0;
    RC_LOG() << "twin " << twin << ", segment angle " << static_cast<double>(angle) << ", region x ["
             << o.region->x.lower << ", " << o.region->x.upper << "], y [" << o.region->y.lower << ", "
             << o.region->y.upper << "], max angle " << max_angle << (o.samples == 0 ? ", no random witnesses" : "");
    RC_PRE(o.region->x.contains(double(to.c.x())) && o.region->y.contains(double(to.c.y())));
    const CertifyResult r = certify_no_direct_singularity(robot, o);
    RC_TAG(describe(r.answer));
    RC_LOG() << describe(r.answer) << ": " << r.note << " (" << r.stats.boxes << " boxes, " << r.seconds << " s)";
    RC_ASSERT(r.answer != CertifyAnswer::certified);
    if (r.answer != CertifyAnswer::singular) return;
    // Its proof, checked by the test's per-leg formulas.
    const CertifySegment& s = *r.singular_segment;
    const Figures fa =
        figures_at(robot, legs, {s.from.position().cast<long double>(), s.gibbs_from.cast<long double>()});
    const Figures fb = figures_at(robot, legs, {s.to.position().cast<long double>(), s.gibbs_to.cast<long double>()});
    RC_ASSERT(fa.in_workspace);
    RC_ASSERT(fb.in_workspace);
    RC_ASSERT(fa.det * fb.det < 0);
  });
}

TEST(CertifyProperty, ARobotWithATiltedRailIsRefused) {
  property::check_cases(kSanitized ? 2 : 10, [&] {
    RobotParameters p;
    const int leg = property::pick(kLegs);
    // Any tilt from 1/8 rad down to 2^-49 rad (a vector up with one in x or y).
    const double tilt = std::ldexp(1.0, -static_cast<int>(property::within(3, 50)));
    p.leg_overrides[static_cast<std::size_t>(leg)].rail_direction =
        property::pick(2) ? Vector3(tilt, 0, 1) : Vector3(0, -tilt, 1);
    const Robot robot(p);
    const std::optional<std::string> why = find_certify_robot_error(robot);
    RC_ASSERT(why.has_value());
    RC_ASSERT(why->find("rail " + std::to_string(leg + 1) + " is tilted") != std::string::npos);
    CertifyOptions o;
    o.region = CertifyRegion{{0, 1}, {0, 1}};
    RC_ASSERT_THROWS_AS(certify_no_direct_singularity(robot, o), std::invalid_argument);
  });
}

}  // namespace
}  // namespace hexaglide
