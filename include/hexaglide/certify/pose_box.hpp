#pragma once
/// The building blocks of the certifier (certify.hpp) that can be checked on their own: boxes
/// of platform positions and orientations, the rational (Gibbs) parametrisation of the
/// rotation, and rigorous enclosures over a box (interval arithmetic rounded outward).
#include <array>

#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide {

/// A closed interval [lower, upper] of doubles.
struct Range {
  double lower = 0.0;
  double upper = 0.0;

  double width() const { return upper - lower; }
  double middle() const { return 0.5 * (lower + upper); }
  bool contains(double v) const { return lower <= v && v <= upper; }
};

/// A box of platform poses with any height: the centre C's x and y (mm) and the orientation's
/// Gibbs vector g = tan(theta / 2) u (rotation by theta about the unit axis u). The height
/// does not enter Phi_q (geometry.md "Singularities": the rails are vertical).
struct PoseBox {
  Range x, y;
  std::array<Range, 3> g;
};

/// R_WP of the Gibbs vector g: ((1 - g.g) I + 2 g g^T + 2 [g]x) / (1 + g.g) (Cayley's formula,
/// only + - * /): the rotation by 2 atan |g| about g.
Matrix3 rotation_from_gibbs(const Vector3& g);

/// The Gibbs vector of a rotation R_WP: (R32 - R23, R13 - R31, R21 - R12) / (1 + trace R).
/// Precondition: the rotation angle is below pi (the vector is infinite at pi).
Vector3 gibbs_from_rotation(const Matrix3& R_WP);

/// The rotation angle 2 atan |g| (rad) of the Gibbs vector g, in [0, pi).
double rotation_angle_of_gibbs(const Vector3& g);

/// The pose with centre (x, y, z) and orientation rotation_from_gibbs(g) (roll-pitch-yaw as
/// geometry.md "Pose").
Pose pose_from_gibbs(double x, double y, double z, const Vector3& g);

/// An interval [lower, upper] that contains det(Phi_q) (raw, mm^3, as analyse_jacobian's
/// det_phi_q) at every pose of `box` (at any height), computed in interval arithmetic rounded
/// outward: the smaller of the natural enclosure and the mean-value form
/// det(mid) + grad det(box) . (box - mid). Where a bar cannot reach its rail the radicand is
/// taken as 0 (such poses are outside the workspace). Thread-safe.
Range det_phi_q_enclosure(const Robot& robot, const PoseBox& box);

/// False only when no pose of `box` (at any height) can be in the workspace with a rotation
/// angle of at most `max_angle` (rad) and every bar at least `min_bar_angle` (rad) from
/// horizontal: the interval form of geometry.md "Workspace"'s conditions, each test pruning
/// only what is surely outside (every bar reaches its rail; the fifteen platform points
/// horizontally inside the base hexagon; a non-empty range of heights for the conditions
/// linear in z). True means "may hold one". Thread-safe.
bool box_may_hold_workspace_pose(const Robot& robot, const PoseBox& box, double max_angle,
                                 double min_bar_angle = 0.0);

}  // namespace hexaglide
