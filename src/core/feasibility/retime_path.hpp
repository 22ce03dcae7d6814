#pragma once
// The retiming's path and what its motion costs at a point (internal to the core; docs/model.md
// "Retiming"): q(s) through the rows, s the original time, and at a path point the slider
// velocity and acceleration and the friction-free actuator force as functions of the path
// speed and acceleration.
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide::detail {

/// q(s) through the rows (t_k, q_k): on each interval the cubic Hermite polynomial with the
/// rows' poses and the feasibility check's row velocities (row_estimates.hpp), so that the
/// path is C1 and passes through every row; its second derivative jumps at the rows.
///
/// The retiming parametrises it by sigma, a length along it: d sigma / ds = rho(s) =
/// sqrt(|p'|^2 + (s_2 |r'|)^2 + rho_0^2), p the centre's position, r the roll-pitch-yaw angles
/// scaled by the joint radius s_2, rho_0 a millionth of the largest |q'| of the rows. Where
/// the input nearly stops without turning back (every slider almost still at once), s_dot
/// would have to spike a thousandfold; sigma_dot does not, and the path's direction per unit
/// sigma hardly turns, so that a grid uniform in sigma and a constant sigma_ddot on each
/// interval can follow the fastest motion there, the sliders at full speed (with rho_0 a
/// thousandth, the direction turned within a row's interval and the sliders slowed to a
/// sixteenth). rho_0 keeps rho away from 0 where the path truly stops (at rest at an end).
class RetimePath {
 public:
  /// Preconditions: at least 2 rows, t strictly increasing, q finite; `joint_radius` > 0.
  RetimePath(std::span<const double> t, std::span<const Pose> q, double joint_radius);

  /// The pose and its first and second derivatives in s on interval `piece` (which holds s:
  /// at a row, the interval names the side).
  void at(std::size_t piece, double s, Vector6& q, Vector6& q1, Vector6& q2) const;
  /// The interval that holds s, the later one at a row (the last at the path's end).
  std::size_t piece_of(double s) const;
  const std::vector<double>& rows_t() const { return t_; }
  /// Whether the path rests at its first (last) row: that row's velocity at most a
  /// ten-thousandth of the fastest row's, or 1e-6 (then exactly 0 on the path).
  bool rests_at_start() const { return rests_at_start_; }
  bool rests_at_end() const { return rests_at_end_; }
  std::size_t rows() const { return t_.size(); }

  /// rho and d rho / ds for q' and q'' (one side of a row).
  double rate(const Vector6& q1) const;
  double rate_slope(const Vector6& q1, const Vector6& q2) const;
  /// rho at s on interval `piece`.
  double rate_at(std::size_t piece, double s) const;
  /// The length in sigma from a to b, both on interval `piece` (adaptive Gauss-Legendre).
  double sigma_between(std::size_t piece, double a, double b) const;
  /// sigma at each row.
  const std::vector<double>& rows_sigma() const { return sigma_; }

  /// Where the path turns back or nearly stops: a local minimum of |q'| inside a piece, below
  /// half of |q'| at both its rows, or an end where it rests. Within about `scale` of it (in s:
  /// the rate there over |q''|) rho doubles; where the path turns back that is rho_0's scale,
  /// far below a row interval, and the grid needs points there at every scale (grid_of).
  struct Turn {
    double s;
    std::size_t piece;
    double scale;
  };
  const std::vector<Turn>& turns() const { return turns_; }

 private:
  struct Estimate {
    Vector6 velocity = Vector6::Zero(), acceleration = Vector6::Zero();
  };
  /// |q'|^2 in the path's metric.
  double square_norm(const Vector6& v) const;
  std::vector<double> t_;
  std::vector<Vector6> q_;
  std::vector<Estimate> e_;
  double joint_radius_;
  double rho0_squared_ = 1.0;
  double fastest_rate_ = 0.0;  ///< the largest |q'| of the rows
  bool rests_at_start_ = false, rests_at_end_ = false;
  std::vector<double> sigma_;  ///< at the rows
  std::vector<Turn> turns_;
  /// The local minima of |q'| inside `piece` (the roots of d|q'|^2/ds, a cubic) into turns_.
  void add_turns(std::size_t piece);
  Turn turn_at(std::size_t piece, double s) const;
};

/// The motion's cost on one side of a path point (the second derivative of the path differs
/// from one side of a row to the other): slider acceleration lambda' u + lambda'' x and
/// friction-free actuator force a u + b x + c, with u = s_ddot and x = s_dot^2.
struct PathSide {
  Vector6 lambda2 = Vector6::Zero();  ///< lambda'' (mm per unit sigma^2), positive down
  Vector6 b = Vector6::Zero();        ///< N per unit (d sigma/dt)^2
};

/// A grid point of the path: s and sigma, its pose, and the coefficients of its motion at both
/// sides, per unit of sigma (RetimePath): u = sigma_ddot, x = sigma_dot^2.
struct PathPoint {
  double s = 0.0;
  double sigma = 0.0;
  double rate = 1.0;  ///< d sigma / ds
  std::size_t left_piece = 0, right_piece = 0;
  Pose q;
  Vector6 lambda1 = Vector6::Zero();  ///< lambda' (mm per unit sigma), the slider velocity, positive down
  Vector6 a = Vector6::Zero();        ///< N per unit d^2 sigma/dt^2
  Vector6 c = Vector6::Zero();        ///< N: the static forces (the weight)
  PathSide left, right;
  /// The share of each limit the point may use: 1, lowered by what the re-check found past it.
  double scale = 1.0;
};

/// The slider velocities per unit path speed inside a grid interval, at a quarter, half and
/// three quarters of it: where x = s_dot^2 moves linearly from one end to the other, the
/// speed limit lambda'^2 x <= v^2 need not hold between the ends (near a point where the path
/// rests, lambda' grows from 0 while x falls from its largest), so it is held at these too.
struct IntervalInside {
  /// Where: s at a quarter, half and three quarters of the interval; `at` their share of its
  /// sigma.
  static constexpr std::array<double, 3> kAt{0.25, 0.5, 0.75};
  std::array<double, 3> at{0.25, 0.5, 0.75};
  std::array<Vector6, 3> lambda1{};
};

/// sigma at s between grid points a and b (values and slopes rho at both): the cubic with those,
/// its error the fourth power of the interval. Precondition: a.s <= s <= b.s.
double sigma_between_points(double s, double s_a, double sigma_a, double rate_a, double s_b, double sigma_b,
                            double rate_b);

/// The inside of the interval from point `from` to point `to` (consecutive, on one piece),
/// per unit of sigma.
IntervalInside interval_inside(const Robot& robot, const RetimePath& path, const PathPoint& from, const PathPoint& to);

/// The coefficients at s, whose sigma is `sigma` (between the two intervals at a row), from the
/// inverse dynamics of
/// `frictionless` (the robot with its rail friction taken off: friction is added at each
/// point's own speed) at (s_dot, s_ddot) = (0, 0), (0, 1) and (1, 0) on each side: the dynamics
/// are linear in the acceleration and quadratic in the velocity. Nothing where the dynamics
/// have no answer (a bar horizontal, a direct singularity).
std::optional<PathPoint> path_point(const Robot& frictionless, const RetimePath& path, double s, double sigma);

}  // namespace hexaglide::detail
