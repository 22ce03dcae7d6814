#include "hexaglide/calibration/calibration_plan.hpp"

#include <cmath>
#include <random>

#include "calibration/identifiability.hpp"
#include "hexaglide/feasibility/limits.hpp"
#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"

namespace hexaglide {
namespace {

/// The weighted reading sensitivity W S of a whole-pose measurement at q (calibrate's
/// weighting: the pose error over the noise), or nothing away from where it is defined.
std::optional<Eigen::MatrixXd> weighted_sensitivity(const Robot& robot, const Pose& q,
                                                    std::span<const GeometryParameter> parameters,
                                                    const MeasurementNoise& noise) {
  const IkResult ik = inverse_kinematics(robot, q);
  if (!ik.intersects() || !(ik.radicand.array() > 0.0).all()) return std::nullopt;
  const std::optional<Matrix6> jinv = inverse_jacobian(robot, ik);
  if (!jinv) return std::nullopt;
  const Eigen::PartialPivLU<Matrix6> lu(slider_height_derivative(*jinv, q));
  const Vector6 inverse_sd(1.0 / noise.position, 1.0 / noise.position, 1.0 / noise.position, 1.0 / noise.angle,
                           1.0 / noise.angle, 1.0 / noise.angle);
  return Eigen::MatrixXd(inverse_sd.asDiagonal() * lu.solve(reading_sensitivity(robot, q, parameters)));
}

/// Every limit's use at most this: the robot as built is not the nominal one (encoder zeros a
/// few millimetres off), so a pose at a limit of the nominal robot may be past it on the real
/// one. On the rails 2% is 15 mm of the default 750 mm half-length.
constexpr double kLimitMargin = 0.98;

bool within_limits(const LimitEvaluator& limits, const Pose& q) {
  const LimitUses uses = limits.pose_uses(q);
  for (int k = 0; k < kLimitCount; ++k) {
    const double use = uses[static_cast<std::size_t>(k)].use;
    if (exceeds(limit_at(k), use / kLimitMargin)) return false;
  }
  return true;
}

}  // namespace

CalibrationPlan plan_calibration(const Robot& robot, int count, const CalibrationPlanOptions& options) {
  CalibrationPlan plan;
  const LimitEvaluator limits(robot);
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double reach = robot.parameters().base_radius;
  std::vector<Pose> poses;
  std::vector<Eigen::MatrixXd> A;
  const int attempts = 50 * options.candidates;
  for (int k = 0; k < attempts && static_cast<int>(poses.size()) < options.candidates; ++k) {
    const Pose q(0.5 * reach * unit(rng), 0.5 * reach * unit(rng), 0.5 * robot.rail_top() * (1.0 + unit(rng)),
                 options.max_tilt * unit(rng), options.max_tilt * unit(rng), options.max_yaw * unit(rng));
    if (!within_limits(limits, q)) continue;
    std::optional<Eigen::MatrixXd> a = weighted_sensitivity(robot, q, options.parameters, options.noise);
    if (!a || !a->allFinite()) continue;
    poses.push_back(q);
    A.push_back(std::move(*a));
  }
  plan.candidates = static_cast<int>(poses.size());
  if (poses.empty() || count <= 0) return plan;
  const Eigen::Index n = static_cast<Eigen::Index>(options.parameters.size());
  // Columns scaled to a unit RMS per candidate, so that the small start (a millionth of one
  // pose's information) weighs every parameter alike.
  Eigen::VectorXd scale = Eigen::VectorXd::Zero(n);
  for (const Eigen::MatrixXd& a : A) scale += a.colwise().squaredNorm().transpose();
  scale = (scale / static_cast<double>(A.size())).cwiseSqrt();
  for (Eigen::Index j = 0; j < n; ++j)
    if (!(scale[j] > 0.0)) scale[j] = 1.0;
  for (Eigen::MatrixXd& a : A) a = a * scale.cwiseInverse().asDiagonal();
  Eigen::MatrixXd information_inverse = Eigen::MatrixXd::Identity(n, n) * 1e6;
  std::vector<bool> taken(poses.size(), false);
  Eigen::MatrixXd chosen(0, n);
  for (int pick = 0; pick < count && pick < static_cast<int>(poses.size()); ++pick) {
    // log det(M + A^T A) = log det M + log det(I + A M^-1 A^T): the 6 x 6 determinant decides.
    double best = -INFINITY;
    std::size_t best_k = 0;
    for (std::size_t k = 0; k < poses.size(); ++k) {
      if (taken[k]) continue;
      const Eigen::MatrixXd B = A[k] * information_inverse;
      const Matrix6 G = Matrix6::Identity() + B * A[k].transpose();
      const double gain = G.llt().matrixLLT().diagonal().array().log().sum();
      if (gain > best) {
        best = gain;
        best_k = k;
      }
    }
    taken[best_k] = true;
    const Eigen::MatrixXd& a = A[best_k];
    const Eigen::MatrixXd B = a * information_inverse;
    const Matrix6 G = Matrix6::Identity() + B * a.transpose();
    information_inverse -= B.transpose() * G.llt().solve(B);  // Woodbury
    plan.poses.push_back(poses[best_k]);
    plan.readings.push_back(inverse_kinematics(robot, poses[best_k]).z);
    chosen.conservativeResize(chosen.rows() + 6, n);
    chosen.bottomRows(6) = a * scale.asDiagonal();
  }
  const Eigen::VectorXd no_prior = Eigen::VectorXd::Zero(n);
  const calibration_detail::Identifiability analysis =
      calibration_detail::analyse_identifiability(chosen, no_prior, CalibrationOptions{}.relative_threshold);
  plan.condition_number = analysis.condition_number;
  const Eigen::MatrixXd cov = calibration_detail::free_covariance(chosen, no_prior, analysis, 1.0);
  plan.predicted_sd.assign(static_cast<std::size_t>(n), std::nullopt);
  for (const int j : analysis.free) plan.predicted_sd[static_cast<std::size_t>(j)] = std::sqrt(cov(j, j));
  return plan;
}

SimulatedMeasurements simulate_measurements(const Robot& truth, std::span<const Pose> poses,
                                            const MeasurementNoise& noise, std::uint32_t seed,
                                            std::span<const Vector3> targets_P) {
  SimulatedMeasurements out;
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (std::size_t m = 0; m < poses.size(); ++m) {
    const Pose& q = poses[m];
    const IkResult ik = inverse_kinematics(truth, q);
    if (!ik.reachable()) {
      out.unreachable = static_cast<int>(m);
      out.measurements.clear();
      return out;
    }
    if (targets_P.empty()) {
      CalibrationMeasurement meas;
      meas.z = ik.z;
      Pose measured = q;
      for (int c = 0; c < 6; ++c) measured[c] += (c < 3 ? noise.position : noise.angle) * normal(rng);
      meas.pose = measured;
      out.measurements.push_back(meas);
      continue;
    }
    for (std::size_t k = 0; k < targets_P.size(); ++k) {
      CalibrationMeasurement meas;
      meas.z = ik.z;
      meas.target = static_cast<int>(k) + 1;
      meas.p_target = ik.p_WC + ik.R_WP * targets_P[k];
      for (int c = 0; c < 3; ++c) meas.p_target[c] += noise.position * normal(rng);
      out.measurements.push_back(meas);
    }
  }
  return out;
}

}  // namespace hexaglide
