// Forward kinematics: the thesis' example (Fig. 4.2), both methods, and seeded round trips.
#include "hexaglide/kinematics/forward_kinematics.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "random_poses.hpp"
#include "singular_poses.hpp"

namespace hexaglide {
namespace {

TEST(ForwardKinematics, NewtonSolvesThesisExampleWithinSixSteps) {
  const Robot robot;
  const FkResult r = forward_kinematics(robot, thesis_example_heights());
  ASSERT_TRUE(r.converged()) << describe(r.status);
  EXPECT_LE(r.iterations, 6);
  ASSERT_EQ(r.errors.size(), static_cast<std::size_t>(r.iterations) + 1);
  // The figures of docs/model.md (an independent implementation): 652.05, 320.8, 34.1, 0.945, 6.6e-4.
  EXPECT_NEAR(r.errors[0], 652.05, 0.01);
  EXPECT_NEAR(r.errors[1], 320.8, 0.1);
  EXPECT_NEAR(r.errors[2], 34.1, 0.1);
  EXPECT_NEAR(r.errors[3], 0.945, 0.001);
  EXPECT_LE(r.errors.back(), 1e-9);
  EXPECT_LE((inverse_kinematics(robot, r.pose).z - thesis_example_heights()).norm(), 1e-9);
}

TEST(ForwardKinematics, SeedMethodDividesTheErrorByThree) {
  const Robot robot;
  FkOptions options;
  options.method = FkMethod::seed;
  options.tolerance = 1e-6;
  const FkResult r = forward_kinematics(robot, thesis_example_heights(), options);
  ASSERT_TRUE(r.converged()) << describe(r.status);
  EXPECT_EQ(r.iterations, 19);  // docs/model.md: 19 steps to 1e-6 mm
  EXPECT_NEAR(r.errors[4], 10.1, 0.05);
  EXPECT_NEAR(r.errors[5], 3.4, 0.05);
  // Linear convergence with ratio 1 / (1 - 1/1.5) = 3 once near the solution.
  for (std::size_t k = 4; k + 1 < r.errors.size(); ++k) EXPECT_NEAR(r.errors[k] / r.errors[k + 1], 3.0, 0.01) << k;
}

TEST(ForwardKinematics, BothMethodsAgree) {
  const Robot robot;
  FkOptions seed;
  seed.method = FkMethod::seed;
  seed.tolerance = 1e-9;
  const FkResult a = forward_kinematics(robot, thesis_example_heights());
  const FkResult b = forward_kinematics(robot, thesis_example_heights(), seed);
  ASSERT_TRUE(a.converged());
  ASSERT_TRUE(b.converged());
  EXPECT_LE((a.pose - b.pose).head<3>().norm(), 1e-6);
  EXPECT_LE((a.pose - b.pose).tail<3>().norm(), 1e-9);
}

TEST(ForwardKinematics, IterationLimitIsReported) {
  const Robot robot;
  FkOptions options;
  options.max_iterations = 2;
  const FkResult r = forward_kinematics(robot, thesis_example_heights(), options);
  EXPECT_EQ(r.status, FkStatus::max_iterations);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_EQ(r.errors.size(), 3u);
}

TEST(ForwardKinematics, UnreachableStartIsReported) {
  const Robot robot;
  FkOptions options;
  options.initial_pose[0] = 3000.0;
  EXPECT_EQ(forward_kinematics(robot, thesis_example_heights(), options).status, FkStatus::unreachable_start);
}

TEST(ForwardKinematics, NonFiniteInputIsReportedNotConverged) {
  const Robot robot;
  SliderHeights z = thesis_example_heights();
  z[2] = std::numeric_limits<double>::quiet_NaN();
  const FkResult r = forward_kinematics(robot, z);
  EXPECT_EQ(r.status, FkStatus::non_finite_input);
  EXPECT_FALSE(r.converged());
}

// IK then FK from the reference pose over 10,000 seeded random reachable poses with tilt up
// to pi/6. Failures are classified: converged to another pose with the same slider heights
// (another assembly mode: det(Phi_q) has the other sign, the solution lies across a direct
// singularity from the start) or not converged at all.
TEST(ForwardKinematics, RoundTripRecoversRandomPoses) {
  const Robot robot;
  std::mt19937_64 rng(20161);
  constexpr int kPoses = 10000;
  int recovered = 0, other_mode = 0, across_singularity = 0, not_converged = 0;
  FkResult r;
  r.errors.reserve(101);
  for (int k = 0; k < kPoses; ++k) {
    const Pose q = random_reachable_pose(robot, rng, std::numbers::pi / 6);
    const SliderHeights z = inverse_kinematics(robot, q).z;
    solve_forward_kinematics(robot, z, FkOptions{}, r);
    const bool same = (r.pose - q).head<3>().norm() <= 1e-6 && (r.pose - q).tail<3>().norm() <= 1e-9;
    if (r.converged() && same)
      ++recovered;
    else if (r.converged()) {
      ++other_mode;
      const double det_true = analyse_jacobian(robot, q)->det_phi_q;
      const double det_found = analyse_jacobian(robot, r.pose)->det_phi_q;
      if (det_true * det_found < 0.0) ++across_singularity;
    } else {
      ++not_converged;
    }
  }
  const double rate = static_cast<double>(recovered) / kPoses;
  std::printf(
      "round trip: %d/%d recovered (%.2f%%), %d converged to another assembly mode (%d with det(Phi_q) "
      "of the other sign), %d did not converge\n",
      recovered, kPoses, 100.0 * rate, other_mode, across_singularity, not_converged);
  RecordProperty("recovered", recovered);
  RecordProperty("other_assembly_mode", other_mode);
  RecordProperty("not_converged", not_converged);
  EXPECT_GE(rate, 0.99);
  EXPECT_EQ(not_converged, 0);
  EXPECT_EQ(across_singularity, other_mode) << "a failure that is not another assembly mode";
}

}  // namespace
}  // namespace hexaglide

