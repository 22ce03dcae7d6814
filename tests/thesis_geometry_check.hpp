#pragma once
// One check of every derived point of the thesis' robot against docs/model.md's tables, for the
// default robot (tests/core) and for the example robot file of docs/interface.md "Robot parameters" (tests/app).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hexaglide/model/robot.hpp"
#include "thesis_values.hpp"

namespace hexaglide::thesis {

/// Expects the base vertices, the rail feet, the rails' ends, the platform joints and their angles, the short-bar
/// roots, the platform's side and circumradius, the bar length, the mass and gravity of
/// `robot` to be docs/model.md's (to the 4 decimals of its tables).
inline void expect_thesis_geometry(const Robot& robot) {
  for (int i = 0; i < kLegs; ++i) {
    // V_i = r_b (cos t_i, sin t_i, 0), t_i = 60 deg i - 90 deg, r_b = 959 mm.
    const double t = (60.0 * (i + 1) - 90.0) * std::numbers::pi / 180.0;
    EXPECT_NEAR((robot.base_vertices_W()[i] - 959.0 * Vector3(std::cos(t), std::sin(t), 0.0)).norm(), 0.0, 1e-9)
        << "vertex " << i + 1;
    const Vector3& g = robot.rail_feet_W()[i];
    EXPECT_NEAR(g.x(), kRailFeet[i][0], 5e-5) << "rail " << i + 1;
    EXPECT_NEAR(g.y(), kRailFeet[i][1], 5e-5) << "rail " << i + 1;
    EXPECT_EQ(g.z(), 300.0) << "rail " << i + 1;
    const Vector3& b = robot.joints_P()[i];
    EXPECT_NEAR(b.x(), kJoints[i][0], 5e-5) << "leg " << i + 1;
    EXPECT_NEAR(b.y(), kJoints[i][1], 5e-5) << "leg " << i + 1;
    EXPECT_EQ(b.z(), 0.0) << "leg " << i + 1;
    double phi = std::atan2(b.y(), b.x()) * 180.0 / std::numbers::pi;
    if (phi < -90.0) phi += 360.0;
    EXPECT_NEAR(phi, kJoints[i][2], 5e-5) << "leg " << i + 1;
    EXPECT_NEAR(robot.short_bar_roots_P()[i].norm(), kShortBarRootRadius, 5e-5) << "leg " << i + 1;
  }
  EXPECT_EQ(robot.rail_bottom(), 300.0);
  EXPECT_EQ(robot.rail_top(), 1800.0);
  EXPECT_EQ(robot.bar_length(0), 1000.0);
  EXPECT_NEAR(robot.joint_radius(), kJointRadius, 5e-5);
  EXPECT_NEAR(robot.platform_side(), kPlatformSide, 5e-5);
  EXPECT_NEAR(robot.parameters().platform.circumradius, kCircumradius, 1e-6);
  EXPECT_NEAR(robot.corners_P()[0].norm(), kCircumradius, 1e-6);
  EXPECT_EQ(robot.parameters().platform.mass, 3.0);
  EXPECT_EQ(robot.parameters().gravity, 9.81);
}

}  // namespace hexaglide::thesis
