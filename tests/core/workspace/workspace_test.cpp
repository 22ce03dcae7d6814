// The workspace for a fixed orientation (docs/model.md "Workspace for a fixed orientation"): the
// exact intervals against check_pose at every grid point, convergence of the volume, the
// robot's three-fold symmetry, monotonicity in the rail length, the conditioning against the
// Jacobian analysis, and the boundary mesh and sections against the volume they bound.
#include "hexaglide/workspace/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/workspace/workspace_boundary.hpp"

namespace hexaglide {
namespace {

/// Orientations of the tests: level, the thesis' Fig. 6.2, and three general ones.
const std::vector<Vector3>& orientations() {
  static const std::vector<Vector3> o = {Vector3(0, 0, 0), Vector3(std::numbers::pi / 6, std::numbers::pi / 6, 0),
                                         Vector3(0.2, -0.1, 0.3), Vector3(-0.3, 0.25, -0.4), Vector3(0, 0, 0.4)};
  return o;
}

/// The grid points the exact method puts inside, as flags over the point-by-point grid.
std::vector<std::uint8_t> inside_flags(const Workspace& w, const PointByPointWorkspace& p) {
  std::vector<std::uint8_t> flags(p.inside.size(), 0);
  for (const WorkspaceColumn& c : w.columns)
    for (int k = c.k_first; k <= c.k_last; ++k) flags[p.index(c.i, c.j, k)] = 1;
  return flags;
}

TEST(Workspace, ExactIntervalsAgreeWithThePointByPointTestOnEveryGridPoint) {
  const Robot robot;
  for (const Vector3& rpy : orientations()) {
    for (double step : {40.0, 27.0}) {
      const Workspace w = compute_workspace(robot, rpy, step);
      const PointByPointWorkspace p = workspace_by_point_check(robot, rpy, step);
      ASSERT_GT(p.points, 1000) << rpy.transpose();
      EXPECT_EQ(w.points, p.points) << rpy.transpose() << " step " << step;
      const std::vector<std::uint8_t> flags = inside_flags(w, p);
      std::size_t differ = 0;
      for (std::size_t k = 0; k < flags.size(); ++k) differ += flags[k] != p.inside[k] ? 1 : 0;
      EXPECT_EQ(differ, 0u) << rpy.transpose() << " step " << step;
    }
  }
}

TEST(Workspace, EveryPointInsidePassesThePoseCheckAndItsColumnNeighboursDoNot) {
  const Robot robot;
  for (const Vector3& rpy : orientations()) {
    const Workspace w = compute_workspace(robot, rpy, 30.0);
    ASSERT_FALSE(w.empty());
    for (const WorkspaceColumn& c : w.columns) {
      const double x = c.i * 30.0, y = c.j * 30.0;
      for (int k = c.k_first; k <= c.k_last; ++k) {
        const PoseCheck check = check_pose(robot, Pose(x, y, k * 30.0, rpy[0], rpy[1], rpy[2]));
        ASSERT_TRUE(check.inside()) << x << ", " << y << ", " << k * 30.0 << ": " << describe(check.fault);
      }
      if (c.points() == 0) continue;
      EXPECT_FALSE(check_pose(robot, Pose(x, y, (c.k_first - 1) * 30.0, rpy[0], rpy[1], rpy[2])).inside());
      EXPECT_FALSE(check_pose(robot, Pose(x, y, (c.k_last + 1) * 30.0, rpy[0], rpy[1], rpy[2])).inside());
    }
  }
}

TEST(Workspace, TheIntervalEndsAreTheBoundsOfThePoseCheck) {
  // Just inside each end the pose check passes, just outside it fails; the floor is strict.
  const Robot robot;
  for (const Vector3& rpy : orientations()) {
    const FixedOrientation o(robot, rpy);
    int checked = 0;
    for (double x = -400; x <= 400; x += 37)
      for (double y = -400; y <= 400; y += 41) {
        const ColumnInterval c = column_interval(o, x, y);
        if (!(c.reachable() && c.length() > 1e-3) || c.xy_margin < 1e-6) continue;
        ++checked;
        const double e = 1e-6;
        EXPECT_TRUE(check_pose(robot, o.pose(x, y, c.z_low + e)).inside());
        EXPECT_TRUE(check_pose(robot, o.pose(x, y, c.z_high - e)).inside());
        EXPECT_FALSE(check_pose(robot, o.pose(x, y, c.z_low - e)).inside());
        EXPECT_FALSE(check_pose(robot, o.pose(x, y, c.z_high + e)).inside());
        if (c.low_open) {
          EXPECT_EQ(check_pose(robot, o.pose(x, y, c.z_low)).fault, PoseFault::below_floor);
        }
      }
    EXPECT_GT(checked, 100) << rpy.transpose();
  }
}

TEST(Workspace, VolumeAt10MmIsWithinHalfAPercentOfTheVolumeAt2Mm) {
  const Robot robot;
  for (const Vector3& rpy : {Vector3(0, 0, 0), Vector3(std::numbers::pi / 6, std::numbers::pi / 6, 0)}) {
    const double fine = compute_workspace(robot, rpy, 2.0).volume;
    const double coarse = compute_workspace(robot, rpy, 10.0).volume;
    EXPECT_GT(fine, 1e8) << rpy.transpose();  // hundreds of litres
    EXPECT_NEAR(coarse / fine, 1.0, 0.005) << rpy.transpose();
  }
}

TEST(Workspace, LevelWorkspaceHasTheRobotsThreeFoldSymmetry) {
  // Each point inside, turned by 120 degrees about z, is inside by the pose check, except
  // points within a step of the boundary (their turned images fall between grid points).
  const Robot robot;
  const double step = 30.0;
  const Workspace w = compute_workspace(robot, Vector3::Zero(), step);
  const FixedOrientation o(robot, Vector3::Zero());
  const auto inside = [&](double x, double y, double z) { return check_pose(robot, o.pose(x, y, z)).inside(); };
  int tested = 0, skipped = 0;
  for (const WorkspaceColumn& c : w.columns)
    for (int k = c.k_first; k <= c.k_last; ++k) {
      const double x = c.i * step, y = c.j * step, z = k * step;
      bool near_boundary = false;
      for (int dx = -1; dx <= 1 && !near_boundary; ++dx)
        for (int dy = -1; dy <= 1 && !near_boundary; ++dy)
          for (int dz = -1; dz <= 1 && !near_boundary; ++dz)
            near_boundary = !inside(x + dx * step, y + dy * step, z + dz * step);
      if (near_boundary) {
        ++skipped;
        continue;
      }
      for (int turn : {1, 2}) {
        const double a = turn * 2.0 * std::numbers::pi / 3.0;
        EXPECT_TRUE(inside(std::cos(a) * x - std::sin(a) * y, std::sin(a) * x + std::cos(a) * y, z))
            << x << ", " << y << ", " << z << " turned " << turn;
      }
      ++tested;
    }
  EXPECT_GT(tested, 3000);
  EXPECT_GT(tested, skipped / 3);
  // The worst conditioning is the same at the three turned places: the level workspace's
  // extreme values repeat every 120 degrees.
  const Vector3 p = w.max_condition.position;
  const std::optional<JacobianAnalysis> here = analyse_jacobian(robot, o.pose(p.x(), p.y(), p.z()));
  ASSERT_TRUE(here);
  for (int turn : {1, 2}) {
    const double a = turn * 2.0 * std::numbers::pi / 3.0;
    const std::optional<JacobianAnalysis> there = analyse_jacobian(
        robot, o.pose(std::cos(a) * p.x() - std::sin(a) * p.y(), std::sin(a) * p.x() + std::cos(a) * p.y(), p.z()));
    ASSERT_TRUE(there);
    EXPECT_NEAR(there->phi_q_condition_number, here->phi_q_condition_number, 1e-9 * here->phi_q_condition_number);
  }
}

TEST(Workspace, ALongerRailNeverShrinksTheWorkspace) {
  RobotParameters p;
  for (const Vector3& rpy : orientations()) {
    double previous_volume = 0.0;
    std::vector<std::uint8_t> previous;
    for (double rail : {1000.0, 1300.0, 1500.0, 1800.0}) {
      p.rail_length = rail;
      const Robot robot(p);
      // One grid for every rail: the tallest robot's (the grid's layers grow with the rail).
      const double step = 35.0;
      const Workspace w = compute_workspace(robot, rpy, step);
      EXPECT_GE(w.volume, previous_volume) << rail;
      std::vector<std::uint8_t> inside(200 * 200 * 100, 0);
      for (const WorkspaceColumn& c : w.columns)
        for (int k = c.k_first; k <= c.k_last; ++k) inside[((c.i + 100) * 200 + (c.j + 100)) * 100 + k] = 1;
      for (std::size_t k = 0; k < previous.size(); ++k)
        ASSERT_TRUE(!previous[k] || inside[k]) << "rail " << rail << ", point " << k << " was inside";
      previous = std::move(inside);
      previous_volume = w.volume;
    }
    EXPECT_GT(previous_volume, 0.0);
  }
}

TEST(Workspace, BoundsAreTheBoxOfThePointsInside) {
  const Robot robot;
  const double step = 25.0;
  const Workspace w = compute_workspace(robot, Vector3(0.1, 0.2, -0.1), step);
  Vector3 lo = Vector3::Constant(1e9), hi = Vector3::Constant(-1e9);
  std::int64_t points = 0;
  for (const WorkspaceColumn& c : w.columns) {
    if (c.points() == 0) continue;
    points += c.points();
    lo = lo.cwiseMin(Vector3(c.i, c.j, c.k_first) * step);
    hi = hi.cwiseMax(Vector3(c.i, c.j, c.k_last) * step);
  }
  EXPECT_EQ(points, w.points);
  EXPECT_EQ(w.bounds_min, lo);
  EXPECT_EQ(w.bounds_max, hi);
  EXPECT_GT(w.bounds_min.z(), 0.0);  // above the floor
  EXPECT_LE(w.bounds_max.z(), robot.rail_top());
}

TEST(Workspace, ConditioningIsTheJacobianAnalysisOfPhiQ) {
  // Each column's figures against analyse_jacobian at a point of it; the worst reported is the
  // largest over the columns with points, and its position is one of them.
  const Robot robot;
  const double step = 30.0;
  for (const Vector3& rpy : {Vector3(0, 0, 0), Vector3(std::numbers::pi / 6, std::numbers::pi / 6, 0)}) {
    const Workspace w = compute_workspace(robot, rpy, step);
    const FixedOrientation o(robot, rpy);
    double largest = 0.0, smallest = 1e300;
    for (const WorkspaceColumn& c : w.columns) {
      if (c.points() == 0) continue;
      const std::optional<JacobianAnalysis> a =
          analyse_jacobian(robot, o.pose(c.i * step, c.j * step, c.k_first * step));
      ASSERT_TRUE(a);
      EXPECT_NEAR(c.conditioning.det, a->scaled_det_phi_q, 1e-9 * std::abs(a->scaled_det_phi_q) + 1e-13);
      EXPECT_NEAR(c.conditioning.condition, a->phi_q_condition_number, 1e-10 * a->phi_q_condition_number);
      largest = std::max(largest, a->phi_q_condition_number);
      smallest = std::min(smallest, std::abs(a->scaled_det_phi_q));
    }
    EXPECT_NEAR(w.max_condition.value, largest, 1e-6 * largest) << rpy.transpose();
    EXPECT_NEAR(w.min_abs_det.value, smallest, 1e-9 * smallest + 1e-15) << rpy.transpose();
    EXPECT_TRUE(check_pose(robot, o.pose(w.max_condition.position.x(), w.max_condition.position.y(),
                                         w.max_condition.position.z()))
                    .inside());
  }
  // The level workspace is well conditioned everywhere; Fig. 6.2's orientation is not.
  EXPECT_LT(compute_workspace(robot, Vector3::Zero(), step).max_condition.value, 10.0);
  EXPECT_GT(compute_workspace(robot, Vector3(std::numbers::pi / 6, std::numbers::pi / 6, 0), step).max_condition.value,
            1000.0);
}

TEST(Workspace, ConditionNumberKeepsItsDigitsNearASingularity) {
  // A robot built singular at its reference pose (its platform joints at its rails' azimuths,
  // tests/app/data/robot_singular.json), its short bars lengthened by delta: the scaled Phi_q's
  // smallest singular value grows with delta, so the condition number runs from about 20 to
  // 2e11, on both sides of kGramConditionLimit. The reference is the SVD of the same matrix in
  // long double. The SVD in double keeps its relative error below about 1e-16 times the
  // condition number (here at most 1e-5); from the eigenvalues of A^T A the error is about
  // 1e-16 times its square, every digit from 1e8 on.
  double smallest = 1e300, largest = 0.0;
  for (const double delta : {100.0, 1.0, 1e-2, 1e-4, 1e-6, 1e-8}) {
    RobotParameters p;
    p.rail_offset = 50.0;
    p.platform.circumradius = 400.0;
    p.platform.short_bar_position = 60.0;
    p.platform.short_bar_length = 353.8274697700471 + delta;
    const Robot robot(p);
    const IkResult ik = inverse_kinematics(robot, reference_pose());
    ASSERT_TRUE(ik.intersects());
    using MatrixL = Eigen::Matrix<long double, 6, 6>;
    const auto sigma = Eigen::JacobiSVD<MatrixL>(scaled_phi_q(robot, ik).cast<long double>()).singularValues();
    const double reference = static_cast<double>(sigma[0] / sigma[5]);
    const double condition = phi_q_conditioning(robot, ik).condition;
    EXPECT_NEAR(condition, reference, std::max(1e-10, 1e-15 * reference) * reference) << delta;
    smallest = std::min(smallest, reference);
    largest = std::max(largest, reference);
  }
  EXPECT_LT(smallest, kGramConditionLimit);
  EXPECT_GT(largest, 1e11);
}

TEST(Workspace, BadGridsAreRefusedBeforeAnyWork) {
  const Robot robot;
  for (double step : {0.0, -10.0, std::nan(""), std::numeric_limits<double>::infinity(), 1e-3, 1e-300}) {
    EXPECT_THROW(compute_workspace(robot, Vector3::Zero(), step), std::invalid_argument) << step;
  }
  EXPECT_GT(workspace_column_count(robot, 1e-3), kMaxWorkspaceColumns);
  EXPECT_TRUE(std::isinf(workspace_column_count(robot, 0.0)));
  EXPECT_LE(workspace_column_count(robot, 1.0), kMaxWorkspaceColumns);
  EXPECT_THROW(compute_workspace(robot, Vector3(std::nan(""), 0, 0), 10.0), std::invalid_argument);
}

/// Every directed edge of the mesh once, and its reverse once: closed and consistently oriented.
void expect_closed_and_oriented(const WorkspaceBoundary& b) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : b.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  int bad = 0;
  for (const auto& [e, count] : edges) {
    const auto reverse = edges.find({e.second, e.first});
    if (count != 1 || reverse == edges.end() || reverse->second != 1) ++bad;
  }
  EXPECT_EQ(bad, 0);
}

TEST(WorkspaceBoundary, IsClosedOrientedAndEnclosesTheVolumeWithinTwoPercent) {
  const Robot robot;
  for (const Vector3& rpy : orientations()) {
    const WorkspaceBoundary b = workspace_boundary(robot, rpy, default_boundary_cell(robot));
    ASSERT_FALSE(b.empty());
    expect_closed_and_oriented(b);
    EXPECT_EQ(b.condition.size(), b.vertices_W.size());
    EXPECT_LT(b.vertices_W.size(), 20000u);  // small, whatever the grid step
    const double volume = compute_workspace(robot, rpy, 10.0).volume;
    EXPECT_NEAR(b.enclosed_volume() / volume, 1.0, 0.02) << rpy.transpose();
    // Every vertex is on the boundary: at an end of its column's interval (where the two ends
    // meet, at both).
    const FixedOrientation o(robot, rpy);
    for (const Vector3& v : b.vertices_W) {
      const ColumnInterval c = column_interval(o, v.x(), v.y());
      EXPECT_LT(std::min(std::abs(v.z() - c.z_low), std::abs(v.z() - c.z_high)), 1e-6) << v.transpose();
    }
  }
}

TEST(WorkspaceBoundary, IsClosedAtSeededRandomOrientations) {
  // Creases (where the bound setting a column's end changes) cut cells in many ways: every
  // such cut must keep the mesh closed, oriented and free of flat triangles.
  const Robot robot;
  std::mt19937_64 rng(20160);
  std::uniform_real_distribution<double> angle(-0.7, 0.7);
  int meshes = 0;
  for (int k = 0; k < 12; ++k) {
    const Vector3 rpy(angle(rng), angle(rng), angle(rng));
    const WorkspaceBoundary b = workspace_boundary(robot, rpy, default_boundary_cell(robot));
    if (b.empty()) continue;
    ++meshes;
    SCOPED_TRACE(::testing::Message() << "orientation " << rpy.transpose());
    expect_closed_and_oriented(b);
    for (const auto& t : b.triangles)
      ASSERT_GT((b.vertices_W[t[1]] - b.vertices_W[t[0]]).cross(b.vertices_W[t[2]] - b.vertices_W[t[0]]).norm(), 0.0);
    EXPECT_NEAR(b.enclosed_volume() / compute_workspace(robot, rpy, 10.0).volume, 1.0, 0.02);
  }
  EXPECT_GT(meshes, 8);
}

TEST(WorkspaceBoundary, IsEmptyWhereNothingIsReachable) {
  // Turned nearly upside down (3 rad about x) the bars cannot hold the platform in the base.
  const Robot robot;
  EXPECT_TRUE(workspace_boundary(robot, Vector3(3.0, 0, 0), 20.0).empty());
  EXPECT_TRUE(compute_workspace(robot, Vector3(3.0, 0, 0), 20.0).empty());
  EXPECT_FALSE(compute_workspace(robot, Vector3(2.5, 0, 0), 20.0).empty());  // thin, but there
  EXPECT_THROW(workspace_boundary(robot, Vector3::Zero(), 0.0), std::invalid_argument);
}

TEST(WorkspaceSection, AreaIsTheIntegralOfTheIntervalsAlongItsLine) {
  // The x-z section at y = y0 has the area of the integral over x of the column lengths.
  const Robot robot;
  for (const Vector3& rpy : {Vector3(0, 0, 0), Vector3(std::numbers::pi / 6, std::numbers::pi / 6, 0)}) {
    const FixedOrientation o(robot, rpy);
    const double y0 = -20.0;
    double integral = 0.0;
    const double dx = 0.5;
    for (double x = -900; x <= 900; x += dx) integral += column_interval(o, x, y0).length() * dx;
    const WorkspaceSection s = workspace_section(robot, rpy, SectionPlane::xz, y0, 6.0);
    EXPECT_NEAR(s.area() / integral, 1.0, 0.01) << rpy.transpose();
    EXPECT_EQ(s.condition.size(), s.vertices.size());
    // The x-y section at z = 600 has the area of the points of that layer inside.
    const WorkspaceSection top = workspace_section(robot, rpy, SectionPlane::xy, 600.0, 6.0);
    double layer = 0.0;
    const double h = 4.0;
    for (double x = -900; x <= 900; x += h)
      for (double y = -960; y <= 960; y += h) layer += column_interval(o, x, y).margin(600.0) > 0.0 ? h * h : 0.0;
    EXPECT_NEAR(top.area() / layer, 1.0, 0.02) << rpy.transpose();
  }
}

}  // namespace
}  // namespace hexaglide
