// The singularity scan (thesis section 7.2): samples the region, finds where det(Phi_q)
// changes sign, bisects down to a singular pose, and refines the worst samples.
#include "hexaglide/workspace/singularity_scan.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/workspace/workspace.hpp"
#include "model/message_text.hpp"
#include "planar_region.hpp"

namespace hexaglide {

double rotation_angle(const Pose& q) {
  const Matrix3 R = platform_rotation(q);
  // atan2 of sin and cos of the angle: accurate near 0 and pi, unlike acos of the trace.
  const Vector3 axis_sin(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(0.5 * axis_sin.norm(), 0.5 * (R.trace() - 1.0));
}

bool is_singular_pose(const Robot& robot, const Pose& q) {
  PoseCheckOptions options;
  options.reject_singular = true;
  return check_pose(robot, q, options).fault == PoseFault::direct_singularity;
}

std::optional<std::string> find_scan_option_error(const Robot& robot, const SingularityScanOptions& o) {
  if (!(o.max_angle > 0.0 && o.max_angle <= std::numbers::pi))
    return "the maximum rotation angle must be in (0, pi] rad, not " + detail::short_text(o.max_angle);
  if (!(std::isfinite(o.step) && o.step > 0.0))
    return "the step must be a positive finite number of mm, not " + detail::short_text(o.step);
  if (!(workspace_column_count(robot, o.step) <= kMaxWorkspaceColumns))
    return "a step of " + detail::short_text(o.step) + " mm gives more than " +
           detail::count_text(kMaxWorkspaceColumns) + " columns";
  if (!(o.axes >= 1 && o.axes <= 100000)) return "the number of axes must be 1 to 100000";
  if (!(o.angle_spacing >= 1e-4 && o.angle_spacing <= std::numbers::pi))
    return "the angle spacing must be in [1e-4, pi] rad";
  if (!(o.search_limit >= 0.0 && o.search_limit <= std::numbers::pi)) return "the search limit must be in [0, pi] rad";
  if (!(o.refine >= 0 && o.refine <= 1000)) return "the number of refined samples must be 0 to 1000";
  // The scan's search space has no height: with vertical rails Phi_q is the same all along a
  // column (docs/model.md "Singularities"). A tilted rail's slider moves sideways as the
  // platform rises, Phi_q changes with the height, and a singular pose could lie between the
  // one height sampled and the column's ends: the scan would miss it and say the claim holds.
  for (int i = 0; i < kLegs; ++i) {
    const Vector3& a = robot.leg(i).rail_direction_W;
    if (a.x() != 0.0 || a.y() != 0.0)
      return "leg " + std::to_string(i + 1) + "'s rail is tilted (direction " + detail::short_text(a.x()) + ", " +
             detail::short_text(a.y()) + ", " + detail::short_text(a.z()) +
             "): the singularity scan samples each column of positions at one height, which holds only for "
             "vertical rails (Phi_q then does not change along it); it cannot scan this robot";
  }
  return std::nullopt;
}

namespace {

/// A point of the search space: the platform centre's (x, y) and the rotation vector (axis
/// times angle, rad). The height is not a coordinate: Phi_q does not depend on it, and each
/// evaluation takes the middle of the column's interval.
struct ScanPoint {
  double x = 0.0, y = 0.0;
  Vector3 r = Vector3::Zero();
};

Vector3 rpy_of(const Vector3& r) {
  const double angle = r.norm();
  if (angle == 0.0) return Vector3::Zero();
  return rpy_from_rotation(Eigen::AngleAxisd(angle, r / angle).toRotationMatrix());
}

/// The scaled Phi_q at one point: its determinant and (when asked) its reciprocal condition
/// number (LU estimate, the measure check_pose's reject_singular applies).
struct Evaluation {
  bool reachable = false;
  Pose pose;
  double det = 0.0;
  double rcond = 1.0;
};

/// Rotation axes spread evenly over the sphere (a Fibonacci lattice).
std::vector<Vector3> sphere_axes(int n) {
  std::vector<Vector3> axes;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / n;
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    axes.emplace_back(rho * std::cos(golden * k), rho * std::sin(golden * k), z);
  }
  return axes;
}

/// A few of the lowest values seen, with where.
class Lowest {
 public:
  explicit Lowest(int keep) : keep_(static_cast<std::size_t>(keep)) {}
  void offer(double value, const ScanPoint& p) {
    if (keep_ == 0 || (items_.size() == keep_ && !(value < items_.back().first))) return;
    if (items_.size() == keep_) items_.pop_back();
    items_.insert(std::upper_bound(items_.begin(), items_.end(), value,
                                   [](double v, const std::pair<double, ScanPoint>& e) { return v < e.first; }),
                  {value, p});
  }
  const std::vector<std::pair<double, ScanPoint>>& items() const { return items_; }

 private:
  std::size_t keep_;
  std::vector<std::pair<double, ScanPoint>> items_;
};

/// Nelder-Mead minimisation of f over R^5 from x0 with initial steps `scale` (a value of
/// +infinity marks a point outside the search region). Returns the best point found.
Eigen::Matrix<double, 5, 1> nelder_mead(const std::function<double(const Eigen::Matrix<double, 5, 1>&)>& f,
                                        const Eigen::Matrix<double, 5, 1>& x0, const Eigen::Matrix<double, 5, 1>& scale,
                                        int max_evaluations) {
  using V5 = Eigen::Matrix<double, 5, 1>;
  std::array<V5, 6> x;
  std::array<double, 6> fx;
  x[0] = x0;
  fx[0] = f(x0);
  for (int k = 0; k < 5; ++k) {
    x[k + 1] = x0;
    x[k + 1][k] += scale[k];
    fx[k + 1] = f(x[k + 1]);
  }
  int evaluations = 6;
  while (evaluations < max_evaluations) {
    std::array<int, 6> order{0, 1, 2, 3, 4, 5};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return fx[a] < fx[b]; });
    const int best = order[0], worst = order[5], second = order[4];
    V5 centroid = V5::Zero();
    for (int k = 0; k < 5; ++k) centroid += x[order[k]];
    centroid /= 5.0;
    const auto point = [&](double t) { return V5(centroid + t * (x[worst] - centroid)); };
    const V5 reflected = point(-1.0);
    const double fr = f(reflected);
    ++evaluations;
    if (fr < fx[best]) {
      const V5 expanded = point(-2.0);
      const double fe = f(expanded);
      ++evaluations;
      if (fe < fr) {
        x[worst] = expanded;
        fx[worst] = fe;
      } else {
        x[worst] = reflected;
        fx[worst] = fr;
      }
    } else if (fr < fx[second]) {
      x[worst] = reflected;
      fx[worst] = fr;
    } else {
      const V5 contracted = fr < fx[worst] ? point(-0.5) : point(0.5);
      const double fc = f(contracted);
      ++evaluations;
      if (fc < std::min(fr, fx[worst])) {
        x[worst] = contracted;
        fx[worst] = fc;
      } else {
        for (int k = 0; k < 6; ++k) {
          if (k == best) continue;
          x[k] = x[best] + 0.5 * (x[k] - x[best]);
          fx[k] = f(x[k]);
          ++evaluations;
        }
      }
    }
    // Stop once the simplex has shrunk to nothing in every coordinate's own scale.
    double spread = 0.0;
    for (int k = 0; k < 6; ++k)
      spread = std::max(spread, ((x[k] - x[best]).cwiseQuotient(scale)).cwiseAbs().maxCoeff());
    if (spread < 1e-6) break;
  }
  int best = 0;
  for (int k = 1; k < 6; ++k)
    if (fx[k] < fx[best]) best = k;
  return x[best];
}

