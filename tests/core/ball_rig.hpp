#pragma once
// The ball controller's rig as the closed-loop tests set it up: the thesis' robot, the robot's
// ball on its plate, a camera's options and that camera ticking at the controller's 1 kHz, and
// the reference controller for them (ball/ball_controller_test.cpp, no_allocation_test.cpp).
#include "hexaglide/ball/ball.hpp"
#include "hexaglide/ball/camera.hpp"
#include "hexaglide/ball/controller.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide::testing {

struct BallRig {
  static constexpr double kTick = 0.001;  // s, BallControllerOptions::tick

  explicit BallRig(const CameraOptions& options = {}) : camera_options(options), camera(camera_options, kTick) {}
  BallRig(const BallRig&) = delete;  // the model and the camera were made from this rig's members
  BallRig& operator=(const BallRig&) = delete;

  /// The reference controller on this rig's robot and camera.
  BallController controller(const BallControllerOptions& options = {}) const {
    return BallController(robot, options, camera_options);
  }

  const Robot robot;
  const BallModel model{robot};
  const CameraOptions camera_options;
  BallCamera camera;
};

}  // namespace hexaglide::testing
