// The 2-D layer of a robot picture: title, legend, axis labels, leg badges and the caption.
#include <cmath>
#include <cstdio>
#include <string>

#include "gl/scene_detail.hpp"
#include "pictures/chart_colours.hpp"

namespace hexaglide::render::detail {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

std::string number(double value, int decimals) { return format_fixed(value, decimals); }

const Rgb kWhite{255, 255, 255};

}  // namespace

void leg_badge(Image& image, TextPainter& text, double cx, double cy, double radius, int leg,
               const SceneOptions& options) {
  const Rgb base = options.leg_colours ? palette().legs[leg] : Rgb{90, 90, 98};
  fill_disc(image, cx, cy, radius + 1.6, kWhite);
  fill_disc(image, cx, cy, radius, mix(base, Rgb{0, 0, 0}, 0.18));
  TextStyle style;
  style.size = static_cast<int>(std::lround(radius * 1.25));
  style.weight = Weight::bold;
  style.colour = kWhite;
  const double cap = text.cap_height(style.size, style.weight);
  text.draw(image, cx, cy + cap / 2.0, std::to_string(leg + 1), style, Align::centre);
}

void annotate_robot(Image& image, TextPainter& text, const Camera& camera, const Robot& robot, const Pose& q,
                    const IkResult& ik, const SceneOptions& options) {
  const PictureLayout layout = picture_layout(image.width, image.height);
  const double s = layout.scale;
  const auto px = [s](double v) { return static_cast<int>(std::lround(v * s)); };

  // World axis labels beyond the arrow tips (z is seen end-on in the plan view: not drawn).
  if (options.axes) {
    const char* names[3] = {"x", "y", "z"};
    const Rgb colours[3] = {{200, 20, 20}, {10, 140, 30}, {25, 60, 210}};
    const Vector2d origin = camera.project(Vector3d::Zero());
    const int count = camera.view == View::plan ? 2 : 3;
    for (int a = 0; a < count; ++a) {
      Vector2d p = camera.project(world_axis_tip(robot, a));
      const Vector2d d = (p - origin).normalized();
      p += d * 13 * s;
      if (a == 2) p += Vector2d(-13 * s, 0);  // beside the z arrow, clear of the platform above
      TextStyle style{px(18), Weight::bold, colours[a], 2};
      const double cap = text.cap_height(style.size, style.weight);
      text.draw(image, p.x(), p.y() + cap / 2.0, names[a], style, Align::centre);
    }
  }

  // The plan view's floor grid, in mm: said in the corner above the caption (numbers on the
  // lines would cross the bars and the frame).
  if (options.grid && camera.view == View::plan)
    text.draw(image, 16 * s, image.height - layout.caption_height - 12 * s,
              "grid: 100 mm squares, bold lines every 500 mm through the base centre",
              TextStyle{px(12), Weight::regular, kMuted, 2});

  // Leg badges beside the sliders (perspective) or outside the rails (plan view).
  if (options.leg_labels) {
    for (int i = 0; i < kLegs; ++i) {
      // Beside the rail's top (plan) or the slider (perspective), on the rail as built.
      const Leg& leg = robot.leg(i);
      const Vector3d& g = leg.rail_point_W;
      const Vector3d out = Vector3d(g.x(), g.y(), 0).normalized();
      Vector3d anchor;
      if (camera.view == View::plan)
        anchor = leg.rail_point_W + robot.parameters().rail_length * leg.rail_direction_W + out * 115.0;
      else
        anchor = leg.slider_point_W(ik.z[i]) + out * 105.0;
      const Vector2d p = camera.project(anchor);
      leg_badge(image, text, p.x(), p.y(), 11.5 * s, i, options);
    }
  }

  // Title and the key of part colours. A title too long for the room left of the key gets a
  // smaller type, down to 15 px; longer still, the key gives way (the title says what the
  // picture is, the key only repeats the palette).
  const double title_base = layout.title_height * 0.70;
  const std::string title = !options.title.empty()      ? options.title
                            : camera.view == View::plan ? "Hexaglide: plan view"
                                                        : "Hexaglide: perspective view";
  const Palette& pal = palette();
  struct Entry {
    const char* name;
    Rgb colour;
  };
  const Entry entries[] = {{"platform", pal.platform},
                           {"sliders", pal.slider},
                           {"rails", pal.rail},
                           {"frame", pal.frame},
                           {"joints", pal.joint}};
  const TextStyle entry_style{px(14), Weight::regular, kMuted};
  const double box = 11 * s;
  double legend_width = 0;
  for (const Entry& e : entries) legend_width += text.width(e.name, entry_style) + 5 * s + box + 16 * s;
  const double legend_left = image.width - legend_width;  // the last gap is the right margin
  TextStyle title_style{px(21), Weight::bold, kInk};
  bool legend = options.legend;
  if (legend) {
    const double room = legend_left - 16 * s - 12 * s;
    while (title_style.size > px(15) && text.width(title, title_style) > room) --title_style.size;
    if (text.width(title, title_style) > room) {
      legend = false;
      title_style.size = px(21);
      while (title_style.size > px(12) && text.width(title, title_style) > image.width - 32 * s) --title_style.size;
    }
  }
  text.draw(image, 16 * s, title_base, title, title_style);
  if (legend) {
    double x = image.width - 16 * s;
    for (int k = static_cast<int>(std::size(entries)) - 1; k >= 0; --k) {
      const double w = text.width(entries[k].name, entry_style);
      text.draw(image, x - w, title_base, entries[k].name, entry_style);
      x -= w + 5 * s + box;
      fill_rect(image, static_cast<int>(std::lround(x)), static_cast<int>(std::lround(title_base - box)),
                static_cast<int>(std::lround(x + box)), static_cast<int>(std::lround(title_base)), entries[k].colour);
      x -= 16 * s;
    }
  }

  // Caption: the pose and the six slider heights.
  if (options.caption) {
    const int y0 = image.height - layout.caption_height;
    fill_rect(image, 0, y0, image.width, image.height, Rgb{246, 247, 249});
    fill_rect(image, 0, y0, image.width, y0 + std::max(1, px(1)), Rgb{210, 213, 220});
    const TextStyle label{px(15), Weight::bold, kInk};
    const TextStyle value{px(15), Weight::regular, kInk};
    const double line1 = y0 + 25 * s, line2 = y0 + 53 * s;
    const double x0 = 16 * s;
    double column = x0 + std::max(text.width("Pose", label), text.width("Sliders (mm)", label)) + 14 * s;

    text.draw(image, x0, line1, "Pose", label);
    const char* names[6] = {"x", "y", "z", "rx", "ry", "rz"};
    std::string pose;
    for (int k = 0; k < 6; ++k) {
      pose += std::string(names[k]) + " = " + (k < 3 ? number(q[k], 2) + " mm" : number(q[k], 4) + " rad");
      if (k < 5) pose += k == 2 ? "      " : "    ";
    }
    text.draw(image, column, line1, pose, value);

    text.draw(image, x0, line2, "Sliders (mm)", label);
    double x = column;
    const double r = 9.5 * s;
    const double cap = text.cap_height(value.size, value.weight);
    const double slot = (image.width - column - 8 * s) / kLegs;
    for (int i = 0; i < kLegs; ++i) {
      leg_badge(image, text, x + r, line2 - cap / 2.0, r, i, options);
      text.draw(image, x + 2 * r + 6 * s, line2, number(ik.z[i], 2), value);
      x += slot;
    }
  }
}

}  // namespace hexaglide::render::detail
