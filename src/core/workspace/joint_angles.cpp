#include "hexaglide/workspace/joint_angles.hpp"

#include <cmath>

namespace hexaglide {
namespace {

/// The angle between two unit vectors, accurate at 0 and at pi.
double angle_between(const Vector3& a, const Vector3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

/// Bar i's unit direction from its slider S_i to its platform joint B_i.
Vector3 bar_direction(const Robot& robot, const IkResult& ik, int i) {
  return (ik.p_WB[static_cast<std::size_t>(i)] - slider_point_W(robot, ik, i)) / robot.bar_length();
}

}  // namespace

JointAngles joint_angles(const Robot& robot, const IkResult& ik, const Matrix3& R_WP) {
  // The mounting axes: the bars' directions at the reference pose (docs/model.md "Joints and
  // collisions"), where the platform's frame is the world's.
  const IkResult reference = inverse_kinematics(robot, reference_pose());
  JointAngles a;
  for (int i = 0; i < kLegs; ++i) {
    const Vector3 u = bar_direction(robot, ik, i), axis = bar_direction(robot, reference, i);
    a.slider[i] = angle_between(u, axis);
    a.platform[i] = angle_between(u, R_WP * axis);
  }
  return a;
}

}  // namespace hexaglide
