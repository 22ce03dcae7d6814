#pragma once
/// The weighted residuals of calibration and their Jacobian in the unknowns x = (theta, t'_1,
/// ..., t'_K) (docs/model.md "Calibration"): what the solver (calibration_solve.cpp, Ceres)
/// and the identifiability analysis share. Private to the core.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "hexaglide/calibration/calibration.hpp"

namespace hexaglide::calibration_detail {

/// The measurements with what stays fixed during the fit: for whole poses, each one's weight
/// W_m = Sigma^(-1/2) (dz/dq)^-1 (dz/dq at the nominal robot: the residual in readings mapped to
/// the pose error it amounts to, over the pose noise; its change with sub-millimetre parameters is
/// second order); for targets, the target index of each and the initial t'_k.
class IdentificationModel {
 public:
  /// Fails (status and message in `error`) for a pose the nominal robot cannot reach.
  IdentificationModel(const Robot& nominal, std::span<const CalibrationMeasurement> measurements,
                      std::span<const GeometryParameter> parameters, const MeasurementNoise& noise,
                      CalibrationResult& error, bool& ok);

  int parameter_count() const { return static_cast<int>(parameters_.size()); }
  int unknown_count() const { return parameter_count() + 3 * static_cast<int>(target_ids_.size()); }
  int residual_count() const { return static_cast<int>(measurements_.size()) * (whole_poses_ ? 6 : 3); }
  int residuals_per_measurement() const { return whole_poses_ ? 6 : 3; }
  bool whole_poses() const { return whole_poses_; }
  const std::vector<int>& target_ids() const { return target_ids_; }
  /// The nominal unknowns: theta nominal, t'_k from the nominal FK poses.
  const Eigen::VectorXd& x0() const { return x0_; }
  /// The name of unknown j: a parameter's, or "targets.<id>.x".
  std::string unknown_name(int j) const;

  /// The robot of the unknowns x.
  Robot robot_of(const Eigen::VectorXd& x) const;
  /// r(x) (weighted) and, when `jacobian` is given, dr/dx. False when a target's readings
  /// have no FK pose on robot_of(x) (measurement index in `failed`). `warm` holds each target
  /// measurement's last FK pose (updated).
  bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& residual, Eigen::MatrixXd* jacobian, std::vector<Pose>& warm,
                int& failed) const;
  /// The unweighted size of each measurement's residual (mm, the position part) and the sums of
  /// squares of the position and angle parts, from a weighted residual.
  void residual_sizes(const Eigen::VectorXd& residual, std::vector<double>& per_measurement, ResidualRms& rms) const;
  /// The initial FK poses of the target measurements (the nominal robot's).
  const std::vector<Pose>& initial_poses() const { return initial_poses_; }

 private:
  Robot nominal_;
  std::vector<CalibrationMeasurement> measurements_;
  std::vector<GeometryParameter> parameters_;
  MeasurementNoise noise_;
  bool whole_poses_ = true;
  std::vector<Matrix6> weights_;      // whole poses: W_m
  std::vector<Matrix6> pose_errors_;  // whole poses: (dz/dq)^-1, the residual's pose error
  std::vector<int> target_of_;        // targets: index into target_ids_
  std::vector<int> target_ids_;
  std::vector<Pose> initial_poses_;
  Eigen::VectorXd x0_;
};

}  // namespace hexaglide::calibration_detail
