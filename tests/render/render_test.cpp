// Tests of the renderer on the pictures themselves.
#include <png.h>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <csetjmp>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/render/frame_pipeline.hpp"
#include "hexaglide/render/renderer.hpp"
#include "shared_renderer.hpp"
#include "thesis_values.hpp"

namespace hr = hexaglide::render;
using hexaglide::IkResult;
using hexaglide::Pose;

namespace {

using hexaglide::testing::thesis_robot;

/// The pictures here are 640 x 480.
hr::Renderer& renderer() { return hexaglide::testing::shared_renderer(640, 480); }

Pose pose(double x, double y, double z, double rx, double ry, double rz) {
  Pose q;
  q << x, y, z, rx, ry, rz;
  return q;
}

hr::Image draw(const Pose& q, hr::View view, const hr::SceneOptions& options = {}) {
  const IkResult ik = hexaglide::inverse_kinematics(thesis_robot(), q);
  EXPECT_TRUE(ik.reachable());
  return renderer().draw_robot(thesis_robot(), q, ik, view, options);
}

/// The options of a picture with the robot alone (no text, axes, grid or leg tints).
hr::SceneOptions bare() {
  hr::SceneOptions o;
  o.caption = o.leg_labels = o.leg_colours = o.axes = o.grid = o.legend = false;
  o.title = " ";
  return o;
}

/// Hue-like comparison of a shaded pixel with a base colour: both normalised to unit sum.
double chroma_distance(hr::Rgb a, hr::Rgb b) {
  const double sa = a.r + a.g + a.b + 1e-9, sb = b.r + b.g + b.b + 1e-9;
  return std::abs(a.r / sa - b.r / sb) + std::abs(a.g / sa - b.g / sb) + std::abs(a.b / sa - b.b / sb);
}

/// The palette colour (among the parts') a pixel looks most like.
std::string closest_part(hr::Rgb c) {
  const hr::Palette& p = hr::palette();
  const std::pair<const char*, hr::Rgb> parts[] = {{"platform", p.platform},
                                                   {"slider", p.slider},
                                                   {"rail", p.rail},
                                                   {"frame", p.frame},
                                                   {"background", p.background}};
  std::string best;
  double best_d = 1e9;
  for (const auto& [name, colour] : parts) {
    const double d = chroma_distance(c, colour);
    if (d < best_d) {
      best_d = d;
      best = name;
    }
  }
  return best;
}

hr::Rgb pixel_at(const hr::Image& image, const Eigen::Vector2d& p) {
  return image.at(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())));
}

/// True when each channel of `c` lies within the range of that channel over the 3x3
/// neighbourhood of (x, y), widened by `tolerance`: an anti-aliased edge shifted by a fraction of a
/// pixel still matches, a wrong colour does not.
bool matches_nearby(const hr::Image& image, int x, int y, hr::Rgb c, int tolerance) {
  int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int u = x + dx, v = y + dy;
      if (u < 0 || v < 0 || u >= image.width || v >= image.height) continue;
      const hr::Rgb p = image.at(u, v);
      const int ch[3] = {p.r, p.g, p.b};
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], ch[k]);
        hi[k] = std::max(hi[k], ch[k]);
      }
    }
  const int want[3] = {c.r, c.g, c.b};
  for (int k = 0; k < 3; ++k)
    if (want[k] < lo[k] - tolerance || want[k] > hi[k] + tolerance) return false;
  return true;
}

/// Pixels inside the disc of `radius` about c that find no match in the picture turned by
/// 120 degrees about c, and the number of pixels compared.
std::pair<int, int> count_asymmetric(const hr::Image& image, const Eigen::Vector2d& c, double radius) {
  const double angle = 2.0 * std::numbers::pi / 3.0;
  int compared = 0, different = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Eigen::Vector2d d(x + 0.5 - c.x(), y + 0.5 - c.y());
      if (d.norm() > radius) continue;
      const Eigen::Vector2d r(std::cos(angle) * d.x() - std::sin(angle) * d.y() + c.x(),
                              std::sin(angle) * d.x() + std::cos(angle) * d.y() + c.y());
      ++compared;
      if (!matches_nearby(image, static_cast<int>(r.x()), static_cast<int>(r.y()), image.at(x, y), 16)) ++different;
    }
  return {different, compared};
}

