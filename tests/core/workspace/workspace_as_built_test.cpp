// The workspace of the machine as built (docs/model.md "Workspace for a fixed orientation", "The
// machine as built"): each leg's own rail point, direction, bar, joint and encoder offset.
// Oracles: check_pose itself, at every grid point and by bisection along each column (it knows
// nothing of intervals); the SVD of Phi_q at every grid point; analytic identities (an encoder
// offset only relabels a slider's readings; the symmetric values spelled out are the symmetric
// robot); and a brute-force search of the bar-rail distance.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/workspace/clearances.hpp"
#include "hexaglide/workspace/singularity_scan.hpp"
#include "hexaglide/workspace/workspace.hpp"
#include "hexaglide/workspace/workspace_boundary.hpp"

namespace hexaglide {
namespace {

/// The grid step of the check_pose oracles (mm): coarser under the sanitizers, ten times slower.
#ifdef HEXAGLIDE_TESTS_SANITIZED
constexpr double kOracleStep = 90.0;
#else
constexpr double kOracleStep = 45.0;
#endif

/// Every leg perturbed at the scales of docs/model.md "The machine as built": rail points by
/// up to 0.4 mm, directions by up to 3 mrad, bars by up to 0.1 mm, joints by up to 0.3 mm,
/// encoder offsets by up to 4 mm.
RobotParameters perturbed_parameters(unsigned seed) {
  std::mt19937 rng(seed);
  const auto u = [&rng](double half) { return std::uniform_real_distribution<double>(-half, half)(rng); };
  const Robot nominal;
  RobotParameters p;
  for (int i = 0; i < kLegs; ++i) {
    LegOverrides& o = p.leg_overrides[static_cast<std::size_t>(i)];
    o.rail_point = nominal.rail_feet_W()[i] + Vector3(u(0.4), u(0.4), u(0.4));
    o.rail_direction = Vector3(u(3e-3), u(3e-3), 1.0);
    o.bar_length = p.bar_length + u(0.1);
    o.platform_joint = nominal.joints_P()[i] + Vector3(u(0.3), u(0.3), u(0.3));
    o.encoder_offset = u(4.0);
  }
  return p;
}

/// Rail `leg` (0..5) tilted by `angle` (rad) outwards from the base's centre, the others
/// vertical.
RobotParameters tilted_parameters(int leg, double angle) {
  const Robot nominal;
  RobotParameters p;
  const Vector3 out = Vector3(nominal.rail_feet_W()[leg].x(), nominal.rail_feet_W()[leg].y(), 0.0).normalized();
  p.leg_overrides[static_cast<std::size_t>(leg)].rail_direction =
      std::sin(angle) * out + std::cos(angle) * Vector3::UnitZ();
  return p;
}

const std::vector<Vector3>& as_built_orientations() {
  static const std::vector<Vector3> o = {Vector3(0, 0, 0), Vector3(0.2, -0.1, 0.3), Vector3(-0.3, 0.25, -0.4)};
  return o;
}

/// The positions check_pose accepts on the vertical line (x, y), found by check_pose alone:
/// samples every `spacing` mm from the floor to the prism's top, then bisection of each change
/// to 1e-9 mm. The total length inside (mm) and the number of separate runs of samples inside.
struct CheckedColumn {
  double length = 0.0;
  int runs = 0;
};
CheckedColumn check_column(const Robot& robot, const Vector3& rpy, double x, double y, double spacing) {
  const auto inside = [&](double z) { return check_pose(robot, Pose(x, y, z, rpy[0], rpy[1], rpy[2])).inside(); };
  const auto edge = [&](double out, double in) {
    for (int k = 0; k < 80 && std::abs(in - out) > 1e-9; ++k) {
      const double mid = 0.5 * (out + in);
      (inside(mid) ? in : out) = mid;
    }
    return 0.5 * (out + in);
  };
  CheckedColumn s;
  const int n = static_cast<int>(robot.rail_top() / spacing);
  bool was_inside = false;
  double start = 0.0;
  for (int k = 0; k <= n + 1; ++k) {
    const double z = std::min(k * spacing, robot.rail_top() + spacing);
    const bool now = k > 0 && z <= robot.rail_top() && inside(z);
    if (now && !was_inside) {
      start = edge(z - spacing, z);
      ++s.runs;
    }
    if (!now && was_inside) s.length += edge(z, z - spacing) - start;
    was_inside = now;
  }
  return s;
}

// Perturbed robots' workspaces against check_pose: their volume against the lengths inside
// found by sampling and bisecting each column with check_pose alone. A column whose inside part
// is shorter than the sampling's spacing can be missed by it (the sampling's error): those
// columns are counted, and the volumes must agree within them.
TEST(WorkspaceAsBuilt, PerturbedRobotsVolumeAgreesWithCheckPoseSampledAlongEveryColumn) {
  for (unsigned seed : {1u, 2u, 3u}) {
    // The third robot's rails are vertical (each its own foot, bar, joint and offset): the
    // closed form of vertical rails.
    RobotParameters p = perturbed_parameters(seed);
    if (seed == 3)
      for (LegOverrides& o : p.leg_overrides) o.rail_direction.reset();
    const Robot robot(p);
    {
      const Vector3 rpy = as_built_orientations()[seed - 1];
      const double step = kOracleStep, spacing = 10.0;
      const Workspace w = compute_workspace(robot, rpy, step);
      const FixedOrientation o(robot, rpy);
      double sampled = 0.0;
      int columns = 0, missed = 0, compared = 0;
      for (int j = w.grid.j_min; j <= w.grid.j_max; ++j)
        for (int i = w.grid.i_min; i <= w.grid.i_max; ++i) {
          const double x = i * step, y = j * step;
          if (outside_base_hexagon(robot, Vector3(x, y, 0.0)) > 0.0) continue;
          const CheckedColumn s = check_column(robot, rpy, x, y, spacing);
          const ColumnInterval c = column_interval(o, x, y);
          ASSERT_LE(s.runs, 1) << "not one interval at " << x << ", " << y;
          sampled += s.length * step * step;
          if (s.runs == 0) {
            missed += c.length() > 0.0;
            EXPECT_LT(c.length(), spacing) << x << ", " << y;
            continue;
          }
          ++columns;
          // Where the sampling saw the column, its length to the bisection's precision.
          EXPECT_NEAR(c.length(), s.length, 1e-6) << "seed " << seed << " at " << x << ", " << y;
          ++compared;
        }
      ASSERT_GT(compared, 100 * (45.0 / step) * (45.0 / step));
      EXPECT_LT(missed, columns / 20);
      EXPECT_NEAR(w.volume, sampled, missed * spacing * step * step + 1e-9 * w.volume)
          << "seed " << seed << " orientation " << rpy.transpose();
    }
  }
}

// The grid points inside are exactly those check_pose accepts, for a perturbed robot, the same
// with vertical rails (each its own foot, bar, joint and offset: the closed form of vertical
// rails) and robots with one rail tilted by 0.15 and 0.2 rad (check_pose at every point of the
// grid's box).
TEST(WorkspaceAsBuilt, GridPointsInsideAreExactlyThoseThePoseCheckAccepts) {
  RobotParameters vertical = perturbed_parameters(6);
  for (LegOverrides& o : vertical.leg_overrides) o.rail_direction.reset();
  int k = 0;
  for (const RobotParameters& p :
       {perturbed_parameters(3), vertical, tilted_parameters(1, 0.15), tilted_parameters(4, -0.2)}) {
    const Robot robot(p);
    ++k;
    for (const Vector3& rpy : {as_built_orientations()[k % 3], as_built_orientations()[(k + 1) % 3]}) {
      const double step = kOracleStep;
      const Workspace w = compute_workspace(robot, rpy, step);
      const PointByPointWorkspace by_point = workspace_by_point_check(robot, rpy, step);
      ASSERT_GT(by_point.points, 1000 * (45.0 / step) * (45.0 / step) * (45.0 / step)) << rpy.transpose();
      EXPECT_EQ(w.points, by_point.points) << rpy.transpose();
      std::int64_t agree = 0;
      for (const WorkspaceColumn& c : w.columns)
        for (int k = c.k_first; k <= c.k_last; ++k) agree += by_point.inside[by_point.index(c.i, c.j, k)];
      EXPECT_EQ(agree, by_point.points) << rpy.transpose();
    }
  }
}

// Spelling the symmetric values out as each leg's own gives the symmetric robot's workspace to
// the last bit; an encoder offset alone relabels the readings and the rails' ends alike, so it
// changes neither the volume nor any point; a tilted rail does change the workspace.
TEST(WorkspaceAsBuilt, SymmetricValuesSpelledOutAndEncoderOffsetsGiveTheSymmetricWorkspace) {
  const Robot nominal;
  RobotParameters spelled;
  RobotParameters offsets;
  for (int i = 0; i < kLegs; ++i) {
    LegOverrides& o = spelled.leg_overrides[static_cast<std::size_t>(i)];
    o.rail_point = nominal.rail_feet_W()[i];
    o.rail_direction = Vector3(0.0, 0.0, 2.5);
    o.bar_length = spelled.bar_length;
    o.platform_joint = nominal.joints_P()[i];
    o.encoder_offset = 0.0;
    offsets.leg_overrides[static_cast<std::size_t>(i)].encoder_offset = 0.75 * i - 2.0;
  }
  const Robot robot(spelled), offset(offsets), tilted(tilted_parameters(2, 0.05));
  ASSERT_TRUE(robot.has_symmetric_legs());
  for (const Vector3& rpy : as_built_orientations()) {
    const Workspace a = compute_workspace(nominal, rpy, 40.0), b = compute_workspace(robot, rpy, 40.0);
    EXPECT_EQ(a.volume, b.volume);
    EXPECT_EQ(a.points, b.points);
    EXPECT_EQ(a.max_condition.value, b.max_condition.value);
    EXPECT_EQ(a.max_condition.position, b.max_condition.position);
    EXPECT_EQ(a.min_abs_det.value, b.min_abs_det.value);
    EXPECT_EQ(a.bounds_min, b.bounds_min);
    EXPECT_EQ(a.bounds_max, b.bounds_max);
    const Workspace c = compute_workspace(offset, rpy, 40.0);
    EXPECT_NEAR(c.volume, a.volume, 1e-9 * a.volume);
    EXPECT_EQ(c.points, a.points);
    EXPECT_NEAR(c.max_condition.value, a.max_condition.value, 1e-9 * a.max_condition.value);
    const Workspace t = compute_workspace(tilted, rpy, 40.0);
    EXPECT_GT(std::abs(t.volume - a.volume), 1e-3 * a.volume) << rpy.transpose();
  }
}

// With a tilted rail Phi_q changes along a column, and the workspace's worst condition number
// is the largest of the SVD's over every grid point inside (JacobianAnalysis at each).
TEST(WorkspaceAsBuilt, TiltedRailsWorstConditionIsTheLargestOverEveryPointInside) {
  const Robot robot(tilted_parameters(0, 0.15));
  const Vector3 rpy = as_built_orientations()[1];
  const double step = 50.0;
  const Workspace w = compute_workspace(robot, rpy, step);
  ASSERT_FALSE(w.empty());
  double largest = 0.0, smallest_det = std::numeric_limits<double>::infinity();
  bool varies = false;
  for (const WorkspaceColumn& c : w.columns) {
    double first = 0.0;
    for (int k = c.k_first; k <= c.k_last; ++k) {
      const Pose q(c.i * step, c.j * step, k * step, rpy[0], rpy[1], rpy[2]);
      const std::optional<JacobianAnalysis> a = analyse_jacobian(robot, inverse_kinematics(robot, q));
      ASSERT_TRUE(a.has_value());
      largest = std::max(largest, a->phi_q_condition_number);
      smallest_det = std::min(smallest_det, std::abs(a->scaled_det_phi_q));
      if (k == c.k_first) first = a->phi_q_condition_number;
      varies = varies || std::abs(a->phi_q_condition_number - first) > 1e-3 * first;
      EXPECT_NEAR(grid_point_conditioning(robot, w, c, k).condition, a->phi_q_condition_number,
                  1e-8 * a->phi_q_condition_number);
    }
  }
  EXPECT_TRUE(varies) << "Phi_q should change along a column with a tilted rail";
  EXPECT_NEAR(w.max_condition.value, largest, 1e-9 * largest);
  EXPECT_NEAR(w.min_abs_det.value, smallest_det, 1e-9 * smallest_det);
}

// The boundary mesh of a tilted robot encloses the volume under its columns (summed on a 4 mm
// grid; to the mesh's own resolution, as for the symmetric robot in workspace_test.cpp), and
// each vertex's condition number is the SVD's at that vertex.
TEST(WorkspaceAsBuilt, TiltedRobotsBoundaryEnclosesItsVolume) {
  const Robot robot(tilted_parameters(3, 0.15));
  const Vector3 rpy = as_built_orientations()[1];
  const FixedOrientation o(robot, rpy);
  double volume = 0.0;
  const double h = 4.0;
  for (double x = -960.0; x <= 960.0; x += h)
    for (double y = -960.0; y <= 960.0; y += h) volume += column_interval(o, x, y).length() * h * h;
  const WorkspaceBoundary b = workspace_boundary(robot, rpy, 12.0);
  ASSERT_FALSE(b.empty());
  EXPECT_NEAR(b.enclosed_volume(), volume, 5e-3 * volume);
  for (std::size_t k = 0; k < b.vertices_W.size(); k += 97) {
    const Vector3& p = b.vertices_W[k];
    const IkResult ik = inverse_kinematics(robot, Pose(p.x(), p.y(), p.z(), rpy[0], rpy[1], rpy[2]));
    if (!(ik.radicand.minCoeff() > 1e-6)) continue;  // on condition 1's wall, where Jac is undefined
    EXPECT_NEAR(b.condition[k], phi_q_condition_number(robot, ik), 1e-8 * b.condition[k]) << k;
  }
}

// The singularity scan samples each column at one height, true only for vertical rails: it
// refuses a tilted robot, naming the leg, and still scans a perturbed robot with vertical rails.
TEST(WorkspaceAsBuilt, SingularityScanRefusesATiltedRailNamingTheLeg) {
  const std::optional<std::string> why = find_scan_option_error(Robot(tilted_parameters(4, 0.01)), {});
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("leg 5"), std::string::npos) << *why;
  EXPECT_THROW(scan_singularities(Robot(tilted_parameters(4, 0.01))), std::invalid_argument);
  RobotParameters vertical = perturbed_parameters(4);
  for (LegOverrides& o : vertical.leg_overrides) o.rail_direction.reset();
  EXPECT_FALSE(find_scan_option_error(Robot(vertical), {}).has_value());
}

// Bar-rail clearances with every rail tilted (by up to 0.18 rad) against a brute-force search over points of the bar
// and of the rail as built (from P_i along a_i for h_g).
TEST(WorkspaceAsBuilt, BarRailClearanceFollowsTheTiltedRail) {
  RobotParameters p = perturbed_parameters(5);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> tilt(-0.13, 0.13);
  for (LegOverrides& o : p.leg_overrides) o.rail_direction = Vector3(tilt(rng), tilt(rng), 1.0);
  const Robot robot(p);
  std::uniform_real_distribution<double> xy(-250.0, 250.0), z(350.0, 800.0), angle(-0.3, 0.3);
  int checked = 0;
  for (int n = 0; n < 40; ++n) {
    const Pose q(xy(rng), xy(rng), z(rng), angle(rng), angle(rng), angle(rng));
    const IkResult ik = inverse_kinematics(robot, q);
    if (!ik.reachable()) continue;
    ++checked;
    double best = std::numeric_limits<double>::infinity();
    constexpr int kSteps = 400;
    for (int i = 0; i < kLegs; ++i)
      for (int j = 0; j < kLegs; ++j) {
        if (i == j) continue;
        const Leg& rail = robot.leg(j);
        const Vector3 s = robot.leg(i).slider_point_W(ik.z[i]);
        for (int a = 0; a <= kSteps; ++a) {
          const Vector3 on_bar = s + (ik.p_WB[i] - s) * (static_cast<double>(a) / kSteps);
          // The closest point of the rail's segment to this point of the bar, in closed form.
          const double t =
              std::clamp((on_bar - rail.rail_point_W).dot(rail.rail_direction_W), 0.0, robot.parameters().rail_length);
          best = std::min(best, (on_bar - (rail.rail_point_W + t * rail.rail_direction_W)).norm());
        }
      }
    const double d = clearances(robot, ik).bar_rail.distance;
    EXPECT_LE(d, best + 1e-9) << n;
    // Half a bar step (at most 1000 / 400 / 2 mm) from the closest point of the bar.
    EXPECT_NEAR(d, best, 1.3) << n;
  }
  EXPECT_GT(checked, 20);
}

}  // namespace
}  // namespace hexaglide
