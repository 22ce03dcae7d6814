#pragma once
/// Which combinations of the unknowns the measurements determine (docs/model.md
/// "Calibration", identifiability): the singular values of the column-scaled weighted
/// identification Jacobian, the unknowns to fix at their nominal values, and the covariance of
/// the rest. Private to the core.
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace hexaglide::calibration_detail {

/// One right singular vector below the threshold, in the scaled unknowns (a unit vector).
struct NullCombination {
  Eigen::VectorXd direction;
  double relative_singular_value = 0.0;
};

struct Identifiability {
  /// Scale of each unknown's column (its norm; 1 for a column of zeros).
  Eigen::VectorXd column_scale;
  std::vector<NullCombination> null_combinations;
  /// The unknowns that are solved for (rank-revealing QR's pivots), ascending; the others stay
  /// at their nominal values.
  std::vector<int> free;
  /// Largest over smallest singular value above the threshold.
  double condition_number = 0.0;
};

/// The analysis of J (weighted residuals by unknowns). `prior_weight` (one per unknown, 0 for
/// none) raises the threshold of a combination v to the prior's weight along it, |diag(w) v|
/// in the scaled unknowns.
Identifiability analyse_identifiability(const Eigen::MatrixXd& J, const Eigen::VectorXd& prior_weight,
                                        double relative_threshold);

/// The covariance of the free unknowns, s2 (J_F^T J_F + diag(w_F)^2)^-1, as a matrix over all
/// unknowns (zero rows and columns for the fixed ones).
Eigen::MatrixXd free_covariance(const Eigen::MatrixXd& J, const Eigen::VectorXd& prior_weight,
                                const Identifiability& analysis, double s2);

}  // namespace hexaglide::calibration_detail