/// The 2-norm condition number of the scaled Phi_q (as JacobianAnalysis computes it, but also
/// where a bar is horizontal and Jac is undefined).
double phi_q_condition(const Robot& robot, const Pose& q) {
  return condition_number(scaled_phi_q(robot, inverse_kinematics(robot, q)));
}

class Scanner {
 public:
  Scanner(const Robot& robot, const SingularityScanOptions& options)
      : robot_(robot),
        options_(options),
        grid_(workspace_grid(robot, options.step)),
        axes_(sphere_axes(options.axes)),
        sparse_axes_(sphere_axes(std::max(1, options.axes / 2))),
        // The worst sample of each figure is kept even when none is refined (refine = 0).
        by_rcond_(std::max(1, options.refine)),
        by_det_(std::max(1, options.refine)) {
    result_.options = options;
  }

  SingularityScan run() {
    const std::vector<double> shells = shell_angles();
    result_.searched_angle = shells.back();
    // The sign of det(Phi_q) in the robot's working assembly: at the best-conditioned position
    // of the identity orientation. A pose of the other sign lies across a singularity.
    const Footprint level = sample(Vector3::Zero(), true);
    if (level.vertices == 0) {
      result_.empty = true;
      return result_;
    }
    reference_sign_ = level.best_det > 0.0 ? 1.0 : -1.0;
    // The level samples were taken before the reference sign was known: a position of the
    // other sign among them is a crossing at the identity orientation itself.
    const bool level_crosses = std::any_of(level.at.begin(), level.at.end(), [this](const Evaluation& e) {
      return e.reachable && e.det * reference_sign_ < 0.0;
    });
    bool found = result_.first_singular_angle.has_value() || level_crosses;
    std::size_t first_shell = 0;
    std::vector<Vector3> crossing_axes;
    for (std::size_t s = 1; s < shells.size() && !found; ++s) {
      // Beyond the region only the first singular angle is sought: half the axes will do.
      const bool in_region = shells[s] <= options_.max_angle * (1.0 + 1e-12);
      for (const Vector3& axis : in_region ? axes_ : sparse_axes_) {
        const Footprint f = sample(shells[s] * axis, in_region);
        if (f.crosses || f.singular) {
          crossing_axes.push_back(axis);
          found = true;
          first_shell = s;
        }
      }
    }
    if (found && first_shell > 0) locate_first_singularity(shells[first_shell], crossing_axes);
    if (found && !result_.first_singular_angle) {
      // Crossed at the identity orientation by sign alone: bisect there.
      const Footprint f = sample(Vector3::Zero(), false);
      witness_in(f);
    }
    if (!claim_fails()) refine_worst();
    if (claim_fails()) {
      // The region holds a singular pose: that is the worst of both figures.
      const Pose& q = result_.first_singular_pose;
      result_.worst_condition = {phi_q_condition(robot_, q), q};
      result_.min_abs_det = {std::abs(evaluate_pose(q).det), q};
    }
    result_.claim_holds = !claim_fails();
    return result_;
  }

