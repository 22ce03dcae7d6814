#pragma once
/// Several poses of one robot side by side (small multiples, `fk_all.png`): every panel in the
/// same perspective view and at the same scale, so that the poses compare at a glance.
#include <string>
#include <vector>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/kinematics/pose.hpp"

namespace hexaglide::render {

/// One panel: the robot at `pose` (ik = inverse_kinematics(robot, pose), reachable), captioned.
struct RobotPanel {
  Pose pose;
  IkResult ik;
  std::string caption;  ///< one line under the panel's number
};

/// What draw_robot_panels draws.
struct RobotPanels {
  std::string title;
  std::string subtitle;
  std::vector<RobotPanel> panels;  ///< at least one
  std::vector<std::string> notes;  ///< lines under the panels (what is not drawn, and why)
};

}  // namespace hexaglide::render
