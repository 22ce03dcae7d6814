#pragma once
/// The boxes the certifier (certify.hpp) splits: platform positions and orientations, the
/// orientation in the rational (Gibbs) parametrisation of the rotation.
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
/// does not enter Phi_q (docs/model.md "Singularities": the rails are vertical).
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
/// docs/model.md "Pose").
Pose pose_from_gibbs(double x, double y, double z, const Vector3& g);

}  // namespace hexaglide
