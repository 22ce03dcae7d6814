// The video's there-and-back motion: ends, turn, zero velocity at all three.
#include "commands/kinematics/motion.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "central_difference.hpp"

namespace hexaglide::app {
namespace {

TEST(Motion, ThereAndBackEndsAtRest) {
  const Pose from = reference_pose();
  Pose to;
  to << 200, 100, 500, 0.3, -0.1, 0.2;
  EXPECT_LE((there_and_back(from, to, 0.0) - from).norm(), 1e-12);
  EXPECT_LE((there_and_back(from, to, 0.5) - to).norm(), 1e-12);
  EXPECT_LE((there_and_back(from, to, 1.0) - from).norm(), 1e-12);
  constexpr double h = 1e-6;
  const auto motion = [&](double tau) { return Vector6(there_and_back(from, to, tau)); };
  for (double tau : {0.0, 0.5, 1.0})
    EXPECT_TRUE(hexaglide::testing::matches_central_difference(motion, tau, h, Vector6::Zero(), 1e-6));
  // At a quarter the speed is the largest: ds/dtau = pi sin(2 pi tau) = pi, along to - from.
  EXPECT_TRUE(hexaglide::testing::matches_central_difference(motion, 0.25, h, std::numbers::pi * (to - from), 1e-4));
}

TEST(Motion, FramePhaseSpansZeroToOne) {
  EXPECT_DOUBLE_EQ(frame_phase(0, 60), 0.0);
  EXPECT_DOUBLE_EQ(frame_phase(59, 60), 1.0);
  EXPECT_DOUBLE_EQ(frame_phase(0, 1), 0.0);
}

}  // namespace
}  // namespace hexaglide::app
