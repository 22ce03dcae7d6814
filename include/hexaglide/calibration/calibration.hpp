#pragma once
/// Calibration: the machine as built from measured static poses (docs/model.md "Calibration:
/// the geometry from measurements"): the inverse-kinematic residuals of whole poses, or the
/// forward-kinematic residuals of targets, solved by Levenberg-Marquardt, with the
/// identifiability of every parameter combination, the covariance and the fit's verdict.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hexaglide/calibration/geometry_parameters.hpp"
#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/robot.hpp"
#include "hexaglide/model/types.hpp"

namespace hexaglide {

/// One static measurement: the six slider readings and what the instrument saw, either the
/// platform frame's whole pose or one target's position (world frame, mm).
struct CalibrationMeasurement {
  SliderHeights z;
  std::optional<Pose> pose;            ///< the measured pose (whole-pose instruments); else a target
  int target = 0;                      ///< the target's id (any integer; the same id is the same target)
  Vector3 p_target = Vector3::Zero();  ///< the target's measured position (mm)
};

/// The instrument's noise: the standard deviation of each measured position coordinate (mm)
/// and of each measured roll-pitch-yaw angle (rad); both > 0 (the residuals' weights).
struct MeasurementNoise {
  double position = 0.01;
  double angle = 5e-5;
};

/// The default parameter groups: every group of the catalogue but the platform joints' z'
/// (docs/model.md "Calibration"; 48 parameters: see default_calibration_parameters).
std::vector<GeometryParameter> default_calibration_parameters();

struct CalibrationOptions {
  std::vector<GeometryParameter> parameters = default_calibration_parameters();
  MeasurementNoise noise;
  /// A prior standard deviation per parameter (same order; empty: no prior; +infinity: none on
  /// that one). It adds (theta - nominal) / sd to the residuals and raises the identifiability
  /// threshold to the prior's weight along each combination.
  std::vector<double> prior_sd;
  /// A combination is unidentifiable when its singular value of the column-scaled weighted
  /// Jacobian is below this times the largest.
  double relative_threshold = 1e-8;
  int max_iterations = 100;
};

/// A combination of parameters the measurements cannot determine: a right singular vector of
/// the column-scaled identification Jacobian whose singular value is below the threshold.
struct UnidentifiableCombination {
  /// The parameters with the largest weights in it (|weight| >= a tenth of the largest),
  /// largest first; the names of the targets' coordinates are "targets.<id>.x" etc.
  std::vector<std::pair<std::string, double>> weights;
  double singular_value = 0.0;  ///< relative to the largest singular value
};

struct ParameterEstimate {
  GeometryParameter parameter;
  double nominal = 0.0;
  double identified = 0.0;
  std::optional<double> sd;  ///< nothing for a parameter left at its nominal value
};

struct ParameterCorrelation {
  int a = 0, b = 0;  ///< indices into CalibrationResult::parameters
  double correlation = 0.0;
};

/// Residual sizes (RMS over the measurements and coordinates): whole poses as the pose error
/// they amount to (position mm, angle rad, per coordinate), targets as position mm (angle NaN).
struct ResidualRms {
  double position = 0.0;
  double angle = 0.0;
};

enum class CalibrationStatus {
  solved,
  invalid_input,          ///< no measurement, a parameter twice, noise not > 0, prior of wrong size
  too_few_measurements,   ///< fewer residuals than unknowns
  mixed_measurements,     ///< whole poses and targets in one set
  unreachable_pose,       ///< a measured pose the nominal robot cannot reach, or at a singularity
  no_forward_kinematics,  ///< the readings of a target measurement have no pose (FK failed)
};

struct CalibrationResult {
  CalibrationStatus status = CalibrationStatus::invalid_input;
  std::string message;   ///< what went wrong, for a status other than solved
  int measurement = -1;  ///< the measurement concerned (0-based), where there is one

  /// The nominal robot's parameters with every identified value written into leg_overrides.
  RobotParameters identified_robot;
  std::vector<ParameterEstimate> parameters;
  /// Each target's identified platform-frame position t'_k (mm), by id, ascending.
  std::vector<std::pair<int, Vector3>> targets;
  std::vector<UnidentifiableCombination> unidentifiable;
  std::vector<ParameterCorrelation> correlated;  ///< |correlation| > 0.9
  bool whole_poses = true;
  ResidualRms rms_before, rms_after;
  /// Per measurement: the size of its residual before and after (the pose error's position
  /// part in mm for whole poses; the target's distance in mm for targets).
  std::vector<double> residual_before, residual_after;
  double chi_square_per_dof = 0.0;
  int degrees_of_freedom = 0;
  /// Largest over smallest singular value of the column-scaled weighted Jacobian on the
  /// identifiable subspace.
  double condition_number = 0.0;
  /// chi-square per degree of freedom <= 4: the residuals are within twice the noise.
  bool model_explains = false;
  int iterations = 0;

  bool solved() const { return status == CalibrationStatus::solved; }
};

/// Identifies options.parameters (and each target's t'_k) from the measurements on `nominal`
/// (docs/model.md "Calibration"). Whole-pose residuals are the readings IK predicts at the
/// measured pose minus the readings, weighted by the pose noise mapped through dz/dq; target
/// residuals are the target FK predicts minus the measured one, over the position noise.
/// Unidentifiable combinations are left at their nominal values (a parameter of each fixed).
CalibrationResult calibrate(const Robot& nominal, std::span<const CalibrationMeasurement> measurements,
                            const CalibrationOptions& options = {});

/// The RMS of the residuals of `measurements` on `robot` (validation): as rms_after, with the
/// targets' t'_k of `targets` (a target not among them: NaN). Nothing when a pose is
/// unreachable or FK fails.
std::optional<ResidualRms> calibration_residual_rms(const Robot& robot,
                                                    std::span<const CalibrationMeasurement> measurements,
                                                    std::span<const std::pair<int, Vector3>> targets);

}  // namespace hexaglide
