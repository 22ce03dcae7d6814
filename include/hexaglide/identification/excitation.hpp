#pragma once
/// The excitation trajectory of an identification (docs/model.md "Identification"; Swevers et
/// al. 1997): a finite Fourier series per pose coordinate, at rest at the reference pose at its
/// start and end, chosen to make the stacked base regressor well conditioned while the check
/// of the robot's limits judges it feasible.
#include <optional>
#include <string>
#include <vector>

#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/progress.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide {

/// The default number of harmonics, and the default period of the series' fundamental (s):
/// harmonics up to 1 Hz.
inline constexpr int kDefaultExcitationHarmonics = 5;
inline constexpr double kExcitationPeriod = 5.0;

/// q(t) = q_ref + sum_{k=1..K} a_jk sin(k w t) + b_jk (cos(k w t) - 1) per pose coordinate j,
/// with sum_k k a_jk = 0 and sum_k k^2 b_jk = 0 (at rest at t = 0 and at every period's end).
class FourierExcitation {
 public:
  /// `period` (s, > 0), `harmonics` K >= 2, every coefficient zero.
  FourierExcitation(double period, int harmonics, const Pose& centre = reference_pose());
  int harmonics() const { return harmonics_; }
  double period() const { return period_; }
  /// The free coefficients: 6 coordinates x 2 (K - 1) (the constraints take one of each
  /// series): a_j2..a_jK, b_j2..b_jK per coordinate (a_j1 and b_j1 follow from the constraints).
  int free_coefficients() const { return 12 * (harmonics_ - 1); }
  void set_free(const Eigen::VectorXd& c);
  const Eigen::VectorXd& free() const { return free_; }
  /// The pose, its first and second derivatives (pose coordinates per s, per s^2) at t.
  Pose pose(double t) const;
  Vector6 velocity(double t) const;
  Vector6 acceleration_of_coordinates(double t) const;

 private:
  double coefficient_a(int j, int k) const;
  double coefficient_b(int j, int k) const;
  double period_;
  int harmonics_;
  Pose centre_;
  Eigen::VectorXd free_;
};

struct ExcitationOptions {
  double duration = 20.0;  ///< s; a whole number of periods (the period shrinks to fit if needed)
  int harmonics = kDefaultExcitationHarmonics;
  double rate = 1000.0;  ///< samples per second of the trajectory written
  unsigned seed = 1;     ///< of the optimisation's random directions
  /// The optimisation's budget: candidate series judged (each scaled to the limits first), so
  /// that the plan does not depend on the machine's speed.
  int max_evaluations = 600;
  /// The largest use of every limit the plan allows at its samples (the margin for what the
  /// check's finer sampling finds between them).
  double max_use = 0.9;
};

struct ExcitationPlan {
  bool found = false;   ///< a feasible excitation was found
  std::string message;  ///< why not, when not
  double period = 0.0;
  FourierExcitation series{kExcitationPeriod, kDefaultExcitationHarmonics};
  std::vector<double> t;  ///< duration * rate + 1 samples
  std::vector<Pose> q;
  double condition_number = 0.0;  ///< of the stacked base regressor along the samples
  bool feasible = false;          ///< the trajectory check's verdict on the samples
  int evaluations = 0;
};

/// The excitation of `robot` for options (docs/model.md "Identification").
/// `progress`: told the candidates judged so far of max_evaluations ("excitation: candidates").
ExcitationPlan plan_excitation(const Robot& robot, const ExcitationOptions& options = {},
                               const ProgressSink& progress = {});

}  // namespace hexaglide
