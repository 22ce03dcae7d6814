// The small multiples of robot poses (robot_panels.hpp): layout, scaling, labels.
#include <algorithm>
#include <cmath>
#include <string>

#include "gl/scene_detail.hpp"
#include "pictures/robot_panels_detail.hpp"

namespace hexaglide::render::detail {

PanelsLayout panels_layout(const RobotPanels& figure, int width, int height) {
  PanelsLayout l;
  l.scale = picture_layout(width, height).scale;
  l.header = static_cast<int>(std::lround(74 * l.scale));
  l.footer = static_cast<int>(std::lround((figure.notes.empty() ? 8 : 14 + 20 * figure.notes.size()) * l.scale));
  l.label_height = static_cast<int>(std::lround(40 * l.scale));
  const int n = std::max<int>(1, static_cast<int>(figure.panels.size()));
  const int free_height = std::max(1, height - l.header - l.footer);
  // The grid whose cells keep the robot largest (its pictures are 4:3).
  double best = -1.0;
  for (int columns = 1; columns <= n; ++columns) {
    const int rows = (n + columns - 1) / columns;
    const double w = static_cast<double>(width) / columns, h = static_cast<double>(free_height) / rows;
    const double side = std::min(w, (h - l.label_height) * 4.0 / 3.0);
    if (side > best) {
      best = side;
      l.columns = columns;
      l.rows = rows;
    }
  }
  l.cell_width = width / l.columns;
  l.cell_height = free_height / l.rows;
  return l;
}

PastedAt paste_scaled(Image& target, const Image& source, int x, int y, int w, int h) {
  if (source.width <= 0 || source.height <= 0 || w <= 0 || h <= 0) return {};
  const double f = std::min(static_cast<double>(w) / source.width, static_cast<double>(h) / source.height);
  const int tw = std::max(1, static_cast<int>(source.width * f)), th = std::max(1, static_cast<int>(source.height * f));
  const int x0 = x + (w - tw) / 2, y0 = y + (h - th) / 2;
  for (int ty = 0; ty < th; ++ty) {
    // The source pixels this target pixel covers (at least one), averaged.
    const int sy0 = static_cast<int>(ty / f), sy1 = std::max(sy0 + 1, static_cast<int>((ty + 1) / f));
    for (int tx = 0; tx < tw; ++tx) {
      const int sx0 = static_cast<int>(tx / f), sx1 = std::max(sx0 + 1, static_cast<int>((tx + 1) / f));
      int r = 0, g = 0, b = 0, count = 0;
      for (int sy = sy0; sy < std::min(sy1, source.height); ++sy)
        for (int sx = sx0; sx < std::min(sx1, source.width); ++sx) {
          const Rgb c = source.at(sx, sy);
          r += c.r;
          g += c.g;
          b += c.b;
          ++count;
        }
      const int px = x0 + tx, py = y0 + ty;
      if (count > 0 && px >= 0 && py >= 0 && px < target.width && py < target.height)
        target.set(px, py,
                   Rgb{static_cast<std::uint8_t>(r / count), static_cast<std::uint8_t>(g / count),
                       static_cast<std::uint8_t>(b / count)});
    }
  }
  return {static_cast<double>(x0), static_cast<double>(y0), f};
}

void annotate_robot_panels(Image& image, TextPainter& text, const RobotPanels& figure, const PanelsLayout& l) {
  const double s = l.scale;
  const auto px = [s](double v) { return static_cast<int>(std::lround(v * s)); };
  const Rgb ink{25, 27, 32}, grey{90, 94, 102};
  const auto centred = [&](const std::string& line, double x, double baseline, TextStyle style, int smallest,
                           double room) {
    while (style.size > smallest && text.width(line, style) > room) --style.size;
    text.draw(image, x, baseline, line, style, Align::centre);
  };
  centred(figure.title, 0.5 * image.width, 30 * s, TextStyle{px(19), Weight::bold, ink}, px(11), image.width - 24 * s);
  centred(figure.subtitle, 0.5 * image.width, 56 * s, TextStyle{px(14), Weight::regular, ink}, px(9),
          image.width - 24 * s);
  for (std::size_t k = 0; k < figure.panels.size(); ++k) {
    const int column = static_cast<int>(k) % l.columns, row = static_cast<int>(k) / l.columns;
    const double cx = (column + 0.5) * l.cell_width;
    const double top = l.header + row * l.cell_height;
    const double room = l.cell_width - 12 * s;
    centred("mode " + std::to_string(k + 1), cx, top + 16 * s, TextStyle{px(15), Weight::bold, ink}, px(9), room);
    centred(figure.panels[k].caption, cx, top + 34 * s, TextStyle{px(12), Weight::regular, grey}, px(8), room);
  }
  double y = image.height - l.footer + 22 * s;
  for (const std::string& note : figure.notes) {
    centred(note, 0.5 * image.width, y, TextStyle{px(13), Weight::regular, ink}, px(8), image.width - 24 * s);
    y += 20 * s;
  }
}

}  // namespace hexaglide::render::detail
