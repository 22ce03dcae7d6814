#pragma once
/// Dynamic identification (docs/model.md "Identification: masses and friction from a logged
/// motion"): the stacked regressor of a logged motion reduced to its base parameters by QR
/// with column pivoting, solved by weighted least squares, with standard deviations.
#include <array>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/QR>

#include "hexaglide/identification/dynamic_parameters.hpp"
#include "hexaglide/identification/log_motion.hpp"

namespace hexaglide {

/// Every parameter of theta, in catalogue order.
std::vector<int> all_dynamic_parameters();

struct IdentificationOptions {
  /// The parameters identified (indices of theta); the others are held at the robot's values.
  std::vector<int> parameters = all_dynamic_parameters();
  /// A parameter is not separable when its column (scaled to unit length) has less than this
  /// of its length outside the span of the base columns chosen before it.
  double separability_threshold = 1e-3;
};

/// A base parameter: a combination sum_k weight_k theta_k of identified parameters that the
/// motion determines, with the base column's parameter first (weight 1).
struct BaseParameter {
  std::vector<std::pair<int, double>> terms;
  std::string name;  ///< e.g. "legs.3.slider_mass + 0.5 legs.3.bar_mass"
  double identified = 0.0;
  double sd = 0.0;
  double true_value(const DynamicParameterVector& theta) const;  ///< the combination of theta
};

enum class IdentificationStatus {
  solved,
  invalid_input,    ///< no parameter, one twice or out of range, sizes that differ, a force not finite
  too_few_samples,  ///< fewer force rows than identified parameters
  singular_pose,    ///< a sample where the regressor is undefined (Jinv or Phi_q)
  no_robot,         ///< the identified theta makes no robot (with_dynamic_parameters)
};

struct IdentificationResult {
  IdentificationStatus status = IdentificationStatus::invalid_input;
  std::string message;
  int sample = -1;

  std::vector<BaseParameter> base;
  /// Identified parameters the motion cannot determine separately: each either moves no force
  /// at all or is a combination of base columns; held at the robot's value (and so folded
  /// into the base parameters that absorb it).
  std::vector<int> not_separable;
  /// Identified parameters the motion excites too little to determine: a base parameter whose
  /// standard deviation would be more than half its scale (dynamic_parameter_scale); held at
  /// the robot's value, and not folded into any combination.
  std::vector<int> not_determined;
  /// The robot's theta with the base parameters solved for their first parameter, the rest
  /// at the robot's values: it predicts the log's forces as the base parameters do.
  DynamicParameterVector theta = DynamicParameterVector::Zero();
  RobotParameters identified_robot;
  /// Per leg, the noise of its forces estimated from the ordinary least-squares residuals
  /// (N): the weights of the weighted solve.
  Vector6 force_sd = Vector6::Zero();
  double residual_rms = 0.0;      ///< of the forces (N), over every sample and leg
  double condition_number = 0.0;  ///< of the stacked base regressor, columns scaled to unit length
  int samples = 0;

  bool solved() const { return status == IdentificationStatus::solved; }
};

/// Identifies options.parameters from the forces (N, id's sign convention) logged along
/// `motion` on `robot` (whose geometry is taken as known and whose values hold the parameters
/// not identified). No allocation per sample beyond the stacked regressor.
IdentificationResult identify_dynamics(const Robot& robot, const LoggedMotion& motion, std::span<const Vector6> forces,
                                       const IdentificationOptions& options = {});

/// The stacked regressor of a motion for the parameters identified, factored once: each leg's
/// rows by a Householder QR. A log's forces are then identified without recomputing the
/// regressor (several logs along one motion, a Monte Carlo over noise draws).
struct FactoredRegressor {
  std::vector<int> parameters;  ///< identified, in catalogue order
  int samples = 0;
  std::array<Eigen::HouseholderQR<Eigen::MatrixXd>, kLegs> legs;  ///< samples x parameters each
  std::vector<Vector6> held_forces;  ///< the forces of the parameters not identified, at the robot's values
  Eigen::VectorXd column_norm;       ///< of each column of the stacked regressor
  int singular_sample = -1;          ///< >= 0: the regressor is undefined at that sample (nothing else set)
};

/// The factored regressor of `motion` on `robot` for `parameters` (valid indices, each once).
FactoredRegressor factor_regressor(const Robot& robot, const LoggedMotion& motion, std::span<const int> parameters);

/// identify_dynamics on a regressor already factored (its robot `robot`).
IdentificationResult identify_dynamics(const Robot& robot, const FactoredRegressor& factored,
                                       std::span<const Vector6> forces, double separability_threshold = 1e-3);

/// The forces `robot` predicts along `motion` (inverse dynamics, actuator_loads), or nothing
/// (with `sample` set) where a sample has none.
std::optional<std::vector<Vector6>> predicted_forces(const Robot& robot, const LoggedMotion& motion,
                                                     int* sample = nullptr);

/// The RMS over every sample and leg of measured minus predicted forces (N).
double force_rms(std::span<const Vector6> measured, std::span<const Vector6> predicted);

/// The condition number of the stacked regressor of `motion` reduced to its base columns, each
/// column scaled to unit length (what identify_dynamics reports), for the parameters given;
/// +infinity where a sample is singular.
double base_condition_number(const Robot& robot, const LoggedMotion& motion, std::span<const int> parameters,
                             double separability_threshold = 1e-3);

}  // namespace hexaglide
