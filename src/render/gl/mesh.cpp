#include "gl/mesh.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>

namespace hexaglide::render::detail {

namespace {

void to_float(Rgb c, float out[3]) {
  out[0] = static_cast<float>(c.r / 255.0);
  out[1] = static_cast<float>(c.g / 255.0);
  out[2] = static_cast<float>(c.b / 255.0);
}

/// Two unit vectors completing d (unit) to an orthonormal basis.
void basis(const Eigen::Vector3d& d, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  const Eigen::Vector3d helper = std::abs(d.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  u = d.cross(helper).normalized();
  v = d.cross(u);
}

constexpr double kTau = 2.0 * std::numbers::pi;

/// (cos t_k, sin t_k) at t_k = kTau * k / segments for k = 0 .. segments, computed once per
/// thread and segment count: a plot's round joins ask for thousands of 12-gons.
const std::vector<Eigen::Vector2d>& circle_points(int segments) {
  thread_local std::map<int, std::vector<Eigen::Vector2d>> tables;
  std::vector<Eigen::Vector2d>& table = tables[segments];
  if (table.empty())
    for (int k = 0; k <= segments; ++k) {
      const double t = kTau * k / segments;
      table.emplace_back(std::cos(t), std::sin(t));
    }
  return table;
}

/// The unit direction from a to b and two unit vectors across it; false when a == b.
struct AxisFrame {
  Eigen::Vector3d d, u, v;
  double length = 0;
};
bool axis_frame(const Eigen::Vector3d& a, const Eigen::Vector3d& b, AxisFrame& f) {
  f.length = (b - a).norm();
  if (f.length <= 0.0) return false;
  f.d = (b - a) / f.length;
  basis(f.d, f.u, f.v);
  return true;
}

}  // namespace

void Mesh::push(const V3& p, const V3& n, const float c[3]) {
  vertices_.push_back({{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())},
                       {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())},
                       {c[0], c[1], c[2]}});
}

void Mesh::triangle(const V3& a, const V3& b, const V3& c, const V3& n, Rgb colour) {
  float col[3];
  to_float(colour, col);
  push(a, n, col);
  push(b, n, col);
  push(c, n, col);
}

void Mesh::triangle(const V3 (&p)[3], const V3 (&n)[3], const Rgb (&colour)[3]) {
  for (int k = 0; k < 3; ++k) {
    float col[3];
    to_float(colour[k], col);
    push(p[k], n[k], col);
  }
}

void Mesh::cylinder(const V3& a, const V3& b, double radius, Rgb colour, int segments) {
  AxisFrame f;
  if (!axis_frame(a, b, f)) return;
  const V3 &d = f.d, &u = f.u, &v = f.v;
  float col[3];
  to_float(colour, col);
  for (int k = 0; k < segments; ++k) {
    const double t0 = kTau * k / segments, t1 = kTau * (k + 1) / segments;
    const V3 n0 = std::cos(t0) * u + std::sin(t0) * v;
    const V3 n1 = std::cos(t1) * u + std::sin(t1) * v;
    const V3 a0 = a + radius * n0, a1 = a + radius * n1, b0 = b + radius * n0, b1 = b + radius * n1;
    push(a0, n0, col);
    push(a1, n1, col);
    push(b1, n1, col);
    push(a0, n0, col);
    push(b1, n1, col);
    push(b0, n0, col);
    push(a, -d, col);
    push(a1, -d, col);
    push(a0, -d, col);
    push(b, d, col);
    push(b0, d, col);
    push(b1, d, col);
  }
}

void Mesh::cone(const V3& base, const V3& tip, double radius, Rgb colour, int segments) {
  AxisFrame f;
  if (!axis_frame(base, tip, f)) return;
  const V3 &d = f.d, &u = f.u, &v = f.v;
  float col[3];
  to_float(colour, col);
  const double slope = radius / f.length;
  for (int k = 0; k < segments; ++k) {
    const double t0 = kTau * k / segments, t1 = kTau * (k + 1) / segments, tm = 0.5 * (t0 + t1);
    const V3 r0 = std::cos(t0) * u + std::sin(t0) * v, r1 = std::cos(t1) * u + std::sin(t1) * v;
    const V3 rm = std::cos(tm) * u + std::sin(tm) * v;
    const V3 n0 = (r0 + slope * d).normalized(), n1 = (r1 + slope * d).normalized();
    const V3 nm = (rm + slope * d).normalized();
    push(base + radius * r0, n0, col);
    push(base + radius * r1, n1, col);
    push(tip, nm, col);
    push(base, -d, col);
    push(base + radius * r1, -d, col);
    push(base + radius * r0, -d, col);
  }
}

