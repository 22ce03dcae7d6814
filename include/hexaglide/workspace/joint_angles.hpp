#pragma once
/// The joints' angles at a pose (docs/model.md "Joints and collisions"): how far each bar
/// turns in its spherical joint on the slider and its cardan joint on the platform, measured
/// from the bar's direction at the reference pose.
#include <array>

#include "hexaglide/kinematics/inverse_kinematics.hpp"

namespace hexaglide {

/// Each joint's angle (rad, in [0, pi]) between the bar and the joint's mounting axis.
struct JointAngles {
  Vector6 slider = Vector6::Zero();    ///< the spherical joints: the axis fixed in the world
  Vector6 platform = Vector6::Zero();  ///< the cardan joints: the axis turned by R_WP
};

/// The joints' mounting axes: each bar's unit direction u_i = (B_i - S_i) / l at the reference
/// pose (0, 0, 400, 0, 0, 0), where the platform's frame is the world's.
struct JointAxes {
  std::array<Vector3, kLegs> axis;
};
JointAxes joint_axes(const Robot& robot);

/// The joints' angles at the pose of `ik` with orientation R_WP: the angle between the bar's
/// direction u_i and its axis for the slider's joint, and R_WP times that axis for the
/// platform's (2 asin of half their chord: accurate near 0 as well). `axes`: joint_axes(robot),
/// computed once for many poses. Precondition: ik.intersects(). No allocation.
JointAngles joint_angles(const Robot& robot, const IkResult& ik, const Matrix3& R_WP, const JointAxes& axes);
/// The same, computing the axes.
JointAngles joint_angles(const Robot& robot, const IkResult& ik, const Matrix3& R_WP);

}  // namespace hexaglide
