// The pose error that tolerances buy (docs/accuracy.md): its linear model at a pose, its map
// over a constant-orientation workspace, and the Monte Carlo check of the linearisation.
#include "hexaglide/calibration/accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/workspace/workspace.hpp"

namespace hexaglide {

namespace {

/// RMS and 3-sigma worst of a 3-D error of covariance `c` (docs/accuracy.md "The figures").
void summarise(const Matrix3& c, double& rms, double& worst) {
  Eigen::SelfAdjointEigenSolver<Matrix3> eigen;
  eigen.computeDirect(c, Eigen::EigenvaluesOnly);
  rms = std::sqrt(std::max(0.0, c.trace()));
  worst = 3.0 * std::sqrt(std::max(0.0, eigen.eigenvalues()(2)));
}

}  // namespace

PoseErrorModel::PoseErrorModel(const Robot& robot, const Tolerances& tolerances)
    : robot_(robot),
      tolerances_(tolerances),
      readings_(6, static_cast<Eigen::Index>(tolerances.parameters.size())),
      weighted_(6, static_cast<Eigen::Index>(tolerances.parameters.size())) {}

std::optional<PoseError> PoseErrorModel::evaluate(const Pose& q) {
  const IkResult ik = inverse_kinematics(robot_, q);
  const std::optional<Matrix6> jinv = inverse_jacobian(robot_, ik);
  if (!jinv || at_direct_singularity(robot_, ik)) return std::nullopt;
  // With the readings held, -Jinv dq + dz/dtheta dtheta = 0 (docs/accuracy.md "The model").
  reading_sensitivity(robot_, ik, tolerances_.parameters, readings_);
  const Eigen::PartialPivLU<Matrix6> lu(*jinv);
  weighted_.noalias() = lu.solve(readings_);
  for (Eigen::Index k = 0; k < weighted_.cols(); ++k) weighted_.col(k) *= tolerances_.sd[static_cast<std::size_t>(k)];
  PoseError e;
  const Matrix3 position = weighted_.topRows<3>() * weighted_.topRows<3>().transpose();
  const Matrix3 angle = weighted_.bottomRows<3>() * weighted_.bottomRows<3>().transpose();
  summarise(position, e.position_rms, e.position_worst);
  summarise(angle, e.angle_rms, e.angle_worst);
  return e;
}

AccuracyMap map_accuracy(const Robot& robot, const Tolerances& tolerances, const Vector3& rpy, double step,
                         const ProgressSink& progress) {
  const Workspace w = compute_workspace(robot, rpy, step, progress);
  AccuracyMap map;
  map.orientation = rpy;
  map.step = step;
  map.points.reserve(static_cast<std::size_t>(w.points));
  Eigen::VectorXd contribution = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(tolerances.parameters.size()));
  PoseErrorModel model(robot, tolerances);
  double position_sum = 0.0, angle_sum = 0.0;
  std::int64_t done = 0;
  for (const WorkspaceColumn& c : w.columns) {
    if (progress) progress({"accuracy: grid points", done, w.points});
    done += c.points();
    for (int k = c.k_first; k <= c.k_last; ++k) {
      const Pose q(c.i * step, c.j * step, k * step, rpy[0], rpy[1], rpy[2]);
      const std::optional<PoseError> e = model.evaluate(q);
      if (!e) {
        ++map.singular;
        continue;
      }
      const bool first = map.points.empty();
      map.points.push_back({q.position(), *e});
      position_sum += e->position_rms * e->position_rms;
      angle_sum += e->angle_rms * e->angle_rms;
      contribution += model.weighted_sensitivity().topRows<3>().colwise().squaredNorm().transpose();
      if (first || e->position_worst > map.position_worst.value) map.position_worst = {e->position_worst, q};
      if (first || e->angle_worst > map.angle_worst.value) map.angle_worst = {e->angle_worst, q};
    }
  }
  if (!map.points.empty()) {
    const double n = static_cast<double>(map.points.size());
    map.position_rms = std::sqrt(position_sum / n);
    map.angle_rms = std::sqrt(angle_sum / n);
    contribution /= n;
  }
  map.position_contribution.assign(contribution.data(), contribution.data() + contribution.size());
  return map;
}

MonteCarloPoseError monte_carlo_pose_error(const Robot& robot, const Tolerances& tolerances, const Pose& q, int draws,
                                           std::uint32_t seed) {
  MonteCarloPoseError out;
  out.draws = draws;
  const SliderHeights z = inverse_kinematics(robot, q).z;  // what the controller commands
  const Matrix3 R = platform_rotation(q);
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  FkOptions options;
  options.initial_pose = q;
  FkResult fk;
  double position_sum = 0.0, angle_sum = 0.0;
  for (int d = 0; d < draws; ++d) {
    RobotParameters p = robot.parameters();
    for (std::size_t k = 0; k < tolerances.parameters.size(); ++k) {
      const GeometryParameter& parameter = tolerances.parameters[k];
      set_parameter(p, robot, parameter, parameter_value(robot, parameter) + tolerances.sd[k] * normal(rng));
    }
    std::optional<Robot> machine;
    try {
      machine.emplace(p);
    } catch (const std::invalid_argument&) {
      continue;  // errors so large that they make no robot (a bar too short to reach its rail)
    }
    solve_forward_kinematics(*machine, z, options, fk);
    if (fk.status != FkStatus::converged) continue;
    ++out.solved;
    position_sum += (fk.pose.position() - q.position()).squaredNorm();
    const double angle = Eigen::AngleAxisd(platform_rotation(fk.pose) * R.transpose()).angle();
    angle_sum += angle * angle;
  }
  if (out.solved > 0) {
    out.position_rms = std::sqrt(position_sum / out.solved);
    out.angle_rms = std::sqrt(angle_sum / out.solved);
  }
  return out;
}

}  // namespace hexaglide
