// examine_box, the certifier's verdict on one box (internal, src/core/certify), against dense
// sampling: every box told of one sign has that sign of det(Phi_q) at every sampled pose (by the
// independent long-double determinant of certify_reference.hpp), and every box told outside
// holds no sampled workspace pose within the angle (by the closed-form column interval). The
// boxes straddle the two places where a verdict is hardest: the singular surface (det = 0) and
// the edge where a bar turns horizontal (a radicand = 0, where the derivatives are unbounded).
// Compiled with -frounding-math, as the certifier is.
#include <algorithm>
#include <array>
#include <cfenv>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "certify/examine_detail.hpp"
#include "certify_reference.hpp"
#include "hexaglide/certify/pose_box.hpp"
#include "hexaglide/workspace/column_interval.hpp"
#include "hexaglide/workspace/pose_check.hpp"

namespace hexaglide::detail {
namespace {

using Point5 = std::array<double, kBoxDims>;

long double long_det_at(const Robot& robot, const Point5& p) {
  return long_det_phi_q(robot, p[0], p[1], LongVector3(p[2], p[3], p[4]));
}

/// The smallest radicand l^2 - |(B_i - G_i)_xy|^2 of the six legs at (x, y, g) (mm^2): < 0 where
/// a bar cannot reach its rail, 0 where it is horizontal.
double smallest_radicand(const Robot& robot, const Point5& p) {
  const Matrix3 R = hexaglide::rotation_from_gibbs(Vector3(p[2], p[3], p[4]));
  double smallest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kLegs; ++i) {
    const Vector3 b = R * robot.joints_P()[i];
    const double dx = p[0] + b.x() - robot.rail_feet_W()[i].x(), dy = p[1] + b.y() - robot.rail_feet_W()[i].y();
    smallest = std::min(smallest, robot.bar_length(0) * robot.bar_length(0) - dx * dx - dy * dy);
  }
  return smallest;
}

/// Bisection between a (f(a) < 0) and b (f(b) >= 0) down to a point of the surface f = 0.
template <class F>
Point5 bisect(Point5 a, Point5 b, const F& f) {
  for (int k = 0; k < 100; ++k) {
    Point5 m;
    for (int d = 0; d < kBoxDims; ++d) m[d] = 0.5 * (a[d] + b[d]);
    (f(m) < 0 ? a : b) = m;
  }
  return a;
}

/// A box near p: half sizes h (mm) in x and y and h / 500 in g, its middle up to six times its
/// half size from p in each coordinate, so that some boxes hold p and some lie to one side.
PoseBox box_near(const Point5& p, double h, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> shift(-6.0, 6.0);
  PoseBox box;
  for (int d = 0; d < kBoxDims; ++d) {
    const double half = d < 2 ? h : h / 500.0;
    const double c = p[d] + half * shift(rng);
    coordinate(box, d) = {c - half, c + half};
  }
  return box;
}

/// The box's 32 corners and `extra` random points.
std::vector<Point5> points_of(const PoseBox& box, std::mt19937_64& rng, int extra) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Point5> points;
  for (int c = 0; c < 32 + extra; ++c) {
    Point5 p;
    for (int d = 0; d < kBoxDims; ++d) {
      const Range& r = coordinate(box, d);
      p[d] = r.lower + (c < 32 ? ((c >> d) & 1) : unit(rng)) * r.width();
    }
    points.push_back(p);
  }
  return points;
}

/// Some height of the line (x, y) at orientation g is in the workspace (docs/model.md
/// conditions 1-4, min_bar_angle 0).
bool holds_workspace_pose(const Robot& robot, const Point5& p) {
  const FixedOrientation o(robot, rpy_from_rotation(hexaglide::rotation_from_gibbs(Vector3(p[2], p[3], p[4]))));
  return column_interval(o, p[0], p[1]).reachable();
}

struct Tally {
  int regularity = 0, mean_value = 0, outside = 0, undecided = 0, straddling = 0;
};

/// Examines `box` and checks its verdict against dense sampling.
void check_box(const Robot& robot, const BoxModel& model, const PoseBox& box, std::mt19937_64& rng, Tally& tally) {
  Examination e;
  {
    const RoundingUpward guard;
    e = examine_box(model, box, true);
  }
  ASSERT_EQ(std::fegetround(), FE_TONEAREST);
  bool positive = false, negative = false;
  for (const Point5& p : points_of(box, rng, 150)) {
    const long double d = long_det_at(robot, p);
    positive = positive || d > 0;
    negative = negative || d < 0;
    if (e.finding == Finding::sign_known) {
      ASSERT_GT(d * e.sign, 0.0L) << "a box told of sign " << e.sign << " (by "
                                  << (e.decider == Decider::regularity ? "the regularity test" : "the mean-value form")
                                  << ") has det " << static_cast<double>(d) << " at (" << p[0] << ", " << p[1] << ", "
                                  << p[2] << ", " << p[3] << ", " << p[4] << ")";
    }
    if (e.finding == Finding::outside && rotation_angle_of_gibbs(Vector3(p[2], p[3], p[4])) <= model.max_angle) {
      ASSERT_FALSE(holds_workspace_pose(robot, p)) << "a box told outside holds a workspace pose at (" << p[0] << ", "
                                                   << p[1] << ", " << p[2] << ", " << p[3] << ", " << p[4] << ")";
    }
  }
  if (positive && negative) ++tally.straddling;
  switch (e.finding) {
    case Finding::outside: ++tally.outside; break;
    case Finding::undecided: ++tally.undecided; break;
    case Finding::sign_known: ++(e.decider == Decider::regularity ? tally.regularity : tally.mean_value); break;
  }
}

