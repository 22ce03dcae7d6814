#pragma once
/// What the certifier proves over one box of poses: an enclosure of det(Phi_q), in interval
/// arithmetic rounded outward.
#include "hexaglide/certify/pose_box.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide {

/// An interval [lower, upper] that contains det(Phi_q) (raw, mm^3, as analyse_jacobian's
/// det_phi_q) at every pose of `box` (at any height), computed in interval arithmetic rounded
/// outward: the smaller of the natural enclosure and the mean-value form
/// det(mid) + grad det(box) . (box - mid). Where a bar cannot reach its rail the radicand is
/// taken as 0 (such poses are outside the workspace). Thread-safe. Throws std::invalid_argument
/// with find_certify_robot_error's message for a robot whose rails are not all vertical.
Range det_phi_q_enclosure(const Robot& robot, const PoseBox& box);

}  // namespace hexaglide
