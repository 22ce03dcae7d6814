#include "hexaglide/feasibility/retime.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "hexaglide/ball/platform_motion.hpp"
#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/model/units.hpp"
#include "numerics/natural_spline.hpp"

namespace hexaglide {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// x = (ds/dt)^2 is capped here (kMaxPathSpeed squared).
constexpr double kMaxX = kMaxPathSpeed * kMaxPathSpeed;

/// The path q(s) through the rows, s the original time: the check's spline, with its
/// one-sided derivatives at the ends (PoseTrajectorySpline rests there, for the ball).
struct PathSpline {
  std::vector<double> s;
  std::vector<Vector6> q, m;

  PoseRates at(double time) const {
    const auto found = std::upper_bound(s.begin(), s.end(), time) - s.begin() - 1;
    const auto piece = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(found, 0, std::ssize(s) - 2));
    PoseRates r;
    Vector6 value, third;
    detail::natural_spline_on_piece<Vector6>(s, q, m, piece, std::clamp(time, s.front(), s.back()), value, r.q_dot,
                                             r.q_ddot, third);
    r.q = Pose(value);
    return r;
  }
};

/// The motion along the path at one grid point, as functions of u = s_ddot and x = s_dot^2:
/// slider velocity lambda' sqrt(x), slider acceleration lambda' u + lambda'' x, and
/// friction-free actuator force a u + b x + c (docs/model.md "Retiming").
struct PathPoint {
  Vector6 lambda1 = Vector6::Zero(), lambda2 = Vector6::Zero();
  Vector6 a = Vector6::Zero(), b = Vector6::Zero(), c = Vector6::Zero();
  /// The share of each bound the point may use: 1, lowered where the re-check failed.
  double scale = 1.0;
};

/// A constraint alpha u + beta x <= gamma, and the limit it comes from.
struct Row {
  double alpha = 0.0, beta = 0.0, gamma = 0.0;
  Limit limit = Limit::reach;
};

/// The rows of one stage (a point's own and its interval's end), at most this many.
constexpr std::size_t kMaxRows = 2 * (6 + 12 + 12) + 3;

struct Rows {
  std::array<Row, kMaxRows> row;
  std::size_t count = 0;
  void add(const Row& r) { row[count++] = r; }
};

/// The feasible x of a set of rows with u free, by eliminating u (Fourier-Motzkin): every pair
/// of an upper and a lower bound on u gives one bound on x. Empty when lo > hi.
struct Interval {
  double lo = 0.0, hi = kMaxX;
  bool empty() const { return !(lo <= hi); }
};

Interval project(const Rows& rows) {
  Interval x;
  std::array<Row, kMaxRows> upper, lower;
  std::size_t uppers = 0, lowers = 0;
  for (std::size_t k = 0; k < rows.count; ++k) {
    Row r = rows.row[k];
    const double norm = std::hypot(r.alpha, r.beta);
    if (norm == 0.0) {
      if (r.gamma < 0.0) x.lo = kInf;
      continue;
    }
    r.alpha /= norm;
    r.beta /= norm;
    r.gamma /= norm;
    if (std::abs(r.alpha) < 1e-12) {
      if (r.beta > 0.0)
        x.hi = std::min(x.hi, r.gamma / r.beta);
      else
        x.lo = std::max(x.lo, r.gamma / r.beta);
    } else if (r.alpha > 0.0) {
      upper[uppers++] = r;
    } else {
      lower[lowers++] = r;
    }
  }
  for (std::size_t p = 0; p < uppers; ++p) {
    for (std::size_t q = 0; q < lowers; ++q) {
      // (gamma_q - beta_q x) / alpha_q <= u <= (gamma_p - beta_p x) / alpha_p.
      const Row& up = upper[p];
      const Row& lo = lower[q];
      const double slope = up.beta / up.alpha - lo.beta / lo.alpha;
      const double bound = up.gamma / up.alpha - lo.gamma / lo.alpha;
      if (slope > 0.0)
        x.hi = std::min(x.hi, bound / slope);
      else if (slope < 0.0)
        x.lo = std::max(x.lo, bound / slope);
      else if (bound < 0.0)
        x.lo = kInf;
    }
  }
  return x;
}

