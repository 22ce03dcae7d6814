// The feasibility check's verdict is the motion's (docs/model.md "Feasibility of a trajectory"):
// on generated motions whose peak use of one limit is known here in closed form to be 5% within
// or 5% beyond it, the check says feasible exactly for the ones within. The motions: smooth
// (a sine, at least 25 rows a period, any phase at the ends) and sampled bang-bang (accelerate,
// then brake, the switch anywhere between two rows). The limits and their closed forms, for
// the thesis' robot (massless legs, vertical rails, the platform level over the base's centre):
// - slider speed |z_dot| and acceleration |z_ddot| (every slider moves with the centre);
// - force m |g + z_ddot| / 6 on each actuator (the legs alike by symmetry);
// - motor torque J_r a_m + L tau k, written here from docs/model.md "Motors";
// - rail: the sliders at z + (1157.6459723565927 - 400) mm (the reference pose's heights);
// - floor: the level platform's points at the centre's height;
// - reach: a horizontal move in x, each bar's horizontal span from the spec's tables of the
//   joints B'_i and the rails' feet G_i.
// Breaking the check to see these fail: the natural spline's accelerations (its ringing: a
// sampled bang-bang read past its own acceleration). A zero acceleration at the end rows alone
// is not caught here (at 25 rows a period the second row reads within 5% of a peak at the
// first); trajectory_check_test's parabola and bang-bang tests catch it.
#include <rapidcheck.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "generated_values.hpp"
#include "hexaglide/feasibility/trajectory_check.hpp"
#include "property_cases.hpp"

namespace hexaglide {
namespace {

constexpr double kReferenceHeight = 1157.6459723565927;  // every z_i at (0, 0, 400, 0, 0, 0)
constexpr double kMass = 3.0;                            // the thesis' platform, kg
// The spec's tables (docs/model.md "Base and rails", "Platform"), mm.
constexpr std::array<std::array<double, 2>, 6> kRailFeet{{{523.3392, -656.8500},
                                                          {523.3392, 656.8500},
                                                          {307.1792, 781.6500},
                                                          {-830.5184, 124.8000},
                                                          {-830.5184, -124.8000},
                                                          {307.1792, -781.6500}}};
constexpr std::array<std::array<double, 2>, 6> kJoints{{{244.6871, -66.6589},
                                                        {244.6871, 66.6589},
                                                        {-64.6153, 245.2346},
                                                        {-180.0718, 178.5758},
                                                        {-180.0718, -178.5758},
                                                        {-64.6153, -245.2346}}};

/// A motion of one coordinate, u(t) about `centre` (z, or x for the reach), with its derivatives.
struct Motion {
  bool bang_bang = false;
  double amplitude = 0, omega = 0, phase = 0;  // smooth: centre + amplitude sin(omega t + phase)
  double accel = 0, tau = 0;                   // bang-bang: +accel until tau, -accel after
  double centre = 400, duration = 1, step = 0.01;