 private:
  bool claim_fails() const {
    return result_.first_singular_angle && *result_.first_singular_angle <= options_.max_angle;
  }

  /// 0, shells up to max_angle at most angle_spacing apart, then on to the search limit.
  std::vector<double> shell_angles() const {
    std::vector<double> shells{0.0};
    const double limit = std::max(options_.search_limit, options_.max_angle);
    const int inside = std::max(1, static_cast<int>(std::ceil(options_.max_angle / options_.angle_spacing - 1e-9)));
    for (int s = 1; s <= inside; ++s) shells.push_back(options_.max_angle * s / inside);
    const double rest = limit - options_.max_angle;
    const int beyond = static_cast<int>(std::ceil(rest / (options_.max_angle / inside) - 1e-9));
    for (int s = 1; s <= beyond; ++s) shells.push_back(options_.max_angle + rest * s / beyond);
    return shells;
  }

  Evaluation evaluate(const FixedOrientation& o, double x, double y, bool want_rcond) {
    Evaluation e;
    const ColumnInterval c = column_interval(o, x, y);
    if (!(c.reachable() && c.length() > 0.0)) return e;
    ++result_.samples;
    e.reachable = true;
    e.pose = o.pose(x, y, 0.5 * (c.z_low + c.z_high));
    const Eigen::PartialPivLU<Matrix6> lu(scaled_phi_q(robot_, inverse_kinematics(robot_, e.pose)));
    e.det = lu.determinant();
    if (want_rcond) {
      e.rcond = lu.rcond();
      if (!std::isfinite(e.rcond)) e.rcond = 0.0;
    }
    return e;
  }

  Evaluation evaluate(const ScanPoint& p, bool want_rcond) {
    return evaluate(FixedOrientation(robot_, rpy_of(p.r)), p.x, p.y, want_rcond);
  }

  Evaluation evaluate_pose(const Pose& q) { return evaluate(FixedOrientation(robot_, q.tail<3>()), q[0], q[1], true); }

  /// One orientation's positions: the workspace's columns at the step and the points of the
  /// footprint's edge between them (found by bisection), where singular poses first appear as
  /// the rotation grows (a bar there is nearly horizontal).
  struct Footprint {
    Vector3 r = Vector3::Zero();
    detail::PlanarRegion region;
    std::vector<Evaluation> at;  ///< per vertex of region
    int vertices = 0;            ///< reachable vertices
    bool crosses = false;        ///< some position has det of the other sign
    bool singular = false;       ///< some sample is itself singular (offered as a witness)
    double best_det = 0.0;       ///< det at the best-conditioned position (in_region scans)
  };