/// The largest u the rows allow at x: the smallest of their upper bounds on it.
double largest_u(const Rows& rows, double x) {
  double u = kInf;
  for (std::size_t k = 0; k < rows.count; ++k) {
    const Row& r = rows.row[k];
    if (r.alpha > 0.0) u = std::min(u, (r.gamma - r.beta * x) / r.alpha);
  }
  return u;
}

/// What the retiming needs of the robot, once.
struct Problem {
  Robot frictionless;
  double max_speed = kInf, max_acceleration = kInf, max_force = kInf;
  double viscous = 0.0, coulomb = 0.0;  ///< N per mm/s, N
};

Robot without_friction(const Robot& robot) {
  RobotParameters p = robot.parameters();
  p.legs.viscous_friction = p.legs.coulomb_friction = 0.0;
  return Robot(p);
}

/// The coefficients at path point s, or nothing where the dynamics have no answer (the
/// pose check has already refused such a point).
std::optional<PathPoint> path_point(const Problem& problem, const PathSpline& path, double s) {
  const PoseRates r = path.at(s);
  // At s_dot = 1, s_ddot = 0 the motion is (T1, T2); at s_dot = 0, s_ddot = 1 it is (0, T1).
  const PlatformMotion moving = platform_motion(r.q, r.q_dot, r.q_ddot);
  Vector6 t1, t2;
  t1 << moving.v_WC, moving.w_W;
  t2 << moving.a_WC, moving.alpha_W;
  const Vector6 zero = Vector6::Zero();
  const auto rest = actuator_loads(problem.frictionless, r.q, zero, zero);
  const auto coasting = actuator_loads(problem.frictionless, r.q, t1, t2);
  const auto pushed = actuator_loads(problem.frictionless, r.q, zero, t1);
  if (!rest || !coasting || !pushed) return std::nullopt;
  PathPoint p;
  p.c = rest->forces;
  p.b = coasting->forces - p.c;
  p.a = pushed->forces - p.c;
  p.lambda1 = coasting->slider_velocity;
  p.lambda2 = coasting->slider_acceleration;
  return p;
}

/// Adds point p's rows with u its acceleration and x_here + shift u its x, for a stage at
/// which x = x_here: shift 0 for the point itself, 2 delta for its interval's end (x there is
/// x + 2 delta u). x_hat: where sqrt(x) is bounded by its tangent (viscous friction); 0: no
/// viscous friction counted (the first pass).
void add_rows(const Problem& pr, const PathPoint& p, double shift, double x_hat, Rows& rows) {
  // alpha u + beta (x + shift u) <= gamma.
  const auto add = [&](double alpha, double beta, double gamma, Limit limit) {
    rows.add({alpha + shift * beta, beta, gamma, limit});
  };
  const double speed = p.scale * pr.max_speed, acceleration = p.scale * pr.max_acceleration;
  const double force = p.scale * pr.max_force;
  for (int i = 0; i < kLegs; ++i) {
    const double l1 = p.lambda1[i], l2 = p.lambda2[i];
    if (std::isfinite(speed) && l1 != 0.0) add(0.0, l1 * l1, speed * speed, Limit::slider_speed);
    if (std::isfinite(acceleration)) {
      add(l1, l2, acceleration, Limit::slider_acceleration);
      add(-l1, -l2, acceleration, Limit::slider_acceleration);
    }
    if (std::isfinite(force)) {
      // Friction phi = sign(lambda') (k |lambda'| s_dot + F_c |tanh|) makes |tau| larger on
      // one side only; there, |tanh| <= 1 and sqrt(x) <= (x + x_hat) / (2 sqrt x_hat).
      double slope = 0.0, constant = 0.0;
      if (l1 != 0.0) {
        constant = pr.coulomb;
        if (pr.viscous != 0.0 && x_hat > 0.0) {
          const double k = pr.viscous * std::abs(l1), root = std::sqrt(x_hat);
          slope = k / (2.0 * root);
          constant += k * root / 2.0;
        }
      }
      const bool pushes_up = l1 > 0.0, pushes_down = l1 < 0.0;
      add(p.a[i], p.b[i] + (pushes_up ? slope : 0.0), force - p.c[i] - (pushes_up ? constant : 0.0), Limit::force);
      add(-p.a[i], -p.b[i] + (pushes_down ? slope : 0.0), force + p.c[i] - (pushes_down ? constant : 0.0),
          Limit::force);
    }
  }
}

