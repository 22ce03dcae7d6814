#include "hexaglide/feasibility/retime.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "feasibility/retime_path.hpp"
#include "feasibility/speed_bounds.hpp"

namespace hexaglide {
namespace {

using detail::LimitMask;
using detail::PathPoint;
using detail::SpeedAt;
using detail::SpeedLimits;
using detail::UBounds;

constexpr double kInf = std::numeric_limits<double>::infinity();
/// x = (d sigma/dt)^2 at p is capped where ds/dt is kMaxPathSpeed.
double max_x(const PathPoint& p) { return kMaxPathSpeed * kMaxPathSpeed * p.rate * p.rate; }

/// The controllable speeds at a grid point: the x from which the path's end can be reached.
struct Range {
  double lo = 0.0, hi = 0.0;
};

/// The bounds on u over interval i (grid points i and i + 1, delta apart) from x at point i:
/// every limit at point i at x exactly, at point i + 1 at x + 2 delta u, and x + 2 delta u
/// within `next` (the controllable speeds there). Friction at point i + 1 is bounded on the
/// range of x + 2 delta u that the rest allows (speed_bounds.hpp).
UBounds interval_bounds(const SpeedLimits& limits, const PathPoint& from, const PathPoint& to,
                        const detail::IntervalInside& inside, double delta, double x, const Range& next,
                        LimitMask mask = detail::kAllRetimedLimits) {
  UBounds b;
  detail::clip_limits(limits, from, from.right, SpeedAt{x, 0.0, x, x}, mask, b);
  if ((mask & limits.set & detail::kSpeedBit)) {
    const double v = limits.max_speed * std::min(from.scale, to.scale);
    for (std::size_t k = 0; k < inside.lambda1.size(); ++k)
      for (int i = 0; i < kLegs; ++i) {
        const double l2 = inside.lambda1[k][i] * inside.lambda1[k][i];
        b.clip(l2 * x, l2 * 2.0 * inside.at[k] * delta, v * v);
      }
  }
  b.clip(x, 2.0 * delta, next.hi);
  b.clip(-x, -2.0 * delta, -next.lo);
  if (b.empty()) return b;
  const SpeedAt far{x, 2.0 * delta, std::max(next.lo, x + 2.0 * delta * b.lo),
                    std::min(next.hi, x + 2.0 * delta * b.hi)};
  detail::clip_limits(limits, to, to.left, far, mask, b);
  return b;
}

/// How much room the interval leaves for u at x: hi - lo, negative when there is none.
double room(const UBounds& b) {
  if (!b.feasible) return -1.0;
  return std::min(b.hi - b.lo, 1e300);
}

/// sup {x in [a, b] : f(x) >= 0} for f(a) >= 0 > f(b), f continuous but where a limit of x
/// alone makes it jump: regula falsi with the Illinois modification, bisecting every fourth
/// step so that the bracket at least halves.
template <class F>
double last_with_room(const F& f, double a, double fa, double b, double fb) {
  const double tolerance = 1e-8 * std::max(b, 1e-300);
  int side = 0;
  for (int it = 0; it < 200 && b - a > tolerance; ++it) {
    double c = 0.5 * (a + b);
    if (it % 4 != 3 && fa > fb) {
      const double secant = (a * fb - b * fa) / (fb - fa);
      if (secant > a && secant < b) c = secant;
    }
    const double fc = f(c);
    if (fc >= 0.0) {
      a = c;
      fa = fc;
      if (side == 1) fb *= 0.5;
      side = 1;
    } else {
      b = c;
      fb = fc;
      if (side == -1) fa *= 0.5;
      side = -1;
    }
  }
  return a;
}

/// inf {x in [a, b] : f(x) >= 0} for f(a) < 0 <= f(b).
template <class F>
double first_with_room(const F& f, double a, double fa, double b, double fb) {
  const auto g = [&](double y) { return f(b - y); };
  return b - last_with_room(g, 0.0, fb, b - a, fa);
}

/// The largest x in [0, cap] with f(x) >= 0 (the top of the interval of such x that holds the
/// guess or lies below it), looked for first about the guess; -1 when none is found.
template <class F>
double highest_with_room(const F& f, double cap, double guess) {
  const double f_cap = f(cap);
  if (f_cap >= 0.0) return cap;
  // A point with room: the guess, or geometrically below it down to 0.
  double a = std::clamp(guess, 0.0, cap), fa = f(a);
  double b = cap, fb = f_cap;
  if (fa >= 0.0) {
    // The smallest cap-ward point without room, by doubling.
    for (double x = std::max(2.0 * a, 1e-300); x < cap; x *= 2.0) {
      const double fx = f(x);
      if (fx < 0.0) {
        b = x;
        fb = fx;
        break;
      }
      a = x;
      fa = fx;
    }
  } else {
    b = a;
    fb = fa;
    bool found = false;
    for (double x = 0.5 * a; x > 1e-12 * std::max(guess, 1.0); x *= 0.5) {
      const double fx = f(x);
      if (fx >= 0.0) {
        a = x;
        fa = fx;
        found = true;
        break;
      }
      b = x;
      fb = fx;
    }
    if (!found) {
      a = 0.0;
      fa = f(0.0);
      if (fa < 0.0) return -1.0;
    }
  }
  return last_with_room(f, a, fa, b, fb);
}

/// The speeds at point i from which the interval's end reaches `next`, within [0, cap]; the
/// guess is where to look first (the neighbour's answer). Empty (lo > hi) when none is found.
template <class F>
Range controllable(const F& f, double cap, double guess) {
  Range r{1.0, 0.0};
  r.hi = highest_with_room(f, cap, guess);
  if (r.hi < 0.0) return Range{1.0, 0.0};
  const double f0 = f(0.0);
  if (f0 >= 0.0) {
    r.lo = 0.0;
  } else {
    const double top = r.hi, f_top = f(top);
    if (f_top < 0.0) return Range{1.0, 0.0};
    r.lo = first_with_room(f, 0.0, f0, top, f_top);
  }
  return r;
}

bool depends_on_pose_only(Limit limit) {
  return std::find(kRetimedLimits.begin(), kRetimedLimits.end(), limit) == kRetimedLimits.end();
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

Robot without_friction(const Robot& robot) {
  RobotParameters p = robot.parameters();
  p.legs.viscous_friction = p.legs.coulomb_friction = 0.0;
  for (LegOverrides& leg : p.leg_overrides) leg.viscous_friction = leg.coulomb_friction = 0.0;
  return Robot(p);
}

/// A grid point: s, sigma there, and whether it is an input row.
struct GridPlace {
  double s, sigma;
  bool row;
};

/// Where the path turns back, rho falls to rho_0 within a scale of s far below a row interval
/// (RetimePath::Turn), and the motion per unit of sigma turns there as fast: the grid gets the
/// turn itself and points at twice, four times, ... that scale on either side, within its
/// piece, so that every scale between has points (an equal share of sigma puts its nearest a
/// 64th of the interval away, where rho is thousands of times rho_0). Each new place's sigma
/// is summed from the place before it, and kept only where it lies more than a 1e-10th of the
/// path's sigma from its neighbours': closer, sigma's rounding (a 1e-16th of it) would be a
/// visible share of the interval, or make it empty (delta = 0).
void add_turn_places(const detail::RetimePath& path, std::vector<GridPlace>& grid) {
  const std::vector<double>& t = path.rows_t();
  std::vector<double> extra;
  for (const detail::RetimePath::Turn& turn : path.turns()) {
    // Up to the rows on either side (beyond its own where the turn is at a row).
    const auto above = std::upper_bound(t.begin(), t.end(), turn.s);
    const auto below = std::lower_bound(t.begin(), t.end(), turn.s);
    const double lo = below == t.begin() ? turn.s : *(below - 1), hi = above == t.end() ? turn.s : *above;
    if (*below != turn.s) extra.push_back(turn.s);
    if (!(turn.scale > 0.0)) continue;
    for (double d = turn.scale; turn.s - d > lo; d *= 2.0) extra.push_back(turn.s - d);
    for (double d = turn.scale; turn.s + d < hi; d *= 2.0) extra.push_back(turn.s + d);
  }
  if (extra.empty()) return;
  std::sort(extra.begin(), extra.end());
  const double min_gap = 1e-10 * grid.back().sigma;
  std::vector<GridPlace> merged;
  merged.reserve(grid.size() + extra.size());
  std::size_t e = 0;
  for (std::size_t g = 0; g < grid.size(); ++g) {
    for (; e < extra.size() && extra[e] < grid[g].s; ++e) {
      const GridPlace& before = merged.back();
      if (extra[e] <= before.s) continue;
      const double sigma = before.sigma + path.sigma_between(path.piece_of(before.s), before.s, extra[e]);
      if (sigma - before.sigma > min_gap && grid[g].sigma - sigma > min_gap) merged.push_back({extra[e], sigma, false});
    }
    merged.push_back(grid[g]);
  }
  grid = std::move(merged);
}

/// The grid: every row, and between rows points about equally spaced in sigma, so that the whole
/// has at least kMinRetimeIntervals intervals of about equal sigma. Within a row interval sigma
/// is summed over small equal steps of s (three-point Gauss-Legendre each) and a point placed at
/// the step nearest each share of it; its sigma is then the exact one from the point before.
std::vector<GridPlace> grid_of(const detail::RetimePath& path) {
  const std::vector<double>& t = path.rows_t();
  const std::vector<double>& sigma = path.rows_sigma();
  const double target = (sigma.back() - sigma.front()) / static_cast<double>(kMinRetimeIntervals);
  constexpr int kSteps = 8;  // small steps per grid interval
  constexpr std::array<double, 3> kNodes{-0.7745966692414834, 0.0, 0.7745966692414834};
  constexpr std::array<double, 3> kWeights{5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  std::vector<GridPlace> grid;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    grid.push_back({t[k], sigma[k], true});
    const auto parts = std::max<long>(1, std::lround((sigma[k + 1] - sigma[k]) / target));
    if (parts == 1) continue;
    const long steps = parts * kSteps;
    const double h = (t[k + 1] - t[k]) / static_cast<double>(steps);
    double at = sigma[k];
    long next = 1;
    for (long m = 0; m < steps && next < parts; ++m) {
      const double a = t[k] + h * static_cast<double>(m), middle = a + 0.5 * h;
      double sum = 0.0;
      for (std::size_t j = 0; j < kNodes.size(); ++j)
        sum += kWeights[j] * path.rate_at(k, middle + 0.5 * h * kNodes[j]);
      at += 0.5 * h * sum;
      if (at >= sigma[k] + (sigma[k + 1] - sigma[k]) * static_cast<double>(next) / static_cast<double>(parts)) {
        const GridPlace& before = grid.back();
        grid.push_back({a + h, before.sigma + path.sigma_between(k, before.s, a + h), false});
        at = grid.back().sigma;
        ++next;
      }
    }
  }
  grid.push_back({t.back(), sigma.back(), true});
  add_turn_places(path, grid);
  return grid;
}

/// The time-optimal profile on one grid: x at each point, u on each interval, or where it is
/// stuck.
struct Profile {
  std::vector<double> x, u;
  std::optional<std::size_t> stuck_at;
};

/// `k` holds the controllable speeds of the points from `valid_from` on (from an earlier solve
/// on the same intervals there: the backward pass starts below them), and gets all of them.
Profile time_optimal(const SpeedLimits& limits, const std::vector<PathPoint>& points,
                     const std::vector<detail::IntervalInside>& inside, double start_cap, double end_cap,
                     std::vector<Range>& k, std::size_t valid_from) {
  const std::size_t n = points.size();
  Profile out;
  k.resize(n);
  if (valid_from >= n) {
    valid_from = n - 1;
    k[n - 1] = {0.0, std::min({max_x(points[n - 1]), end_cap,
                               detail::speed_cap(limits, points[n - 1], detail::kAllRetimedLimits)})};
  }
  // Backwards: the speeds from which the end can be reached (TOPP-RA's controllable sets).
  for (std::size_t i = valid_from; i-- > 0;) {
    const double delta = points[i + 1].sigma - points[i].sigma;
    const double cap = std::min(
        {max_x(points[i]), i == 0 ? start_cap : kInf, detail::speed_cap(limits, points[i], detail::kAllRetimedLimits)});
    const auto f = [&](double x) {
      return room(interval_bounds(limits, points[i], points[i + 1], inside[i], delta, x, k[i + 1]));
    };
    k[i] = controllable(f, cap, k[i + 1].hi);
    if (!(k[i].lo <= k[i].hi)) {
      out.stuck_at = i;
      return out;
    }
  }
  // Forwards: the fastest speed each time, within the controllable speeds.
  out.x.assign(n, 0.0);
  out.u.assign(n - 1, 0.0);
  out.x[0] = k[0].hi;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double delta = points[i + 1].sigma - points[i].sigma, x = out.x[i];
    const UBounds b = interval_bounds(limits, points[i], points[i + 1], inside[i], delta, x, k[i + 1]);
    const double u = b.empty() ? (k[i + 1].lo - x) / (2.0 * delta) : b.hi;
    const double next = std::clamp(x + 2.0 * delta * u, k[i + 1].lo, k[i + 1].hi);
    out.u[i] = (next - x) / (2.0 * delta);
    out.x[i + 1] = next;
    if (x == 0.0 && next == 0.0) {
      out.stuck_at = i;
      return out;
    }
  }
  return out;
}

}  // namespace

bool can_retime(const Robot& robot) { return robot.parameters().limits.limits_motion(); }

Retimed retime(const LimitEvaluator& evaluator, std::span<const double> t, std::span<const Pose> q,
               const RetimeOptions& options) {
  const Robot& robot = evaluator.robot();
  const Robot frictionless = without_friction(robot);
  const SpeedLimits limits(robot);
  const detail::RetimePath path(t, q, robot.joint_radius());

  Retimed out;
  out.original_duration = t.back() - t.front();
  const auto fail = [&out](RetimeFault fault, double s, Limit limit, const LimitUse& use) {
    out.fault = fault;
    out.fault_s = s;
    out.fault_limit = limit;
    out.fault_use = use;
    return out;
  };

  // The grid points: at the rows every limit of the pose first (what no speed can pass; between
  // rows the re-check finds one broken), then the coefficients of the motion.
  const std::vector<GridPlace> grid = grid_of(path);
  std::vector<PathPoint> points;
  std::vector<char> is_row;  // the point is an input row
  const auto point_at = [&](double s, double sigma, bool at_row) -> std::optional<PathPoint> {
    std::optional<PathPoint> p = detail::path_point(frictionless, path, s, sigma);
    if (p && !at_row) return p;
    Vector6 pose, q1, q2;
    path.at(path.piece_of(s), s, pose, q1, q2);
    const LimitUses uses = evaluator.pose_uses(Pose(pose));
    if (const auto broken = broken_pose_limit(evaluator.checked(), uses)) {
      fail(RetimeFault::impassable, s, *broken, uses[static_cast<std::size_t>(*broken)]);
      return std::nullopt;
    }
    if (!p) fail(RetimeFault::impassable, s, Limit::condition, uses[static_cast<std::size_t>(Limit::condition)]);
    return p;
  };
  points.reserve(grid.size());
  for (const GridPlace& g : grid) {
    std::optional<PathPoint> p = point_at(g.s, g.sigma, g.row);
    if (!p) return out;
    points.push_back(*p);
    is_row.push_back(g.row ? 1 : 0);
  }
  // No faster than the input at its ends: its own speed there (s_dot = 1, sigma_dot = rho), or
  // from rest where it rests (RetimePath: every slider still there, whatever the path speed).
  const auto end_cap = [&](const PathPoint& p, bool rests) { return rests ? kInf : p.rate * p.rate; };
  const double start_cap = end_cap(points.front(), path.rests_at_start()),
               finish_cap = end_cap(points.back(), path.rests_at_end());
  out.starts_at_rest = path.rests_at_start();
  out.ends_at_rest = path.rests_at_end();

  // The speed limit held inside each interval too, and the controllable speeds of the last
  // solve with the first point from which they still hold (the grid unchanged after it).
  std::vector<detail::IntervalInside> inside;
  const auto inside_of = [&](const PathPoint& a, const PathPoint& b) {
    return limits.set & detail::kSpeedBit ? detail::interval_inside(frictionless, path, a, b)
                                          : detail::IntervalInside{};
  };
  std::vector<Range> controllable_speeds;
  std::size_t valid_from = std::numeric_limits<std::size_t>::max();
  // Per interval: a part of one the adaptive rule below cut, which it does not cut again.
  std::vector<char> cut_by_overlap;
  // Cuts each interval j into parts[j] equal parts of sigma (a new point's share of its limits
  // the lower of its neighbours'), keeping the controllable speeds of the points from old
  // point `still_valid` on (the grid is unchanged after it); false when a new point refuses the
  // path (`out` says why). `by_overlap`: the adaptive rule's cut.
  const auto split_intervals = [&](const std::vector<int>& parts, std::size_t still_valid, bool by_overlap) {
    std::vector<PathPoint> old_points = std::move(points);
    std::vector<char> old_rows = std::move(is_row);
    std::vector<char> old_cut = std::move(cut_by_overlap);
    cut_by_overlap.clear();
    std::vector<detail::IntervalInside> old_inside = std::move(inside);
    std::vector<Range> old_k = std::move(controllable_speeds);
    points.clear();
    is_row.clear();
    inside.clear();
    controllable_speeds.clear();
    valid_from = std::numeric_limits<std::size_t>::max();
    for (std::size_t j = 0; j < old_points.size(); ++j) {
      if (j == still_valid) valid_from = points.size();
      points.push_back(old_points[j]);
      is_row.push_back(old_rows[j]);
      controllable_speeds.push_back(j < old_k.size() ? old_k[j] : Range{});
      if (j + 1 == old_points.size()) break;
      const PathPoint &a = old_points[j], &b = old_points[j + 1];
      const char cut = (j < old_cut.size() && old_cut[j]) || (by_overlap && parts[j] > 1);
      cut_by_overlap.insert(cut_by_overlap.end(), static_cast<std::size_t>(std::max(parts[j], 1)), cut);
      if (parts[j] <= 1) {
        inside.push_back(j < old_inside.size() ? old_inside[j] : inside_of(a, b));
        continue;
      }
      for (int m = 1; m < parts[j]; ++m) {
        // The s at that share of sigma on the cubic of sigma(s), then its own sigma exactly.
        const double target = a.sigma + (b.sigma - a.sigma) * m / parts[j];
        double lo = a.s, hi = b.s;
        for (int it = 0; it < 40; ++it) {
          const double mid = 0.5 * (lo + hi);
          (detail::sigma_between_points(mid, a.s, a.sigma, a.rate, b.s, b.sigma, b.rate) < target ? lo : hi) = mid;
        }
        const double s = 0.5 * (lo + hi);
        std::optional<PathPoint> p = point_at(s, a.sigma + path.sigma_between(a.right_piece, a.s, s), false);
        if (!p) return false;
        p->scale = std::min(a.scale, b.scale);
        inside.push_back(inside_of(points.back(), *p));
        points.push_back(*p);
        is_row.push_back(0);
        controllable_speeds.push_back(Range{});
      }
      inside.push_back(inside_of(points.back(), b));
    }
    return true;
  };

  // Where the u that the limits allow at one end of an interval and at the other hardly
  // overlap (the limits' own figures turn quickly there: the path turns back or nearly stops,
  // a slider's friction turns round), one u for the whole interval costs time: such an interval
  // is cut into as many parts as the shift of those ranges asks (four per range's width it
  // moves by, at most 64) and the grid solved again from its last cut backwards, up to
  // kAdaptiveRounds times.
  constexpr int kAdaptiveRounds = 3;
  int adaptive = 0;
  // Where rho changes quickly (the path turns back, nearly stops, or comes to rest at an end),
  // the motion's figures per unit of sigma turn quickly too (where the path turns back, the
  // largest speed the limits allow goes as rho^4): an interval over which log rho changes by
  // more than 0.1 (about 10%, at its ends or its middle, where a turn between two points shows)
  // is cut into as many parts as that takes, at most 64, twice over.
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> parts(points.size() - 1, 1);
    bool any = false;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const double a = points[i].rate, b = points[i + 1].rate;
      const double m = path.rate_at(points[i].right_piece, 0.5 * (points[i].s + points[i + 1].s));
      const double change = std::max({std::abs(std::log(b / a)), std::abs(std::log(m / a)), std::abs(std::log(m / b))});
      if (change > 0.1) {
        parts[i] = static_cast<int>(std::min(64.0, std::ceil(change / 0.1)));
        any = true;
      }
    }
    if (!any) break;
    if (!split_intervals(parts, std::numeric_limits<std::size_t>::max(), false)) return out;
  }
  if (inside.size() + 1 != points.size()) {
    inside.clear();
    for (std::size_t i = 0; i + 1 < points.size(); ++i) inside.push_back(inside_of(points[i], points[i + 1]));
  }
  for (int round = 0;;) {
    const Profile profile =
        time_optimal(limits, points, inside, start_cap, finish_cap, controllable_speeds, valid_from);
    const std::size_t n = points.size();
    if (!profile.stuck_at && adaptive < kAdaptiveRounds) {
      std::vector<int> parts(n - 1, 1);
      bool any = false;
      std::size_t last = 0;
      for (std::size_t i = 0; i + 1 < n; ++i) {
        if (i < cut_by_overlap.size() && cut_by_overlap[i]) continue;
        UBounds near, far;
        detail::clip_limits(limits, points[i], points[i].right, SpeedAt{profile.x[i], 0.0, profile.x[i], profile.x[i]},
                            detail::kAllRetimedLimits, near);
        detail::clip_limits(limits, points[i + 1], points[i + 1].left,
                            SpeedAt{profile.x[i + 1], 0.0, profile.x[i + 1], profile.x[i + 1]},
                            detail::kAllRetimedLimits, far);
        if (near.empty() || far.empty()) continue;
        const double overlap = std::min(near.hi, far.hi) - std::max(near.lo, far.lo);
        const double width = std::min(near.hi - near.lo, far.hi - far.lo);
        if (std::isfinite(width) && width > 0.0 && overlap < 0.5 * width) {
          const double shift = (width - overlap) / width;  // in widths
          parts[i] = static_cast<int>(std::min(64.0, std::ceil(4.0 * shift) + 1.0));
          any = true;
          last = i;
        }
      }
      ++adaptive;
      if (any) {
        if (!split_intervals(parts, last + 1, true)) return out;
        continue;
      }
      adaptive = kAdaptiveRounds;
    }
    if (profile.stuck_at) {
      // Said at the first point of the path where holding still breaks a force or torque
      // limit (the backward pass meets the last one first), else where the pass got stuck.
      std::size_t at = *profile.stuck_at;
      Limit limit = limits.set & detail::kForceBit ? Limit::force : Limit::motor_torque;
      LimitUses held;
      bool found = false;
      for (std::size_t j = 0; j < n && !found; ++j) {
        held = evaluator.uses(points[j].q, Vector6::Zero(), Vector6::Zero());
        for (Limit l : {Limit::force, Limit::motor_torque})
          if (evaluator.checked()[static_cast<std::size_t>(l)] && exceeds(l, held[static_cast<std::size_t>(l)].use)) {
            at = j;
            limit = l;
            found = true;
            break;
          }
      }
      if (!found) held = evaluator.uses(points[at].q, Vector6::Zero(), Vector6::Zero());
      return fail(RetimeFault::stuck, points[at].s, limit, held[static_cast<std::size_t>(limit)]);
    }

    // The time at each grid point.
    std::vector<double> times(n, 0.0);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const double speeds = std::sqrt(profile.x[i]) + std::sqrt(profile.x[i + 1]);
      times[i + 1] = times[i] + 2.0 * (points[i + 1].sigma - points[i].sigma) / speeds;
    }
    out.grid_duration = out.duration = times.back();
    if (!(out.duration <= options.max_duration)) {
      LimitUse use;
      use.value = out.duration;
      use.bound = options.max_duration;
      use.use = use.value / use.bound;
      return fail(RetimeFault::too_long, points.front().s, Limit::slider_speed, use);
    }
    out.refinements = round;
    out.s.resize(n);
    out.s_dot.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      out.s[j] = points[j].s;
      out.s_dot[j] = std::sqrt(profile.x[j]) / points[j].rate;
    }

    // The rows: every input row at the time the motion passes it, and between two of them
    // equal steps of at most options.step.
    out.t.clear();
    out.q.clear();
    std::vector<double> row_s;
    std::size_t interval = 0, row = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (!is_row[j]) continue;
      if (j == 0) {
        out.t.push_back(0.0);
        out.q.push_back(q[row++]);
        row_s.push_back(points[0].s);
        continue;
      }
      const double from = out.t.back(), span = times[j] - from;
      const auto steps = static_cast<std::size_t>(std::max(1.0, std::ceil(span / options.step - 1e-9)));
      for (std::size_t m = 1; m < steps; ++m) {
        const double tau = from + span * static_cast<double>(m) / static_cast<double>(steps);
        while (interval + 2 < n && times[interval + 1] <= tau) ++interval;
        const double local = tau - times[interval];
        const PathPoint &a = points[interval], &b = points[interval + 1];
        const double sigma =
            std::clamp(a.sigma + std::sqrt(profile.x[interval]) * local + 0.5 * profile.u[interval] * local * local,
                       a.sigma, b.sigma);
        // s at sigma: the cubic with ds/dsigma = 1/rho at both ends (its error the fourth power
        // of the interval).
        const double h = b.sigma - a.sigma, v = (sigma - a.sigma) / h, v2 = v * v, v3 = v2 * v;
        const double s = std::clamp((2 * v3 - 3 * v2 + 1) * a.s + (v3 - 2 * v2 + v) * h / a.rate +
                                        (-2 * v3 + 3 * v2) * b.s + (v3 - v2) * h / b.rate,
                                    a.s, b.s);
        Vector6 pose, q1, q2;
        path.at(path.piece_of(s), s, pose, q1, q2);
        out.t.push_back(tau);
        out.q.emplace_back(pose);
        row_s.push_back(s);
      }
      out.t.push_back(times[j]);
      out.q.push_back(q[row++]);
      row_s.push_back(points[j].s);
    }
    out.duration = out.t.back();

    // Which limits are active at each grid point: the one whose rows bound u where the
    // result's u is (at the point's own x, both sides), or the speed limit where x is at its cap.
    for (auto& v : out.speed_allowed_by) v.assign(n, std::numeric_limits<double>::quiet_NaN());
    out.binding_at.assign(n, 0);
    out.binding = {};
    const auto mark = [&](std::size_t j, LimitMask bits) {
      for (std::size_t k = 0; k < kRetimedLimits.size(); ++k)
        if (bits & (1u << k)) {
          const Limit limit = kRetimedLimits[k];
          out.binding_at[j] |= static_cast<std::uint16_t>(1u << static_cast<unsigned>(limit));
          out.binding[static_cast<std::size_t>(limit)] = true;
        }
    };
    for (std::size_t j = 0; j < n; ++j) {
      const PathPoint& p = points[j];
      const double x = profile.x[j];
      for (const auto& [side, u] :
           {std::pair{&p.right, profile.u[std::min(j, n - 2)]}, std::pair{&p.left, profile.u[j > 0 ? j - 1 : 0]}}) {
        UBounds own;
        detail::clip_limits(limits, p, *side, SpeedAt{x, 0.0, x, x}, detail::kAllRetimedLimits, own);
        const double tolerance = 1e-6 * (1.0 + std::abs(u));
        if (std::abs(u - own.hi) <= tolerance) mark(j, own.hi_by);
        if (std::abs(u - own.lo) <= tolerance) mark(j, own.lo_by);
      }
      if (x >= (1.0 - 1e-6) * detail::speed_cap(limits, p, detail::kSpeedBit)) mark(j, detail::kSpeedBit);
    }
    // The speed each limit allows alone, for the picture: at about 500 points.
    const std::size_t stride = std::max<std::size_t>(1, n / 500);
    std::array<double, kRetimedLimits.size()> previous;
    previous.fill(1.0);
    for (std::size_t j = 0; options.speeds_allowed; j = std::min(j + stride, n - 1)) {
      const PathPoint& p = points[j];
      for (std::size_t k = 0; k < kRetimedLimits.size(); ++k) {
        const auto bit = static_cast<LimitMask>(1u << k);
        if (!(limits.set & bit)) {
          out.speed_allowed_by[k][j] = kInf;
          continue;
        }
        // The largest x with room for some u at this point's own sides: the speed limit's in
        // closed form, the others looked for about the previous point's.
        const auto alone = [&](double xx) {
          UBounds b;
          detail::clip_limits(limits, p, p.right, SpeedAt{xx, 0.0, xx, xx}, bit, b);
          detail::clip_limits(limits, p, p.left, SpeedAt{xx, 0.0, xx, xx}, bit, b);
          return room(b);
        };
        const double cap = max_x(p);
        const double top = bit == detail::kSpeedBit ? std::min(cap, detail::speed_cap(limits, p, bit))
                                                    : highest_with_room(alone, cap, previous[k]);
        if (top > 0.0 && top < cap) previous[k] = top;
        out.speed_allowed_by[k][j] = top >= 0.0 && top < cap ? std::sqrt(top) / p.rate : kInf;
      }
      if (j + 1 == n) break;
    }
    if (!options.recheck) return out;

    // The re-check is the feasibility check of those rows, exactly what `check` finds in the
    // file they are written to. Where a sample fails, its grid interval and the ones next to it
    // are halved.
    TrajectoryChecker checker(evaluator, options.step);
    std::vector<char> refine(n - 1, 0);
    std::vector<double> scale_to(n, 1.0);
    std::optional<double> pose_fault_s, first_broken_s;
    LimitUses pose_fault_uses;
    Limit pose_fault_limit = Limit::reach;
    TrajectorySampler::Sample sample;
    LimitUses uses;
    const auto judge = [&] {
      while (checker.next(sample, uses)) {
        bool broken = false;
        double worst = 1.0;
        for (int l = 0; l < kLimitCount; ++l) {
          const auto li = static_cast<std::size_t>(l);
          if (!evaluator.checked()[li] || !exceeds(limit_at(l), uses[li].use)) continue;
          broken = true;
          if (!depends_on_pose_only(limit_at(l))) worst = std::max(worst, uses[li].use);
        }
        if (!broken) continue;
        const double s = row_s[sample.row];
        if (!first_broken_s) first_broken_s = s;
        if (const auto p = broken_pose_limit(evaluator.checked(), uses); p && !pose_fault_s) {
          pose_fault_s = s;
          pose_fault_uses = uses;
          pose_fault_limit = *p;
        }
        const auto interval_of = [&](double at) {
          const auto g = static_cast<std::size_t>(std::upper_bound(out.s.begin(), out.s.end(), at) - out.s.begin());
          return std::min(g > 0 ? g - 1 : 0, n - 2);
        };
        refine[interval_of(s)] = 1;
        // A sample at most a thousandth past (or any, from the third round on): the limits are
        // lowered by that and a ten-thousandth more, as well, over the grid intervals its
        // estimates read (the rows either side of it): the rows' velocities and
        // accelerations are means of the pose's, a slider's a nonlinear function of the pose,
        // and near a slider's reversal its Coulomb friction turns with the sign of a velocity a
        // fraction of a mm/s, so that a little past can remain however fine the grid. Further
        // past, the grid missed something between its points (a bend of a limit's curve, a
        // slider reversing): refining it is what helps, first.
        const std::size_t from = interval_of(row_s[sample.row > 0 ? sample.row - 1 : 0]);
        const std::size_t to = interval_of(row_s[std::min(sample.row + 1, row_s.size() - 1)]) + 1;
        if (worst <= 1.001 || round >= 2)
          for (std::size_t m = from > 0 ? from - 1 : 0; m <= std::min(to + 1, n - 1); ++m)
            scale_to[m] = std::min(scale_to[m], points[m].scale * (1.0 / worst - 1e-4));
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
    // Halve every interval that failed, and its neighbours, with their limits lowered.
    std::vector<int> parts(n - 1, 1);
    std::size_t last = 0;
    for (std::size_t j = 0; j + 1 < n; ++j)
      if (refine[j] || (j > 0 && refine[j - 1]) || (j + 2 < n && refine[j + 1])) parts[j] = 2, last = j + 1;
    for (std::size_t j = 0; j < n; ++j)
      if (scale_to[j] < points[j].scale) points[j].scale = scale_to[j], last = std::max(last, std::min(j + 1, n - 1));
    if (!split_intervals(parts, last + 1, false)) return out;
    ++round;
  }
}

}  // namespace hexaglide
