// Parameter sets that make no robot are named by their JSON key (interface.md "Robot parameters").
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "hexaglide/robot.hpp"

namespace hexaglide {
namespace {

std::string key_of_error(const RobotParameters& p) {
  const std::optional<ParameterError> e = find_parameter_error(p);
  return e ? e->key : "";
}

TEST(RobotParameters, ThesisDefaultsMakeARobot) {
  EXPECT_FALSE(find_parameter_error(RobotParameters{}).has_value());
  EXPECT_DOUBLE_EQ(RobotParameters{}.platform.circumradius, (2.0 / 3.0) * std::sqrt(170755.2));
}

TEST(RobotParameters, EachAbsurdValueIsNamed) {
  RobotParameters p;
  p.bar_length = -1000;
  EXPECT_EQ(key_of_error(p), "bar_length");
  p = {};
  p.platform.mass = 0;
  EXPECT_EQ(key_of_error(p), "platform.mass");
  p = {};
  p.rail_bottom = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(key_of_error(p), "rail_bottom");
  p = {};
  p.gravity = -9.81;
  EXPECT_EQ(key_of_error(p), "gravity");
  p = {};
  p.rail_offset = 500;  // past the middle of the 959 mm hexagon side: the rail pair would cross
  EXPECT_EQ(key_of_error(p), "rail_offset");
  p = {};
  p.platform.short_bar_position = 300;  // past the middle of the 477 mm triangle side
  EXPECT_EQ(key_of_error(p), "platform.short_bar_position");
  p = {};
  p.platform.circumradius = 900;  // wider than the base
  EXPECT_EQ(key_of_error(p), "platform.circumradius");
  p = {};
  p.bar_length = 300;  // the level, centred platform's joints are ~653 mm from their rails
  EXPECT_EQ(key_of_error(p), "bar_length");
}

TEST(RobotParameters, ConstructorRefusesWithTheKey) {
  RobotParameters p;
  p.rail_length = 0;
  try {
    const Robot robot(p);
    FAIL() << "accepted a zero rail length";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "rail_length: must be positive");
  }
}

}  // namespace
}  // namespace hexaglide