/// Whether any pixel within `reach` of p has (about) the hue of `c`.
bool hue_nearby(const hr::Image& image, const Eigen::Vector2d& p, hr::Rgb c, int reach = 1) {
  const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx)
      if (chroma_distance(image.at(x + dx, y + dy), c) < 0.05) return true;
  return false;
}

struct Decoded {
  int width = 0, height = 0, bit_depth = 0, colour_type = 0;
  std::vector<unsigned char> rgb;
};

/// Decodes PNG bytes with libpng's simplified API.
Decoded decode_png(const std::vector<unsigned char>& bytes) {
  Decoded d;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) return d;
  d.width = static_cast<int>(image.width);
  d.height = static_cast<int>(image.height);
  d.colour_type = static_cast<int>(image.format);
  image.format = PNG_FORMAT_RGB;
  d.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, d.rgb.data(), 0, nullptr)) d.rgb.clear();
  png_image_free(&image);
  return d;
}

}  // namespace

TEST(Renderer, PicturesHaveTheRendererSize) {
  const hr::Image a = draw(hexaglide::reference_pose(), hr::View::perspective);
  EXPECT_EQ(a.width, 640);
  EXPECT_EQ(a.height, 480);
  EXPECT_EQ(a.pixels.size(), 640u * 480u * 3u);
  const hr::Image b = renderer().draw_plot(hr::Plot{});
  EXPECT_EQ(b.width, 640);
  EXPECT_EQ(b.height, 480);
}

TEST(Renderer, RejectsBadSizesWithAMessage) {
  try {
    hr::Renderer r(100000, 480);
    FAIL() << "no error";
  } catch (const hr::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("width 100000"), std::string::npos) << e.what();
  }
  EXPECT_THROW(hr::Renderer(640, 480, 3), hr::RenderError);
}

TEST(Renderer, PlatformCentreHasThePlatformColourInThePlanView) {
  for (const Pose& q :
       {hexaglide::reference_pose(), hexaglide::thesis::fig_5_2_pose(), pose(0, 0, 500, 0.4, -0.35, 0.3)}) {
    const hr::Image image = draw(q, hr::View::plan);
    const hr::Camera camera = renderer().camera(thesis_robot(), hr::View::plan);
    const hexaglide::Vector3 c = q.head<3>();
    const hr::Rgb seen = pixel_at(image, camera.project(c));
    EXPECT_EQ(closest_part(seen), "platform")
        << q.transpose() << ": " << int(seen.r) << " " << int(seen.g) << " " << int(seen.b);
  }
}

TEST(Renderer, SliderHasTheSliderColourInThePerspectiveView) {
  const Pose q = pose(0, 0, 500, 0.4, -0.35, 0.3);
  const IkResult ik = hexaglide::inverse_kinematics(thesis_robot(), q);
  const hr::Image image = renderer().draw_robot(thesis_robot(), q, ik, hr::View::perspective, bare());
  const hr::Camera camera = renderer().camera(thesis_robot(), hr::View::perspective);
  // The slider nearest the camera, at its outer face (its bar leaves on the inner side).
  int nearest = 0;
  for (int i = 1; i < hexaglide::kLegs; ++i)
    if ((thesis_robot().rail_feet_W()[i] - camera.eye_W).norm() <
        (thesis_robot().rail_feet_W()[nearest] - camera.eye_W).norm())
      nearest = i;
  const hexaglide::Vector3 g = thesis_robot().rail_feet_W()[nearest];
  const hexaglide::Vector3 out = hexaglide::Vector3(g.x(), g.y(), 0).normalized();
  const hexaglide::Vector3 face(g.x() + 30 * out.x(), g.y() + 30 * out.y(), ik.z[nearest] - 20);
  const hr::Rgb seen = pixel_at(image, camera.project(face));
  EXPECT_EQ(closest_part(seen), "slider") << int(seen.r) << " " << int(seen.g) << " " << int(seen.b);
}

