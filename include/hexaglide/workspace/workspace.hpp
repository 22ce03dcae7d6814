#pragma once
/// The workspace for a fixed orientation (thesis chapter 6; geometry.md "Workspace for a fixed
/// orientation"), computed the exact way: for a fixed orientation, conditions 1 and the
/// horizontal part of 3 depend on the platform centre's (x, y) only, and conditions 2, the top
/// of 3 and 4 are linear in its z, so on each vertical line (x, y) the positions that pass
/// check_pose form one z interval, found here in closed form from the same robot quantities
/// check_pose uses. The thesis' way (check_pose at every point of a 3-D grid) is
/// workspace_by_point_check, for comparison.
///
/// Conditioning: closeness to a direct singularity is measured on Phi_q, not on Jac
/// (geometry.md "Singularities"), with Phi_q's three rotational columns divided by the joint
/// radius s_2 so that every column is unit-free. The figures reported are the 2-norm condition
/// number of that scaled Phi_q (JacobianAnalysis::phi_q_condition_number) and the absolute
/// value of its determinant, |det(Phi_q)| / s_2^3 (JacobianAnalysis::scaled_det_phi_q), both
/// unit-free. Phi_q does not change along a vertical line (the rails are vertical: moving the
/// platform up moves every slider by the same amount), so each column has one value.
#include <array>
#include <cstdint>
#include <vector>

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
/// geometry.md's condition 4 is strict) or z_low <= z <= z_high (the rails set it), provided
/// xy_margin >= 0.
struct ColumnInterval {
  /// Conditions 1 and the horizontal part of 3 (which depend on (x, y) only) as a margin, mm:
  /// the smaller of min_i radicand_i / (2 l) (close to how far each joint is inside the reach
  /// of its bar) and of how far the platform points are inside the base hexagon. >= 0 exactly
  /// when they hold (both bounds are inclusive).
  double xy_margin = -1.0;
  /// The ends of the interval (mm): the largest lower bound and the smallest upper bound of
  /// conditions 2 (each slider on its rail), 3 (the points below the top of the prism) and 4
  /// (above the floor). Only meaningful when xy_margin >= 0.
  double z_low = 0.0;
  double z_high = -1.0;
  /// The lower end comes from the floor, so z_low itself is outside.
  bool low_open = false;
  /// Which bound sets each end: leg 0..5's rail (its slider at the rail's bottom for z_low,
  /// at its top for z_high), or kPlatformBound: the floor (z_low) or the top of the base
  /// prism (z_high) under the platform's lowest or highest point. Where it changes, the
  /// boundary surface has a crease.
  static constexpr int kPlatformBound = kLegs;
  int low_bound = kPlatformBound;
  int high_bound = kPlatformBound;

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
/// (geometry.md "Workspace", conditions 1 to 4). No allocation.
ColumnInterval column_interval(const FixedOrientation& o, double x, double y);

/// How close to a direct singularity a pose is, on the scaled Phi_q (see the top of this file).
struct PhiQConditioning {
  /// 2-norm condition number (largest over smallest singular value), >= 1; +infinity when
  /// the matrix is singular.
  double condition = 0.0;
  /// det(Phi_q) / s_2^3 (signed, unit-free).
  double det = 0.0;
};

/// The conditioning of the scaled Phi_q at the pose of `ik`. The condition number comes from
/// the eigenvalues of Phi^T Phi (a third of the time of an SVD; it agrees with
/// JacobianAnalysis::phi_q_condition_number to about 1e-16 times its square, so to 1e-8 up
/// to 1e4). Precondition: ik.intersects(). No allocation.
PhiQConditioning phi_q_conditioning(const Robot& robot, const IkResult& ik);

/// The conditioning on the vertical line (x, y) (any height: Phi_q does not depend on z).
/// Precondition: column_interval(o, x, y).xy_margin >= 0 (every bar reaches its rail's line).
PhiQConditioning column_conditioning(const FixedOrientation& o, double x, double y);

/// The grid of points (i step, j step, k step) (mm). Its columns (i, j) cover the base
/// hexagon's bounding box, where the platform centre always is (it lies inside the platform's
/// triangle, whose corners must be inside the hexagon); its layers k cover 0 to the top of the
/// base prism.
struct WorkspaceGrid {
  double step = 10.0;
  int i_min = 0, i_max = -1;  ///< x = i step
  int j_min = 0, j_max = -1;  ///< y = j step
  int k_min = 0, k_max = -1;  ///< z = k step

