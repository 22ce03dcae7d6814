#include "hexaglide/dynamics/drive.hpp"

#include <numbers>

#include "hexaglide/model/units.hpp"

namespace hexaglide {

double motor_radians_per_metre(const DriveParameters& drive) {
  return 2.0 * std::numbers::pi * drive.gear_ratio / (*drive.screw_lead / kMmPerM);
}

MotorLoad motor_load(const DriveParameters& drive, double tau, double lambda_dot, double lambda_ddot) {
  const double g = drive.gear_ratio;
  const double radians_per_m = motor_radians_per_metre(drive);
  const double load = tau / radians_per_m;
  // The screw and gear lose (1 - eta) of the power that flows through them, whichever way.
  const double through_drive = tau * lambda_dot >= 0.0 ? load / drive.efficiency : load * drive.efficiency;
  const double alpha_m = radians_per_m * lambda_ddot / kMmPerM;
  return MotorLoad{drive.rotor_inertia * alpha_m + through_drive, 60.0 * g * lambda_dot / *drive.screw_lead};
}

}  // namespace hexaglide
