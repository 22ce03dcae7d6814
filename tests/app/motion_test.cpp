// The video's there-and-back motion: ends, turn, zero velocity at all three.
#include "commands/kinematics/motion.hpp"

#include <numbers>

#include <gtest/gtest.h>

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
  for (double tau : {0.0, 0.5, 1.0}) {
    const Vector6 velocity = (there_and_back(from, to, tau + h) - there_and_back(from, to, tau - h)) / (2 * h);
    EXPECT_LE(velocity.norm(), 1e-6) << "tau = " << tau;
  }
  // At a quarter the speed is the largest: ds/dtau = pi sin(2 pi tau) = pi.
  const Vector6 v = (there_and_back(from, to, 0.25 + h) - there_and_back(from, to, 0.25 - h)) / (2 * h);
  EXPECT_NEAR(v.norm(), std::numbers::pi * (to - from).norm(), 1e-4);
}

TEST(Motion, FramePhaseSpansZeroToOne) {
  EXPECT_DOUBLE_EQ(frame_phase(0, 60), 0.0);
  EXPECT_DOUBLE_EQ(frame_phase(59, 60), 1.0);
  EXPECT_DOUBLE_EQ(frame_phase(0, 1), 0.0);
}

}  // namespace
}  // namespace hexaglide::app
