#pragma once
/// Before calibrating: which poses to measure (a greedy D-optimal plan), and what an
/// instrument would measure on a given robot (docs/model.md "Calibration", planning).
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "hexaglide/calibration/calibration.hpp"

namespace hexaglide {

struct CalibrationPlanOptions {
  std::vector<GeometryParameter> parameters = default_calibration_parameters();
  MeasurementNoise noise;
  /// Candidate poses drawn (inside the workspace, within the robot's limits and its
  /// max_condition_number, each limit's use at most 0.98: a margin for the robot as built)
  /// before the greedy choice.
  int candidates = 2000;
  /// The candidates' roll and pitch within +-max_tilt, yaw within +-max_yaw (rad).
  double max_tilt = 0.3;
  double max_yaw = 0.5;
  std::uint32_t seed = 1;
};

struct CalibrationPlan {
  std::vector<Pose> poses;
  std::vector<SliderHeights> readings;  ///< the nominal robot's at each pose
  /// The standard deviation each parameter would have from whole-pose measurements at these
  /// poses with the given noise (nothing for one they cannot determine).
  std::vector<std::optional<double>> predicted_sd;
  double condition_number = 0.0;  ///< of the column-scaled weighted identification Jacobian
  int candidates = 0;             ///< how many were drawn and passed
};

/// `count` poses chosen one by one from the candidates, each the one that most raises the
/// determinant of the information matrix sum W S^T S W of whole-pose measurements (D-optimal;
/// S = reading_sensitivity, W the weight of calibrate). Fewer when fewer candidates pass.
CalibrationPlan plan_calibration(const Robot& robot, int count, const CalibrationPlanOptions& options = {});

/// What an instrument would measure on `truth` at each pose: the readings of its inverse
/// kinematics (exact: the encoders' own noise is far below the instrument's) and either the
/// pose with a normal error of the noise's sizes on every coordinate (`targets_P` empty) or,
/// for each target k in turn, its position C + R t'_k with a normal error of the position
/// noise (target id k + 1). Seeded: the same seed gives the same file.
struct SimulatedMeasurements {
  std::vector<CalibrationMeasurement> measurements;
  int unreachable = -1;  ///< the first pose `truth` cannot reach (0-based), or -1
};
SimulatedMeasurements simulate_measurements(const Robot& truth, std::span<const Pose> poses,
                                            const MeasurementNoise& noise, std::uint32_t seed,
                                            std::span<const Vector3> targets_P = {});

}  // namespace hexaglide
