// Parameter sets that make no robot are named by their JSON key (docs/interface.md "Robot parameters").
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "hexaglide/model/robot.hpp"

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

TEST(RobotParameters, TheBallsKeysAreNamed) {
  const BallParameters d;
  EXPECT_EQ(d.radius, 20.0);  // a solid steel ball of 40 mm diameter
  EXPECT_EQ(d.mass, 0.263);
  EXPECT_EQ(d.inertia_ratio, 0.4);
  EXPECT_EQ(d.friction, 0.3);
  EXPECT_EQ(d.rolling_resistance, 0.0);
  EXPECT_EQ(PlatformParameters{}.thickness, 0.0);
  RobotParameters p;
  p.ball.radius = 0;
  EXPECT_EQ(key_of_error(p), "ball.radius");
  p = {};
  p.ball.mass = -0.1;
  EXPECT_EQ(key_of_error(p), "ball.mass");
  p = {};
  p.ball.mass = std::numeric_limits<double>::infinity();
  EXPECT_EQ(key_of_error(p), "ball.mass");
  p = {};
  p.ball.inertia_ratio = 0.7;  // more than a thin shell's 2/3
  EXPECT_EQ(key_of_error(p), "ball.inertia_ratio");
  p = {};
  p.ball.inertia_ratio = 2.0 / 3.0;  // a ping-pong ball is fine
  EXPECT_EQ(key_of_error(p), "");
  p = {};
  p.ball.friction = 0;
  EXPECT_EQ(key_of_error(p), "ball.friction");
  p = {};
  p.ball.rolling_resistance = -0.01;
  EXPECT_EQ(key_of_error(p), "ball.rolling_resistance");
  p = {};
  p.platform.thickness = -1;
  EXPECT_EQ(key_of_error(p), "platform.thickness");
  p = {};
  p.platform.thickness = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(key_of_error(p), "platform.thickness");
  // Larger than the plate: the face's inscribed circle has radius h_1 / 2 = 137.74 mm.
  p = {};
  p.ball.radius = 137.8;
  const std::optional<ParameterError> e = find_parameter_error(p);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->key, "ball.radius");
  EXPECT_NE(e->message.find("larger than the plate"), std::string::npos) << e->message;
  p.ball.radius = 137.7;
  EXPECT_EQ(key_of_error(p), "");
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