TEST(ExamineBox, EachVerdictHoldsAtEverySampledPoseAcrossTheSingularSurfaceAndTheHorizontalBarEdge) {
  const Robot robot;
  const double max_angle = 0.4;
  // Points of the singular surface: between a workspace pose of the other sign than the
  // reference pose's (found by random search with the long-double determinant, in a region
  // where the first singularities of the thesis robot lie) and a pose of the reference sign at
  // the identity orientation, bisected on the same determinant.
  const long double reference = long_det_phi_q(robot, 0.0L, 0.0L, LongVector3::Zero());
  ASSERT_LT(reference, 0.0L);
  std::mt19937_64 search(30);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> normal;
  std::optional<Point5> other;
  for (int k = 0; k < 1'000'000 && !other; ++k) {
    const Vector3 g = std::tan(0.5 * max_angle * std::cbrt(u(search))) *
                      Vector3(normal(search), normal(search), normal(search)).normalized();
    const Point5 p{-491 + 40 * u(search), 23 + 40 * u(search), g[0], g[1], g[2]};
    if (long_det_at(robot, p) > 0 && holds_workspace_pose(robot, p)) other = p;
  }
  ASSERT_TRUE(other) << "no pose of the other sign found";
  const Point5 witness = *other;

  const BoxModel model(robot, max_angle, 0.0);
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Tally singular, edge;
  for (int k = 0; k < 40; ++k) {
    // A level pose at a random position of the region (reference sign) towards the witness.
    const Point5 level{-491 + 40 * unit(rng), 23 + 40 * unit(rng), 0.0, 0.0, 0.0};
    if (!(long_det_at(robot, level) < 0)) continue;
    const Point5 on =
        bisect(level, witness, [&](const Point5& p) { return static_cast<double>(long_det_at(robot, p)); });
    for (double h : {1e-5, 1e-3, 0.05, 1.0, 5.0}) check_box(robot, model, box_near(on, h, rng), rng, singular);
  }
  // Points of the edge where a bar turns horizontal: from the middle of the base outwards at a
  // random orientation, bisected on the smallest radicand.
  for (int k = 0; k < 60; ++k) {
    const double azimuth = 2 * std::numbers::pi * unit(rng);
    const Vector3 g =
        std::tan(0.5 * max_angle * unit(rng)) * Vector3(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5).normalized();
    const Point5 middle{0, 0, g[0], g[1], g[2]};
    const Point5 far{2000 * std::cos(azimuth), 2000 * std::sin(azimuth), g[0], g[1], g[2]};
    const Point5 on = bisect(far, middle, [&](const Point5& p) { return smallest_radicand(robot, p); });
    for (double h : {1e-5, 1e-3, 0.05, 1.0, 5.0}) check_box(robot, model, box_near(on, h, rng), rng, edge);
  }
  // The sampling must have seen every verdict, and boxes of both signs (which none may decide).
  for (const Tally* t : {&singular, &edge}) {
    RecordProperty(t == &singular ? "singular_surface" : "horizontal_bar_edge",
                   std::to_string(t->regularity) + " regularity, " + std::to_string(t->mean_value) + " mean value, " +
                       std::to_string(t->outside) + " outside, " + std::to_string(t->undecided) + " undecided, " +
                       std::to_string(t->straddling) + " straddling");
  }
  EXPECT_GT(singular.regularity, 20);
  EXPECT_GT(singular.mean_value, 5);
  EXPECT_GT(singular.undecided, 20);
  EXPECT_GT(singular.straddling, 20);
  EXPECT_GT(edge.outside, 20);
  EXPECT_GT(edge.regularity + edge.mean_value, 50);
}