  std::int64_t columns() const { return std::int64_t{i_max - i_min + 1} * (j_max - j_min + 1); }
  std::int64_t points() const { return columns() * (k_max - k_min + 1); }
};

/// Most columns a grid may have (memory: a few tens of bytes per column): step 1 mm gives 3.2
/// million for the thesis' robot.
inline constexpr double kMaxWorkspaceColumns = 1.0e7;

/// The number of columns of the grid at `step` (mm), as a double so that a tiny step cannot
/// overflow it (infinity for a step of 0). Compare it with kMaxWorkspaceColumns before any work.
double workspace_column_count(const Robot& robot, double step);

/// The grid at `step`. Throws std::invalid_argument when step is not a positive finite number
/// or the grid has more than kMaxWorkspaceColumns columns.
WorkspaceGrid workspace_grid(const Robot& robot, double step);

/// One column of the grid that the workspace meets.
struct WorkspaceColumn {
  int i = 0, j = 0;          ///< x = i step, y = j step
  ColumnInterval interval;   ///< the exact interval (reachable)
  int k_first = 0;           ///< the grid points inside: z = k step for k_first <= k <= k_last
  int k_last = -1;           ///< (none when k_last < k_first)
  PhiQConditioning conditioning;  ///< of the scaled Phi_q on this column

  int points() const { return k_last >= k_first ? k_last - k_first + 1 : 0; }
};

/// The worst value of a figure over the workspace's points, and where (a grid point inside).
struct WorstAt {
  double value = 0.0;
  Vector3 position = Vector3::Zero();
};

/// The workspace for one orientation on one grid.
struct Workspace {
  Vector3 orientation = Vector3::Zero();  ///< rx, ry, rz (rad)
  WorkspaceGrid grid;
  /// Every column whose interval is not empty, ordered by j, then i.
  std::vector<WorkspaceColumn> columns;
  /// Grid points inside (each passes check_pose).
  std::int64_t points = 0;
  /// Sum over the grid's columns of the exact interval lengths times step^2 (mm^3).
  double volume = 0.0;
  /// The box of the grid points inside (mm); both zero when there is none.
  Vector3 bounds_min = Vector3::Zero();
  Vector3 bounds_max = Vector3::Zero();
  /// Over the grid points inside: the largest condition number of the scaled Phi_q (computed
  /// by the SVD, as JacobianAnalysis::phi_q_condition_number) and the smallest |det| of it.
  WorstAt max_condition;
  WorstAt min_abs_det;

  bool empty() const { return points == 0; }
};

/// The workspace of `robot` at orientation `rpy` (rad) on the grid of `step` (mm), column by
/// column in closed form; the grid points it counts inside are exactly those check_pose
/// accepts (a point within 1e-7 mm of a bound, where rounding could decide, is decided by
/// check_pose itself). Throws std::invalid_argument as workspace_grid does, and for a
/// non-finite orientation. About 10 ms at 10 mm.
Workspace compute_workspace(const Robot& robot, const Vector3& rpy, double step);

/// The thesis' way (its Workspace.m): check_pose at every point of the grid's bounding box.
struct PointByPointWorkspace {
  WorkspaceGrid grid;
  /// inside[index(i, j, k)] is 1 when the point passes check_pose.
  std::vector<std::uint8_t> inside;
  std::int64_t points = 0;

  std::size_t index(int i, int j, int k) const {
    const std::size_t nx = grid.i_max - grid.i_min + 1, ny = grid.j_max - grid.j_min + 1;
    return (static_cast<std::size_t>(k - grid.k_min) * ny + (j - grid.j_min)) * nx + (i - grid.i_min);
  }
};

/// check_pose at each of grid.points() points (about 0.1 us each). Throws as compute_workspace.
PointByPointWorkspace workspace_by_point_check(const Robot& robot, const Vector3& rpy, double step);

}  // namespace hexaglide
