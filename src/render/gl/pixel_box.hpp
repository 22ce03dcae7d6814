#pragma once
/// Rectangles of a picture's pixels, and the one a mesh can touch (internal).
#include <algorithm>
#include <array>

#include <Eigen/Core>

#include "gl/mesh.hpp"

namespace hexaglide::render::detail {

/// Pixels [x0, x1) x [y0, y1) of a picture, x to the right and y down from the top-left corner.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  /// The smallest box holding both (an empty box adds nothing).
  PixelBox joined(const PixelBox& o) const {
    if (o.empty()) return *this;
    if (empty()) return o;
    return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
  }
  /// The pixels in both (empty when they do not overlap).
  PixelBox intersected(const PixelBox& o) const {
    return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
  }
  friend bool operator==(const PixelBox&, const PixelBox&) = default;
};

/// Four disjoint boxes that together cover the pixels of `whole` outside `hole` (some empty):
/// the bands above and below it, and the parts of its rows left and right of it.
std::array<PixelBox, 4> boxes_around(const PixelBox& hole, const PixelBox& whole);

/// A box holding every sample that `mesh`'s triangles, drawn with `mvp` into the viewport
/// (vx, vy, vw, vh: pixels, origin top-left), can cover, inside a width x height picture:
/// the projected vertices' bounds widened by two pixels (sample positions and rasterisation
/// rounding lie well inside that). The whole picture when a vertex is at or behind the eye
/// (clipping could then place a triangle anywhere).
PixelBox covered_box(const Mesh& mesh, const Eigen::Matrix4d& mvp, int vx, int vy, int vw, int vh, int width,
                     int height);

}  // namespace hexaglide::render::detail
