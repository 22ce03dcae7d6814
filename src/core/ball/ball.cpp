// The ball's equations of motion: docs/ball_model.md, equations B1-B9 (the numbers below).
#include "hexaglide/ball/ball.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace hexaglide {
namespace {

std::array<Vector2, 3> robot_face(const Robot& robot) {
  std::array<Vector2, 3> face;
  for (int j = 0; j < 3; ++j) face[j] = robot.corners_P()[j].head<2>();
  return face;
}

Vector3 planar(const Vector2& v) { return Vector3(v.x(), v.y(), 0.0); }

}  // namespace

BallModel::BallModel(const Robot& robot)
    : BallModel(robot.parameters().ball, robot.parameters().platform.thickness, robot_face(robot),
                robot.parameters().gravity) {}

BallModel::BallModel(const BallParameters& ball, double face_height, const std::array<Vector2, 3>& face, double gravity)
    : ball_(ball), face_height_(face_height), g_W_(0.0, 0.0, -gravity * kMmPerM), face_(face) {
  for (int i = 0; i < 3; ++i) {
    const Vector2 edge = face_[(i + 1) % 3] - face_[i];
    edge_normals_[i] = Vector2(-edge.y(), edge.x()).normalized();  // left of a counter-clockwise edge
  }
}

double BallModel::distance_inside_face(const Vector2& p_PQ) const {
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) d = std::min(d, edge_normals_[i].dot(p_PQ - face_[i]));
  return d;
}

bool BallModel::on_face(const Vector2& p_PQ) const { return distance_inside_face(p_PQ) >= 0.0; }

std::string_view describe(BallEvent event) {
  switch (event) {
    case BallEvent::none: return "rolling";
    case BallEvent::contact_lost: return "contact lost";
    case BallEvent::slipped: return "slipped";
    case BallEvent::left_plate: return "left the plate";
  }
  return "rolling";
}

BallRates ball_rates(const BallModel& model, const BallState& s, const PlatformMotion& platform) {
  const double r = model.radius(), k = model.inertia_ratio();
  const BallParameters& ball = model.parameters();
  const Matrix3 R_PW = platform.R_WP.transpose();
  // Platform-frame quantities: Omega = R^T w, A = R^T alpha (= dOmega/dt), a_C and g in P.
  const Vector3 Omega = R_PW * platform.w_W;
  const Vector3 A = R_PW * platform.alpha_W;
  const Vector3 a_C = R_PW * platform.a_WC;
  const Vector3 g = R_PW * model.gravity_W();
  const Vector3 d(s.p_PQ.x(), s.p_PQ.y(), model.face_height() + r);  // p_PB
  const Vector3 u_dot = planar(s.v_PQ);

  // B2 without its last term R u_ddot: the acceleration of the centre carried by the plate
  // (transport, angular acceleration, centripetal) plus Coriolis.
  const Vector3 a_carried = a_C + A.cross(d) + Omega.cross(Omega.cross(d)) + 2.0 * Omega.cross(u_dot);
  // F / m = a_B - g (B4); its normal part does not depend on u_ddot, which lies in the plane.
  const Vector3 f_carried = a_carried - g;
  const double normal_specific = f_carried.z();  // N / m, mm/s^2

  // B6: (1 + k) u_ddot = -[a_carried - g]_t - k Omega_z J u_dot
  //                      - k r (A_y - sigma_rel Omega_x, -A_x - sigma_rel Omega_y) - c_rr (N / m) u_hat.
  const double sigma_rel = s.spin - Omega.z();
  Vector2 rhs = -f_carried.head<2>();
  rhs -= k * Omega.z() * Vector2(-s.v_PQ.y(), s.v_PQ.x());
  rhs -= k * r * Vector2(A.y() - sigma_rel * Omega.x(), -A.x() - sigma_rel * Omega.y());
  if (ball.rolling_resistance > 0.0 && normal_specific > 0.0) {
    // B9: a couple c_rr r N against the rolling; its direction fades out below the speed scale.
    const double speed = std::sqrt(s.v_PQ.squaredNorm() + kRollingResistanceSpeedScale * kRollingResistanceSpeedScale);
    rhs -= ball.rolling_resistance * normal_specific * (s.v_PQ / speed);
  }

  BallRates rates;
  rates.v_PQ = s.v_PQ;
  rates.a_PQ = rhs / (1.0 + k);
  // B7: the spin about the normal changes only as the normal turns under the rolling ball.
  rates.spin_rate = -(Omega.x() * s.v_PQ.x() + Omega.y() * s.v_PQ.y()) / r;
  // B8: F = m (a_B - g), split into the normal force and the friction force.
  const double force_per_acceleration = model.mass() / kKgMmPerS2PerNewton;  // N per mm/s^2
  BallContact& c = rates.contact;
  c.normal_force = force_per_acceleration * normal_specific;
  c.tangential_force_P = force_per_acceleration * (f_carried.head<2>() + rates.a_PQ);
  c.friction_use = c.normal_force > 0.0 ? c.tangential_force_P.norm() / (ball.friction * c.normal_force)
                                        : std::numeric_limits<double>::infinity();
  return rates;
}