TEST(ContractedToWorkspace, KeepsEverySampledWorkspacePoseWithinTheAngle) {
  // The shrinking the branch and bound does before it examines a box: at the edge where a bar
  // turns horizontal and at the ball of allowed rotations, every sampled pose of the box that
  // is in the workspace (the closed-form column interval, independent of the intervals) with
  // its angle within the limit stays in the shrunk box; and it does shrink.
  const Robot robot;
  for (double min_bar_angle : {0.0, 0.2}) {
    const BoxModel model(robot, 0.4, min_bar_angle);
    std::mt19937_64 rng(33);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int kept = 0, shrunk = 0, emptied = 0;
    for (int k = 0; k < 300; ++k) {
      const double azimuth = 2 * std::numbers::pi * unit(rng);
      const Vector3 g = std::tan(0.2 * (0.9 + 0.2 * unit(rng))) *
                        Vector3(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5).normalized();
      const Point5 middle{0, 0, g[0], g[1], g[2]};
      const Point5 far{2000 * std::cos(azimuth), 2000 * std::sin(azimuth), g[0], g[1], g[2]};
      const Point5 centre = bisect(far, middle, [&](const Point5& p) { return smallest_radicand(robot, p); });
      for (double h : {0.01, 1.0, 20.0}) {
        const PoseBox box = box_near(centre, h, rng);
        PoseBox small = box;
        bool left = false;
        {
          const RoundingUpward guard;
          left = contracted_to_workspace(model, small);
        }
        if (!left) ++emptied;
        double before = 1, after = 1;
        for (int c = 0; c < kBoxDims; ++c) {
          before *= coordinate(box, c).width();
          after *= left ? coordinate(small, c).width() : 0.0;
        }
        if (after < 0.99 * before) ++shrunk;
        for (const Point5& p : points_of(box, rng, 60)) {
          if (rotation_angle_of_gibbs(Vector3(p[2], p[3], p[4])) > model.max_angle) continue;
          bool in_box = true;  // lower + width can round past upper
          for (int c = 0; c < kBoxDims; ++c) in_box = in_box && coordinate(box, c).contains(p[c]);
          if (!in_box) continue;
          const FixedOrientation o(robot, rpy_from_rotation(hexaglide::rotation_from_gibbs(Vector3(p[2], p[3], p[4]))));
          const double rise = robot.bar_length(0) * std::sin(min_bar_angle);
          if (!column_interval(o, p[0], p[1]).reachable() || smallest_radicand(robot, p) < rise * rise) continue;
          ++kept;
          ASSERT_TRUE(left) << "a box with a workspace pose was emptied";
          for (int c = 0; c < kBoxDims; ++c)
            ASSERT_TRUE(coordinate(small, c).contains(p[c]))
                << "coordinate " << c << " of a workspace pose was cut off: " << p[c] << " from ["
                << coordinate(box, c).lower << ", " << coordinate(box, c).upper << "] to ["
                << coordinate(small, c).lower << ", " << coordinate(small, c).upper << "]";
        }
      }
    }
    RecordProperty(
        min_bar_angle > 0 ? "with_bar_angle" : "without_bar_angle",
        std::to_string(kept) + " kept, " + std::to_string(shrunk) + " shrunk, " + std::to_string(emptied) + " emptied");
    EXPECT_GT(kept, 500);
    EXPECT_GT(shrunk, 100);
  }
}

TEST(SurelyInside, EveryPoseOfABoxProvenInsideIsInTheWorkspaceAtTheCommonHeights) {
  // The test a singular segment's proof rests on, against the one pose check: boxes at the edge
  // where a bar turns horizontal (as above) and at random, each told inside or not; every
  // sampled pose of a box told inside passes check_pose at the lowest, middle and highest
  // height of its range.
  const Robot robot;
  const BoxModel model(robot, 0.5, 0.0);
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int inside = 0, refused = 0;
  for (int k = 0; k < 200; ++k) {
    const Vector3 g =
        std::tan(0.25 * unit(rng)) * Vector3(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5).normalized();
    const double azimuth = 2 * std::numbers::pi * unit(rng);
    const Point5 middle{0, 0, g[0], g[1], g[2]};
    const Point5 far{2000 * std::cos(azimuth), 2000 * std::sin(azimuth), g[0], g[1], g[2]};
    const Point5 centre = k % 2 ? bisect(far, middle, [&](const Point5& p) { return smallest_radicand(robot, p); })
                                : Point5{-600 + 1200 * unit(rng), -600 + 1200 * unit(rng), g[0], g[1], g[2]};
    for (double h : {1e-4, 0.01, 1.0, 20.0}) {
      const PoseBox box = box_near(centre, h, rng);
      bool proven = false;
      HeightRange range{};
      {
        const RoundingUpward guard;
        const BoxIntervals b = intervals_of(box);
        const Rotation<Interval> R = rotation_from_gibbs(b.g1, b.g2, b.g3);
        const Legs<Interval> legs = evaluate_legs(model, b.x, b.y, R, false);
        range = height_range(model, R, legs);
        proven = surely_inside(model, b, R, legs) && range.lower < range.upper;
      }
      if (!proven) {
        ++refused;
        continue;
      }
      ++inside;
      for (const Point5& p : points_of(box, rng, 20)) {
        for (double t : {1e-9, 0.5, 1.0 - 1e-9}) {
          const double z = range.lower + t * (range.upper - range.lower);
          const Pose q = hexaglide::pose_from_gibbs(p[0], p[1], z, Vector3(p[2], p[3], p[4]));
          const PoseCheck c = check_pose(robot, q);
          ASSERT_TRUE(c.inside()) << describe(c.fault) << " at (" << p[0] << ", " << p[1] << ", " << z << ", " << p[2]
                                  << ", " << p[3] << ", " << p[4] << ")";
        }
      }
    }
  }
  RecordProperty("inside", inside);
  RecordProperty("refused", refused);
  EXPECT_GT(inside, 100);
  EXPECT_GT(refused, 100);
}

}  // namespace
}  // namespace hexaglide::detail
