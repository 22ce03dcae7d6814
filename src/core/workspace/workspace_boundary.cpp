// The workspace's boundary mesh and its plane sections, cut from the exact column intervals.
#include "hexaglide/workspace/workspace_boundary.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "model/message_text.hpp"
#include "planar_region.hpp"

namespace hexaglide {

namespace {

/// Most cells of a cut grid.
constexpr double kMaxCells = 1.0e6;

/// Where the boundary's footprint ends because the column's two ends meet (its length goes to
/// zero there), the top and bottom vertices are one: below this length (mm) they merge.
constexpr double kMergeLength = 1e-6;

void check_cut(const Vector3& rpy, double cell, double width, double height) {
  if (!rpy.allFinite()) throw std::invalid_argument("the orientation must be finite");
  if (!(std::isfinite(cell) && cell > 0.0))
    throw std::invalid_argument("the cell must be a positive finite number of mm, not " + detail::short_text(cell));
  if (!((width / cell + 3.0) * (height / cell + 3.0) <= kMaxCells))
    throw std::invalid_argument("a cell of " + detail::short_text(cell) + " mm gives too many cells");
}

/// A grid of `cell` over [lo, hi] with one cell to spare on each side (so that its outer
/// nodes are outside the base, where f <= 0).
struct Axis {
  double origin;
  int cells;
};
Axis axis_over(double lo, double hi, double cell) {
  const int n = static_cast<int>(std::ceil((hi - lo) / cell));
  return {lo - cell - 0.5 * (n * cell - (hi - lo)), n + 2};
}

void base_box(const Robot& robot, Vector3& lo, Vector3& hi) {
  lo = Vector3(1e300, 1e300, 0.0);
  hi = Vector3(-1e300, -1e300, robot.rail_top());
  for (const Vector3& v : robot.base_vertices_W()) {
    lo = lo.cwiseMin(Vector3(v.x(), v.y(), 0.0));
    hi = hi.cwiseMax(Vector3(v.x(), v.y(), robot.rail_top()));
  }
}

}  // namespace

double WorkspaceBoundary::enclosed_volume() const {
  double six_v = 0.0;
  for (const auto& t : triangles) six_v += vertices_W[t[0]].dot(vertices_W[t[1]].cross(vertices_W[t[2]]));
  return six_v / 6.0;
}

double default_boundary_cell(const Robot& robot) { return 2.0 * robot.parameters().base_radius / 100.0; }

WorkspaceBoundary workspace_boundary(const Robot& robot, const Vector3& rpy, double cell) {
  Vector3 lo, hi;
  base_box(robot, lo, hi);
  check_cut(rpy, cell, hi.x() - lo.x(), hi.y() - lo.y());
  const FixedOrientation o(robot, rpy);
  const Axis ax = axis_over(lo.x(), hi.x(), cell), ay = axis_over(lo.y(), hi.y(), cell);
  const detail::PlanarRegion footprint =
      detail::cut_planar_region(ax.origin, ay.origin, cell, ax.cells, ay.cells,
                                [&o](double x, double y) { return column_interval(o, x, y).footprint_margin(); });

  WorkspaceBoundary mesh;
  const std::size_t n = footprint.vertices.size();
  std::vector<int> top(n), bottom(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vector2& p = footprint.vertices[k];
    const ColumnInterval c = column_interval(o, p.x(), p.y());
    if (c.split) throw std::domain_error(split_column_message(o, p.x(), p.y()));
    top[k] = static_cast<int>(mesh.vertices_W.size());
    if (footprint.on_boundary[k] && c.z_high - c.z_low < kMergeLength) {
      const double z = 0.5 * (c.z_low + c.z_high);
      mesh.vertices_W.emplace_back(p.x(), p.y(), z);
      mesh.condition.push_back(conditioning_at(o, p.x(), p.y(), z).condition);
      bottom[k] = top[k];
      continue;
    }
    mesh.vertices_W.emplace_back(p.x(), p.y(), c.z_high);
    mesh.vertices_W.emplace_back(p.x(), p.y(), c.z_low);
    // With vertical rails one value for the whole column (column_interval.hpp), computed once.
    const double top_condition = conditioning_at(o, p.x(), p.y(), c.z_high).condition;
    mesh.condition.push_back(top_condition);
    mesh.condition.push_back(robot.has_vertical_rails() ? top_condition
                                                        : conditioning_at(o, p.x(), p.y(), c.z_low).condition);
    bottom[k] = top[k] + 1;
  }
  const auto add = [&mesh](int a, int b, int c) {
    if (a != b && b != c && c != a) mesh.triangles.push_back({a, b, c});
  };
  // The top and bottom surfaces, cell by cell. Where the bound that sets a column's end
  // changes (one slider reaching its rail's end instead of another, or the platform the
  // floor or the prism's top), the surface has a crease: its point on each cell edge is
  // found by bisection, and the cell is cut along it, so that the crease is an edge of the
  // mesh instead of a zigzag across the cells.
  for (const bool upper : {true, false}) {
    const auto bound_at = [&](const Vector2& p) {
      const ColumnInterval c = column_interval(o, p.x(), p.y());
      return upper ? c.high_bound : c.low_bound;
    };
    std::vector<int> bound(n);
    for (std::size_t k = 0; k < n; ++k) bound[k] = bound_at(footprint.vertices[k]);
    std::map<std::pair<int, int>, int> creases;  // cell edge (lower id first) -> vertex, or -1
    const auto crease = [&](int a, int b) {
      if (bound[a] == bound[b] || (footprint.on_boundary[a] && footprint.on_boundary[b])) return -1;
      const auto key = std::minmax(a, b);
      const auto found = creases.find(key);
      if (found != creases.end()) return found->second;
      Vector2 same = footprint.vertices[a], other = footprint.vertices[b];
      for (int k = 0; k < 40; ++k) {
        const Vector2 mid = 0.5 * (same + other);
        (bound_at(mid) == bound[a] ? same : other) = mid;
      }
      const Vector2 p = 0.5 * (same + other);
      const ColumnInterval c = column_interval(o, p.x(), p.y());
      const int id = static_cast<int>(mesh.vertices_W.size());
      const double z = upper ? c.z_high : c.z_low;
      mesh.vertices_W.emplace_back(p.x(), p.y(), z);
      mesh.condition.push_back(conditioning_at(o, p.x(), p.y(), z).condition);
      creases.emplace(key, id);
      return id;
    };
    for (const std::vector<int>& polygon : footprint.polygons) {
      std::vector<int> ring;         // mesh vertices, counter-clockwise seen from above
      std::vector<bool> fan_from;    // a vertex the fan may start from (not on the boundary)
      std::vector<std::size_t> cut;  // where in the ring the crease points are
      const std::size_t m = polygon.size();
      for (std::size_t k = 0; k < m; ++k) {
        const int a = polygon[k], b = polygon[(k + 1) % m];
        ring.push_back(upper ? top[a] : bottom[a]);
        fan_from.push_back(!footprint.on_boundary[a]);
        const int c = crease(a, b);
        if (c < 0) continue;
        cut.push_back(ring.size());
        ring.push_back(c);
        fan_from.push_back(true);
      }
      // Fans, counter-clockwise seen from above; the bottom's triangles turn the other way.
      const auto fan = [&](std::size_t first, std::size_t count) {
        for (std::size_t k = 1; k + 1 < count; ++k) {
          const int p = ring[first % ring.size()], q = ring[(first + k) % ring.size()],
                    r = ring[(first + k + 1) % ring.size()];
          if (upper)
            add(p, q, r);
          else
            add(p, r, q);
        }
      };
      // The cell's polygon is strictly convex; a crease point lies inside one of its sides.
      if (cut.size() == 2) {
        // The chord between the two crease points cuts it into two strictly convex ones.
        fan(cut[0], cut[1] - cut[0] + 1);
        fan(cut[1], ring.size() - (cut[1] - cut[0]) + 1);
      } else if (!cut.empty()) {
        // Fanned from a crease point, no triangle is flat: the only points on its side are
        // its two neighbours, never a pair of the fan.
        fan(cut[0], ring.size());
      } else {
        std::size_t first = 0;
        while (!fan_from[first]) ++first;
        fan(first, ring.size());
      }
    }
  }
  // Walls: the footprint's boundary edge p -> q has the region on its left, outside on its
  // right; the wall's quad (q top, p top, p bottom, q bottom) then faces outwards.
  for (const auto& e : footprint.boundary) {
    const int p = e[0], q = e[1];
    add(top[q], top[p], bottom[p]);
    add(top[q], bottom[p], bottom[q]);
  }
  return mesh;
}

double WorkspaceSection::area() const {
  double twice = 0.0;
  for (const auto& t : triangles) {
    const Vector2 a = vertices[t[1]] - vertices[t[0]], b = vertices[t[2]] - vertices[t[0]];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return twice / 2.0;
}

WorkspaceSection workspace_section(const Robot& robot, const Vector3& rpy, SectionPlane plane, double at, double cell) {
  Vector3 lo, hi;
  base_box(robot, lo, hi);
  // (u, v) axes of the plane in the world.
  const int u_axis = plane == SectionPlane::yz ? 1 : 0;
  const int v_axis = plane == SectionPlane::xy ? 1 : 2;
  check_cut(rpy, cell, hi[u_axis] - lo[u_axis], hi[v_axis] - lo[v_axis]);
  if (!std::isfinite(at)) throw std::invalid_argument("the section's plane must be finite");
  const FixedOrientation o(robot, rpy);
  const auto world = [&](double u, double v) {
    Vector3 p = Vector3::Constant(at);
    p[u_axis] = u;
    p[v_axis] = v;
    return p;
  };
  const Axis au = axis_over(lo[u_axis], hi[u_axis], cell), av = axis_over(lo[v_axis], hi[v_axis], cell);
  detail::PlanarRegion region =
      detail::cut_planar_region(au.origin, av.origin, cell, au.cells, av.cells, [&](double u, double v) {
        const Vector3 p = world(u, v);
        const ColumnInterval c = column_interval(o, p.x(), p.y());
        if (c.split) throw std::domain_error(split_column_message(o, p.x(), p.y()));
        return c.margin(p.z());
      });
  WorkspaceSection s;
  s.plane = plane;
  s.at = at;
  s.condition.reserve(region.vertices.size());
  for (const Vector2& p : region.vertices) {
    const Vector3 w = world(p.x(), p.y());
    s.condition.push_back(conditioning_at(o, w.x(), w.y(), w.z()).condition);
  }
  s.vertices = std::move(region.vertices);
  s.triangles = std::move(region.triangles);
  s.outline = std::move(region.boundary);
  return s;
}

}  // namespace hexaglide
