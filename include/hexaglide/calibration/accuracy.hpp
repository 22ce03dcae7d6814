#pragma once
/// What the tolerances of manufacture (or a calibration's standard deviations) cost in pose
/// accuracy (docs/accuracy.md): the controller
/// commands the nominal robot's readings, the machine as built has parameters theta + dtheta,
/// and the platform stops at q + dq with, to first order, dz/dq dq + dz/dtheta dtheta = 0.
#include <cstdint>
#include <optional>
#include <vector>

#include "hexaglide/calibration/geometry_parameters.hpp"
#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/progress.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide {

/// Independent errors of the parameters, each of zero mean and its standard deviation.
struct Tolerances {
  std::vector<GeometryParameter> parameters;
  /// sd[k] for parameters[k]: mm, or rad for a rail slope (to first order); positive, finite.
  std::vector<double> sd;
};

/// The pose error at one pose. The position error is that of the platform centre C (mm); the
/// angle error is the rotation angle of the platform's error rotation (rad), to first order the
/// norm of the twist's angular part (the world-frame rotation vector).
struct PoseError {
  /// sqrt(trace) of the position covariance S diag(sd^2) S^T: the RMS of |dC| (mm).
  double position_rms = 0.0;
  /// 3 sqrt(largest eigenvalue) of that covariance: the half-length of the 3-sigma ellipsoid's
  /// longest axis, the error along the worst direction that a Gaussian machine exceeds with
  /// probability 0.27% (mm).
  double position_worst = 0.0;
  /// The same two for the rotation vector (rad).
  double angle_rms = 0.0;
  double angle_worst = 0.0;
};

/// The pose error's linear model at poses of one robot for one set of tolerances: the
/// sensitivity dq/dtheta = -(dz/dq)^-1 dz/dtheta, with dz/dq = -Jinv in twist coordinates
/// (v_C, omega_W) (jacobian.hpp), so dq/dtheta = Jinv^-1 dz/dtheta (reading_sensitivity).
class PoseErrorModel {
 public:
  /// Precondition: every sd is positive and finite, as many as parameters.
  PoseErrorModel(const Robot& robot, const Tolerances& tolerances);

  /// The pose error at q; nothing when inverse_jacobian has none at q (a leg that does not reach
  /// its rail's line, a horizontal bar) or q is a direct singularity (at_direct_singularity:
  /// the error is unbounded there). No allocation.
  std::optional<PoseError> evaluate(const Pose& q);

  /// After an evaluate that returned a value: column k is parameter k's one-sigma effect on the
  /// twist, sd_k d(v_C, omega_W)/dtheta_k (mm; rad).
  const Eigen::Matrix<double, 6, Eigen::Dynamic>& weighted_sensitivity() const { return weighted_; }

  const Robot& robot() const { return robot_; }
  const Tolerances& tolerances() const { return tolerances_; }

 private:
  Robot robot_;
  Tolerances tolerances_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> readings_;  ///< dz/dtheta
  Eigen::Matrix<double, 6, Eigen::Dynamic> weighted_;
};

/// One grid point of the map.
struct AccuracyPoint {
  Vector3 position = Vector3::Zero();  ///< the platform centre (mm)
  PoseError error;
};

/// The largest value of a figure over the map, and the pose where it is.
struct AccuracyWorst {
  double value = 0.0;
  Pose pose;
};

/// The pose error over the grid points of a constant-orientation workspace (compute_workspace).
struct AccuracyMap {
  Vector3 orientation = Vector3::Zero();
  double step = 0.0;
  /// Every grid point inside but the singular ones, column by column as the workspace's.
  std::vector<AccuracyPoint> points;
  /// Grid points inside left out: direct singularities, where the error is unbounded.
  std::int64_t singular = 0;
  /// sqrt of the mean over the points of position_rms^2 (mm) and of angle_rms^2 (rad).
  double position_rms = 0.0;
  double angle_rms = 0.0;
  /// The largest position_worst and angle_worst over the points.
  AccuracyWorst position_worst, angle_worst;
  /// Per parameter (the tolerances' order): the mean over the points of its one-sigma effect's
  /// squared position norm (mm^2). They add up to position_rms^2.
  std::vector<double> position_contribution;

  bool empty() const { return points.empty(); }
};

/// The map at orientation `rpy` (rad) on the workspace grid of `step` (mm). Throws
/// std::invalid_argument as compute_workspace does (a tilted rail's column split in two, too).
/// Precondition: valid tolerances. `progress`: told compute_workspace's rows, then the grid
/// points done of the workspace's ("accuracy: grid points"), once per column.
AccuracyMap map_accuracy(const Robot& robot, const Tolerances& tolerances, const Vector3& rpy, double step,
                         const ProgressSink& progress = {});

/// The linearisation checked: the RMS pose error over machines drawn at random.
struct MonteCarloPoseError {
  int draws = 0;  ///< machines drawn
  /// Of which forward kinematics converged: the others (and draws so far off that they make
  /// no robot) are left out.
  int solved = 0;
  double position_rms = 0.0;  ///< RMS of |C_fk - C| (mm)
  double angle_rms = 0.0;     ///< RMS of the rotation angle of R_fk R^T (rad)
};

/// At pose q: `draws` machines with each parameter the robot's value plus a Gaussian error of its
/// sd (std::mt19937 from `seed`), each solved by forward kinematics from the nominal robot's
/// readings at q, starting at q. Precondition: q reachable, valid tolerances.
MonteCarloPoseError monte_carlo_pose_error(const Robot& robot, const Tolerances& tolerances, const Pose& q, int draws,
                                           std::uint32_t seed);

}  // namespace hexaglide