namespace hexaglide {
namespace {

// A tolerance below what double precision reaches on the thesis' example (docs/model.md: the
// error falls to about 3e-13 mm) ends as stagnation, with the error reached, in both methods.
TEST(ForwardKinematics, ToleranceBelowThePrecisionFloorStagnates) {
  const Robot robot;
  const double floor = fk_precision_floor(robot, thesis_example_heights());
  EXPECT_GT(floor, 1e-12);
  EXPECT_LT(floor, 1e-10);
  for (FkMethod method : {FkMethod::newton, FkMethod::seed}) {
    FkOptions o;
    o.method = method;
    o.tolerance = 1e-14;
    const FkResult r = forward_kinematics(robot, thesis_example_heights(), o);
    EXPECT_EQ(r.status, FkStatus::stagnated) << describe(r.status);
    EXPECT_LE(r.errors.back(), floor);
    EXPECT_GT(r.errors.back(), o.tolerance);
    EXPECT_LT(r.iterations, o.max_iterations);
  }
}

TEST(ForwardKinematics, InvalidOptionsAreAStatus) {
  const Robot robot;
  for (double tolerance : {-1.0, std::numeric_limits<double>::quiet_NaN()}) {
    FkOptions o;
    o.tolerance = tolerance;
    EXPECT_EQ(forward_kinematics(robot, thesis_example_heights(), o).status, FkStatus::invalid_options);
  }
  FkOptions o;
  o.max_iterations = -1;
  EXPECT_EQ(forward_kinematics(robot, thesis_example_heights(), o).status, FkStatus::invalid_options);
}

TEST(ForwardKinematics, HeightsNoPoseHasAreFoundWithoutSolving) {
  const Robot robot;
  EXPECT_FALSE(find_slider_conflict(robot, thesis_example_heights()));
  SliderHeights z = thesis_example_heights();
  z[5] = 99999;
  const std::optional<SliderConflict> c = find_slider_conflict(robot, z);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->leg_b, 5);
  EXPECT_GT(c->distance, c->span);
}

}  // namespace
}  // namespace hexaglide

