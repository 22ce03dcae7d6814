#pragma once
/// Whether a box of poses may hold a workspace pose: the workspace's conditions in interval
/// arithmetic rounded outward, pruning only what is surely outside.
#include "hexaglide/certify/pose_box.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide {

/// False only when no pose of `box` (at any height) can be in the workspace with a rotation
/// angle of at most `max_angle` (rad) and every bar at least `min_bar_angle` (rad) from
/// horizontal: the interval form of docs/model.md "Workspace for a fixed orientation"'s conditions, each test pruning
/// only what is surely outside (every bar reaches its rail; the fifteen platform points
/// horizontally inside the base hexagon; a non-empty range of heights for the conditions
/// linear in z). True means "may hold one". Thread-safe. Throws std::invalid_argument with
/// find_certify_robot_error's message for a robot whose rails are not all vertical.
bool box_may_hold_workspace_pose(const Robot& robot, const PoseBox& box, double max_angle, double min_bar_angle = 0.0);

}  // namespace hexaglide
