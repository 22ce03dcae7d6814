#pragma once
/// The motor behind each actuator (docs/model.md "Motors"): a rotary motor turning a screw of
/// lead L through a gear of ratio G, so that the slider moves L / G per motor revolution.
#include "hexaglide/model/robot.hpp"

namespace hexaglide {

/// What one motor does at one instant.
struct MotorLoad {
  double torque = 0.0;  ///< N m, positive turning the slider down (along a_i)
  double speed = 0.0;   ///< rpm, positive turning the slider down
};

/// The motor's torque and speed for actuator force tau (N, positive down) on a slider moving at
/// lambda_dot (mm/s) with acceleration lambda_ddot (mm/s^2), both positive down:
///   speed = 60 G lambda_dot / L,  torque = J_r alpha_m + tau L / (2 pi G) / eta when the motor
///   drives the slider (tau lambda_dot >= 0, holding included), x eta when the slider drives it,
/// with alpha_m = 2 pi G lambda_ddot / L the rotor's acceleration (L in m for the torque).
/// Precondition: drive.screw_lead holds a value.
MotorLoad motor_load(const DriveParameters& drive, double tau, double lambda_dot, double lambda_ddot);

/// The motor's radians per metre of slider travel, 2 pi G / L (L in m). Precondition:
/// drive.screw_lead holds a value.
double motor_radians_per_metre(const DriveParameters& drive);

}  // namespace hexaglide
