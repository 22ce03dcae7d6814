#pragma once
/// The workspace for a fixed orientation (thesis chapter 6; docs/model.md "Workspace for a fixed
/// orientation"), computed the exact way: for a fixed orientation, conditions 1 and the
/// horizontal part of 3 depend on the platform centre's (x, y) only, and conditions 2, the top
/// of 3 and 4 are linear in its z, so on each vertical line (x, y) the positions that pass
/// check_pose form one z interval, found here in closed form from the same robot quantities
/// check_pose uses. The thesis' way (check_pose at every point of a 3-D grid) is
/// workspace_by_point_check, for comparison.
#include <array>
#include <cstdint>
#include <vector>

#include "hexaglide/model/progress.hpp"
#include "hexaglide/workspace/column_interval.hpp"
#include "hexaglide/workspace/pose_check.hpp"

namespace hexaglide {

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
  int i = 0, j = 0;         ///< x = i step, y = j step
  ColumnInterval interval;  ///< the exact interval (reachable)
  int k_first = 0;          ///< the grid points inside: z = k step for k_first <= k <= k_last
  int k_last = -1;          ///< (none when k_last < k_first)
  /// Of the scaled Phi_q on this column: with vertical rails its one value there; with a
  /// tilted rail (it changes along the column) the largest condition number and the smallest
  /// |det| over the column's grid points (the middle of its interval when it has none).
  PhiQConditioning conditioning;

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
/// non-finite orientation; std::domain_error, saying where and why, when a column's positions
/// are not one interval (ColumnInterval::split: a tilted rail's slider leaving and re-entering
/// its rail), which this column-by-column form cannot hold. `progress`: told the rows of the
/// grid done ("workspace: grid rows"), once per row.
Workspace compute_workspace(const Robot& robot, const Vector3& rpy, double step, const ProgressSink& progress = {});

/// The conditioning of the scaled Phi_q at grid point k of column c of `w` (c.k_first <= k <=
/// c.k_last): c.conditioning with vertical rails, computed at that point with a tilted one.
PhiQConditioning grid_point_conditioning(const Robot& robot, const Workspace& w, const WorkspaceColumn& c, int k);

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

/// check_pose at each of grid.points() points. Throws as compute_workspace.
PointByPointWorkspace workspace_by_point_check(const Robot& robot, const Vector3& rpy, double step);

}  // namespace hexaglide
