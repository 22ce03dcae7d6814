#include "planar_region.hpp"

#include <cstdint>
#include <unordered_map>

namespace hexaglide::detail {

namespace {

/// Halvings of a cell edge to find where f changes sign: the boundary point is within
/// h / 2^40 (about 1e-11 of the cell) of it.
constexpr int kBisections = 40;

class Cutter {
 public:
  Cutter(double u0, double v0, double h, int na, int nb, const std::function<double(double, double)>& f)
      : u0_(u0),
        v0_(v0),
        h_(h),
        na_(na),
        nb_(nb),
        f_(f),
        node_value_((na + 1) * (nb + 1)),
        node_vertex_((na + 1) * (nb + 1), -1) {
    for (int b = 0; b <= nb; ++b)
      for (int a = 0; a <= na; ++a) node_value_[node(a, b)] = f_(u(a), v(b));
  }

  PlanarRegion run() {
    for (int b = 0; b < nb_; ++b)
      for (int a = 0; a < na_; ++a) cut_cell(a, b);
    return std::move(region_);
  }

 private:
  double u(int a) const { return u0_ + a * h_; }
  double v(int b) const { return v0_ + b * h_; }
  int node(int a, int b) const { return b * (na_ + 1) + a; }
  bool in(int a, int b) const { return node_value_[node(a, b)] > 0.0; }

  int node_vertex(int a, int b) {
    int& id = node_vertex_[node(a, b)];
    if (id < 0) id = add_vertex(Vector2(u(a), v(b)), false);
    return id;
  }

  int add_vertex(const Vector2& p, bool boundary) {
    region_.vertices.push_back(p);
    region_.on_boundary.push_back(boundary);
    return static_cast<int>(region_.vertices.size()) - 1;
  }

  /// The boundary point on the edge from node (a, b) to its neighbour (a + da, b + db) (one of
  /// them inside, the other not), shared by the two cells of that edge.
  int crossing(int a, int b, int da, int db) {
    // Key: the edge's lower node and its direction.
    if (da < 0 || db < 0) {
      a += da;
      b += db;
      da = -da;
      db = -db;
    }
    const std::int64_t key = (static_cast<std::int64_t>(node(a, b)) << 1) | (db != 0 ? 1 : 0);
    const auto found = edge_vertex_.find(key);
    if (found != edge_vertex_.end()) return found->second;
    const Vector2 p(u(a), v(b)), q(u(a + da), v(b + db));
    Vector2 inside = p, outside = q;
    if (!in(a, b)) std::swap(inside, outside);
    for (int k = 0; k < kBisections; ++k) {
      const Vector2 mid = 0.5 * (inside + outside);
      (f_(mid.x(), mid.y()) > 0.0 ? inside : outside) = mid;
    }
    const int id = add_vertex(inside, true);
    edge_vertex_.emplace(key, id);
    return id;
  }

  /// Emits the part of cell (a, b) inside: walks its corners counter-clockwise, taking the
  /// corners inside and the crossings between, and fans the polygon(s) from a corner.
  void cut_cell(int a, int b) {
    const int ca[4] = {a, a + 1, a + 1, a}, cb[4] = {b, b, b + 1, b + 1};
    bool inside[4];
    int count = 0;
    for (int k = 0; k < 4; ++k) count += (inside[k] = in(ca[k], cb[k])) ? 1 : 0;
    if (count == 0) return;
    // The walk: (vertex, is it a crossing) in counter-clockwise order.
    std::array<std::pair<int, bool>, 8> walk;
    int n = 0;
    for (int k = 0; k < 4; ++k) {
      const int next = (k + 1) % 4;
      if (inside[k]) walk[n++] = {node_vertex(ca[k], cb[k]), false};
      if (inside[k] != inside[next]) walk[n++] = {crossing(ca[k], cb[k], ca[next] - ca[k], cb[next] - cb[k]), true};
    }
    const bool saddle = count == 2 && inside[0] == inside[2];
    if (saddle && !(f_(u(a) + 0.5 * h_, v(b) + 0.5 * h_) > 0.0)) {
      // Two separate corners, each with the two crossings beside it: from a corner at s, the
      // walk is corner, crossing, crossing, corner, crossing, crossing (cyclically).
      const int s = walk[0].second ? 1 : 0;
      const auto w = [&](int k) { return walk[(s + k + n) % n]; };
      emit_polygon({w(-1), w(0), w(1)});
      emit_polygon({w(2), w(3), w(4)});
      return;
    }
    emit_polygon(std::vector<std::pair<int, bool>>(walk.begin(), walk.begin() + n));
  }

  void emit_polygon(const std::vector<std::pair<int, bool>>& polygon) {
    const int n = static_cast<int>(polygon.size());
    std::vector<int>& ids = region_.polygons.emplace_back();
    for (const auto& p : polygon) ids.push_back(p.first);
    // Fan from a corner (never a crossing), so that no triangle has only boundary vertices.
    int first = 0;
    while (polygon[first].second) ++first;
    for (int k = 1; k + 1 < n; ++k)
      region_.triangles.push_back(
          {polygon[first].first, polygon[(first + k) % n].first, polygon[(first + k + 1) % n].first});
    // Edges from one crossing to the next run along the boundary, region on their left.
    for (int k = 0; k < n; ++k) {
      const auto& p = polygon[k];
      const auto& q = polygon[(k + 1) % n];
      if (p.second && q.second) region_.boundary.push_back({p.first, q.first});
    }
  }

  double u0_, v0_, h_;
  int na_, nb_;
  const std::function<double(double, double)>& f_;
  std::vector<double> node_value_;
  std::vector<int> node_vertex_;
  std::unordered_map<std::int64_t, int> edge_vertex_;
  PlanarRegion region_;
};

}  // namespace

PlanarRegion cut_planar_region(double u0, double v0, double h, int na, int nb,
                               const std::function<double(double, double)>& f) {
  return Cutter(u0, v0, h, na, nb, f).run();
}

}  // namespace hexaglide::detail
