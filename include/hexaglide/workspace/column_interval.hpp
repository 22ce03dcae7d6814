#pragma once
/// The workspace on one vertical line (x, y) of the platform centre, for a fixed orientation:
/// one z interval in closed form (see workspace.hpp), and the conditioning of Phi_q there.
///
/// Conditioning: closeness to a direct singularity is measured on Phi_q, not on Jac
/// (docs/model.md "Singularities"), with Phi_q's three rotational columns divided by the joint
/// radius s_2 so that every column is unit-free. The figures reported are the 2-norm condition
/// number of that scaled Phi_q (JacobianAnalysis::phi_q_condition_number) and the absolute
/// value of its determinant, |det(Phi_q)| / s_2^3 (JacobianAnalysis::scaled_det_phi_q), both
/// unit-free. With vertical rails Phi_q does not change along a vertical line (moving the
/// platform up moves every slider by the same amount), so each column has one value; with a
/// tilted rail it does (its slider moves along a_i, the bar turns), and it is taken per point.
#include <array>
#include <string>

#include "hexaglide/workspace/pose_check.hpp"

namespace hexaglide {

/// A fixed orientation of the platform and what it fixes: R_WP and the platform's points
/// turned by it, relative to the centre C (world axes, mm). Holds a copy of the robot.
class FixedOrientation {
 public:
  /// Orientation `rpy` = (rx, ry, rz) (rad, R_WP = Rx Ry Rz as in a Pose).
  FixedOrientation(const Robot& robot, const Vector3& rpy);

  const Robot& robot() const { return robot_; }
  const Vector3& rpy() const { return rpy_; }
  const Matrix3& R_WP() const { return R_WP_; }
  /// The pose with centre (x, y, z) at this orientation.
  Pose pose(double x, double y, double z) const { return Pose(x, y, z, rpy_[0], rpy_[1], rpy_[2]); }
  /// R_WP B'_i: joint i relative to C, world axes (mm).
  const std::array<Vector3, kLegs>& joint_offsets_W() const { return p_CB_W_; }
  /// R_WP p'_k for the fifteen platform points of platform_points_P (mm).
  const std::array<Vector3, kPlatformPoints>& point_offsets_W() const { return p_CP_W_; }
  /// Lowest and highest z of the fifteen points relative to C (mm).
  double lowest_point_z() const { return lowest_z_; }
  double highest_point_z() const { return highest_z_; }

 private:
  Robot robot_;
  Vector3 rpy_;
  Matrix3 R_WP_;
  std::array<Vector3, kLegs> p_CB_W_;
  std::array<Vector3, kPlatformPoints> p_CP_W_;
  double lowest_z_ = 0.0, highest_z_ = 0.0;
};

/// The positions of C on the vertical line (x, y), at a fixed orientation, that are in the
/// workspace: every z with z_low < z <= z_high (low_open, when the floor sets the lower end:
/// docs/model.md's condition 4 is strict) or z_low <= z <= z_high (the rails set it), provided
/// xy_margin >= 0 and not split.
///
/// With a tilted rail (docs/model.md "Workspace for a fixed orientation", the machine as built)
/// that leg's reach and travel depend on z along the line: its positions there are one or two
/// intervals (column_interval.cpp), and its reach's ends are z bounds like its rail's ends.
struct ColumnInterval {
  /// Conditions 1 and the horizontal part of 3 (which depend on (x, y) only) as a margin, mm:
  /// the smaller of min_i radicand_i / (2 l_i) (close to how far each joint is inside the reach
  /// of its bar; for a tilted rail the largest radicand on the line) and of how far the
  /// platform points are inside the base hexagon. >= 0 exactly when they hold (both bounds are
  /// inclusive; for a tilted rail: when its bar reaches the rail's line somewhere on this one).
  double xy_margin = -1.0;
  /// The ends of the interval (mm): the largest lower bound and the smallest upper bound of
  /// conditions 2 (each slider on its rail), 3 (the points below the top of the prism) and 4
  /// (above the floor), and for a tilted rail of condition 1. Only meaningful when xy_margin
  /// >= 0; when split, the hull of the pieces.
  double z_low = 0.0;
  double z_high = -1.0;
  /// The lower end comes from the floor, so z_low itself is outside.
  bool low_open = false;
  /// Which bound sets each end: leg 0..5's rail (its slider at the rail's bottom for z_low,
  /// at its top for z_high; or, for a tilted rail, its slider at either end or its bar just
  /// reaching the rail), or kPlatformBound: the floor (z_low) or the top of the base
  /// prism (z_high) under the platform's lowest or highest point. Where it changes, the
  /// boundary surface has a crease.
  static constexpr int kPlatformBound = kLegs;
  int low_bound = kPlatformBound;
  int high_bound = kPlatformBound;
  /// The positions inside on this line are two or more separate intervals: only possible with
  /// a tilted rail, whose slider can leave the top of its rail and come back onto it as the
  /// platform rises (its bar turning through perpendicular to the rail). Not an interval: what
  /// works with intervals refuses it (compute_workspace, workspace_boundary).
  bool split = false;