TEST(Renderer, ProjectionPutsTheBaseCentreInThePlanViewCentre) {
  const hr::Camera camera = renderer().camera(thesis_robot(), hr::View::plan);
  const Eigen::Vector2d p = camera.project(hexaglide::Vector3(0, 0, 400));
  EXPECT_NEAR(p.x(), camera.viewport_x + camera.viewport_width / 2.0, 1e-6);
  EXPECT_NEAR(p.y(), camera.viewport_y + camera.viewport_height / 2.0, 1e-6);
  // x to the right, y up.
  EXPECT_GT(camera.project(hexaglide::Vector3(500, 0, 400)).x(), p.x());
  EXPECT_LT(camera.project(hexaglide::Vector3(0, 500, 400)).y(), p.y());
  // The whole base fits in the perspective viewport.
  const hr::Camera persp = renderer().camera(thesis_robot(), hr::View::perspective);
  for (const auto& v : thesis_robot().base_vertices_W())
    for (double z : {0.0, thesis_robot().rail_top()}) {
      const Eigen::Vector2d q = persp.project(hexaglide::Vector3(v.x(), v.y(), z));
      EXPECT_GT(q.x(), persp.viewport_x);
      EXPECT_LT(q.x(), persp.viewport_x + persp.viewport_width);
      EXPECT_GT(q.y(), persp.viewport_y);
      EXPECT_LT(q.y(), persp.viewport_y + persp.viewport_height);
    }
}

TEST(Renderer, PlanViewOfTheReferencePoseHasThreeFoldSymmetry) {
  const hr::Image image = draw(hexaglide::reference_pose(), hr::View::plan, bare());
  const hr::Camera camera = renderer().camera(thesis_robot(), hr::View::plan);
  const Eigen::Vector2d c = camera.project(hexaglide::Vector3(0, 0, 400));
  const double radius =
      (camera.project(hexaglide::Vector3(thesis_robot().parameters().base_radius * 1.02, 0, 0)) - c).norm();
  const auto [different, compared] = count_asymmetric(image, c, radius);
  int robot_pixels = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y) != hr::palette().background) ++robot_pixels;
  ASSERT_GT(compared, 10000);
  EXPECT_GT(robot_pixels, compared / 20);  // the comparison is not of an empty picture
  EXPECT_LT(different, compared / 500) << different << " of " << compared << " pixels differ";

  // A pose that breaks the symmetry is caught by the same measure.
  const hr::Image moved = draw(pose(150, 0, 400, 0, 0, 0), hr::View::plan, bare());
  const int moved_different = count_asymmetric(moved, c, radius).first;
  EXPECT_GT(moved_different, 5 * different + compared / 100) << moved_different;
}

TEST(Renderer, SameInputGivesTheSameBytes) {
  const Pose q = hexaglide::thesis::fig_5_2_pose();
  for (hr::View view : {hr::View::perspective, hr::View::plan}) {
    const std::vector<unsigned char> a = hr::encode_png(draw(q, view));
    const std::vector<unsigned char> b = hr::encode_png(draw(q, view));
    EXPECT_EQ(a, b);
  }
  // A second renderer of the same size draws the same picture.
  hr::Renderer other(640, 480);
  const IkResult ik = hexaglide::inverse_kinematics(thesis_robot(), q);
  EXPECT_EQ(other.draw_robot(thesis_robot(), q, ik, hr::View::perspective), draw(q, hr::View::perspective));
}

TEST(Plot, CurvePassesThroughItsDataPoints) {
  hr::Plot plot;
  plot.log_y = true;
  plot.title = "error";
  plot.x_label = "iteration";
  plot.y_label = "error (mm)";
  const hr::Rgb colour{200, 30, 30};
  plot.series.push_back({"Newton", {0, 1, 2, 3, 4, 5}, {652.05, 320.8, 34.1, 0.945, 6.6e-4, 3.0e-10}, colour, false});
  const hr::Image image = renderer().draw_plot(plot);
  const hr::PlotFrame frame = hr::make_plot_frame(plot, image.width, image.height);
  for (std::size_t k = 0; k < plot.series[0].x.size(); ++k)
    EXPECT_TRUE(hue_nearby(image, frame.to_pixel(plot.series[0].x[k], plot.series[0].y[k]), colour)) << "point " << k;
  // Halfway between two points, on the segment, and well off it.
  const Eigen::Vector2d a = frame.to_pixel(2, 34.1), b = frame.to_pixel(3, 0.945);
  EXPECT_TRUE(hue_nearby(image, 0.5 * (a + b), colour));
  EXPECT_FALSE(hue_nearby(image, 0.5 * (a + b) + Eigen::Vector2d(40, 0), colour, 3));
  // The log axis spans whole decades around the data.
  EXPECT_DOUBLE_EQ(frame.y_min, -10);
  EXPECT_DOUBLE_EQ(frame.y_max, 3);
}