  /// Samples the orientation with rotation vector r. `in_region`: also rank the samples for
  /// refinement (with their reciprocal condition numbers).
  Footprint sample(const Vector3& r, bool in_region) {
    Footprint f;
    f.r = r;
    const FixedOrientation o(robot_, rpy_of(r));
    const double h = grid_.step;
    // The cut grid's nodes are the workspace grid's columns, with a ring outside the base.
    f.region = detail::cut_planar_region(
        (grid_.i_min - 1) * h, (grid_.j_min - 1) * h, h, grid_.i_max - grid_.i_min + 2, grid_.j_max - grid_.j_min + 2,
        [&o](double x, double y) { return column_interval(o, x, y).footprint_margin(); });
    ++result_.orientations;
    f.at.reserve(f.region.vertices.size());
    double best_rcond = -1.0;
    for (const Vector2& p : f.region.vertices) {
      Evaluation e = evaluate(o, p.x(), p.y(), in_region);
      if (e.reachable) {
        ++f.vertices;
        if (reference_sign_ != 0.0 && e.det * reference_sign_ < 0.0) f.crosses = true;
        if (!in_region && std::abs(e.det) < 1e-9) e.rcond = evaluate(o, p.x(), p.y(), true).rcond;
        if (e.rcond < kDirectSingularityReciprocalCondition && is_singular_pose(robot_, e.pose)) {
          f.singular = true;
          offer_witness(e.pose);
        }
        if (in_region) {
          const ScanPoint sp{p.x(), p.y(), r};
          by_rcond_.offer(e.rcond, sp);
          by_det_.offer(std::abs(e.det), sp);
          if (e.rcond > best_rcond) {
            best_rcond = e.rcond;
            f.best_det = e.det;
          }
        }
      }
      f.at.push_back(e);
    }
    return f;
  }

  void offer_witness(const Pose& q) {
    const double angle = rotation_angle(q);
    if (!result_.first_singular_angle || angle < *result_.first_singular_angle) {
      result_.first_singular_angle = angle;
      result_.first_singular_pose = q;
    }
  }

  /// True when the orientation with rotation vector r has a position across a singularity.
  bool crosses(const Vector3& r) {
    const Footprint f = sample(r, false);
    return f.crosses || f.singular;
  }

  /// Bisects between two neighbouring positions of opposite signs of a crossing footprint
  /// down to a singular pose, and offers it as a witness. False when there is no such pair
  /// whose segment stays in the workspace.
  bool witness_in(const Footprint& f) {
    const FixedOrientation o(robot_, rpy_of(f.r));
    const auto across = [&](int k) { return f.at[k].reachable && f.at[k].det * reference_sign_ < 0.0; };
    const auto usual = [&](int k) { return f.at[k].reachable && f.at[k].det * reference_sign_ > 0.0; };
    for (const auto& t : f.region.triangles)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          if (across(t[a]) && usual(t[b]) && bisect_positions(o, f.region.vertices[t[a]], f.region.vertices[t[b]]))
            return true;
    return false;
  }

  /// Bisects the segment from a (det of the other sign) to b (the reference sign) at
  /// orientation o; offers the singular pose at its end. False when the segment leaves the
  /// workspace or the end is not singular.
  bool bisect_positions(const FixedOrientation& o, Vector2 a, Vector2 b) {
    Evaluation ea = evaluate(o, a.x(), a.y(), false), eb = evaluate(o, b.x(), b.y(), false);
    for (int k = 0; k < 80; ++k) {
      const Vector2 m = 0.5 * (a + b);
      if (m == a || m == b) break;
      const Evaluation em = evaluate(o, m.x(), m.y(), false);
      if (!em.reachable) return false;
      (em.det * reference_sign_ < 0.0 ? a : b) = m;
      (em.det * reference_sign_ < 0.0 ? ea : eb) = em;
    }
    const Pose& q = std::abs(ea.det) < std::abs(eb.det) ? ea.pose : eb.pose;
    if (!is_singular_pose(robot_, q)) return false;
    offer_witness(q);
    return true;
  }

