// The frames of a video are drawn over the backdrop kept from the frame before (the floor, the
// grid, the base prism and the rails: the samples restored where the last frame drew, only the
// moving parts' boxes resolved). Each must be the picture a renderer draws with nothing kept.
#include <vector>

#include <gtest/gtest.h>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/render/ball_pictures.hpp"
#include "hexaglide/render/plot.hpp"
#include "hexaglide/render/renderer.hpp"
#include "shared_renderer.hpp"

namespace hr = hexaglide::render;
using hexaglide::Pose;
using hexaglide::testing::thesis_robot;

namespace {

Pose pose_at(double x, double y, double z, double rx, double ry, double rz) {
  Pose q;
  q << x, y, z, rx, ry, rz;
  return q;
}

/// One picture of the sequence: a pose seen in a view, with or without the ball.
struct Shot {
  Pose q;
  hr::View view = hr::View::perspective;
  bool ball = false;
  Eigen::Vector2d ball_P = Eigen::Vector2d::Zero();
  bool grid = true;
};

hr::Image shoot(hr::Renderer& r, const Shot& s) {
  const hexaglide::IkResult ik = hexaglide::inverse_kinematics(thesis_robot(), s.q);
  hr::SceneOptions options;
  options.grid = s.grid;
  if (!s.ball) return r.draw_robot(thesis_robot(), s.q, ik, s.view, options);
  hr::BallScene ball;
  ball.ball_P = s.ball_P;
  ball.target_P = Eigen::Vector2d(50, 0);
  return r.draw_robot_with_ball(thesis_robot(), s.q, ik, ball, s.view, options);
}

/// A plot: it draws over the whole framebuffer, which then no longer holds the backdrop.
hr::Image some_plot(hr::Renderer& r) {
  hr::Plot plot;
  plot.title = "between two frames";
  hr::Series series;
  series.name = "line";
  series.x = {0, 1, 2};
  series.y = {0, 1, 0};
  plot.series = {series};
  return r.draw_plot(plot);
}

}  // namespace

TEST(KeptBackdrop, EachFrameIsThePictureDrawnWithNothingKept) {
  std::vector<Shot> shots;
  const Pose q0 = hexaglide::reference_pose(), q1 = pose_at(120, -80, 520, 0.25, -0.2, 0.3);
  for (int k = 0; k <= 4; ++k) shots.push_back({Pose(q0 + (k / 4.0) * (q1 - q0))});  // a motion
  shots.push_back({q1, hr::View::plan});                                             // another camera
  shots.push_back({q0, hr::View::plan});
  shots.push_back({q0});                                                                // back to the first camera
  shots.push_back({q1, hr::View::perspective, false, Eigen::Vector2d::Zero(), false});  // another backdrop: no grid
  // The ball: the platform still (the close-up's camera too), the ball moving; then both moving.
  const Pose level = pose_at(0, 0, 420, 0.02, -0.03, 0);
  for (int k = 0; k < 3; ++k) shots.push_back({level, hr::View::perspective, true, Eigen::Vector2d(-60 + 40 * k, 20)});
  shots.push_back({pose_at(40, 30, 450, 0.05, 0, 0.1), hr::View::perspective, true, Eigen::Vector2d(10, 10)});
  shots.push_back({level, hr::View::perspective, true, Eigen::Vector2d(0, 0)});
  shots.push_back({level});  // the ball gone: the close-up's corner drawn again

  hr::Renderer kept(400, 300), fresh(400, 300);
  for (std::size_t k = 0; k < shots.size(); ++k) {
    const hr::Image frame = shoot(kept, shots[k]);
    if (k == 3) some_plot(kept);  // the next frame restores the whole backdrop
    // The fresh renderer keeps another backdrop (no grid, or the grid) before each shot.
    Shot other = shots[k];
    other.grid = !other.grid;
    shoot(fresh, other);
    const hr::Image reference = shoot(fresh, shots[k]);
    ASSERT_EQ(frame.width, reference.width);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < frame.pixels.size(); ++i) differing += frame.pixels[i] != reference.pixels[i];
    EXPECT_EQ(differing, 0u) << "shot " << k;
  }
}