void Mesh::sphere(const V3& centre, double radius, Rgb colour, int slices, int stacks) {
  float col[3];
  to_float(colour, col);
  const auto point = [&](int i, int j) {
    const double theta = std::numbers::pi * j / stacks, phi = kTau * i / slices;
    return V3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  };
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const V3 p00 = point(i, j), p10 = point(i + 1, j), p01 = point(i, j + 1), p11 = point(i + 1, j + 1);
      if (j > 0) {
        push(centre + radius * p00, p00, col);
        push(centre + radius * p01, p01, col);
        push(centre + radius * p10, p10, col);
      }
      if (j < stacks - 1) {
        push(centre + radius * p10, p10, col);
        push(centre + radius * p01, p01, col);
        push(centre + radius * p11, p11, col);
      }
    }
}

void Mesh::box(const V3& c, const V3& ex, const V3& ey, const V3& ez, const V3& h, Rgb colour) {
  const V3 axes[3] = {ex * h.x(), ey * h.y(), ez * h.z()};
  const V3 units[3] = {ex, ey, ez};
  for (int a = 0; a < 3; ++a)
    for (int s = -1; s <= 1; s += 2) {
      const V3& n = units[a];
      const V3 p = axes[(a + 1) % 3], q = axes[(a + 2) % 3];
      const V3 f = c + s * axes[a];
      const V3 c00 = f - p - q, c10 = f + p - q, c11 = f + p + q, c01 = f - p + q;
      triangle(c00, c10, c11, s * n, colour);
      triangle(c00, c11, c01, s * n, colour);
    }
}

void Mesh::slab(const std::vector<V3>& polygon, const V3& n, double thickness, Rgb colour) {
  const V3 half = 0.5 * thickness * n;
  const std::size_t count = polygon.size();
  for (std::size_t k = 1; k + 1 < count; ++k) {
    triangle(polygon[0] + half, polygon[k] + half, polygon[k + 1] + half, n, colour);
    triangle(polygon[0] - half, polygon[k + 1] - half, polygon[k] - half, -n, colour);
  }
  for (std::size_t k = 0; k < count; ++k) {
    const V3& a = polygon[k];
    const V3& b = polygon[(k + 1) % count];
    const V3 side = (b - a).cross(n).normalized();
    triangle(a - half, b - half, b + half, side, colour);
    triangle(a - half, b + half, a + half, side, colour);
  }
}

void Mesh::flat_line(const V3& a, const V3& b, double width, const V3& plane_n, Rgb colour) {
  const V3 d = b - a;
  if (d.norm() <= 0.0) return;
  const V3 side = d.cross(plane_n).normalized() * (0.5 * width);
  const V3 zero = V3::Zero();
  triangle(a - side, b - side, b + side, zero, colour);
  triangle(a - side, b + side, a + side, zero, colour);
}

void Mesh::flat_disc(const V3& centre, double radius, const V3& n, Rgb colour, int segments) {
  V3 u, v;
  basis(n.normalized(), u, v);
  const V3 zero = V3::Zero();
  const std::vector<Eigen::Vector2d>& c = circle_points(segments);
  for (int k = 0; k < segments; ++k)
    triangle(centre, centre + radius * (c[k].x() * u + c[k].y() * v),
             centre + radius * (c[k + 1].x() * u + c[k + 1].y() * v), zero, colour);
}

void Mesh::flat_ring(const V3& centre, double inner, double outer, const V3& n, Rgb colour, int segments) {
  V3 u, v;
  basis(n.normalized(), u, v);
  const V3 zero = V3::Zero();
  const std::vector<Eigen::Vector2d>& c = circle_points(segments);
  for (int k = 0; k < segments; ++k) {
    const V3 d0 = c[k].x() * u + c[k].y() * v, d1 = c[k + 1].x() * u + c[k + 1].y() * v;
    triangle(centre + inner * d0, centre + outer * d0, centre + outer * d1, zero, colour);
    triangle(centre + inner * d0, centre + outer * d1, centre + inner * d1, zero, colour);
  }
}

}  // namespace hexaglide::render::detail
