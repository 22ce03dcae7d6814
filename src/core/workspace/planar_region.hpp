#pragma once
// A plane region {f > 0} cut out of a square grid (marching squares), triangulated, with its
// boundary found on every cell edge by bisection on f (internal to the core's workspace code).
#include <array>
#include <functional>
#include <vector>

#include "hexaglide/model/types.hpp"

namespace hexaglide::detail {

/// The cut region: a triangle mesh of the grid's cells clipped to {f > 0}, whose vertices are
/// grid nodes inside or points of the boundary, shared between neighbouring cells.
struct PlanarRegion {
  std::vector<Vector2> vertices;
  /// The vertex lies on the boundary (found by bisection; f > 0 there, within 1e-9 of a cell
  /// of f = 0), else it is a grid node with f > 0.
  std::vector<bool> on_boundary;
  /// The part of each cell inside, as convex counter-clockwise polygons (u to the right, v
  /// up): one per cell, two for a saddle cell whose corners inside are not joined.
  std::vector<std::vector<int>> polygons;
  /// The polygons fanned into counter-clockwise triangles, each fan from a grid node, so that
  /// no triangle has only boundary vertices.
  std::vector<std::array<int, 3>> triangles;
  /// The boundary as directed edges with the region on their left: every one belongs to one
  /// triangle, every other edge of the triangles to two.
  std::vector<std::array<int, 2>> boundary;
};

/// The region {f > 0} over the nodes (u0 + a h, v0 + b h), 0 <= a <= na, 0 <= b <= nb.
/// f must be continuous and <= 0 on the grid's outer nodes; a cell whose four corners are
/// inside is kept whole (features smaller than a cell are missed, as on any grid).
/// A saddle cell (two opposite corners inside) is decided by f at its centre.
PlanarRegion cut_planar_region(double u0, double v0, double h, int na, int nb,
                               const std::function<double(double, double)>& f);

}  // namespace hexaglide::detail