/// One pass of TOPP-RA on the grid: the controllable sets backwards from rest at the end,
/// then the greedy forward pass from rest at the start. x_hat: the tangent points (empty: no
/// viscous friction). Returns x at each grid point and u on each interval, or the index of
/// the grid point where no speed passes.
struct Profile {
  std::vector<double> x, u;
  std::optional<std::size_t> stuck_at;
};

Profile topp(const Problem& pr, const std::vector<double>& s, const std::vector<PathPoint>& points,
             const std::vector<double>& x_hat) {
  const std::size_t n = s.size();
  const auto hat = [&](std::size_t i) { return x_hat.empty() ? 0.0 : x_hat[i]; };
  const auto stage_rows = [&](std::size_t i, Rows& rows) {
    const double delta = s[i + 1] - s[i];
    rows.count = 0;
    add_rows(pr, points[i], 0.0, hat(i), rows);
    add_rows(pr, points[i + 1], 2.0 * delta, hat(i + 1), rows);
  };
  Profile out;
  std::vector<Interval> controllable(n);
  controllable[n - 1] = {0.0, 0.0};
  Rows rows;
  for (std::size_t i = n - 1; i-- > 0;) {
    const double delta = s[i + 1] - s[i];
    stage_rows(i, rows);
    rows.add({2.0 * delta, 1.0, controllable[i + 1].hi, Limit::reach});
    rows.add({-2.0 * delta, -1.0, -controllable[i + 1].lo, Limit::reach});
    Interval k = project(rows);
    k.lo = std::max(k.lo, 0.0);
    if (k.empty() && k.lo <= k.hi * (1.0 + 1e-9) + 1e-12) k.lo = k.hi;  // rounding
    if (k.empty()) {
      out.stuck_at = i;
      return out;
    }
    controllable[i] = k;
  }
  if (controllable[0].lo > 1e-12 * std::max(1.0, controllable[0].hi)) {
    out.stuck_at = 0;
    return out;
  }
  out.x.assign(n, 0.0);
  out.u.assign(n - 1, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double delta = s[i + 1] - s[i];
    stage_rows(i, rows);
    rows.add({2.0 * delta, 1.0, controllable[i + 1].hi, Limit::reach});
    const double u = largest_u(rows, out.x[i]);
    const double next = std::clamp(out.x[i] + 2.0 * delta * u, controllable[i + 1].lo, controllable[i + 1].hi);
    out.u[i] = (next - out.x[i]) / (2.0 * delta);
    out.x[i + 1] = next;
  }
  return out;
}

/// The largest path speed each of kRetimedLimits alone allows at point p (tangent at x_hat).
std::array<double, kRetimedLimits.size()> speeds_allowed(const Problem& pr, const PathPoint& p, double x_hat) {
  Rows all;
  add_rows(pr, p, 0.0, x_hat, all);
  std::array<double, kRetimedLimits.size()> speed{};
  for (std::size_t k = 0; k < kRetimedLimits.size(); ++k) {
    Rows alone;
    for (std::size_t r = 0; r < all.count; ++r)
      if (all.row[r].limit == kRetimedLimits[k]) alone.add(all.row[r]);
    const Interval x = project(alone);
    speed[k] = alone.count == 0 || x.hi >= kMaxX ? kInf : std::sqrt(std::max(0.0, x.hi));
  }
  return speed;
}

bool depends_on_pose_only(Limit limit) {
  return limit != Limit::slider_speed && limit != Limit::slider_acceleration && limit != Limit::force;
}

/// The first limit of the pose alone that `uses` breaks, if any.
std::optional<Limit> broken_pose_limit(const CheckedLimits& checked, const LimitUses& uses) {
  for (int k = 0; k < kLimitCount; ++k) {
    const Limit l = limit_at(k);
    if (checked[static_cast<std::size_t>(k)] && depends_on_pose_only(l) &&
        exceeds(l, uses[static_cast<std::size_t>(k)].use))
      return l;
  }
  return std::nullopt;
}

}  // namespace