  /// Some z of this line is in the workspace.
  bool reachable() const { return xy_margin >= 0.0 && (low_open ? z_high > z_low : z_high >= z_low); }
  /// z_high - z_low when reachable, else 0 (mm).
  double length() const { return reachable() ? z_high - z_low : 0.0; }
  /// A signed margin of the point (x, y, z), mm: min(xy_margin, z - z_low, z_high - z), > 0
  /// inside, < 0 outside (continuous in x, y, z; what the sections are cut along).
  double margin(double z) const;
  /// The same for the whole line: min(xy_margin, z_high - z_low) (what the boundary's
  /// footprint is cut along).
  double footprint_margin() const;
};

/// The interval of the vertical line (x, y) (mm) at orientation `o`, in closed form
/// (docs/model.md "Workspace for a fixed orientation", conditions 1 to 4). No allocation.
ColumnInterval column_interval(const FixedOrientation& o, double x, double y);

/// Why what works with intervals refuses the line (x, y) when column_interval(o, x, y).split:
/// where, and that a slider on a tilted rail leaves its rail and comes back onto it there.
std::string split_column_message(const FixedOrientation& o, double x, double y);

/// How close to a direct singularity a pose is, on the scaled Phi_q (see the top of this file).
struct PhiQConditioning {
  /// 2-norm condition number (largest over smallest singular value), >= 1; +infinity when
  /// the matrix is singular.
  double condition = 0.0;
  /// det(Phi_q) / s_2^3 (signed, unit-free).
  double det = 0.0;
};

/// Below this condition number phi_q_conditioning takes it from the eigenvalues of Phi^T Phi
/// (to 1e-10 of the SVD's), above it from the SVD.
inline constexpr double kGramConditionLimit = 1e3;

/// The conditioning of the scaled Phi_q at the pose of `ik`: its determinant, and its condition
/// number as JacobianAnalysis::phi_q_condition_number has it (condition_number, by the SVD), to
/// 1e-10 relative (see kGramConditionLimit). Precondition: ik.intersects(). No allocation.
PhiQConditioning phi_q_conditioning(const Robot& robot, const IkResult& ik);

/// The conditioning on the vertical line (x, y) for vertical rails (any height: Phi_q does not
/// depend on z; taken at the rails' middle height). Precondition: column_interval(o, x,
/// y).xy_margin >= 0 (every bar reaches its rail's line).
PhiQConditioning column_conditioning(const FixedOrientation& o, double x, double y);

/// The conditioning at the centre (x, y, z): column_conditioning(o, x, y) when every rail is
/// vertical (to the last bit, whatever z), else at that pose, where Phi_q depends on z.
/// Precondition: every bar reaches its rail's line at (x, y, z). No allocation.
PhiQConditioning conditioning_at(const FixedOrientation& o, double x, double y, double z);

}  // namespace hexaglide