TEST(Plot, TheClearestCornerTakesTheLegendAwayFromTheCurveAndAMarkIsDrawnWhereItIs) {
  // A diagonal from the bottom left to the top right, and a mark whose label stands at the top
  // left: the bottom right is the one clear corner.
  hr::Plot plot;
  plot.title = "diagonal";
  plot.legend = hr::Plot::Corner::clearest;
  const hr::Rgb colour{30, 30, 200};
  hr::Series diagonal{"a rather long series name", {}, {}, colour, false};
  for (int k = 0; k <= 100; ++k) diagonal.x.push_back(k), diagonal.y.push_back(k);
  plot.series.push_back(diagonal);
  plot.x_marks.push_back({25.0, "kick"});
  const hr::Image image = renderer().draw_plot(plot);
  const hr::PlotFrame frame = hr::make_plot_frame(plot, image.width, image.height);
  // The legend's frame colour (plot.cpp: {200, 204, 212}) in each quarter of the box.
  const auto frame_pixels = [&](double x0, double x1, double y0, double y1) {
    int n = 0;
    for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y)
      for (int x = static_cast<int>(x0); x < static_cast<int>(x1); ++x)
        if (image.at(x, y) == hr::Rgb{200, 204, 212}) ++n;
    return n;
  };
  const double mx = 0.5 * (frame.left + frame.right), my = 0.5 * (frame.top + frame.bottom);
  EXPECT_GT(frame_pixels(mx, frame.right, my, frame.bottom), 50);
  EXPECT_EQ(frame_pixels(frame.left, mx, frame.top, my), 0);
  EXPECT_EQ(frame_pixels(mx, frame.right, frame.top, my), 0);
  EXPECT_EQ(frame_pixels(frame.left, mx, my, frame.bottom), 0);
  // The mark: a dashed grey line at x = 25 (the diagonal is far below there at the top), about
  // half of the column covered.
  int grey = 0;
  const int column = static_cast<int>(std::lround(frame.x_pixel(25.0)));
  for (int y = static_cast<int>(frame.top) + 30; y < static_cast<int>(my); ++y) {
    hr::Rgb darkest{255, 255, 255};
    for (int dx = -1; dx <= 1; ++dx)
      darkest = image.at(column + dx, y).r < darkest.r ? image.at(column + dx, y) : darkest;
    if (darkest.r < 200 && std::abs(darkest.r - darkest.b) < 30) ++grey;
  }
  EXPECT_GT(grey, 0.3 * (my - frame.top - 30));
  EXPECT_LT(grey, 0.8 * (my - frame.top - 30));
}

/// The ball of the frame tests: 20 mm, off the face's centre at (60, -40) mm.
hr::BallScene ball_off_centre() {
  hr::BallScene ball;
  ball.ball_P = Eigen::Vector2d(60, -40);
  ball.radius = 20;
  return ball;
}

TEST(BallPictures, TheBallSitsOnThePlateWhereItIs) {
  const Pose q = pose(0, 0, 450, 0.05, -0.04, 0.2);
  const IkResult ik = hexaglide::inverse_kinematics(thesis_robot(), q);
  const hr::BallScene ball = ball_off_centre();
  hr::SceneOptions plain;  // the robot alone, as bare() but keeping the default title
  plain.caption = plain.leg_labels = plain.leg_colours = plain.axes = plain.grid = plain.legend = false;
  const hr::Image with = renderer().draw_robot_with_ball(thesis_robot(), q, ik, ball, hr::View::plan, plain);
  const hr::Image without = renderer().draw_robot(thesis_robot(), q, ik, hr::View::plan, plain);
  const hr::Camera camera = renderer().camera(thesis_robot(), hr::View::plan);
  // On the drawn plate (its top 9 mm above the joints' plane), the centre r above the top.
  const hexaglide::Vector3 centre = q.head<3>() + hexaglide::platform_rotation(q) * hexaglide::Vector3(60, -40, 9 + 20);
  const hr::Rgb on_ball = pixel_at(with, camera.project(centre)), plate = pixel_at(without, camera.project(centre));
  EXPECT_EQ(closest_part(plate), "platform");
  // Steel grey: no hue, unlike the blue plate under it.
  EXPECT_LT(std::max({on_ball.r, on_ball.g, on_ball.b}) - std::min({on_ball.r, on_ball.g, on_ball.b}), 30)
      << int(on_ball.r) << " " << int(on_ball.g) << " " << int(on_ball.b);
  // Away from the ball (and from the close-up in the lower left corner) nothing changed.
  const Eigen::Vector2d far = camera.project(q.head<3>() + hexaglide::Vector3(-100, 100, 0));
  EXPECT_EQ(pixel_at(with, far), pixel_at(without, far));
  // The close-up in the lower left corner is new.
  EXPECT_NE(pixel_at(with, Eigen::Vector2d(60, 330)), pixel_at(without, Eigen::Vector2d(60, 330)));
}

