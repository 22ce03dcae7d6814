#include "feasibility/speed_bounds.hpp"

#include <algorithm>
#include <cmath>

#include "hexaglide/dynamics/drive.hpp"
#include "hexaglide/dynamics/mechanism_dynamics.hpp"
#include "hexaglide/model/units.hpp"

namespace hexaglide::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Each bound aimed 1e-5 inside its limit: the re-check's row velocities and accelerations are
/// means of the pose's over the rows about each (row_estimates.hpp), and a slider's is a
/// nonlinear function of the pose, so between grid points it can read a few millionths past
/// what the grid holds (the re-check lowers the bound further where it still does).
constexpr double kInside = 1.0 - 1e-5;

/// An affine function of x, p + s x.
struct Affine {
  double p = 0.0, s = 0.0;
};

/// The set {u : c0 + c1 u <= bound} as a half-line: `upper` when it bounds u from above.
struct HalfLine {
  bool all = false, none = false, upper = true;
  double at = 0.0;
};

HalfLine half_line(double c0, double c1, double bound) {
  HalfLine h;
  if (c1 == 0.0) {
    (c0 <= bound ? h.all : h.none) = true;
    return h;
  }
  h.upper = c1 > 0.0;
  h.at = (bound - c0) / c1;
  return h;
}

/// Narrows b to the union of two half-lines {c0a + c1a u <= bound} or {c0b + c1b u <= bound}
/// (a motor torque where the drive's losses change side: drive.hpp). Where the union leaves
/// two pieces of b, the upper one is kept.
void clip_either(UBounds& b, double c0a, double c1a, double c0b, double c1b, double bound) {
  const HalfLine x = half_line(c0a, c1a, bound), y = half_line(c0b, c1b, bound);
  if (x.all || y.all) return;
  if (x.none && y.none) {
    b.feasible = false;
    return;
  }
  if (x.none || y.none) {
    const HalfLine& h = x.none ? y : x;
    h.upper ? b.lower_hi(h.at) : b.raise_lo(h.at);
    return;
  }
  if (x.upper == y.upper) {
    x.upper ? b.lower_hi(std::max(x.at, y.at)) : b.raise_lo(std::min(x.at, y.at));
    return;
  }
  // u <= below or u >= above: nothing excluded when they overlap, else the gap between.
  const double below = x.upper ? x.at : y.at, above = x.upper ? y.at : x.at;
  if (above <= below) return;
  if (b.hi <= below || b.lo >= above) return;
  if (b.hi >= above)
    b.raise_lo(above);
  else if (b.lo <= below)
    b.lower_hi(below);
  else
    b.feasible = false;  // b lies inside the gap
}

/// Tangent of phi at w: p + s x.
Affine tangent(double phi, double slope, double w) { return {phi - slope * w, slope}; }

/// Chord of phi over [w_lo, w_hi].
Affine chord(double phi_lo, double phi_hi, double w_lo, double w_hi) {
  if (!(w_hi > w_lo)) return {phi_lo, 0.0};
  const double s = (phi_hi - phi_lo) / (w_hi - w_lo);
  return {phi_lo - s * w_lo, s};
}

}  // namespace

SpeedLimits::SpeedLimits(const Robot& r) : robot(r) {
  const LimitParameters& l = r.parameters().limits;
  max_speed = l.max_slider_speed.value_or(kInf) * kInside;
  max_acceleration = l.max_slider_acceleration.value_or(kInf) * kInside;
  max_force = l.max_force.value_or(kInf) * kInside;
  max_torque = l.max_motor_torque.value_or(kInf) * kInside;
  friction = r.has_rail_friction();
  for (int i = 0; i < kLegs; ++i) coulomb[i] = r.leg(i).dynamics.coulomb_friction;
  set = (l.max_slider_speed ? kSpeedBit : 0) | (l.max_slider_acceleration ? kAccelerationBit : 0) |
        (l.max_force ? kForceBit : 0) | (l.max_motor_torque ? kTorqueBit : 0);
  const DriveParameters& d = r.parameters().drives;
  if (d.screw_lead) {
    // drive.hpp's motor_load, its torque split into the rotor's and the load's.
    const double radians_per_m = motor_radians_per_metre(d);
    inertia = d.rotor_inertia * radians_per_m / kMmPerM;  // N m per mm/s^2
    load = 1.0 / radians_per_m;                           // N m per N
    efficiency = d.efficiency;
  }
}

