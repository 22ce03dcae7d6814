#pragma once
/// The video's default motion (docs/interface.md "video (option 3)"): from a start pose to a final pose
/// and back, at rest at the start, the turn and the end.
#include "hexaglide/kinematics/pose.hpp"

namespace hexaglide::app {

/// The pose at phase tau in [0, 1] of the there-and-back motion from `from` to `to`:
/// from + s(tau) (to - from) with s(tau) = (1 - cos(2 pi tau)) / 2, so s(0) = s(1) = 0,
/// s(1/2) = 1 and ds/dtau = 0 at all three. Pose coordinates (position and RPY angles) are
/// interpolated linearly.
Pose there_and_back(const Pose& from, const Pose& to, double tau);

/// The phase of frame k (0-based) of n >= 2 frames: k / (n - 1), so that the first and the
/// last frame are both the start pose.
inline double frame_phase(int k, int n) { return n > 1 ? static_cast<double>(k) / (n - 1) : 0.0; }

}  // namespace hexaglide::app
