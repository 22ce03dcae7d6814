#pragma once
/// Triangle soup built on the CPU for one picture (internal).
#include <vector>

#include <Eigen/Core>

#include "hexaglide/render/image.hpp"

namespace hexaglide::render::detail {

/// One vertex as the shader reads it: position (mm or pixels), normal (zero: unlit), colour.
struct Vertex {
  float position[3];
  float normal[3];
  float colour[3];
};

/// Non-indexed triangles with the shapes the scene is made of.
class Mesh {
 public:
  using V3 = Eigen::Vector3d;

  void clear() { vertices_.clear(); }
  const std::vector<Vertex>& vertices() const { return vertices_; }
  std::size_t size() const { return vertices_.size(); }

  void triangle(const V3& a, const V3& b, const V3& c, const V3& n, Rgb colour);
  /// A triangle with its own normal and colour at each corner (smooth shading, colour ramps).
  void triangle(const V3 (&p)[3], const V3 (&n)[3], const Rgb (&colour)[3]);
  /// A smooth-shaded cylinder from a to b, closed with flat caps.
  void cylinder(const V3& a, const V3& b, double radius, Rgb colour, int segments = 24);
  /// A cone with its base disc at `base` and its apex at `tip`.
  void cone(const V3& base, const V3& tip, double radius, Rgb colour, int segments = 24);
  void sphere(const V3& centre, double radius, Rgb colour, int slices = 24, int stacks = 14);
  /// A box centred at `centre` with unit axes ex, ey, ez (orthonormal) and half sizes h.
  void box(const V3& centre, const V3& ex, const V3& ey, const V3& ez, const V3& h, Rgb colour);
  /// A flat polygon (convex, counter-clockwise seen from n) extruded by `thickness` along n,
  /// centred on its plane.
  void slab(const std::vector<V3>& polygon, const V3& n, double thickness, Rgb colour);
  /// An unlit flat strip of `width` from a to b, lying in the plane with normal `plane_n`.
  void flat_line(const V3& a, const V3& b, double width, const V3& plane_n, Rgb colour);
  /// An unlit filled disc in the plane with normal n (used for 2-D plot markers and joins).
  void flat_disc(const V3& centre, double radius, const V3& n, Rgb colour, int segments = 20);
  /// An unlit flat ring between radii `inner` and `outer` in the plane with normal n.
  void flat_ring(const V3& centre, double inner, double outer, const V3& n, Rgb colour, int segments = 32);

 private:
  void push(const V3& p, const V3& n, const float c[3]);
  std::vector<Vertex> vertices_;
};

}  // namespace hexaglide::render::detail
