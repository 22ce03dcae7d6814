// certify_no_direct_singularity against a singularity the test proves itself: a region of the
// (x, y) plane around a known singular segment of the thesis' robot (or one of its five twins
// under the robot's symmetries), with a rotation-angle limit a little above the segment's, is
// never certified. The known segment is checked here with the test's own formulas (inverse
// kinematics, the workspace conditions and det(Phi_q) in long double): its ends are in the
// workspace, within the angle, and det(Phi_q) has opposite signs at them, so a direct
// singularity lies between them. When the certifier answers SINGULAR, its own segment is
// checked the same way.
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

/// What the test computes at a pose, by its own formulas (docs/model.md "Inverse kinematics",
/// "Workspace for a fixed orientation", "Singularities").
struct Figures {
  bool in_workspace = false;
  long double det = 0;  ///< det(Phi_q), rows [n_i^T, (n_i x (C - B_i))^T], n_i from slider to joint
};

Figures figures_at(const Robot& robot, const GibbsPose& q) {
  const LongMatrix3 R = long_rotation_from_gibbs(q.g);
  const long double l = robot.bar_length(0);
  Figures out;
  out.in_workspace = true;
  Eigen::Matrix<long double, 6, 6> phi;
  for (int i = 0; i < kLegs; ++i) {
    const LongVector3 b = q.c + R * robot.joints_P()[i].cast<long double>();
    const long double dx = robot.rail_feet_W()[i].x() - b.x(), dy = robot.rail_feet_W()[i].y() - b.y();
    const long double radicand = l * l - dx * dx - dy * dy;
    if (radicand < 0) return {};  // the bar does not reach its rail
    const LongVector3 s(robot.rail_feet_W()[i].x(), robot.rail_feet_W()[i].y(), b.z() + std::sqrt(radicand));
    out.in_workspace = out.in_workspace && s.z() >= robot.rail_bottom() && s.z() <= robot.rail_top();
    const LongVector3 n = (b - s) / l;
    phi.block<1, 3>(i, 0) = n.transpose();
    phi.block<1, 3>(i, 3) = n.cross(q.c - b).transpose();
  }
  // The fifteen platform points inside the base prism (the hexagon's half-planes) and above
  // the floor.
  std::vector<Vector3> points(robot.corners_P().begin(), robot.corners_P().end());
  points.insert(points.end(), robot.short_bar_roots_P().begin(), robot.short_bar_roots_P().end());
  points.insert(points.end(), robot.joints_P().begin(), robot.joints_P().end());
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
  for (int twin = 0; twin < 6; ++twin) {
    const GibbsPose from = twin_of(kFrom, twin), to = twin_of(kTo, twin);
    const Figures a = figures_at(robot, from), b = figures_at(robot, to);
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
    // across; the limit 0.8 to 1.4e-3 rad above the certified angle of the README (0.33199 rad),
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
    const Figures fa = figures_at(robot, a), fb = figures_at(robot, b);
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

}  // namespace
}  // namespace hexaglide