// Every picture size the program takes (16 to 8192 a side) gives a ball frame of that size:
// below about 512 x 384 the close-up shrinks to fit, and where it cannot show anything it is
// left out (drawn outside the picture, it wrote outside the framebuffer: `ball --fps 10
// --width 160 --height 120` crashed).
TEST(BallPictures, AFrameOfAnySizeFitsTheCloseUpOrLeavesItOut) {
  const Pose q = pose(0, 0, 450, 0.05, -0.04, 0.2);
  const IkResult ik = hexaglide::inverse_kinematics(thesis_robot(), q);
  const hr::BallScene ball = ball_off_centre();
  for (const auto& [w, h] : {std::pair{16, 16}, {32, 24}, {100, 80}, {160, 120}, {320, 240}, {511, 383}, {2000, 60}}) {
    hr::Renderer r(w, h);
    const hr::Image with = r.draw_robot_with_ball(thesis_robot(), q, ik, ball, hr::View::perspective, {});
    ASSERT_EQ(with.width, w);
    ASSERT_EQ(with.height, h);
    // The close-up's background shows in its lower left corner when there is one: at 320 x 240
    // it is 153 x 86 pixels from (7, 114).
    const hr::Image without = r.draw_robot(thesis_robot(), q, ik, hr::View::perspective, {});
    if (w == 320) EXPECT_NE(with.at(20, 150), without.at(20, 150)) << w << " x " << h;
    if (w <= 100) EXPECT_EQ(with.at(w / 4, h / 2), without.at(w / 4, h / 2)) << w << " x " << h << ": no close-up";
  }
}

TEST(BallPictures, TheFigurePutsThePlanOnTheLeftAndThePanelsOnTheRight) {
  hr::BallFigure figure;
  const hr::Rgb red{220, 20, 20}, green{20, 170, 40};
  figure.plan.series.push_back({"square", {-100, 100, 100, -100, -100}, {-100, -100, 100, 100, -100}, red, false});
  hr::Plot panel;
  panel.series.push_back({"", {0, 1, 2}, {0, 1, 0}, green, false});
  figure.panels = {panel, panel};
  const hr::Image image = renderer().draw_ball_figure(figure);
  ASSERT_EQ(image.width, 640);
  int red_left = 0, red_right = 0, green_left = 0, green_right = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const hr::Rgb c = image.at(x, y);
      const bool left = x < image.width / 2;
      if (chroma_distance(c, red) < 0.05 && c.r > 150) (left ? red_left : red_right)++;
      if (chroma_distance(c, green) < 0.05 && c.g > 120) (left ? green_left : green_right)++;
    }
  EXPECT_GT(red_left, 200);
  EXPECT_EQ(red_right, 0);
  EXPECT_GT(green_right, 200);
  EXPECT_EQ(green_left, 0);
  figure.panels[1].series[0].y.pop_back();
  EXPECT_THROW(renderer().draw_ball_figure(figure), std::invalid_argument);
}

