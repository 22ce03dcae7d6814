// all_assembly_modes: every solution satisfies the bar equations and is a pose of the heights,
// Newton's pose is among them, the symmetric heights' solutions are closed under the robot's
// symmetries, heights no pose has give a complete empty answer, bad input is refused; a mode
// with the pitch at pi/2 or a bar nearly horizontal is kept (it is told from the other root on
// its own box), a zero whose bar is horizontal to within rounding makes the answer not
// complete, and so does a floating-point unit set to flush subnormals to zero.
#include "hexaglide/certify/assembly_modes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "long_rotation.hpp"
#include "singular_poses.hpp"

namespace hexaglide {
namespace {

/// Under the sanitizers the searches take ten times as long: the longest three skip themselves
/// there (the thesis' heights test runs the same code).
#ifdef HEXAGLIDE_TESTS_SANITIZED
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

/// The largest | |B_i - S_i| - l | at pose q (mm), in long double; +infinity when a slider is
/// below its joint (then q is the other root of that bar, not a pose of the heights).
long double bar_equation_error(const Robot& robot, const SliderHeights& z, const Pose& q) {
  using V = Eigen::Matrix<long double, 3, 1>;
  const Eigen::Matrix<long double, 3, 3> R = platform_rotation(q).cast<long double>();
  long double worst = 0;
  for (int i = 0; i < kLegs; ++i) {
    const V b = q.position().cast<long double>() + R * robot.joints_P()[i].cast<long double>();
    const V s(robot.rail_feet_W()[i].x(), robot.rail_feet_W()[i].y(), z[i]);
    if (s.z() < b.z()) return std::numeric_limits<long double>::infinity();
    worst = std::max(worst, std::abs((b - s).norm() - static_cast<long double>(robot.bar_length(0))));
  }
  return worst;
}

bool has_pose(const AssemblyModes& r, const Vector3& p, const Matrix3& R) {
  for (const AssemblyMode& m : r.solutions)
    if ((m.pose.position() - p).norm() < 1e-6 && (m.R_WP - R).norm() < 1e-9) return true;
  return false;
}

/// Each solution is a pose of the heights: its six bars are l long, each slider above its joint
/// (in long double; a round trip through inverse kinematics in double loses half the digits where
/// a bar is nearly horizontal). Where no bar is, inverse kinematics gives the heights back too.
void expect_solutions_of(const Robot& robot, const SliderHeights& z, const AssemblyModes& r) {
  for (const AssemblyMode& m : r.solutions) {
    EXPECT_LE(bar_equation_error(robot, z, m.pose), 1e-9L) << m.pose.transpose();
    const IkResult ik = inverse_kinematics(robot, m.pose);
    if (ik.radicand.minCoeff() > 1.0) {
      EXPECT_LE((ik.z - z).cwiseAbs().maxCoeff(), 1e-9) << m.pose.transpose();
    }
    EXPECT_LE(m.residual, 1e-9);
    EXPECT_TRUE(m.R_WP.isApprox(platform_rotation(m.pose), 1e-12));
  }
  // Distinct poses.
  for (std::size_t a = 0; a < r.solutions.size(); ++a)
    for (std::size_t b = a + 1; b < r.solutions.size(); ++b)
      EXPECT_GT((r.solutions[a].pose.position() - r.solutions[b].pose.position()).norm() +
                    (r.solutions[a].R_WP - r.solutions[b].R_WP).norm(),
                1e-3);
}

TEST(AssemblyModes, TheThesisHeightsHaveNewtonsPoseAmongProvenModes) {
  const Robot robot;
  const SliderHeights z = thesis_example_heights();
  const AssemblyModes r = all_assembly_modes(robot, z);
  ASSERT_TRUE(r.complete) << r.note;
  EXPECT_EQ(r.undecided_boxes, 0);
  expect_solutions_of(robot, z, r);
  const FkResult newton = forward_kinematics(robot, z);
  ASSERT_TRUE(newton.converged());
  EXPECT_TRUE(has_pose(r, newton.pose.position(), platform_rotation(newton.pose)));
  // Newton's is not the only one: forward kinematics alone cannot say which mode the robot is in.
  EXPECT_GE(r.solutions.size(), 2u);
  RecordProperty("modes", static_cast<int>(r.solutions.size()));
  RecordProperty("boxes", static_cast<int>(r.boxes));
}

TEST(AssemblyModes, TheReferencePosesHeightsHaveModesClosedUnderTheRobotsSymmetries) {
  // At the reference pose all six heights are equal, and the robot is symmetric under a third
  // of a turn about z and under the mirror y -> -y: the image of a solution under either has
  // the same heights (its legs permuted), so it is a solution too.
  if (kSanitized) GTEST_SKIP() << "7 s under the sanitizers";
  const Robot robot;
  const SliderHeights z = inverse_kinematics(robot, reference_pose()).z;
  const AssemblyModes r = all_assembly_modes(robot, z);
  ASSERT_TRUE(r.complete) << r.note;
  expect_solutions_of(robot, z, r);
  EXPECT_TRUE(has_pose(r, reference_pose().position(), Matrix3::Identity()));
  const Matrix3 turn = Eigen::AngleAxisd(2.0 * std::numbers::pi / 3.0, Vector3::UnitZ()).toRotationMatrix();
  const Matrix3 mirror = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();
  for (const AssemblyMode& m : r.solutions) {
    const Vector3 p = m.pose.position();
    EXPECT_TRUE(has_pose(r, turn * p, turn * m.R_WP * turn.transpose())) << m.pose.transpose();
    EXPECT_TRUE(has_pose(r, turn.transpose() * p, turn.transpose() * m.R_WP * turn)) << m.pose.transpose();
    EXPECT_TRUE(has_pose(r, mirror * p, mirror * m.R_WP * mirror)) << m.pose.transpose();
  }
  // Besides the reference pose (its own image) the modes come in orbits of three.
  EXPECT_EQ((r.solutions.size() - 1) % 3, 0u);
  EXPECT_GE(r.solutions.size(), 4u);
}

TEST(AssemblyModes, HeightsNoPoseHasGiveACompleteEmptyAnswer) {
  const Robot robot;
  // Three sliders 800 mm above the other three: no pose reaches both.
  const AssemblyModes r = all_assembly_modes(robot, SliderHeights(100, 100, 100, 900, 900, 900));
  EXPECT_TRUE(r.complete) << r.note;
  EXPECT_TRUE(r.solutions.empty());
  EXPECT_GT(r.boxes, 0);
  // So far apart that the domain is empty from the start.
  const AssemblyModes far = all_assembly_modes(robot, SliderHeights(0, 0, 0, 1e5, 1e5, 1e5));
  EXPECT_TRUE(far.complete);
  EXPECT_TRUE(far.solutions.empty());
}

TEST(AssemblyModes, TheCompletenessProofCatchesASolutionsBoxRemovedFromTheSearch) {
  if (kSanitized) GTEST_SKIP() << "6 s under the sanitizers";
  const Robot robot;
  const SliderHeights z = thesis_example_heights();
  AssemblyModeOptions o;
  o.record_leaves = true;
  const AssemblyModes r = all_assembly_modes(robot, z, o);
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(find_completeness_gap(robot, z, r, o), std::nullopt);
  const auto solution = std::find_if(r.leaves.begin(), r.leaves.end(),
                                     [](const AssemblyLeaf& l) { return l.kind == AssemblyLeaf::Kind::solution; });
  ASSERT_NE(solution, r.leaves.end());
  // The solution's box dropped from the search, as a search that skipped it would have.
  AssemblyModes dropped = r;
  dropped.leaves.erase(dropped.leaves.begin() + (solution - r.leaves.begin()));
  const std::optional<std::string> gap = find_completeness_gap(robot, z, dropped, o);
  ASSERT_TRUE(gap);
  EXPECT_NE(gap->find("not decided as the record says"), std::string::npos) << *gap;
  // Or kept but called excluded: that verdict cannot be proven again.
  AssemblyModes hidden = r;
  hidden.leaves[static_cast<std::size_t>(solution - r.leaves.begin())].kind = AssemblyLeaf::Kind::excluded;
  EXPECT_TRUE(find_completeness_gap(robot, z, hidden, o));
  // Or its mode left out of the answer.
  AssemblyModes missing = r;
  missing.solutions.clear();
  EXPECT_TRUE(find_completeness_gap(robot, z, missing, o));
}

// The heights of the reachable pose (-23.8288417, -1.54708918, 500, -0.0194159985, pi/2, 0)
// have three modes; a round trip of each proven zero through roll-pitch-yaw angles (singular at
// ry = pi/2) and inverse kinematics dropped the generating pose and still said complete.
TEST(AssemblyModes, APoseWithThePitchAtHalfPiIsAmongItsHeightsModes) {
  if (kSanitized) GTEST_SKIP() << "14 s under the sanitizers (fk_all_e2e_test runs the same search in the binary)";
  const Robot robot;
  const SliderHeights z(856.370572112266, 841.2559572784212, 1335.9402312068883, 1264.9164170971535, 1272.2063819748091,
                        1345.866982534507);
  const AssemblyModes r = all_assembly_modes(robot, z);
  ASSERT_TRUE(r.complete) << r.note;
  expect_solutions_of(robot, z, r);
  EXPECT_EQ(r.solutions.size(), 3u);
  // By rotation matrix (the angles of the mode found are ill-conditioned there).
  const Vector3 c(-23.8288417, -1.54708918, 500);
  const Matrix3 R = long_rpy_rotation(-0.0194159985L, std::numbers::pi_v<long double> / 2, 0).cast<double>();
  bool found = false;
  for (const AssemblyMode& m : r.solutions)
    found = found || ((m.pose.position() - c).norm() < 1e-5 && (m.R_WP - R).norm() < 1e-7);
  EXPECT_TRUE(found);
}

// The level pose at C = (-148.29, 314.09, 400) with bar 1 rising 1e-4 mm from its joint to its
// slider: two modes; the round trip through inverse kinematics (whose root there loses half the
// digits) dropped the generating pose.
TEST(AssemblyModes, APoseWithABarNearlyHorizontalIsAmongItsHeightsModes) {
  const Robot robot;
  const SliderHeights z(400.0001000585712, 1261.095022702349, 1224.669331785657, 1182.6356085594334, 1224.669331785657,
                        478.45941414297994);
  const AssemblyModes r = all_assembly_modes(robot, z);
  ASSERT_TRUE(r.complete) << r.note;
  expect_solutions_of(robot, z, r);
  EXPECT_EQ(r.solutions.size(), 2u);
  const auto level = std::find_if(r.solutions.begin(), r.solutions.end(), [](const AssemblyMode& m) {
    return (m.R_WP - Matrix3::Identity()).norm() < 1e-9 && std::abs(m.pose.z() - 400.0) < 1e-6;
  });
  ASSERT_NE(level, r.solutions.end());
  EXPECT_NEAR(level->pose.x(), -148.29, 0.01);
  EXPECT_NEAR(level->pose.y(), 314.09, 0.01);
  // Bar 1 rises by 1e-4 mm from its joint to its slider.
  const double rise = z[0] - (level->pose.position() + level->R_WP * robot.joints_P()[0]).z();
  EXPECT_GT(rise, 0.5e-4);
  EXPECT_LT(rise, 2e-4);
}

// A bar exactly horizontal (the radicand exactly 0): its zero's box cannot tell the slider above
// the joint from below it to within rounding. Either the box proves the slider level or above
// (a mode), or the zero is reported as undecided and the answer is not complete; it is never
// dropped in silence.
TEST(AssemblyModes, AZeroWithABarHorizontalToWithinRoundingIsNeverDroppedSilently) {
  const Robot robot;
  const std::optional<Pose> q = testing::horizontal_bar_pose(robot);
  ASSERT_TRUE(q);
  const SliderHeights z = inverse_kinematics(robot, *q).z;
  const AssemblyModes r = all_assembly_modes(robot, z);
  const Vector3 c = q->position();
  const Matrix3 R = platform_rotation(*q);
  const auto here = [&](const AssemblyMode& m) {
    return (m.pose.position() - c).norm() < 1e-6 && (m.R_WP - R).norm() < 1e-9;
  };
  const bool mode = std::any_of(r.solutions.begin(), r.solutions.end(), here);
  const bool undecided = std::any_of(r.undecided_zeros.begin(), r.undecided_zeros.end(), here);
  EXPECT_TRUE(mode || undecided) << r.note;
  if (undecided) {
    EXPECT_FALSE(r.complete);
    EXPECT_NE(r.note.find("horizontal to within rounding"), std::string::npos) << r.note;
  }
  RecordProperty("undecided", undecided ? 1 : 0);
}

#if defined(__SSE__)
// Flush-to-zero and denormals-are-zero (MXCSR bits 15 and 6), as a library may leave them: the
// rounding probe fails and the search refuses, not complete, saying why.
TEST(AssemblyModes, FlushToZeroOrDenormalsAreZeroMakeTheSearchRefuse) {
  const Robot robot;
  const unsigned saved = _mm_getcsr();
  for (const unsigned bits : {0x8000u, 0x0040u, 0x8040u}) {
    _mm_setcsr(saved | bits);
    const AssemblyModes r = all_assembly_modes(robot, thesis_example_heights());
    _mm_setcsr(saved);
    EXPECT_FALSE(r.complete) << bits;
    EXPECT_TRUE(r.unsound_arithmetic) << bits;
    EXPECT_TRUE(r.solutions.empty()) << bits;
    EXPECT_NE(r.note.find("flushes subnormal numbers to zero"), std::string::npos) << r.note;
  }
  EXPECT_EQ(_mm_getcsr(), saved);
  EXPECT_TRUE(all_assembly_modes(robot, SliderHeights(100, 100, 100, 900, 900, 900)).complete);
}
#endif

TEST(AssemblyModes, ABudgetTooSmallIsNotComplete) {
  const Robot robot;
  AssemblyModeOptions o;
  o.max_boxes = 100;
  const AssemblyModes r = all_assembly_modes(robot, thesis_example_heights(), o);
  EXPECT_FALSE(r.complete);
  EXPECT_TRUE(r.out_of_budget);
  EXPECT_GT(r.unexamined_boxes, 0);
  EXPECT_NE(r.note.find("budget"), std::string::npos);
}

TEST(AssemblyModes, HeightsThatAreNotFiniteAreRefused) {
  const Robot robot;
  SliderHeights z = thesis_example_heights();
  z[3] = std::nan("");
  EXPECT_THROW(all_assembly_modes(robot, z), std::invalid_argument);
  ASSERT_TRUE(find_assembly_mode_error(z, {}));
  EXPECT_NE(find_assembly_mode_error(z, {})->find("slider 4"), std::string::npos);
  z[3] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(find_assembly_mode_error(z, {}));
  // Finite but so far that a millimetre is below the doubles' spacing.
  z[3] = 1e300;
  ASSERT_TRUE(find_assembly_mode_error(z, {}));
  EXPECT_NE(find_assembly_mode_error(z, {})->find("within 1e6 mm"), std::string::npos);
  z[3] = -2e6;
  EXPECT_TRUE(find_assembly_mode_error(z, {}));
  z[3] = 1e6;
  EXPECT_FALSE(find_assembly_mode_error(z, {}));
}

}  // namespace
}  // namespace hexaglide