double speed_cap(const SpeedLimits& limits, const PathPoint& p, LimitMask mask) {
  if (!(mask & kSpeedBit) || !std::isfinite(limits.max_speed)) return kInf;
  const double v = limits.max_speed * p.scale, fastest = p.lambda1.cwiseAbs().maxCoeff();
  return fastest > 0.0 ? (v / fastest) * (v / fastest) : kInf;
}

void clip_limits(const SpeedLimits& limits, const PathPoint& p, const PathSide& side, const SpeedAt& at, LimitMask mask,
                 UBounds& b) {
  mask &= limits.set;
  const bool loads = (mask & (kForceBit | kTorqueBit)) != 0;
  const bool near = at.w1 == 0.0;
  // Friction phi_i(x) = f_i(lambda'_i sqrt(x)) (mechanism_dynamics.hpp's rail_friction, odd in
  // the speed), added to tau: concave in x where lambda' > 0, convex where lambda' < 0.
  Vector6 phi0 = Vector6::Zero(), phi_lo = phi0, phi_hi = phi0, slope_lo = phi0, slope_hi = phi0;
  double w_lo = at.w_lo, w_hi = at.w_hi;
  if (loads && limits.friction) {
    if (near) {
      phi0 = rail_friction(limits.robot, p.lambda1 * std::sqrt(std::max(at.w0, 0.0)));
    } else {
      w_lo = std::max(w_lo, 0.0);
      w_hi = std::max(w_hi, w_lo);
      phi_lo = rail_friction(limits.robot, p.lambda1 * std::sqrt(w_lo));
      phi_hi = rail_friction(limits.robot, p.lambda1 * std::sqrt(w_hi));
      // Tangents at the ends of the range, kept off x = 0 where sqrt(x) is vertical (any
      // tangent bounds a concave function from above everywhere).
      const double floor_w = 1e-9 * w_hi;
      const double t_lo = std::max(w_lo, floor_w), t_hi = std::max(w_hi, floor_w);
      if (t_hi > 0.0) {
        const Vector6 r_lo = p.lambda1 * std::sqrt(t_lo), r_hi = p.lambda1 * std::sqrt(t_hi);
        slope_lo = rail_friction_slope(limits.robot, r_lo).cwiseProduct(p.lambda1) / (2.0 * std::sqrt(t_lo));
        slope_hi = rail_friction_slope(limits.robot, r_hi).cwiseProduct(p.lambda1) / (2.0 * std::sqrt(t_hi));
        // The phi at the tangent points (t_lo may sit just above w_lo).
        if (t_lo != w_lo) phi_lo = rail_friction(limits.robot, r_lo);
        w_lo = t_lo;
        w_hi = t_hi;
      }
    }
  }
  const double w0 = at.w0, w1 = at.w1, v = limits.max_speed * p.scale, v2 = v * v;
  const double max_acceleration = limits.max_acceleration * p.scale, max_force = limits.max_force * p.scale;
  for (int i = 0; i < kLegs; ++i) {
    const double l1 = p.lambda1[i], l2 = side.lambda2[i];
    b.by = kSpeedBit;
    if ((mask & kSpeedBit) && l1 != 0.0) b.clip(l1 * l1 * w0, l1 * l1 * w1, v2);
    // Slider acceleration lambda' u + lambda'' x = A0 + A1 u.
    const double A0 = l2 * w0, A1 = l1 + l2 * w1;
    b.by = kAccelerationBit;
    if (mask & kAccelerationBit) {
      b.clip(A0, A1, max_acceleration);
      b.clip(-A0, -A1, max_acceleration);
    }
    if (!loads) continue;
    // tau = a u + b x + c + phi(x): with phi bounded above (for tau <= bound) and below.
    const double base0 = side.b[i] * w0 + p.c[i], base1 = p.a[i] + side.b[i] * w1;
    Affine above{phi0[i], 0.0}, below{phi0[i], 0.0};
    if (!near && limits.friction && l1 != 0.0) {
      // phi is monotone on the range: its values at the ends bound it (a constant, which
      // keeps the row's sense in u); on a narrow range the tangent where the row binds (the
      // top of the range when it bounds u from above: x grows with u at the far end), or the
      // chord, is tight. The affine bound is taken unless its slope would turn the row round.
      const bool concave = l1 > 0.0;
      above = {std::max(phi_lo[i], phi_hi[i]), 0.0};
      below = {std::min(phi_lo[i], phi_hi[i]), 0.0};
      {
        const Affine t_top = tangent(phi_hi[i], slope_hi[i], w_hi), t_bottom = tangent(phi_lo[i], slope_lo[i], w_lo);
        const Affine secant = chord(phi_lo[i], phi_hi[i], w_lo, w_hi);
        const Affine up = concave ? (base1 > 0.0 ? t_top : t_bottom) : secant;
        const Affine down = concave ? secant : (base1 > 0.0 ? t_bottom : t_top);
        const auto keeps_sense = [&](const Affine& f) { return std::abs(f.s * w1) <= 0.5 * std::abs(base1); };
        if (keeps_sense(up)) above = up;
        if (keeps_sense(down)) below = down;
      }
    }
    if (limits.coulomb[i] > 0.0 && std::abs(l1) * std::sqrt(std::max(near ? w0 : w_lo, 0.0)) < kCoulombBandSpeed) {
      const double top = near ? above.p : std::max(above.p + above.s * w_lo, above.p + above.s * w_hi);
      const double bottom = near ? below.p : std::min(below.p + below.s * w_lo, below.p + below.s * w_hi);
      above = {std::max(top, limits.coulomb[i]), 0.0};
      below = {std::min(bottom, -limits.coulomb[i]), 0.0};
    }
    const double up0 = base0 + above.p + above.s * w0, up1 = base1 + above.s * w1;
    const double lo0 = base0 + below.p + below.s * w0, lo1 = base1 + below.s * w1;
    b.by = kForceBit;
    if (mask & kForceBit) {
      b.clip(up0, up1, max_force);
      b.clip(-lo0, -lo1, max_force);
    }
    b.by = kTorqueBit;
    if (mask & kTorqueBit) {
      // torque = I lambda_ddot + L kappa tau; the drive's losses: kappa = 1/eta while the motor
      // drives (tau lambda' >= 0), eta while it is driven. In tau, kappa tau is the larger of
      // the two branches where lambda' > 0 (convex), the smaller where lambda' < 0.
      const double T = limits.max_torque * p.scale, I = limits.inertia, L = limits.load, eta = limits.efficiency;
      const auto branch0 = [&](double t0, double kappa) { return I * A0 + L * kappa * t0; };
      const auto branch1 = [&](double t1, double kappa) { return I * A1 + L * kappa * t1; };
      if (l1 == 0.0) {
        b.clip(branch0(up0, 1.0 / eta), branch1(up1, 1.0 / eta), T);
        b.clip(-branch0(lo0, 1.0 / eta), -branch1(lo1, 1.0 / eta), T);
      } else if (l1 > 0.0) {
        b.clip(branch0(up0, 1.0 / eta), branch1(up1, 1.0 / eta), T);
        b.clip(branch0(up0, eta), branch1(up1, eta), T);
        clip_either(b, -branch0(lo0, 1.0 / eta), -branch1(lo1, 1.0 / eta), -branch0(lo0, eta), -branch1(lo1, eta), T);
      } else {
        clip_either(b, branch0(up0, 1.0 / eta), branch1(up1, 1.0 / eta), branch0(up0, eta), branch1(up1, eta), T);
        b.clip(-branch0(lo0, 1.0 / eta), -branch1(lo1, 1.0 / eta), T);
        b.clip(-branch0(lo0, eta), -branch1(lo1, eta), T);
      }
    }
  }
  b.by = 0;
}

}  // namespace hexaglide::detail