// The bars are exact colours (no anti-aliasing: axis-aligned rectangles), each group's parts
// stacked from the zero line: positive up, negative down, heights in proportion to the values.
TEST(StackedBars, EachGroupStacksItsPartsFromZeroInProportion) {
  const hr::Rgb blue{31, 119, 180}, orange{255, 127, 14};
  hr::PlotBesideBars figure;
  figure.plot.series.push_back({"", {0, 1, 2}, {0, 1, 0}, hr::Rgb{20, 170, 40}, false});
  figure.bars.groups = {"1", "2"};
  figure.bars.components = {{"a", blue, {3.0, -1.0}}, {"b", orange, {-5.0, -2.0}}};
  const hr::Image image = renderer().draw_plot_beside_bars(figure);
  // Per group (the left and right half of the bars' part) and colour: the rows it fills in the
  // column where it fills most (a bar's, not a legend swatch's).
  struct Rows {
    int top = 1 << 30, bottom = -1;
    int height() const { return bottom - top + 1; }
  };
  Rows rows[2][2];
  // The bars' columns: the two runs of columns with orange in them, right of the line plot.
  const int start = static_cast<int>(0.56 * image.width) + 1;
  const auto has = [&](int x, hr::Rgb want) {
    for (int y = image.height / 4; y < image.height; ++y) {
      const hr::Rgb c = image.at(x, y);
      if (c.r == want.r && c.g == want.g && c.b == want.b) return true;
    }
    return false;
  };
  int middle = start;
  while (middle < image.width && !has(middle, orange)) ++middle;
  while (middle < image.width && has(middle, orange)) ++middle;
  ASSERT_LT(middle, image.width * 9 / 10) << "the first bar ends before the picture does";
  for (int k = 0; k < 2; ++k) {
    const hr::Rgb want = k == 0 ? blue : orange;
    int most[2] = {0, 0};
    for (int x = start; x < image.width; ++x) {
      Rows column;
      int count = 0;
      for (int y = 0; y < image.height; ++y) {
        const hr::Rgb c = image.at(x, y);
        if (c.r != want.r || c.g != want.g || c.b != want.b) continue;
        ++count;
        column.top = std::min(column.top, y);
        column.bottom = std::max(column.bottom, y);
      }
      const int group = x < middle ? 0 : 1;
      if (count > most[group]) {
        most[group] = count;
        rows[group][k] = column;
      }
    }
  }
  // Group 1: +3 above the zero line, -5 below it; group 2: -1 then -2 below it.
  EXPECT_LT(rows[0][0].bottom, rows[0][1].top + 3);
  EXPECT_NEAR(static_cast<double>(rows[0][0].height()) / rows[0][1].height(), 3.0 / 5.0, 0.06);
  EXPECT_LE(rows[1][0].bottom, rows[1][1].top + 2);
  EXPECT_NEAR(static_cast<double>(rows[1][0].height()) / rows[1][1].height(), 1.0 / 2.0, 0.08);
  EXPECT_NEAR(rows[0][0].bottom, rows[1][0].top, 2) << "both start at the zero line";
  figure.bars.components[1].values.pop_back();
  EXPECT_THROW(renderer().draw_plot_beside_bars(figure), std::invalid_argument);
}

TEST(Plot, MismatchedSeriesIsRejected) {
  hr::Plot plot;
  plot.series.push_back({"bad", {0, 1, 2}, {1, 2}, {}, true});
  EXPECT_THROW(renderer().draw_plot(plot), std::invalid_argument);
}

/// Pixels of `image` in columns [x0, x1) whose hue is within `tolerance` of `colour` (and not
/// washed out: far from white).
int count_hue(const hr::Image& image, int x0, int x1, hr::Rgb colour, double tolerance = 0.06) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = x0; x < x1; ++x) {
      const hr::Rgb c = image.at(x, y);
      if (c.r + c.g + c.b < 600 && chroma_distance(c, colour) < tolerance) ++n;
    }
  return n;
}

/// A 100 mm horizontal circle at z = 400 mm over 2 s, 400 samples.
hr::PointPath circle_path() {
  hr::PointPath path;
  path.title = "path";
  for (int k = 0; k < 400; ++k) {
    const double t = 2.0 * k / 399, a = std::numbers::pi * t;
    path.t.push_back(t);
    path.p_W.emplace_back(100 * std::sin(a), 100 - 100 * std::cos(a), 400);
  }
  return path;
}

TEST(PathPicture, TheTimeColoursAndTheMarksAreInTheViewAndTheProjections) {
  const Pose q = pose(0, 0, 400, 0, 0, 0);
  const hr::Image image =
      renderer().draw_path(thesis_robot(), q, hexaglide::inverse_kinematics(thesis_robot(), q), circle_path());
  ASSERT_EQ(image.width, 640);
  const int split = static_cast<int>(0.56 * image.width);
  // Late times (yellow) on the 3-D view's tube and in the projections (not the colour bar:
  // it lies below the view, and is counted in the left part too).
  EXPECT_GT(count_hue(image, split, image.width, hr::time_colour(0.97)), 30);
  EXPECT_GT(count_hue(image, split, image.width, hr::time_colour(0.25)), 8);
  EXPECT_GT(count_hue(image, 0, split, hr::time_colour(0.97)), 30);
  // The start ring (green) and the end dot (red) in the projections, where no robot is drawn.
  EXPECT_GT(count_hue(image, split, image.width, hr::Rgb{30, 170, 70}), 20);
  EXPECT_GT(count_hue(image, split, image.width, hr::Rgb{215, 35, 35}), 20);
}

