#include "hexaglide/workspace/joint_angles.hpp"

#include <algorithm>
#include <cmath>

namespace hexaglide {
namespace {

/// The angle between two unit vectors from their chord: 2 asin(|a - b| / 2), accurate to
/// rounding from 0 to well past pi/2 (a bar turns less than that in its joint), with one asin
/// where atan2 of |a x b| and a . b costs a cross product and more.
double angle_between(const Vector3& a, const Vector3& b) {
  return 2.0 * std::asin(std::min(1.0, 0.5 * (a - b).norm()));
}

/// Bar i's unit direction from its slider S_i to its platform joint B_i.
Vector3 bar_direction(const Robot& robot, const IkResult& ik, int i) {
  return (ik.p_WB[static_cast<std::size_t>(i)] - slider_point_W(robot, ik, i)) / robot.bar_length(i);
}

}  // namespace

JointAxes joint_axes(const Robot& robot) {
  // docs/model.md "Joints and collisions": the bars' directions at the reference pose.
  const IkResult reference = inverse_kinematics(robot, reference_pose());
  JointAxes axes;
  for (int i = 0; i < kLegs; ++i) axes.axis[static_cast<std::size_t>(i)] = bar_direction(robot, reference, i);
  return axes;
}

JointAngles joint_angles(const Robot& robot, const IkResult& ik, const Matrix3& R_WP, const JointAxes& axes) {
  JointAngles a;
  for (int i = 0; i < kLegs; ++i) {
    const Vector3 u = bar_direction(robot, ik, i);
    const Vector3& axis = axes.axis[static_cast<std::size_t>(i)];
    a.slider[i] = angle_between(u, axis);
    a.platform[i] = angle_between(u, R_WP * axis);
  }
  return a;
}

JointAngles joint_angles(const Robot& robot, const IkResult& ik, const Matrix3& R_WP) {
  return joint_angles(robot, ik, R_WP, joint_axes(robot));
}

}  // namespace hexaglide
