#pragma once
/// A ball rolling without slipping on the platform's top face, driven by the platform's
/// motion (docs/ball_model.md: the derivation, equations B1-B9). No I/O; no allocation.
///
/// Frames and names: W the world, P the platform (origin C, z normal to the plate). Q is the
/// contact point, B the ball's centre: p_PQ = (x, y, h) with h = platform.thickness, and
/// p_PB = (x, y, h + r). Units: mm, s, rad, kg; forces in N.
#include <array>
#include <cstdint>
#include <string_view>

#include "hexaglide/ball/platform_motion.hpp"
#include "hexaglide/model/robot.hpp"
#include "hexaglide/model/units.hpp"

namespace hexaglide {

/// Below this speed (mm/s) of the contact point over the plate, rolling resistance fades out
/// smoothly (its direction u_dot / sqrt(|u_dot|^2 + eps^2)), so that the equations stay smooth
/// at rest (docs/ball_model.md "Rolling resistance").
inline constexpr double kRollingResistanceSpeedScale = 0.1;

/// The ball and the face it rolls on: parameters and the constants derived from them, computed
/// once. Immutable and cheap to copy.
class BallModel {
 public:
  /// The robot's ball on the robot's platform: RobotParameters::ball, the top face
  /// `platform.thickness` above the joints' plane, the triangle of corners_P(), the robot's g.
  explicit BallModel(const Robot& robot);
  /// Any ball on any triangular face (corners counter-clockwise seen from +z, platform frame,
  /// mm) `face_height` above C, in gravity `gravity` (m/s^2, along -z of the world). For
  /// synthetic tests (a plate larger than the robot's). Precondition: valid parameters.
  BallModel(const BallParameters& ball, double face_height, const std::array<Vector2, 3>& face, double gravity);

  const BallParameters& parameters() const { return ball_; }
  double radius() const { return ball_.radius; }
  double mass() const { return ball_.mass; }
  double inertia_ratio() const { return ball_.inertia_ratio; }
  /// Height h of the top face above C (mm).
  double face_height() const { return face_height_; }
  /// g in the world, mm/s^2: (0, 0, -gravity * 1000).
  const Vector3& gravity_W() const { return g_W_; }
  /// The face's corners in platform coordinates (mm).
  const std::array<Vector2, 3>& face() const { return face_; }
  /// True when the contact point (x, y) lies on the face, its edges included.
  bool on_face(const Vector2& p_PQ) const;
  /// Distance (mm) from (x, y) to the nearest edge of the face: positive inside, negative outside.
  double distance_inside_face(const Vector2& p_PQ) const;

 private:
  BallParameters ball_;
  double face_height_ = 0.0;
  Vector3 g_W_;
  std::array<Vector2, 3> face_;
  std::array<Vector2, 3> edge_normals_;  // unit, pointing into the face
};

/// The ball's state (docs/ball_model.md "State").
struct BallState {
  Vector2 p_PQ = Vector2::Zero();  ///< contact point (x, y) in platform coordinates, mm
  Vector2 v_PQ = Vector2::Zero();  ///< its rate (x_dot, y_dot) as seen on the plate, mm/s
  double spin = 0.0;               ///< the ball's angular velocity about the plate normal, w_B . n (rad/s)
};

/// The force of the plate on the ball at the contact point (eq. B8).
struct BallContact {
  double normal_force = 0.0;                     ///< N = F . n (N); > 0 while in contact
  Vector2 tangential_force_P = Vector2::Zero();  ///< F in the plate's plane, platform axes (N)
  /// |F_t| / (mu N): the share of friction used; > 1 slips. +infinity when N <= 0.
  double friction_use = 0.0;
};

/// The time derivative of the state and the contact force that goes with it.
struct BallRates {
  Vector2 v_PQ;      ///< d p_PQ / dt (mm/s)
  Vector2 a_PQ;      ///< d v_PQ / dt (mm/s^2), eq. B6
  double spin_rate;  ///< d spin / dt (rad/s^2), eq. B7
  BallContact contact;
};

/// Why the rolling model stops holding.
enum class BallEvent : std::uint8_t {
  none,          ///< rolling on the face
  contact_lost,  ///< the normal force is not positive: the ball leaves the face upwards
  slipped,       ///< the tangential force exceeds mu times the normal force
  left_plate,    ///< the contact point is off the triangular face
};

/// "contact lost", "slipped", "left the plate" (docs/interface.md "JSON keys": ball `stopped.reason`);
/// "rolling" for none.
std::string_view describe(BallEvent event);

/// The equations of motion B6-B8 at one instant: the state's rates and the contact force, for a
/// platform moving as `platform`. No allocation.
BallRates ball_rates(const BallModel& model, const BallState& state, const PlatformMotion& platform);

/// The first event the state and its contact force show: contact_lost (N <= 0), slipped
/// (friction_use > 1), left_plate (contact point off the face), in that order, or none.
BallEvent ball_event(const BallModel& model, const BallState& state, const BallContact& contact);

/// One classical RK4 step of `dt` seconds from `state` (updated in place): `start`, `middle`
/// and `end` are the platform's motion at t, t + dt/2 and t + dt. Returns the rates at the
/// start of the step (their contact force is the one at t). No allocation.
BallRates step_ball(const BallModel& model, BallState& state, const PlatformMotion& start, const PlatformMotion& middle,
                    const PlatformMotion& end, double dt);

/// The ball's centre in the world (mm), eq. B1's position.
Vector3 ball_centre_W(const BallModel& model, const BallState& state, const PlatformMotion& platform);
/// The velocity of the ball's centre in the world (mm/s), eq. B1.
Vector3 ball_velocity_W(const BallModel& model, const BallState& state, const PlatformMotion& platform);
/// The acceleration of the ball's centre in the world (mm/s^2), eq. B2, with the rates of `rates`.
Vector3 ball_acceleration_W(const BallModel& model, const BallState& state, const BallRates& rates,
                            const PlatformMotion& platform);
/// The ball's angular velocity in the world (rad/s), from the rolling constraint B3.
Vector3 ball_angular_velocity_W(const BallModel& model, const BallState& state, const PlatformMotion& platform);
/// Kinetic plus potential energy of the ball (J), the potential 0 at the world's floor.
double ball_energy(const BallModel& model, const BallState& state, const PlatformMotion& platform);

}  // namespace hexaglide