bool can_retime(const Robot& robot) {
  const LimitParameters& l = robot.parameters().limits;
  return l.max_slider_speed || l.max_slider_acceleration || l.max_force;
}

Retimed retime(const LimitEvaluator& evaluator, std::span<const double> t, std::span<const Pose> q,
               const RetimeOptions& options) {
  const Robot& robot = evaluator.robot();
  const LimitParameters& limits = robot.parameters().limits;
  Problem pr{without_friction(robot)};
  // Each bound aimed at a millionth inside, so that the re-check's rounding does not find the
  // grid points' exact answer a hair past it.
  constexpr double kInside = 1.0 - 1e-6;
  pr.max_speed = limits.max_slider_speed.value_or(kInf) * kInside;
  pr.max_acceleration = limits.max_slider_acceleration.value_or(kInf) * kInside;
  pr.max_force = limits.max_force.value_or(kInf) * kInside;
  pr.viscous = robot.parameters().legs.viscous_friction / kMmPerM;
  pr.coulomb = robot.parameters().legs.coulomb_friction;

  PathSpline path;
  path.s.assign(t.begin(), t.end());
  path.q.assign(q.begin(), q.end());
  path.m = detail::natural_spline_second_derivatives<Vector6>(path.s, path.q);

  Retimed out;
  out.original_duration = t.back() - t.front();
  const auto fail = [&out](RetimeFault fault, double s, Limit limit, const LimitUse& use) {
    out.fault = fault;
    out.fault_s = s;
    out.fault_limit = limit;
    out.fault_use = use;
    return out;
  };

  // The grid points: every limit of the pose first (what no speed can pass), then the
  // coefficients of the motion; `scale` from the neighbours a new point is put between.
  std::vector<double> grid;
  std::vector<PathPoint> points;
  const auto add_point = [&](double s, double scale) -> std::optional<Retimed> {
    const LimitUses uses = evaluator.pose_uses(path.at(s).q);
    if (const auto broken = broken_pose_limit(evaluator.checked(), uses))
      return fail(RetimeFault::impassable, s, *broken, uses[static_cast<std::size_t>(*broken)]);
    std::optional<PathPoint> p = path_point(pr, path, s);
    if (!p) return fail(RetimeFault::impassable, s, Limit::condition, uses[static_cast<std::size_t>(Limit::condition)]);
    p->scale = scale;
    grid.push_back(s);
    points.push_back(*p);
    return std::nullopt;
  };
  grid.reserve(t.size());
  points.reserve(t.size());
  for (double s : t)
    if (auto refused = add_point(s, 1.0)) return *refused;

  for (int round = 0;; ++round) {
    // TOPP-RA, then again with viscous friction bounded by tangents at the last answer.
    Profile profile = topp(pr, grid, points, {});
    for (int pass = 0; pass < 2 && pr.viscous != 0.0 && !profile.stuck_at; ++pass) {
      std::vector<double> x_hat = profile.x;
      const double top = *std::max_element(x_hat.begin(), x_hat.end());
      for (double& x : x_hat) x = std::max(x, std::max(1e-6 * top, 1e-12));
      profile = topp(pr, grid, points, x_hat);
    }
    if (profile.stuck_at) {
      // Said at the first point of the path where holding still takes more than the limit
      // (the backward pass meets the last one first); else where the pass got stuck.
      std::size_t i = *profile.stuck_at;
      for (std::size_t j = 0; j < points.size(); ++j)
        if (points[j].c.cwiseAbs().maxCoeff() + pr.coulomb > pr.max_force * points[j].scale) {
          i = j;
          break;
        }
      LimitUse use;
      use.value = std::abs(points[i].c.maxCoeff()) > std::abs(points[i].c.minCoeff()) ? points[i].c.maxCoeff()
                                                                                      : points[i].c.minCoeff();
      use.value = std::abs(use.value) + pr.coulomb;
      use.bound = limits.max_force.value_or(kInf);
      use.use = use.value / use.bound;
      return fail(RetimeFault::stuck, grid[i], Limit::force, use);
    }

    // The time at each grid point.
    const std::size_t n = grid.size();
    std::vector<double> times(n, 0.0);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const double speeds = std::sqrt(profile.x[i]) + std::sqrt(profile.x[i + 1]);
      times[i + 1] = times[i] + (speeds > 0.0 ? 2.0 * (grid[i + 1] - grid[i]) / speeds : 0.0);
    }
    if (round == 0) out.grid_duration = times.back();
    out.duration = times.back();
    if (!(out.duration <= options.max_duration)) {
      LimitUse use;
      use.value = out.duration;
      use.bound = options.max_duration;
      use.use = use.value / use.bound;
      return fail(RetimeFault::too_long, grid.front(), Limit::slider_speed, use);
    }
    out.s = grid;
    out.s_dot.resize(n);
    for (std::size_t j = 0; j < n; ++j) out.s_dot[j] = std::sqrt(profile.x[j]);
    for (auto& v : out.speed_allowed_by) v.resize(n);
    out.binding_at.assign(n, 0);
    out.binding = {};
    for (std::size_t j = 0; j < n; ++j) {
      const double x_hat = std::max(profile.x[j], 1e-12);
      const auto speeds = speeds_allowed(pr, points[j], pr.viscous != 0.0 ? x_hat : 0.0);
      for (std::size_t k = 0; k < speeds.size(); ++k) out.speed_allowed_by[k][j] = speeds[k];
      Rows own;
      add_rows(pr, points[j], 0.0, pr.viscous != 0.0 ? x_hat : 0.0, own);
      const double u = profile.u[std::min(j, n - 2)];
      for (std::size_t r = 0; r < own.count; ++r) {
        const Row& row = own.row[r];
        const double slack = row.gamma - (row.alpha * u + row.beta * profile.x[j]);
        if (slack <= 1e-6 * (std::abs(row.gamma) + 1e-9)) {
          out.binding_at[j] |= static_cast<std::uint16_t>(1u << static_cast<unsigned>(row.limit));
          out.binding[static_cast<std::size_t>(row.limit)] = true;
        }
      }
    }
    out.refinements = round;

    // The result every step of its time: s from s_dot and s_ddot = u on the interval it is in,
    // then averaged over kSmoothingSteps steps, so that its acceleration has no jump: through
    // a jump, the natural spline `check` lays through the rows overshoots by up to 13% of it
    // (its ringing), and the bang-bang answer of the grid jumps at every switch. The motion
    // takes (kSmoothingSteps - 1) steps longer, at rest at both ends as before.
    constexpr std::size_t kSmoothingSteps = 9;
    std::vector<double> raw;
    std::size_t i = 0;
    for (std::size_t k = 0;; ++k) {
      const double tau = static_cast<double>(k) * options.step;
      if (tau >= out.duration) {
        raw.push_back(grid.back());
        break;
      }
      while (i + 2 < n && times[i + 1] <= tau) ++i;
      const double local = tau - times[i], root = std::sqrt(profile.x[i]), u = profile.u[i];
      raw.push_back(std::min(grid[i] + root * local + 0.5 * u * local * local, grid[i + 1]));
    }
    const std::size_t rows = raw.size() + kSmoothingSteps - 1;
    out.t.resize(rows);
    out.q.resize(rows);
    std::vector<double> smooth_s(rows);
    for (std::size_t m = 0; m < rows; ++m) {
      double sum = 0.0;
      for (std::size_t j = 0; j < kSmoothingSteps; ++j) {
        const std::size_t at =
            m + j < kSmoothingSteps - 1 ? 0 : std::min(m + j - (kSmoothingSteps - 1), raw.size() - 1);
        sum += raw[at];
      }
      smooth_s[m] = m + 1 == rows ? grid.back() : std::min(sum / static_cast<double>(kSmoothingSteps), grid.back());
      out.t[m] = static_cast<double>(m) * options.step;
      out.q[m] = path.at(smooth_s[m]).q;
    }
    out.duration = out.t.back();
    // The grid interval each row's s lies in, for the re-check's failures.
    std::vector<std::size_t> interval_of(rows);
    for (std::size_t m = 0; m < rows; ++m) {
      const auto found = std::upper_bound(grid.begin(), grid.end(), smooth_s[m]) - grid.begin() - 1;
      interval_of[m] = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(found, 0, std::ssize(grid) - 2));
    }
    if (!options.recheck) return out;
    // The re-check is the feasibility check of those rows, exactly what `check` finds in the
    // file they are written to. Its spline through them rounds the corners of the result's
    // acceleration (a jump in it overshoots by up to 13% of the jump, the natural spline's
    // ringing), so a failure there lowers the bounds near it, as well as refining the grid.
    TrajectoryChecker checker(evaluator, options.step);
    std::vector<double> scale_to(n, 1.0);
    std::vector<char> refine(n - 1, 0);
    std::optional<double> pose_fault_s, first_broken_s;
    LimitUses pose_fault_uses;
    Limit pose_fault_limit = Limit::reach;
    TrajectorySampler::Sample sample;
    LimitUses uses;
    const auto judge = [&] {
      while (checker.next(sample, uses)) {
        const std::size_t j = interval_of[sample.row];
        double worst = 0.0;
        bool broken = false;
        for (int l = 0; l < kLimitCount; ++l) {
          const auto li = static_cast<std::size_t>(l);
          if (!evaluator.checked()[li] || !exceeds(limit_at(l), uses[li].use)) continue;
          broken = true;
          if (!depends_on_pose_only(limit_at(l))) worst = std::max(worst, uses[li].use);
        }
        if (!broken) continue;
        const double s = grid[j];
        if (!first_broken_s) first_broken_s = s;
        if (const auto p = broken_pose_limit(evaluator.checked(), uses); p && !pose_fault_s) {
          pose_fault_s = s;
          pose_fault_uses = uses;
          pose_fault_limit = *p;
        }
        // Refine where it failed, and lower the bounds over the averaging's reach around it.
        refine[j] = 1;
        const double lower = std::min(0.98, 0.995 / worst);
        const std::size_t from = sample.row >= 2 * kSmoothingSteps ? sample.row - 2 * kSmoothingSteps : 0;
        const std::size_t to = std::min(sample.row + 2 * kSmoothingSteps, rows - 1);
        for (std::size_t m = interval_of[from]; m <= std::min(interval_of[to] + 1, n - 1); ++m)
          scale_to[m] = std::min(scale_to[m], lower);
      }
    };
    for (std::size_t k = 0; k < out.t.size(); ++k) {
      checker.push(out.t[k], out.q[k]);
      judge();
    }
    checker.finish();
    judge();
    out.recheck = checker.record();
    if (pose_fault_s)
      return fail(RetimeFault::impassable, *pose_fault_s, pose_fault_limit,
                  pose_fault_uses[static_cast<std::size_t>(pose_fault_limit)]);

    if (out.recheck.feasible()) return out;
    if (round >= options.max_refinements) {
      out.fault = RetimeFault::unresolved;
      const Violation& v = *out.recheck.first_violation();
      out.fault_s = *first_broken_s;
      out.fault_limit = v.limit;
      out.fault_use = v.use;
      return out;
    }
    // Halve every interval that failed, and its neighbours; lower the bounds near each failure.
    std::vector<double> old_grid = std::move(grid);
    std::vector<PathPoint> old_points = std::move(points);
    grid.clear();
    points.clear();
    for (std::size_t j = 0; j < n; ++j) {
      grid.push_back(old_grid[j]);
      points.push_back(old_points[j]);
      points.back().scale *= scale_to[j];
      if (j + 1 == n) break;
      const bool near = refine[j] || (j > 0 && refine[j - 1]) || (j + 2 < n && refine[j + 1]);
      if (!near) continue;
      const double scale = std::min(old_points[j].scale * scale_to[j], old_points[j + 1].scale * scale_to[j + 1]);
      if (auto refused = add_point(0.5 * (old_grid[j] + old_grid[j + 1]), scale)) return *refused;
    }
  }
}

}  // namespace hexaglide