BallEvent ball_event(const BallModel& model, const BallState& state, const BallContact& contact) {
  if (!(contact.normal_force > 0.0)) return BallEvent::contact_lost;
  if (contact.friction_use > 1.0) return BallEvent::slipped;
  if (!model.on_face(state.p_PQ)) return BallEvent::left_plate;
  return BallEvent::none;
}

BallRates step_ball(const BallModel& model, BallState& state, const PlatformMotion& start, const PlatformMotion& middle,
                    const PlatformMotion& end, double dt) {
  const auto advance = [](const BallState& s, const BallRates& k, double h) {
    BallState next;
    next.p_PQ = s.p_PQ + h * k.v_PQ;
    next.v_PQ = s.v_PQ + h * k.a_PQ;
    next.spin = s.spin + h * k.spin_rate;
    return next;
  };
  const BallRates k1 = ball_rates(model, state, start);
  const BallRates k2 = ball_rates(model, advance(state, k1, dt / 2), middle);
  const BallRates k3 = ball_rates(model, advance(state, k2, dt / 2), middle);
  const BallRates k4 = ball_rates(model, advance(state, k3, dt), end);
  state.p_PQ += dt / 6.0 * (k1.v_PQ + 2.0 * k2.v_PQ + 2.0 * k3.v_PQ + k4.v_PQ);
  state.v_PQ += dt / 6.0 * (k1.a_PQ + 2.0 * k2.a_PQ + 2.0 * k3.a_PQ + k4.a_PQ);
  state.spin += dt / 6.0 * (k1.spin_rate + 2.0 * k2.spin_rate + 2.0 * k3.spin_rate + k4.spin_rate);
  return k1;
}

namespace {

Vector3 centre_P(const BallModel& model, const BallState& s) {
  return Vector3(s.p_PQ.x(), s.p_PQ.y(), model.face_height() + model.radius());
}

}  // namespace

Vector3 ball_centre_W(const BallModel& model, const BallState& s, const PlatformMotion& platform) {
  return platform.p_WC + platform.R_WP * centre_P(model, s);
}

Vector3 ball_velocity_W(const BallModel& model, const BallState& s, const PlatformMotion& platform) {
  // B1: v_B = v_C + w x R d + R u_dot.
  return platform.v_WC + platform.w_W.cross(platform.R_WP * centre_P(model, s)) + platform.R_WP * planar(s.v_PQ);
}

Vector3 ball_acceleration_W(const BallModel& model, const BallState& s, const BallRates& rates,
                            const PlatformMotion& platform) {
  // B2: a_B = a_C + alpha x R d + w x (w x R d) + 2 w x R u_dot + R u_ddot.
  const Vector3 Rd = platform.R_WP * centre_P(model, s);
  const Vector3 Ru_dot = platform.R_WP * planar(s.v_PQ);
  return platform.a_WC + platform.alpha_W.cross(Rd) + platform.w_W.cross(platform.w_W.cross(Rd)) +
         2.0 * platform.w_W.cross(Ru_dot) + platform.R_WP * planar(rates.a_PQ);
}

Vector3 ball_angular_velocity_W(const BallModel& model, const BallState& s, const PlatformMotion& platform) {
  // B3: w_B = w + n x R u_dot / r + sigma_rel n, sigma_rel = spin - w . n.
  const Vector3 n = platform.R_WP.col(2);
  const Vector3 Ru_dot = platform.R_WP * planar(s.v_PQ);
  const double sigma_rel = s.spin - platform.w_W.dot(n);
  return platform.w_W + n.cross(Ru_dot) / model.radius() + sigma_rel * n;
}

double ball_energy(const BallModel& model, const BallState& s, const PlatformMotion& platform) {
  const double m = model.mass(), r = model.radius();
  const Vector3 v = ball_velocity_W(model, s, platform);
  const Vector3 w = ball_angular_velocity_W(model, s, platform);
  const double kinetic = 0.5 * m * (v.squaredNorm() + model.inertia_ratio() * r * r * w.squaredNorm());
  const double potential = -m * model.gravity_W().dot(ball_centre_W(model, s, platform));
  return (kinetic + potential) * kJoulesPerKgMm2PerS2;
}

}  // namespace hexaglide
