#include "commands/ball/ball_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "commands/ball/ball.hpp"
#include "hexaglide/render/renderer.hpp"
#include "io/ball_columns.hpp"
#include "output/output_files.hpp"
#include "output/pictures.hpp"

namespace hexaglide::app {
namespace {

/// Points per curve of ball.png at the most: more would not show, and would slow the drawing.
constexpr std::size_t kMaxPlotPoints = 1500;

const render::Rgb kGrey{150, 155, 162};
const render::Rgb kTargetGreen{24, 160, 60};
const render::Rgb kBallBlue{31, 119, 180};
const render::Rgb kStartOrange{255, 127, 14};
const render::Rgb kStopRed{214, 39, 40};
const render::Rgb kKickPurple{148, 103, 189};

render::Series series(std::string name, render::Rgb colour, bool markers) {
  render::Series s;
  s.name = std::move(name);
  s.colour = colour;
  s.markers = markers;
  return s;
}

/// Every stride-th sample's value, and the last one.
template <class Value>
void sampled(const BallRun& run, render::Series& s, Value&& value) {
  const std::size_t n = run.samples.size(), stride = std::max<std::size_t>(1, n / kMaxPlotPoints);
  for (std::size_t k = 0; k < n; k += stride) {
    s.x.push_back(run.samples[k].t);
    s.y.push_back(value(run.samples[k]));
  }
  if ((n - 1) % stride != 0) {
    s.x.push_back(run.samples.back().t);
    s.y.push_back(value(run.samples.back()));
  }
}

/// Slider k's speed (mm/s) per bucket of ticks, the largest in magnitude of each bucket (so
/// that no peak is lost to the thinning).
render::Series slider_speeds(const BallRun& run, int leg, double dt) {
  render::Series s = series(std::to_string(leg + 1), render::palette().legs[static_cast<std::size_t>(leg)], false);
  const std::size_t n = run.samples.size(), stride = std::max<std::size_t>(1, n / kMaxPlotPoints);
  for (std::size_t k = 1; k < n; k += stride) {
    double peak = 0.0;
    for (std::size_t j = k; j < std::min(n, k + stride); ++j) {
      const double v = (run.samples[j].z[leg] - run.samples[j - 1].z[leg]) / dt;
      if (std::abs(v) > std::abs(peak)) peak = v;
    }
    s.x.push_back(run.samples[k].t);
    s.y.push_back(peak);
  }
  return s;
}

render::Plot plan_plot(const BallRun& run, const BallScenario& scenario, const Robot& robot, const std::string& title) {
  render::Plot plan;
  plan.title = title;
  plan.x_label = "x (mm, platform)";
  plan.y_label = "y (mm, platform)";
  render::Series face = series("face", kGrey, false);
  for (int j = 0; j <= 3; ++j) {
    const Vector3& c = robot.corners_P()[static_cast<std::size_t>(j % 3)];
    face.x.push_back(c.x());
    face.y.push_back(c.y());
  }
  plan.series.push_back(face);
  render::Series ball = series("ball", kBallBlue, false);
  const std::size_t n = run.samples.size(), stride = std::max<std::size_t>(1, n / kMaxPlotPoints);
  for (std::size_t k = 0; k < n; k += stride) {
    ball.x.push_back(run.samples[k].ball.p_PQ.x());
    ball.y.push_back(run.samples[k].ball.p_PQ.y());
  }
  ball.x.push_back(run.samples.back().ball.p_PQ.x());
  ball.y.push_back(run.samples.back().ball.p_PQ.y());
  plan.series.push_back(ball);
  // Over the ball's path: where it follows the target well, the target hides it.
  if (scenario.controlled) {
    const bool point = scenario.target.kind() == BallPath::Kind::point;
    render::Series target = series("target", kTargetGreen, point);
    for (const Vector2& p : scenario.target.outline()) {
      target.x.push_back(p.x());
      target.y.push_back(p.y());
    }
    plan.series.push_back(target);
  }
  render::Series start = series("start", kStartOrange, true);
  start.x.push_back(run.samples.front().ball.p_PQ.x());
  start.y.push_back(run.samples.front().ball.p_PQ.y());
  plan.series.push_back(start);
  // Where the ball was when the kick came.
  if (scenario.kick) {
    const auto at = std::find_if(run.samples.begin(), run.samples.end(),
                                 [&](const BallSample& s) { return s.t >= scenario.kick->time; });
    if (at != run.samples.end()) {
      render::Series kick = series("kick", kKickPurple, true);
      kick.line = false;
      kick.x.push_back(at->ball.p_PQ.x());
      kick.y.push_back(at->ball.p_PQ.y());
      plan.series.push_back(kick);
    }
  }
  if (run.stop != BallEvent::none) {
    render::Series stop = series(std::string(describe(run.stop)), kStopRed, true);
    stop.x.push_back(run.samples.back().ball.p_PQ.x());
    stop.y.push_back(run.samples.back().ball.p_PQ.y());
    plan.series.push_back(stop);
  }
  return plan;
}

}  // namespace

void write_ball_csv(Context& ctx, const BallRun& run) {
  AtomicFile file = ctx.output.open("ball.csv");
  BufferedWriter out(file);
  for (std::size_t c = 0; c < kBallColumns.size(); ++c) {
    out.put(kBallColumns[c]);
    out.put(c + 1 < kBallColumns.size() ? ',' : '\n');
  }
  for (const BallSample& s : run.samples) {
    const auto values = ball_csv_row(s);
    bool first = true;
    for (double v : values) {
      if (!first) out.put(',');
      out.put(v + 0.0);  // -0 (an angle of rpy_from_rotation) as 0
      first = false;
    }
    out.put('\n');
  }
  out.flush();
  file.commit();
}

void write_ball_figure(Context& ctx, const BallRun& run, const BallScenario& scenario, const std::string& title) {
  const double dt = scenario.controller.tick;
  render::BallFigure figure;
  figure.plan = plan_plot(run, scenario, ctx.robot, title);

  render::Plot first;
  if (scenario.controlled) {
    first.title = "distance of the ball from the target";
    first.y_label = "error (mm)";
    render::Series error = series("", kBallBlue, false);
    sampled(run, error, [](const BallSample& s) { return (s.ball.p_PQ - s.target).norm(); });
    first.series.push_back(error);
  } else {
    first.title = "the ball on the plate";
    first.y_label = "position (mm)";
    render::Series x = series("x", render::plot_colours()[0], false), y = series("y", render::plot_colours()[1], false);
    sampled(run, x, [](const BallSample& s) { return s.ball.p_PQ.x(); });
    sampled(run, y, [](const BallSample& s) { return s.ball.p_PQ.y(); });
    first.series = {x, y};
    first.key_in_title = true;
  }
  figure.panels.push_back(first);

  render::Plot tilt;
  tilt.title = "platform tilt";
  tilt.y_label = "angle (rad)";
  render::Series rx = series("rx", render::plot_colours()[4], false),
                 ry = series("ry", render::plot_colours()[3], false);
  sampled(run, rx, [](const BallSample& s) { return s.pose[3]; });
  sampled(run, ry, [](const BallSample& s) { return s.pose[4]; });
  tilt.series = {rx, ry};
  tilt.key_in_title = true;  // a legend box would hide the curves, which fill the panel
  figure.panels.push_back(tilt);

  render::Plot speeds;
  // Each leg's number in its colour after the title: which curve is which slider.
  speeds.title = "slider speeds of legs";
  speeds.key_in_title = true;
  speeds.y_label = "speed (mm/s)";
  speeds.x_label = "time (s)";
  for (int leg = 0; leg < kLegs; ++leg) speeds.series.push_back(slider_speeds(run, leg, dt));
  figure.panels.push_back(speeds);
  if (scenario.kick)
    for (render::Plot& panel : figure.panels) panel.x_marks.push_back({scenario.kick->time, "kick"});

  write_png(ctx, "ball.png", renderer(ctx).draw_ball_figure(figure));
}

int ball_frame_count(double seconds, double fps) { return static_cast<int>(std::floor(seconds * fps + 1e-9)) + 1; }

bool write_ball_frames(Context& ctx, const BallRun& run, const BallScenario& scenario, const FrameOutputs& outputs) {
  const double fps = outputs.fps;
  const double dt = scenario.controller.tick;
  const double end = run.samples.back().t;
  const int n = ball_frame_count(end, fps);
  const BallParameters& ball = ctx.robot.parameters().ball;
  render::BallScene scene;
  scene.radius = ball.radius;
  scene.face_height = ctx.robot.parameters().platform.thickness;
  if (scenario.controlled && scenario.target.kind() != BallPath::Kind::point) scene.path_P = scenario.target.outline();
  render::Renderer& r = renderer(ctx);
  return write_frames(
      ctx, kBallFrames, n,
      [&](int j) {
        const std::size_t k = std::min(run.samples.size() - 1, static_cast<std::size_t>(std::llround(j / fps / dt)));
        const BallSample& s = run.samples[k];
        scene.ball_P = s.ball.p_PQ;
        if (scenario.controlled) scene.target_P = s.target;
        render::SceneOptions options;
        char title[96];
        std::snprintf(title, sizeof title, "ball: t = %.2f s", s.t);
        options.title = title;
        if (k + 1 == run.samples.size() && run.stop != BallEvent::none)
          options.title += " (" + std::string(describe(run.stop)) + ")";
        return r.draw_robot_with_ball(ctx.robot, s.pose, inverse_kinematics(ctx.robot, s.pose), scene,
                                      render::View::perspective, options);
      },
      outputs);
}

}  // namespace hexaglide::app
