#include "gl/pixel_box.hpp"

#include <cmath>
#include <limits>

namespace hexaglide::render::detail {

PixelBox covered_box(const Mesh& mesh, const Eigen::Matrix4d& mvp, int vx, int vy, int vw, int vh, int width,
                     int height) {
  const PixelBox whole{0, 0, width, height};
  if (mesh.size() == 0) return {};
  double x_min = std::numeric_limits<double>::infinity(), y_min = x_min;
  double x_max = -x_min, y_max = -x_min;
  for (const Vertex& v : mesh.vertices()) {
    const Eigen::Vector4d clip = mvp * Eigen::Vector4d(v.position[0], v.position[1], v.position[2], 1.0);
    if (!(clip.w() > 1e-9)) return whole;
    const double x = vx + 0.5 * (clip.x() / clip.w() + 1.0) * vw;
    const double y = vy + 0.5 * (1.0 - clip.y() / clip.w()) * vh;
    if (!std::isfinite(x) || !std::isfinite(y)) return whole;
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
    y_min = std::min(y_min, y);
    y_max = std::max(y_max, y);
  }
  constexpr double kMargin = 2.0;
  const auto clamp = [](double value, int high) {
    return static_cast<int>(std::clamp(value, 0.0, static_cast<double>(high)));
  };
  return {clamp(std::floor(x_min - kMargin), width), clamp(std::floor(y_min - kMargin), height),
          clamp(std::ceil(x_max + kMargin), width), clamp(std::ceil(y_max + kMargin), height)};
}

std::array<PixelBox, 4> boxes_around(const PixelBox& hole, const PixelBox& whole) {
  const PixelBox h = hole.intersected(whole);
  if (h.empty()) return {whole, PixelBox{}, PixelBox{}, PixelBox{}};
  return {PixelBox{whole.x0, whole.y0, whole.x1, h.y0}, PixelBox{whole.x0, h.y1, whole.x1, whole.y1},
          PixelBox{whole.x0, h.y0, h.x0, h.y1}, PixelBox{h.x1, h.y0, whole.x1, h.y1}};
}

}  // namespace hexaglide::render::detail