  /// The smallest angle of a singular pose near the first shell that crossed: for each axis
  /// that crossed there, the angle where it starts to cross (bisection), then the axis moved
  /// about the best of them while that lowers the angle; then a singular pose there.
  void locate_first_singularity(double shell, const std::vector<Vector3>& axes) {
    double best_angle = std::numeric_limits<double>::infinity();
    Vector3 best_axis = axes.front();
    for (const Vector3& axis : axes) {
      if (!crosses(std::min(shell, best_angle) * axis)) continue;
      const double angle = onset_angle(axis, std::min(shell, best_angle));
      if (angle < best_angle) {
        best_angle = angle;
        best_axis = axis;
      }
    }
    // Move the axis about the best one (in its tangent plane) while that lowers the onset.
    double delta = std::sqrt(4.0 * std::numbers::pi / static_cast<double>(axes_.size())) / 2.0;
    for (int round = 0; round < 8; ++round) {
      const Vector3 t1 = best_axis.unitOrthogonal(), t2 = best_axis.cross(t1);
      bool improved = false;
      for (const Vector3& t : {t1, Vector3(-t1), t2, Vector3(-t2)}) {
        const Vector3 axis = (best_axis + delta * t).normalized();
        const double below = best_angle * (1.0 - 1e-4);
        if (!crosses(below * axis)) continue;
        const double angle = onset_angle(axis, below);
        if (angle < best_angle) {
          best_angle = angle;
          best_axis = axis;
          improved = true;
        }
      }
      if (!improved) delta /= 2.0;
    }
    // A singular pose just past the onset: bisect between positions of opposite signs there.
    for (double past : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
      const Footprint f = sample(best_angle * (1.0 + past) * best_axis, false);
      if (f.singular || (f.crosses && witness_in(f))) return;
    }
  }

  /// Bisection on the angle about `axis` between 0 and hi (where it crosses): where the
  /// footprint starts to cross, to hi / 2^16.
  double onset_angle(const Vector3& axis, double hi) {
    double lo = 0.0;
    for (int k = 0; k < 16; ++k) {
      const double mid = 0.5 * (lo + hi);
      (crosses(mid * axis) ? hi : lo) = mid;
    }
    return hi;
  }

  /// Refines the worst samples of the region (Nelder-Mead over (x, y, r), staying in the
  /// workspace and within max_angle), for the largest condition number and smallest |det|;
  /// with refine = 0, takes the worst sample of each as it is.
  void refine_worst() {
    using V5 = Eigen::Matrix<double, 5, 1>;
    const auto point = [](const V5& v) { return ScanPoint{v[0], v[1], v.tail<3>()}; };
    const auto vec = [](const ScanPoint& p) { return (V5() << p.x, p.y, p.r).finished(); };
    V5 scale;
    const double angle_step =
        options_.max_angle / std::max(1.0, std::ceil(options_.max_angle / options_.angle_spacing));
    scale << options_.step / 2.0, options_.step / 2.0, angle_step / 2.0, angle_step / 2.0, angle_step / 2.0;
    const double inf = std::numeric_limits<double>::infinity();
    // Each figure as a value to minimise; +infinity outside the workspace or the region.
    const auto figure = [&](const V5& v, bool condition) {
      const ScanPoint p = point(v);
      if (p.r.norm() > options_.max_angle) return inf;
      const Evaluation e = evaluate(p, false);
      if (!e.reachable) return inf;
      if (!condition) return std::log(std::abs(e.det) + 1e-300);
      return -std::log(phi_q_conditioning(robot_, inverse_kinematics(robot_, e.pose)).condition);
    };
    for (const bool condition : {true, false}) {
      PoseFigure& best = condition ? result_.worst_condition : result_.min_abs_det;
      bool have = false;
      for (const auto& [value, start] : (condition ? by_rcond_ : by_det_).items()) {
        const V5 v = options_.refine > 0
                         ? nelder_mead([&](const V5& x) { return figure(x, condition); }, vec(start), scale, 600)
                         : vec(start);
        const Evaluation e = evaluate(point(v), true);
        if (!e.reachable) continue;
        if (is_singular_pose(robot_, e.pose)) offer_witness(e.pose);
        const double f = condition ? phi_q_condition(robot_, e.pose) : std::abs(e.det);
        if (!have || (condition ? f > best.value : f < best.value)) {
          best = {f, e.pose};
          have = true;
        }
      }
    }
  }

  const Robot& robot_;
  SingularityScanOptions options_;
  WorkspaceGrid grid_;
  std::vector<Vector3> axes_, sparse_axes_;
  Lowest by_rcond_, by_det_;
  double reference_sign_ = 0.0;
  SingularityScan result_;
};

}  // namespace

SingularityScan scan_singularities(const Robot& robot, const SingularityScanOptions& options) {
  if (const std::optional<std::string> error = find_scan_option_error(robot, options))
    throw std::invalid_argument(*error);
  return Scanner(robot, options).run();
}

}  // namespace hexaglide