TEST(PathPicture, MismatchedPathIsRejectedAndTheColourScaleHasItsEnds) {
  hr::PointPath path = circle_path();
  path.t.pop_back();
  const Pose q = pose(0, 0, 400, 0, 0, 0);
  EXPECT_THROW(renderer().draw_path(thesis_robot(), q, hexaglide::inverse_kinematics(thesis_robot(), q), path),
               std::invalid_argument);
  EXPECT_EQ(hr::time_colour(0.0), (hr::Rgb{68, 1, 84}));
  EXPECT_EQ(hr::time_colour(1.0), (hr::Rgb{253, 231, 37}));
  EXPECT_EQ(hr::time_colour(7.0), hr::time_colour(1.0));
  EXPECT_EQ(hr::time_colour(std::nan("")), hr::time_colour(0.0));
}

TEST(Png, EncodesAndDecodesRoundTrip) {
  const hr::Image image = draw(pose(0, 0, 500, 0.4, -0.35, 0.3), hr::View::perspective);
  const std::vector<unsigned char> png = hr::encode_png(image);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png[1], 'P');
  EXPECT_EQ(png[2], 'N');
  EXPECT_EQ(png[3], 'G');
  const Decoded decoded = decode_png(png);
  EXPECT_EQ(decoded.width, image.width);
  EXPECT_EQ(decoded.height, image.height);
  EXPECT_EQ(decoded.rgb, image.pixels);
  EXPECT_THROW(hr::encode_png(hr::Image()), std::invalid_argument);
}

TEST(FramePipeline, DeliversEveryFrameInOrder) {
  std::vector<int> order;
  std::vector<std::vector<unsigned char>> pngs;
  const Pose q0 = hexaglide::reference_pose(), q1 = pose(100, -50, 500, 0.2, -0.1, 0.25);
  {
    hr::FramePipeline pipeline(renderer(), [&](int frame, const hr::Image&, std::vector<unsigned char>&& png) {
      order.push_back(frame);
      pngs.push_back(std::move(png));
    });
    for (int k = 0; k < 6; ++k) {
      const Pose q(q0 + (k / 5.0) * (q1 - q0));
      pipeline.submit(thesis_robot(), q, hexaglide::inverse_kinematics(thesis_robot(), q), hr::View::perspective);
    }
    pipeline.finish();
  }
  ASSERT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  // Each delivered frame is the picture of its pose.
  EXPECT_EQ(pngs[5], hr::encode_png(draw(q1, hr::View::perspective)));
  EXPECT_NE(pngs[0], pngs[5]);
}

// A sink that fails at frame 1 while frames 2 and 3 wait in the queue (max_pending = 2): the
// sink sees frames 0 and 1 only (the waiting ones are dropped, never encoded nor delivered),
// the next submit and every finish() rethrow the sink's error, and nothing is submitted after.
TEST(FramePipeline, ASinkErrorDropsTheWaitingFramesExactly) {
  std::vector<int> delivered;
  std::mutex mutex;
  std::condition_variable changed;
  bool queued = false;
  hr::FramePipeline pipeline(renderer(), [&](int frame, const hr::Image&, std::vector<unsigned char>&&) {
    delivered.push_back(frame);
    if (frame != 1) return;
    // Fail only once frames 2 and 3 are queued behind this one.
    std::unique_lock lock(mutex);
    changed.wait(lock, [&] { return queued; });
    throw std::runtime_error("disk full");
  });
  const hr::Image small(16, 16);
  for (int k = 0; k < 4; ++k) pipeline.submit(small);  // 0 and 1 to the sink, 2 and 3 queued
  {
    const std::lock_guard lock(mutex);
    queued = true;
  }
  changed.notify_all();
  try {
    pipeline.submit(small);  // waits for room, which the failure makes
    FAIL() << "submit after the sink failed did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "disk full");
  }
  EXPECT_EQ(pipeline.submitted(), 4);
  EXPECT_THROW(pipeline.finish(), std::runtime_error);
  EXPECT_THROW(pipeline.finish(), std::runtime_error);
  EXPECT_EQ(delivered, (std::vector<int>{0, 1}));
}