  double u(double t) const {
    if (!bang_bang) return centre + amplitude * std::sin(omega * t + phase);
    return centre + (t <= tau
                         ? 0.5 * accel * t * t
                         : 0.5 * accel * tau * tau + accel * tau * (t - tau) - 0.5 * accel * (t - tau) * (t - tau));
  }
  double u1(double t) const {
    if (!bang_bang) return amplitude * omega * std::cos(omega * t + phase);
    return t <= tau ? accel * t : accel * tau - accel * (t - tau);
  }
  double u2(double t) const {
    if (!bang_bang) return -amplitude * omega * omega * std::sin(omega * t + phase);
    return t <= tau ? accel : -accel;
  }
  /// The largest of f over the motion, on a grid 100 times finer than its rows.
  double peak(const std::function<double(double)>& f) const {
    double m = -1e300;
    const int n = static_cast<int>(std::ceil(duration / step)) * 100;
    for (int j = 0; j <= n; ++j) m = std::max(m, f(duration * j / n));
    return m;
  }
};

/// A motion about `centre` within `max_amplitude` of it.
Motion generate_motion(double centre, double max_amplitude) {
  Motion m;
  m.centre = centre;
  m.bang_bang = property::pick(2) == 1;
  if (m.bang_bang) {
    // Accelerate until tau, then brake: at most until 2 tau, where it comes to rest a tau^2
    // above where it started.
    m.step = property::within(1e-3, 10e-3);
    m.tau = property::within(0.3, 1.0);
    m.duration = m.tau * property::within(1.3, 2.0);
    m.accel = property::within(0.2, 1.0) * max_amplitude / (m.tau * m.tau);
    m.centre -= 0.5 * max_amplitude;
  } else {
    m.step = property::within(0.5e-3, 10e-3);
    const double period = property::within(30.0, 200.0) * m.step;
    m.omega = 2 * std::numbers::pi / period;
    m.duration = property::within(1.0, 3.0) * period;
    m.amplitude = property::within(0.2, 1.0) * max_amplitude;
    m.phase = property::within(0.0, 2 * std::numbers::pi);
  }
  RC_LOG() << (m.bang_bang ? "bang-bang" : "smooth") << " motion: rows every " << m.step << " s over " << m.duration
           << " s, amplitude " << m.amplitude << " omega " << m.omega << " phase " << m.phase << ", accel " << m.accel
           << " switch " << m.tau;
  return m;
}

/// The check of the motion's rows (in z, or x when `horizontal`).
FeasibilityRecord check(const Robot& robot, const Motion& m, bool horizontal) {
  const LimitEvaluator evaluator(robot);
  TrajectoryChecker checker(evaluator);
  TrajectorySampler::Sample s;
  LimitUses uses;
  const int rows = static_cast<int>(std::round(m.duration / m.step));
  for (int k = 0; k <= rows; ++k) {
    const double t = m.duration * k / rows;
    checker.push(t, horizontal ? Pose(m.u(t), 0, 400, 0, 0, 0) : Pose(0, 0, m.u(t), 0, 0, 0));
    while (checker.next(s, uses)) {
    }
  }
  checker.finish();
  while (checker.next(s, uses)) {
  }
  return checker.record();
}

/// The peak use of the limit under test, in closed form, for the motion and a robot whose
/// bound of it is 1 (the robot's own bound is then set to peak / target).
enum class Tested { speed, acceleration, force, motor_torque, rail, floor, reach };

// lab.json's drive, at an efficiency of 1: with losses the torque jumps where a slider reverses
// (the losses change side), and rows a few ms apart need not fall on the side of the jump
// that is the larger.
constexpr double kLead = 10.0, kEfficiency = 1.0, kRotorInertia = 1.3e-5;

/// The motor torque (N m) at one instant of a vertical motion (docs/model.md "Motors").
double motor_torque(const Motion& m, double t) {
  const double lambda_dot = -m.u1(t), lambda_ddot = -m.u2(t);             // positive down
  const double tau = -kMass * (property::kGravityMm + m.u2(t)) / 6000.0;  // N, positive down
  const double radians_per_m = 2 * std::numbers::pi / (kLead / 1000.0);
  const double load = tau / radians_per_m;
  const double drive = tau * lambda_dot >= 0 ? load / kEfficiency : load * kEfficiency;
  return kRotorInertia * radians_per_m * lambda_ddot / 1000.0 + drive;
}

/// Each bar's horizontal span at centre x (level, y = 0, z = 400), mm.
double largest_span(double x) {
  double worst = 0;
  for (int i = 0; i < 6; ++i)
    worst = std::max(worst, std::hypot(x + kJoints[i][0] - kRailFeet[i][0], kJoints[i][1] - kRailFeet[i][1]));
  return worst;
}

// One limit at a time, 5% within or beyond: the verdict, which limit breaks first, and the
// worst use the check reports within 2% of the closed form's.
TEST(CheckProperty, TheVerdictIsTheMotionsWithinFivePerCent) {
  property::check_cases(150 / property::kCaseDivisor, [] {
    const auto tested = static_cast<Tested>(property::pick(7));
    const double target = *rc::gen::element(0.95, 1.05);
    RC_TAG(static_cast<int>(tested));
    RobotParameters p;
    Limit limit = Limit::reach;
    double peak = 0;
    Motion m;
    bool horizontal = false;
    switch (tested) {
      case Tested::speed:
        m = generate_motion(400, 100);
        peak = m.peak([&](double t) { return std::abs(m.u1(t)); });
        p.limits.max_slider_speed = peak / target;
        limit = Limit::slider_speed;
        break;
      case Tested::acceleration:
        m = generate_motion(400, 100);
        peak = m.peak([&](double t) { return std::abs(m.u2(t)); });
        p.limits.max_slider_acceleration = peak / target;
        limit = Limit::slider_acceleration;
        break;
      case Tested::force:
        m = generate_motion(400, 100);
        peak = m.peak([&](double t) { return kMass * std::abs(property::kGravityMm + m.u2(t)) / 6000.0; });
        p.limits.max_force = peak / target;
        limit = Limit::force;
        break;
      case Tested::motor_torque:
        m = generate_motion(400, 100);
        p.drives.screw_lead = kLead;
        p.drives.efficiency = kEfficiency;
        p.drives.rotor_inertia = kRotorInertia;
        peak = m.peak([&](double t) { return std::abs(motor_torque(m, t)); });
        p.limits.max_motor_torque = peak / target;
        limit = Limit::motor_torque;
        break;
      case Tested::rail: {
        m = generate_motion(400, 150);
        const double offset = kReferenceHeight - 400.0;
        const double top = m.peak([&](double t) { return m.u(t) + offset; });
        const double bottom = -m.peak([&](double t) { return -(m.u(t) + offset); });
        // A rail centred on the sliders' travel, its half length the travel's over the target.
        const double half = 0.5 * (top - bottom) / target;
        p.rail_bottom = 0.5 * (top + bottom) - half;
        p.rail_length = 2 * half;
        RC_PRE(p.rail_bottom > 50.0);
        peak = target;
        limit = Limit::rail;
        break;
      }
      case Tested::floor: {
        m = generate_motion(400, 300);
        // The lowest height made 5% of the prism's height (1800 mm) above or below the floor.
        const double lowest = -m.peak([&](double t) { return -m.u(t); });
        const double wanted = (1.0 - target) * (p.rail_bottom + p.rail_length);
        m.centre += wanted - lowest;
        peak = target;
        limit = Limit::floor;
        break;
      }
      case Tested::reach: {
        // A move in x; the bars made the length that the widest span is the target's share of.
        m = generate_motion(0, 60);
        p.bar_length = m.peak([&](double t) { return largest_span(m.u(t)); }) / target;
        horizontal = true;
        peak = target;
        limit = Limit::reach;
        break;
      }
    }
    RC_PRE(!find_parameter_error(p).has_value());
    RC_LOG() << "limit " << limit_name(limit) << ", target use " << target << ", closed-form peak " << peak;
    const Robot robot(p);
    const FeasibilityRecord r = check(robot, m, horizontal);
    const double worst = r.worst()[static_cast<std::size_t>(limit)].use;
    RC_LOG() << "feasible " << r.feasible() << ", worst use " << worst
             << (r.first_violation() ? ", first: " + std::string(limit_name(r.first_violation()->limit)) : "");
    RC_ASSERT(r.feasible() == (target < 1.0));
    if (!r.feasible()) RC_ASSERT(r.first_violation()->limit == limit);
    // Within 4% of the closed form: a peak at the first or last row reads the nearest inner
    // row's acceleration, (omega h)^2 (1 + 1/6) / 2 below a sine's at 30 rows a period.
    RC_ASSERT(std::abs(worst - target) <= 0.04 * target);
  });
}

}  // namespace
}  // namespace hexaglide
