#pragma once
/// The search for direct singularities over a region of poses (thesis section 7.2, docs/model.md
/// "Singularities"): every position of the workspace and every orientation whose rotation
/// angle (about any axis) is at most a limit. The thesis claims, from observation, that within
/// pi/6 the robot meets no singularity; this scan checks it by sampling densely, then refining.
///
/// What it measures is the scaled Phi_q (its rotational columns divided by the joint radius
/// s_2: unit-free), as column_interval.hpp does: the 2-norm condition number and |det|. A pose is
/// *singular* when check_pose with reject_singular refuses it: the scaled Phi_q's reciprocal
/// condition number (LU estimate) is below kDirectSingularityReciprocalCondition = 1e-10.
///
/// What a sampled scan can prove: that a singular pose exists (it returns one, inside the
/// workspace, which anyone can check with check_pose). What it cannot: that none exists, since
/// a singular set thinner than the samples' spacing can lie between them; for that, see the
/// certifier (`certify`).
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>

#include "hexaglide/kinematics/pose.hpp"
#include "hexaglide/model/robot.hpp"

namespace hexaglide {

/// How densely the scan samples and how much it refines.
struct SingularityScanOptions {
  /// The region: rotation angles (rad) up to this, about any axis; in (0, pi].
  double max_angle = std::numbers::pi / 6.0;
  /// Positions: the workspace's columns (x, y) at this step (mm), one height each (Phi_q does
  /// not change along a column: the rails are vertical, or the scan refuses the robot).
  double step = 20.0;
  /// Rotation axes, spread evenly over the sphere (a Fibonacci lattice), 1 to 100000.
  int axes = 200;
  /// Rotation angles: shells at most this far apart (rad), from 0 to max_angle, and on with
  /// the same spacing (up to max(search_limit, max_angle)) to find the first singular angle.
  double angle_spacing = 5.0 * std::numbers::pi / 180.0;
  /// The first singular angle is looked for up to max(search_limit, max_angle) (rad).
  double search_limit = std::numbers::pi / 2.0;
  /// How many of the worst samples of each figure are refined locally (Nelder-Mead over
  /// position and rotation, staying inside the workspace and the region); with 0, the worst
  /// sample of each figure is reported as it was sampled.
  int refine = 8;
};

/// The first reason why `options` are unusable (a max_angle outside (0, pi], a step that is
/// not positive or gives more than kMaxWorkspaceColumns columns, ...) or the scan cannot treat
/// `robot` (a tilted rail: the scan's columns have one height each, see Phi_q above), or nothing.
std::optional<std::string> find_scan_option_error(const Robot& robot, const SingularityScanOptions& options);

/// A figure and the pose where it was found.
struct PoseFigure {
  double value = 0.0;
  Pose pose;
};

/// What the scan found.
struct SingularityScan {
  SingularityScanOptions options;
  /// Over the region (rotation angle <= max_angle, positions in the workspace): the largest
  /// condition number of the scaled Phi_q found (by the SVD, as option 4), and the smallest
  /// |det| of it, with their poses. When a singular pose was found in the region, both are
  /// that pose's figures.
  PoseFigure worst_condition;
  PoseFigure min_abs_det;
  /// The thesis' claim at max_angle: no singular pose was found with a rotation angle up to it.
  bool claim_holds = true;
  /// The smallest rotation angle (rad) of a singular pose the scan found, looking up to
  /// `searched_angle`, and that pose (inside the workspace, refused by check_pose with
  /// reject_singular); nothing when none was found.
  std::optional<double> first_singular_angle;
  Pose first_singular_pose;
  double searched_angle = 0.0;
  /// Poses evaluated (samples, bisections and refinements) and orientations sampled.
  std::int64_t samples = 0;
  std::int64_t orientations = 0;
  /// No position of the workspace at the identity orientation: nothing was scanned.
  bool empty = false;
};

/// Scans `robot` as described at the top of this file. Throws std::invalid_argument with the
/// message of find_scan_option_error. Seconds of one core at the defaults (tests/bench/README.md).
SingularityScan scan_singularities(const Robot& robot, const SingularityScanOptions& options = {});

/// The rotation angle of the platform (rad, in [0, pi]): the angle of R_WP about its axis.
double rotation_angle(const Pose& q);

/// True when the pose is in the workspace and singular as this scan counts it (see the top).
bool is_singular_pose(const Robot& robot, const Pose& q);

}  // namespace hexaglide