namespace hexaglide {
namespace {

// Every status of FkStatus is reached by one of the tests of this file or of
// non_finite_input_test.cpp (non_finite_input, invalid_options, diverged); the singular ones
// here from a start pose exactly at the singularity, where the first step cannot be taken.

/// Both methods, started at `start` towards the thesis' example, stop there with `expected`.
void expect_stop_at_start(const Pose& start, FkStatus expected) {
  const Robot robot;
  ASSERT_TRUE(inverse_kinematics(robot, start).intersects()) << start.transpose();
  FkOptions o;
  o.initial_pose = start;
  for (FkMethod method : {FkMethod::newton, FkMethod::seed}) {
    o.method = method;
    const FkResult r = forward_kinematics(robot, thesis_example_heights(), o);
    EXPECT_EQ(r.status, expected) << describe(r.status);
    EXPECT_EQ(r.iterations, 0);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_TRUE(std::isfinite(r.errors[0]));
    EXPECT_EQ(r.pose, start);
  }
}

TEST(ForwardKinematics, DirectSingularityAtTheStartIsItsOwnStatus) {
  expect_stop_at_start(testing::direct_singular_pose(Robot()), FkStatus::direct_singularity);
}

TEST(ForwardKinematics, HorizontalBarAtTheStartIsAnInverseSingularity) {
  const std::optional<Pose> flat = testing::horizontal_bar_pose(Robot());
  ASSERT_TRUE(flat.has_value());
  expect_stop_at_start(*flat, FkStatus::inverse_singularity);
}

// The bars still reach a vertical platform; its roll-pitch-yaw rates are undefined.
TEST(ForwardKinematics, RyOfHalfPiAtTheStartIsAnAngleSingularity) {
  expect_stop_at_start(Pose(0, 0, 400, 0, std::numbers::pi / 2, 0), FkStatus::angle_singularity);
}

// The reference pose's heights with slider 1 raised by 300 mm: Newton lowers the error for about
// 20 steps, to 17.28 mm, then no step along its direction lowers it inside the reachable region
// (the least error is on its edge).
TEST(ForwardKinematics, NoStepThatLowersTheErrorIsNoDescent) {
  const Robot robot;
  SliderHeights z = inverse_kinematics(robot, reference_pose()).z;
  z[0] += 300.0;
  ASSERT_FALSE(find_slider_conflict(robot, z));
  const FkResult r = forward_kinematics(robot, z);
  EXPECT_EQ(r.status, FkStatus::no_descent) << describe(r.status);
  EXPECT_GT(r.iterations, 10);
  EXPECT_LT(r.iterations, 40);
  EXPECT_NEAR(r.errors.back(), 17.2788, 1e-3);
  EXPECT_GT(r.errors.back(), fk_precision_floor(robot, z));
  for (std::size_t k = 0; k + 1 < r.errors.size(); ++k) EXPECT_LT(r.errors[k + 1], r.errors[k]) << k;
  // The thesis' method takes its first damped step out of the reachable region.
  FkOptions seed;
  seed.method = FkMethod::seed;
  const FkResult s = forward_kinematics(robot, SliderHeights(300, 1800, 300, 1800, 300, 1800), seed);
  EXPECT_EQ(s.status, FkStatus::no_descent) << describe(s.status);
  EXPECT_EQ(s.iterations, 0);
}

TEST(ForwardKinematics, EveryStatusHasItsOwnDescription) {
  std::set<std::string> seen;
  for (FkStatus s :
       {FkStatus::converged, FkStatus::max_iterations, FkStatus::direct_singularity, FkStatus::inverse_singularity,
        FkStatus::angle_singularity, FkStatus::no_descent, FkStatus::stagnated, FkStatus::diverged,
        FkStatus::unreachable_start, FkStatus::non_finite_input, FkStatus::invalid_options})
    EXPECT_TRUE(seen.insert(std::string(describe(s))).second) << describe(s);
}

}  // namespace
}  // namespace hexaglide
