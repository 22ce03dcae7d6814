// The workspace for a fixed orientation on a grid: the exact interval of every column, its
// grid points, the volume, the bounds and the conditioning; and the thesis' point-by-point way.
#include "hexaglide/workspace/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "hexaglide/kinematics/jacobian.hpp"
#include "model/message_text.hpp"

namespace hexaglide {

namespace {

/// The base hexagon's bounding box (x, y), where the platform centre always is.
void hexagon_box(const Robot& robot, double& x_min, double& x_max, double& y_min, double& y_max) {
  x_min = y_min = std::numeric_limits<double>::infinity();
  x_max = y_max = -x_min;
  for (const Vector3& v : robot.base_vertices_W()) {
    x_min = std::min(x_min, v.x());
    x_max = std::max(x_max, v.x());
    y_min = std::min(y_min, v.y());
    y_max = std::max(y_max, v.y());
  }
}

/// Grid points whose z is within this of an end of their interval (mm) are decided by
/// check_pose itself: the closed form rearranges the conditions' arithmetic (z_g - offset <= z
/// instead of z + offset >= z_g), which can round differently by a few units in the last place.
constexpr double kTieTolerance = 1e-7;
/// The same with a tilted rail, whose reach ends in z are roots of a quadratic: near a column
/// where the bar only just reaches the rail's line (a radicand whose largest value is small)
/// they round by more (docs/model.md "Workspace for a fixed orientation", the machine as built).
constexpr double kTiltedTieTolerance = 1e-4;

/// Grid points of the bounding box the point-by-point way will visit at the most.
constexpr double kMaxPointByPoint = 2.0e8;

}  // namespace

double workspace_column_count(const Robot& robot, double step) {
  double x0, x1, y0, y1;
  hexagon_box(robot, x0, x1, y0, y1);
  const double nx = std::floor(x1 / step) - std::ceil(x0 / step) + 1.0;
  const double ny = std::floor(y1 / step) - std::ceil(y0 / step) + 1.0;
  return nx * ny;
}

WorkspaceGrid workspace_grid(const Robot& robot, double step) {
  if (!(std::isfinite(step) && step > 0.0))
    throw std::invalid_argument("the grid step must be a positive finite number of mm, not " +
                                detail::short_text(step));
  const double columns = workspace_column_count(robot, step);
  if (!(columns <= kMaxWorkspaceColumns))
    throw std::invalid_argument("a grid step of " + detail::short_text(step) + " mm gives " +
                                detail::count_text(columns) + " columns, more than the " +
                                detail::count_text(kMaxWorkspaceColumns) + " allowed");
  const double layers = std::floor(robot.rail_top() / step);
  if (!(layers <= 1e9))
    throw std::invalid_argument("a grid step of " + detail::short_text(step) + " mm gives too many layers");
  double x0, x1, y0, y1;
  hexagon_box(robot, x0, x1, y0, y1);
  WorkspaceGrid g;
  g.step = step;
  g.i_min = static_cast<int>(std::ceil(x0 / step));
  g.i_max = static_cast<int>(std::floor(x1 / step));
  g.j_min = static_cast<int>(std::ceil(y0 / step));
  g.j_max = static_cast<int>(std::floor(y1 / step));
  g.k_min = 0;  // the floor; the platform is above it
  g.k_max = static_cast<int>(layers);
  return g;
}

namespace {

/// The grid points z = k step of a column that are inside: the closed form decides every
/// point farther than kTieTolerance (kTiltedTieTolerance) from the interval's ends, check_pose
/// the others (and every point of a column whose (x, y) conditions are themselves a near tie).
/// The points check_pose accepts on a vertical line form one interval even in floating point
/// (with vertical rails each of its tests is monotonic in z; a tilted rail's are concave, one
/// interval too where the column is not split, which compute_workspace refuses), so trimming
/// the ends is enough.
void grid_points(const FixedOrientation& o, const WorkspaceGrid& grid, double x, double y, const ColumnInterval& c,
                 int& k_first, int& k_last) {
  const double step = grid.step;
  const double tie = o.robot().has_vertical_rails() ? kTieTolerance : kTiltedTieTolerance;
  const auto inside = [&](int k) { return check_pose(o.robot(), o.pose(x, y, k * step)).inside(); };
  k_first = std::max(grid.k_min, static_cast<int>(std::ceil((c.z_low - tie) / step)));
  k_last = std::min(grid.k_max, static_cast<int>(std::floor((c.z_high + tie) / step)));
  if (std::abs(c.xy_margin) <= tie) {
    while (k_first <= k_last && !inside(k_first)) ++k_first;
    while (k_last >= k_first && !inside(k_last)) --k_last;
    return;
  }
  if (c.xy_margin < 0.0) {
    k_last = k_first - 1;
    return;
  }
  while (k_first <= k_last && k_first * step - c.z_low <= tie && !inside(k_first)) ++k_first;
  while (k_last >= k_first && c.z_high - k_last * step <= tie && !inside(k_last)) --k_last;
}

/// The worst conditioning over the grid points of a column (tilted rails, where it changes
/// along it): the largest condition number and the smallest |det| (col.conditioning holds
/// both), each with its k. A column without grid points takes the middle of its interval.
void worst_on_column(const FixedOrientation& o, double step, double x, double y, WorkspaceColumn& col, int& k_condition,
                     int& k_det) {
  if (col.points() == 0) {
    col.conditioning = conditioning_at(o, x, y, 0.5 * (col.interval.z_low + col.interval.z_high));
    return;
  }
  for (int k = col.k_first; k <= col.k_last; ++k) {
    const PhiQConditioning at = conditioning_at(o, x, y, k * step);
    if (k == col.k_first || at.condition > col.conditioning.condition) {
      col.conditioning.condition = at.condition;
      k_condition = k;
    }
    if (k == col.k_first || std::abs(at.det) < std::abs(col.conditioning.det)) {
      col.conditioning.det = at.det;
      k_det = k;
    }
  }
}

}  // namespace

Workspace compute_workspace(const Robot& robot, const Vector3& rpy, double step, const ProgressSink& progress) {
  if (!rpy.allFinite()) throw std::invalid_argument("the orientation must be finite");
  Workspace w;
  w.orientation = rpy;
  w.grid = workspace_grid(robot, step);
  const WorkspaceGrid& grid = w.grid;
  const FixedOrientation o(robot, rpy);
  // The platform centre lies inside its triangle, which must be inside the (convex) hexagon:
  // a column whose centre is clearly outside it cannot be reached, and is skipped unexamined.
  constexpr double kClearlyOutside = 1e-6;
  std::size_t worst_condition = 0, worst_det = 0;
  int k_worst_condition = 0, k_worst_det = 0;
  const bool vertical = robot.has_vertical_rails();
  const std::int64_t rows = grid.j_max - grid.j_min + 1;
  for (int j = grid.j_min; j <= grid.j_max; ++j) {
    if (progress) progress({"workspace: grid rows", j - grid.j_min, rows});
    const double y = j * step;
    for (int i = grid.i_min; i <= grid.i_max; ++i) {
      const double x = i * step;
      if (outside_base_hexagon(robot, Vector3(x, y, 0.0)) > kClearlyOutside) continue;
      WorkspaceColumn col;
      col.i = i;
      col.j = j;
      col.interval = column_interval(o, x, y);
      if (col.interval.xy_margin < -(vertical ? kTieTolerance : kTiltedTieTolerance)) continue;
      if (col.interval.split) throw std::domain_error(split_column_message(o, x, y));
      grid_points(o, grid, x, y, col.interval, col.k_first, col.k_last);
      if (!col.interval.reachable() && col.points() == 0) continue;
      w.volume += col.interval.length() * step * step;
      int k_condition = (col.k_first + col.k_last) / 2, k_det = k_condition;
      if (vertical) {
        col.conditioning = column_conditioning(o, x, y);
      } else {
        // Phi_q changes along the column: its worst over the column's grid points, and where.
        worst_on_column(o, step, x, y, col, k_condition, k_det);
      }
      if (col.points() > 0) {
        const Vector3 low(x, y, col.k_first * step), high(x, y, col.k_last * step);
        const bool first = w.points == 0;
        w.bounds_min = first ? low : w.bounds_min.cwiseMin(low);
        w.bounds_max = first ? high : w.bounds_max.cwiseMax(high);
        w.points += col.points();
        if (first || col.conditioning.condition > w.max_condition.value) {
          worst_condition = w.columns.size();
          k_worst_condition = k_condition;
          w.max_condition.value = col.conditioning.condition;
        }
        if (first || std::abs(col.conditioning.det) < w.min_abs_det.value) {
          worst_det = w.columns.size();
          k_worst_det = k_det;
          w.min_abs_det.value = std::abs(col.conditioning.det);
        }
      }
      w.columns.push_back(col);
    }
  }
  if (w.points > 0) {
    // Where each worst value is: the middle grid point of its column (vertical rails: any point
    // of it has the value), or the grid point where it was found.
    const auto where = [&](const WorkspaceColumn& c, int k) { return Vector3(c.i * step, c.j * step, k * step); };
    w.max_condition.position = where(w.columns[worst_condition], k_worst_condition);
    // The reported figure by the SVD, as option 4 computes it.
    const std::optional<JacobianAnalysis> a = analyse_jacobian(
        robot, inverse_kinematics(robot, o.pose(w.max_condition.position.x(), w.max_condition.position.y(),
                                                w.max_condition.position.z())));
    if (a) w.max_condition.value = a->phi_q_condition_number;
    w.min_abs_det.position = where(w.columns[worst_det], k_worst_det);
  }
  return w;
}

PhiQConditioning grid_point_conditioning(const Robot& robot, const Workspace& w, const WorkspaceColumn& c, int k) {
  if (robot.has_vertical_rails()) return c.conditioning;
  const double step = w.grid.step;
  const Vector3& r = w.orientation;
  return phi_q_conditioning(robot, inverse_kinematics(robot, Pose(c.i * step, c.j * step, k * step, r[0], r[1], r[2])));
}

PointByPointWorkspace workspace_by_point_check(const Robot& robot, const Vector3& rpy, double step) {
  if (!rpy.allFinite()) throw std::invalid_argument("the orientation must be finite");
  PointByPointWorkspace w;
  w.grid = workspace_grid(robot, step);
  if (!(static_cast<double>(w.grid.points()) <= kMaxPointByPoint))
    throw std::invalid_argument("a grid step of " + detail::short_text(step) +
                                " mm gives too many points to test one by one");
  w.inside.assign(static_cast<std::size_t>(w.grid.points()), 0);
  const WorkspaceGrid& g = w.grid;
  for (int k = g.k_min; k <= g.k_max; ++k)
    for (int j = g.j_min; j <= g.j_max; ++j)
      for (int i = g.i_min; i <= g.i_max; ++i) {
        const Pose q(i * step, j * step, k * step, rpy[0], rpy[1], rpy[2]);
        if (check_pose(robot, q).inside()) {
          w.inside[w.index(i, j, k)] = 1;
          ++w.points;
        }
      }
  return w;
}

}  // namespace hexaglide
