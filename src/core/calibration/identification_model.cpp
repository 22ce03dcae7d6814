#include "calibration/identification_model.hpp"

#include <algorithm>
#include <cmath>

#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"

namespace hexaglide::calibration_detail {
namespace {

Matrix3 skew(const Vector3& v) {
  Matrix3 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

constexpr const char* kAxes[] = {"x", "y", "z"};

/// A pose the FK of the readings would start from: near the reference, or the last solution.
FkOptions fk_options(const Pose& start) {
  FkOptions o;
  o.initial_pose = start;
  o.tolerance = 1e-9;
  o.max_iterations = 100;
  return o;
}

}  // namespace

IdentificationModel::IdentificationModel(const Robot& nominal, std::span<const CalibrationMeasurement> measurements,
                                         std::span<const GeometryParameter> parameters, const MeasurementNoise& noise,
                                         CalibrationResult& error, bool& ok)
    : nominal_(nominal),
      measurements_(measurements.begin(), measurements.end()),
      parameters_(parameters.begin(), parameters.end()),
      noise_(noise) {
  ok = false;
  whole_poses_ = !measurements_.empty() && measurements_.front().pose.has_value();
  const Eigen::DiagonalMatrix<double, 6> inverse_sd(Vector6(1.0 / noise.position, 1.0 / noise.position,
                                                            1.0 / noise.position, 1.0 / noise.angle, 1.0 / noise.angle,
                                                            1.0 / noise.angle));
  std::vector<Vector3> target_sum;
  std::vector<int> target_count;
  for (std::size_t m = 0; m < measurements_.size(); ++m) {
    const CalibrationMeasurement& meas = measurements_[m];
    const auto fail = [&](CalibrationStatus status, const std::string& why) {
      error.status = status;
      error.measurement = static_cast<int>(m);
      error.message = why;
    };
    if (whole_poses_) {
      const IkResult ik = inverse_kinematics(nominal, *meas.pose);
      std::optional<Matrix6> jinv;
      if (ik.intersects() && (ik.radicand.array() > 0.0).all()) jinv = inverse_jacobian(nominal, ik);
      if (!jinv) {
        fail(CalibrationStatus::unreachable_pose,
             "the measured pose is out of the robot's reach (a bar cannot meet its rail)");
        return;
      }
      const Matrix6 D = slider_height_derivative(*jinv, *meas.pose);
      const Eigen::FullPivLU<Matrix6> lu(D);
      if (!lu.isInvertible() || condition_number(D) > 1e12) {
        fail(CalibrationStatus::unreachable_pose, "the measured pose is at a singularity (dz/dq is singular)");
        return;
      }
      weights_.push_back(inverse_sd * lu.inverse());
    } else {
      const FkResult fk = forward_kinematics(nominal, meas.z, fk_options(reference_pose()));
      if (!fk.converged()) {
        fail(CalibrationStatus::no_forward_kinematics,
             "the readings have no pose on the nominal robot (forward kinematics: " + std::string(describe(fk.status)) +
                 ")");
        return;
      }
      initial_poses_.push_back(fk.pose);
      auto it = std::find(target_ids_.begin(), target_ids_.end(), meas.target);
      if (it == target_ids_.end()) {
        target_ids_.push_back(meas.target);
        target_sum.push_back(Vector3::Zero());
        target_count.push_back(0);
        it = target_ids_.end() - 1;
      }
      const int k = static_cast<int>(it - target_ids_.begin());
      target_of_.push_back(k);
      // t'_k from the nominal poses: the mean of R^T (p - C), the least-squares value.
      target_sum[static_cast<std::size_t>(k)] +=
          platform_rotation(fk.pose).transpose() * (meas.p_target - fk.pose.position());
      ++target_count[static_cast<std::size_t>(k)];
    }
  }
  x0_.resize(unknown_count());
  for (int j = 0; j < parameter_count(); ++j)
    x0_[j] = parameter_value(nominal, parameters_[static_cast<std::size_t>(j)]);
  for (std::size_t k = 0; k < target_ids_.size(); ++k)
    x0_.segment<3>(parameter_count() + 3 * static_cast<int>(k)) = target_sum[k] / target_count[k];
  ok = true;
}

std::string IdentificationModel::unknown_name(int j) const {
  if (j < parameter_count()) return parameter_name(parameters_[static_cast<std::size_t>(j)]);
  const int k = (j - parameter_count()) / 3;
  return "targets." + std::to_string(target_ids_[static_cast<std::size_t>(k)]) + "." +
         kAxes[(j - parameter_count()) % 3];
}

Robot IdentificationModel::robot_of(const Eigen::VectorXd& x) const {
  RobotParameters p = nominal_.parameters();
  for (int j = 0; j < parameter_count(); ++j)
    set_parameter(p, nominal_, parameters_[static_cast<std::size_t>(j)], x[j]);
  return Robot(p);
}

bool IdentificationModel::evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& residual, Eigen::MatrixXd* jacobian,
                                   std::vector<Pose>& warm, int& failed) const {
  const Robot robot = robot_of(x);
  const int n = parameter_count();
  residual.resize(residual_count());
  if (jacobian) jacobian->setZero(residual_count(), unknown_count());
  for (std::size_t m = 0; m < measurements_.size(); ++m) {
    const CalibrationMeasurement& meas = measurements_[m];
    const int row = static_cast<int>(m) * residuals_per_measurement();
    if (whole_poses_) {
      const IkResult ik = inverse_kinematics(robot, *meas.pose);
      if (!ik.intersects() || !(ik.radicand.array() > 0.0).all()) {
        failed = static_cast<int>(m);
        return false;
      }
      residual.segment<6>(row) = weights_[m] * (ik.z - meas.z);
      if (jacobian) jacobian->block(row, 0, 6, n) = weights_[m] * reading_sensitivity(robot, *meas.pose, parameters_);
      continue;
    }
    // The pose the readings give on this robot; its derivative in theta through z(q, theta) =
    // readings: dq/dtheta = -(dz/dq)^-1 dz/dtheta.
    FkResult fk = forward_kinematics(robot, meas.z, fk_options(warm[m]));
    if (!fk.converged()) fk = forward_kinematics(robot, meas.z, fk_options(initial_poses_[m]));
    if (!fk.converged()) {
      failed = static_cast<int>(m);
      return false;
    }
    warm[m] = fk.pose;
    const int k = target_of_[m];
    const Vector3 t = x.segment<3>(n + 3 * k);
    const Matrix3 R = platform_rotation(fk.pose);
    const Vector3 Rt = R * t;
    residual.segment<3>(row) = (fk.pose.position() + Rt - meas.p_target) / noise_.position;
    if (!jacobian) continue;
    const std::optional<Matrix6> jinv = inverse_jacobian(robot, fk.ik);
    if (!jinv) {
      failed = static_cast<int>(m);
      return false;
    }
    const Matrix6 D = slider_height_derivative(*jinv, fk.pose);
    Eigen::Matrix<double, 3, 6> dp_dq;
    dp_dq << Matrix3::Identity(), -skew(Rt) * angular_velocity_map(fk.pose);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> dq_dtheta =
        -D.partialPivLu().solve(reading_sensitivity(robot, fk.pose, parameters_));
    jacobian->block(row, 0, 3, n) = dp_dq * dq_dtheta / noise_.position;
    jacobian->block<3, 3>(row, n + 3 * k) = R / noise_.position;
  }
  return true;
}

void IdentificationModel::residual_sizes(const Eigen::VectorXd& residual, std::vector<double>& per_measurement,
                                         ResidualRms& rms) const {
  per_measurement.assign(measurements_.size(), 0.0);
  double position = 0.0, angle = 0.0;
  const int per = residuals_per_measurement();
  for (std::size_t m = 0; m < measurements_.size(); ++m) {
    // The weighted residual is the pose (or target) error over the noise.
    const Vector3 dp = residual.segment<3>(static_cast<int>(m) * per) * noise_.position;
    per_measurement[m] = dp.norm();
    position += dp.squaredNorm();
    if (whole_poses_) angle += (residual.segment<3>(static_cast<int>(m) * per + 3) * noise_.angle).squaredNorm();
  }
  const double count = 3.0 * static_cast<double>(std::max<std::size_t>(measurements_.size(), 1));
  rms.position = std::sqrt(position / count);
  rms.angle = whole_poses_ ? std::sqrt(angle / count) : std::nan("");
}

}  // namespace hexaglide::calibration_detail
