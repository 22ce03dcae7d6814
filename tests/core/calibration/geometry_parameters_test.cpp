// The parameters of the machine as built (docs/model.md "The machine as built", "Calibration"):
// their names round-trip, setting one changes that one only, and reading_sensitivity's analytic
// derivative agrees with central differences of inverse kinematics on perturbed robots.
#include "hexaglide/calibration/geometry_parameters.hpp"

#include <gtest/gtest.h>

#include "central_difference.hpp"
#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "perturbed_robot.hpp"

namespace hexaglide {
namespace {

std::vector<GeometryParameter> every_parameter() { return parameters_of(kGeometryGroups); }

TEST(GeometryParameters, NamesRoundTripAndCountNinePerLeg) {
  const std::vector<GeometryParameter> all = every_parameter();
  ASSERT_EQ(all.size(), 54u);
  for (const GeometryParameter& p : all) {
    const std::optional<GeometryParameter> back = parameter_named(parameter_name(p));
    ASSERT_TRUE(back.has_value()) << parameter_name(p);
    EXPECT_EQ(*back, p);
  }
  EXPECT_EQ(parameter_name({2, GeometryGroup::bar_length, 0}), "legs.3.bar_length");
  EXPECT_EQ(parameter_name({0, GeometryGroup::rail_point, 1}), "legs.1.rail_point.y");
  EXPECT_EQ(parameter_name({5, GeometryGroup::platform_joint, 2}), "legs.6.platform_joint.z");
  for (const char* bad : {"legs.0.bar_length", "legs.7.bar_length", "legs.3.bar_length.x", "legs.3.rail_point",
                          "legs.3.rail_point.z", "legs.3.barlength", "bar_length", "legs.3", "legs.x.bar_length"})
    EXPECT_FALSE(parameter_named(bad).has_value()) << bad;
}

TEST(GeometryParameters, SettingOneChangesThatOneOnly) {
  const RobotParameters base = test::perturbed_robot_parameters(7);
  const Robot robot(base);
  const std::vector<GeometryParameter> all = every_parameter();
  for (const GeometryParameter& changed : all) {
    RobotParameters p = base;
    const double value = parameter_value(robot, changed) + 0.01;
    set_parameter(p, robot, changed, value);
    const Robot after(p);
    for (const GeometryParameter& other : all) {
      const double expected = other == changed ? value : parameter_value(robot, other);
      EXPECT_NEAR(parameter_value(after, other), expected, 1e-12)
          << parameter_name(other) << " after setting " << parameter_name(changed);
    }
  }
}

TEST(GeometryParameters, TheSymmetricRobotsValuesAreTheDrawingsAndSettingThemBackChangesNothing) {
  const Robot nominal;
  RobotParameters p;
  for (const GeometryParameter& q : every_parameter()) set_parameter(p, nominal, q, parameter_value(nominal, q));
  const Robot spelled(p);
  EXPECT_TRUE(spelled.has_symmetric_legs());
  EXPECT_TRUE(spelled.has_vertical_rails());
  EXPECT_EQ(parameter_value(nominal, {0, GeometryGroup::rail_direction, 0}), 0.0);
  EXPECT_EQ(parameter_value(nominal, {3, GeometryGroup::bar_length, 0}), 1000.0);
}

TEST(GeometryParameters, ReadingSensitivityIsTheCentralDifferenceOfInverseKinematics) {
  const std::vector<GeometryParameter> all = every_parameter();
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    // Tilts ten times the spec's, so that the rail direction's terms are not negligible.
    test::PerturbationScales scales;
    scales.rail_tilt = 0.03;
    const RobotParameters base = test::perturbed_robot_parameters(seed, {}, 1.0, scales);
    const Robot robot(base);
    for (const Pose& q :
         {Pose(0, 0, 400, 0, 0, 0), Pose(200, 100, 400, 0.5, 0, 0), Pose(-150, 80, 650, 0.2, -0.3, 0.4)}) {
      ASSERT_TRUE(inverse_kinematics(robot, q).intersects());
      const Eigen::Matrix<double, 6, Eigen::Dynamic> analytic = reading_sensitivity(robot, q, all);
      for (std::size_t k = 0; k < all.size(); ++k) {
        const double h = all[k].group == GeometryGroup::rail_direction ? 1e-6 : 1e-4;
        const auto readings = [&](double value) {
          RobotParameters changed = base;
          set_parameter(changed, robot, all[k], value);
          return Vector6(inverse_kinematics(Robot(changed), q).z);
        };
        const Vector6 difference = testing::central_difference(readings, parameter_value(robot, all[k]), h);
        for (int i = 0; i < kLegs; ++i)
          EXPECT_NEAR(analytic(i, static_cast<Eigen::Index>(k)), difference[i], 2e-6 * (1.0 + std::abs(difference[i])))
              << parameter_name(all[k]) << ", reading " << i + 1 << ", seed " << seed;
      }
    }
  }
}

}  // namespace
}  // namespace hexaglide
