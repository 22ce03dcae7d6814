#include "commands/ball/ball.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <ostream>
#include <sstream>
#include <vector>

#include "commands/ball/ball_output.hpp"
#include "commands/kinematics/video.hpp"
#include "hexaglide/ball/figures.hpp"
#include "hexaglide/ball/simulation.hpp"
#include "input/timed_rows.hpp"
#include "io/report_format.hpp"

namespace hexaglide::app {
namespace fs = std::filesystem;

namespace {

/// Most rows of a `--path` or `--trajectory` file: an hour at 1 kHz.
constexpr std::size_t kMaxRows = 3600000;

/// "(x, y)": as typed (the shortest text that reads back), or with `decimals` decimals for a
/// point the program computed (the plate's corners to 0.1 mm, not 17 digits).
std::string point_text(const Vector2& p, std::optional<int> decimals = std::nullopt) {
  const auto text = [&](double v) { return decimals ? fixed(v, *decimals) : shortest(v); };
  // Appended piece by piece: GCC 12 warns falsely about "(" + std::string (PR 105329).
  std::string s(1, '(');
  s += text(p.x());
  s += ", ";
  s += text(p.y());
  s += ')';
  return s;
}

/// Throws InputError unless the contact point p lies on the face.
void require_on_face(const BallModel& model, const Vector2& p, const std::string& what) {
  if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !model.on_face(p))
    throw InputError(what + " " + point_text(p) +
                     " mm is off the plate: the contact point must lie on the triangular "
                     "face (platform coordinates, corners at " +
                     point_text(model.face()[0], 1) + ", " + point_text(model.face()[1], 1) + ", " +
                     point_text(model.face()[2], 1) + ")");
}

BallPath path_from_file(const fs::path& file, const BallModel& model) {
  std::vector<double> t;
  std::vector<Vector2> p;
  TimedRowReader in(file, kBallPathColumns, {.max_rows = kMaxRows});
  std::array<double, 3> v{};
  while (in.next(v)) {
    const Vector2 point(v[1], v[2]);
    if (!model.on_face(point))
      throw InputError(in.where() + "the point " + point_text(point) + " mm is off the plate (the triangular face)");
    t.push_back(v[0]);
    p.push_back(point);
  }
  // The target is the spline through the rows, which can overshoot them: checked where it is
  // farthest along the normal of one of the face's edges.
  BallPath path = BallPath::sampled(t, p);
  const std::array<Vector2, 3>& face = model.face();
  std::array<Vector2, 3> normals;
  for (int i = 0; i < 3; ++i) {
    const Vector2 edge = face[(i + 1) % 3] - face[i];
    normals[i] = Vector2(-edge.y(), edge.x());
  }
  for (const double time : path.extreme_times(normals)) {
    const Vector2 point = path.position(time);
    if (!model.on_face(point)) {
      // Strictly between two rows, as every row is on the face.
      const auto after = std::clamp(std::upper_bound(t.begin(), t.end(), time), t.begin() + 1, t.end() - 1);
      throw InputError(file.string() + ": the path through the rows at t = " + shortest(*(after - 1)) + " and " +
                       shortest(*after) + " s leaves the plate between them (at " + point_text(point) +
                       " mm, t = " + fixed(time, 3) +
                       " s): the target follows a natural cubic spline through the "
                       "rows, which overshoots them");
    }
  }
  return path;
}

/// The target of a controlled run; every point of it checked to lie on the face.
BallPath target_path(const BallOptions& o, const BallModel& model) {
  switch (o.path) {
    case BallPathKind::none: {
      const Vector2 target = o.target.value_or(kDefaultBallTarget);
      require_on_face(model, target, "--target");
      return BallPath::point(target);
    }
    case BallPathKind::file: return path_from_file(o.path_file, model);
    case BallPathKind::circle:
    case BallPathKind::figure_eight: {
      const bool circle = o.path == BallPathKind::circle;
      const BallPath path = circle ? BallPath::circle(o.path_radius, o.path_period)
                                   : BallPath::figure_eight(o.path_radius, o.path_period);
      for (const Vector2& p : path.outline(720))
        if (!model.on_face(p))
          throw InputError("--path " + std::string(circle ? "circle" : "figure8") + " of radius " +
                           shortest(o.path_radius) + " mm leaves the plate (at " + point_text(p) +
                           " mm; the face's inscribed circle has radius " +
                           fixed(model.distance_inside_face(Vector2::Zero()), 2) + " mm)");
      return path;
    }
  }
  return {};
}

/// The platform's trajectory of an uncontrolled run, every sample checked with check_pose.
/// Returns nothing (after saying why on ctx.err) when a pose is unreachable.
std::optional<PoseTrajectorySpline> read_trajectory(const fs::path& file, Context& ctx) {
  const PoseTrajectory trajectory = read_pose_trajectory(file, {.max_rows = kMaxRows});
  if (const auto unreachable = find_unreachable_pose(ctx.robot, trajectory)) {
    ctx.err << *unreachable << '\n';
    return std::nullopt;
  }
  return differentiate_pose_trajectory(trajectory.t, trajectory.q);
}

/// The flags' combinations that make no scenario.
void check_combinations(const BallOptions& o, Context& ctx) {
  if (o.mp4 && ctx.common.no_images) throw InputError("--mp4 needs the frames: it cannot go with --no-images");
  if (o.controlled && !o.trajectory.empty())
    throw InputError("--trajectory moves the platform without the controller: it needs --controller off");
  if (!o.controlled && (o.target || o.path != BallPathKind::none))
    throw InputError("--target and --path are for the controller: they cannot go with --controller off");
  if (o.kick && o.kick_time > o.time)
    throw InputError("--kick-time " + shortest(o.kick_time) + " s is after the end of the run (--time " +
                     shortest(o.time) + " s)");
  if (!ctx.common.no_images && (o.frames || o.mp4) && ball_frame_count(o.time, o.fps) > kMaxFrames)
    throw InputError("--time " + shortest(o.time) + " s at --fps " + shortest(o.fps) + " makes more than " +
                     std::to_string(kMaxFrames) + " frames: lower --fps or use --no-images");
}

std::string describe_ball(const Robot& robot) {
  const BallParameters& b = robot.parameters().ball;
  std::ostringstream s;
  s << "ball of radius " << shortest(b.radius) << " mm, " << shortest(b.mass)
    << " kg, k = " << shortest(b.inertia_ratio) << ", mu = " << shortest(b.friction);
  if (b.rolling_resistance > 0) s << ", rolling resistance " << shortest(b.rolling_resistance);
  return s.str();
}

std::string target_text(const BallOptions& o) {
  switch (o.path) {
    case BallPathKind::none: return "target " + point_text(o.target.value_or(kDefaultBallTarget)) + " mm";
    case BallPathKind::circle:
      return "circle of radius " + shortest(o.path_radius) + " mm in " + shortest(o.path_period) + " s";
    case BallPathKind::figure_eight:
      return "figure eight of radius " + shortest(o.path_radius) + " mm in " + shortest(o.path_period) + " s";
    case BallPathKind::file: return "path " + o.path_file.filename().string();
  }
  return "";
}

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? finite_or_null(*v) : nlohmann::json(nullptr);
}

/// "x.xx unit" or "not measured (why)".
std::string figure(const std::optional<double>& v, int decimals, const std::string& unit, const std::string& why) {
  return v ? fixed(*v, decimals) + unit : "not measured (" + why + ")";
}

void print_report(const BallOptions& o, const BallScenario& scenario, const BallRun& run, const BallFigures& f,
                  const std::optional<PeakActuatorForce>& peak, Context& ctx) {
  std::ostream& out = ctx.out;
  const BallControllerOptions& c = scenario.controller;
  out << "Ball: " << describe_ball(ctx.robot) << ".\n";
  if (o.controlled) {
    out << "Controller: LQI, " << target_text(o) << "; camera " << shortest(o.camera.frame_rate) << " frames/s, "
        << shortest(o.camera.latency_frames) << " frames late, " << shortest(o.camera.noise) << " mm noise.\n";
  } else {
    out << "No controller: the platform "
        << (o.trajectory.empty() ? "stays at the reference pose" : "follows " + o.trajectory.string()) << ".\n";
  }
  out << "Ran " << fixed(run.samples.back().t, 3) << " s (" << run.samples.size() << " samples at " << rate_text(c.tick)
      << "): ";
  if (run.stop == BallEvent::none)
    out << "the ball rolled on the plate throughout.\n";
  else
    out << "stopped at t = " << fixed(run.stop_time, 3) << " s: " << describe(run.stop) << ".\n";
  const std::string stopped = "the run stopped";
  if (o.controlled) {
    if (scenario.target.kind() == BallPath::Kind::point) {
      if (f.step_size > 1e-9) {
        out << "Step of " << fixed(f.step_size, 1) << " mm: settling time (2%) "
            << figure(f.settling_time, 3, " s", "it did not settle") << ", overshoot "
            << fixed(f.overshoot.value_or(0), 1) << "%.\n";
      }
      out << "Holding the target: RMS error " << figure(f.rms_error, 3, " mm", stopped) << ", peak "
          << figure(f.peak_error, 3, " mm", stopped) << (f.step_size > 1e-9 ? " (after settling)" : "") << ".\n";
    } else {
      out << "On the path (second half of the run): RMS error " << figure(f.path_rms_error, 3, " mm", stopped)
          << ", lag " << figure(f.path_lag, 4, " s", f.path_rms_error ? "no lag within 0.5 s fits" : stopped) << ".\n";
    }
    if (f.peak_error_whole_run)
      out << "Largest distance from the target over the whole run: " << fixed(*f.peak_error_whole_run, 1)
          << " mm, at t = " << fixed(f.peak_error_whole_run_time, 3) << " s.\n";
    if (o.kick) {
      out << "Kick of " << point_text(*o.kick) << " mm/s at " << shortest(o.kick_time) << " s: peak excursion "
          << figure(f.peak_excursion, 1, " mm", "no kick in the run") << ", recovery time (back within "
          << fixed(f.recovery_band, 1) << " mm) " << figure(f.recovery_time, 3, " s", "it did not recover") << ".\n";
    }
    out << "Peak tilt " << fixed(f.peak_tilt, 4) << " rad (limit " << shortest(c.max_tilt) << "), slider speed "
        << fixed(f.peak_slider_speed, 1) << " mm/s (limit " << shortest(c.max_slider_speed) << "), slider acceleration "
        << fixed(f.peak_slider_acceleration, 0) << " mm/s^2 (limit " << shortest(c.max_slider_acceleration) << ").\n";
  } else {
    out << "Peak tilt " << fixed(f.peak_tilt, 4) << " rad, slider speed " << fixed(f.peak_slider_speed, 1)
        << " mm/s, slider acceleration " << fixed(f.peak_slider_acceleration, 0) << " mm/s^2.\n";
  }
  out << "Smallest normal force " << fixed(f.min_normal_force, 4) << " N; largest friction use "
      << (std::isfinite(f.max_friction_use) ? fixed(f.max_friction_use, 3) : std::string("infinite"))
      << " (of mu N).\n";
  if (peak)
    out << "Peak actuator force " << fixed(peak->force, 2) << " N (actuator " << peak->leg
        << ", t = " << fixed(peak->t, 3) << " s), the ball's push on the plate included.\n";
  if (o.controlled) {
    out << "Worst controller step " << fixed(f.worst_step_time * 1e6, 1) << " us of CPU time (median "
        << fixed(f.median_step_time * 1e6, 2) << " us)";
    if (run.held_ticks > 0) out << "; the pose check refused " << run.held_ticks << " poses (held)";
    out << ".\n";
  }
}

nlohmann::json report_json(const BallScenario& scenario, const BallRun& run, const BallFigures& f,
                           const std::optional<PeakActuatorForce>& peak, Context& ctx) {
  nlohmann::json j;
  j["samples"] = run.samples.size();
  j["stopped"] = run.stop == BallEvent::none
                     ? nlohmann::json(nullptr)
                     : nlohmann::json{{"reason", std::string(describe(run.stop))}, {"t", run.stop_time}};
  if (scenario.controlled) {
    j["settling_time"] = optional_json(f.settling_time);
    j["overshoot"] = optional_json(f.overshoot);
    j["rms_error"] = optional_json(f.rms_error);
    j["peak_error"] = optional_json(f.peak_error);
    j["peak_error_whole_run"] = optional_json(f.peak_error_whole_run);
    j["path_rms_error"] = optional_json(f.path_rms_error);
    j["path_lag"] = optional_json(f.path_lag);
    j["recovery_time"] = optional_json(f.recovery_time);
    j["peak_excursion"] = optional_json(f.peak_excursion);  // after a kick: the ball's largest error
    j["peak_tilt"] = f.peak_tilt;
    j["peak_slider_speed"] = f.peak_slider_speed;
    j["peak_slider_acceleration"] = f.peak_slider_acceleration;
  }
  j["min_normal_force"] = finite_or_null(f.min_normal_force);
  j["max_friction_use"] = finite_or_null(f.max_friction_use);
  if (scenario.controlled) j["worst_step_time"] = f.worst_step_time;
  j["peak_actuator_force"] = peak ? nlohmann::json(peak->force) : nlohmann::json(nullptr);
  j["files"] = ctx.output.written();
  return j;
}

}  // namespace

std::optional<OptionError> find_ball_option_error(const BallOptions& o) {
  if (auto e = check_positive("path-radius", o.path_radius, kMaxPathRadius)) return e;
  if (auto e = check_positive("path-period", o.path_period, kMaxPathPeriod)) return e;
  if (auto e = check_nonnegative("kick-time", o.kick_time, kMaxBallTime)) return e;
  if (auto e = check_positive("time", o.time, kMaxBallTime)) return e;
  if (auto e = check_positive("fps", o.fps, kMaxFramesPerSecond)) return e;
  if (auto e = check_positive("camera-fps", o.camera.frame_rate, kMaxCameraFrameRate)) return e;
  // A frame period longer than the run sees nothing, and sizes the estimator's buffers by it
  // (1e-6 frames/s: 144 GB; 1e-300: a tick count beyond any integer).
  if (o.camera.frame_rate * o.time < 1.0)
    return OptionError{"camera-fps",
                       shortest(o.camera.frame_rate) + " frames/s is one frame every " +
                           significant(1.0 / o.camera.frame_rate) + " s, longer than the " + shortest(o.time) +
                           " s run",
                       ""};
  if (auto e = check_nonnegative("latency", o.camera.latency_frames, kMaxLatencyFrames)) return e;
  if (o.camera.latency_frames / o.camera.frame_rate > kMaxLatencySeconds)
    return OptionError{"latency",
                       shortest(o.camera.latency_frames) + " frames at " + shortest(o.camera.frame_rate) +
                           " frames/s is more than " + shortest(kMaxLatencySeconds) + " s",
                       ""};
  if (auto e = check_nonnegative("noise", o.camera.noise, kMaxCameraNoise)) return e;
  if (auto e = check_positive("max-tilt", o.controller.max_tilt, kMaxTilt)) return e;
  if (auto e = check_positive("max-slider-speed", o.controller.max_slider_speed, kMaxSliderSpeed)) return e;
  if (auto e = check_positive("max-slider-acceleration", o.controller.max_slider_acceleration, kMaxSliderAcceleration))
    return e;
  const double level_error = o.level_error.cwiseAbs().maxCoeff();
  if (!(level_error <= kMaxLevelError))
    return OptionError{"level-error",
                       "each angle must be within " + shortest(kMaxLevelError) + " rad, got " + shortest(level_error),
                       ""};
  return std::nullopt;
}

BallSetUp ball_scenario(const BallOptions& o, const Robot& robot) {
  const BallModel model(robot);
  require_on_face(model, o.start, "--start");
  BallSetUp set_up;
  BallScenario& scenario = set_up.scenario;
  scenario.duration = o.time;
  scenario.start_position = o.start;
  scenario.start_velocity = o.start_velocity;
  if (o.kick) scenario.kick = BallKick{o.kick_time, *o.kick};
  scenario.controlled = o.controlled;
  scenario.level_error = o.level_error;
  scenario.camera = o.camera;
  scenario.controller = o.controller;
  if (o.controlled) {
    scenario.target = target_path(o, model);
    if (const std::optional<TiltBoxFault> fault = find_tilt_box_fault(robot, scenario.controller)) {
      set_up.failure = "The controller cannot tilt the platform by up to " + shortest(scenario.controller.max_tilt) +
                       " rad about " + format_vector(scenario.controller.centre, 4) + ": at " +
                       format_vector(fault->pose, 4) + " ";
      if (!fault->check.inside())
        set_up.failure += "the pose is unreachable: " + unreachable_reason(fault->check);
      else
        set_up.failure += "the scaled Phi_q has condition number " + fixed(fault->condition, 1) + " (above " +
                          fixed(fault->condition_limit, 1) + ": too close to a direct singularity)";
    }
  }
  return set_up;
}

ExitStatus run_ball(const BallOptions& o, Context& ctx) {
  throw_if_invalid(find_ball_option_error(o));
  check_combinations(o, ctx);
  BallSetUp set_up = ball_scenario(o, ctx.robot);
  if (!set_up.failure.empty()) {
    ctx.err << set_up.failure << "; nothing written\n";
    return ExitStatus::no_solution;
  }
  BallScenario& scenario = set_up.scenario;
  if (!o.controlled && !o.trajectory.empty()) {
    std::optional<PoseTrajectorySpline> trajectory = read_trajectory(o.trajectory, ctx);
    if (!trajectory) return ExitStatus::no_solution;
    scenario.trajectory = std::move(*trajectory);
  }

  const BallRun run = run_ball_scenario(ctx.robot, scenario);
  const BallFigures f = ball_figures(run, scenario);
  const std::optional<PeakActuatorForce> peak = peak_actuator_force(ctx.robot, run);

  write_ball_csv(ctx, run);
  bool mp4_ok = true;
  if (!ctx.common.no_images) {
    std::string title = o.controlled ? "ball: " + target_text(o) : std::string("ball: no controller");
    write_ball_figure(ctx, run, scenario, title);
    if (o.frames || o.mp4)
      mp4_ok = write_ball_frames(ctx, run, scenario, {.png = !o.no_png, .mp4 = o.mp4, .fps = o.fps});
  }
  if (ctx.common.json)
    ctx.out << report_json(scenario, run, f, peak, ctx).dump(2) << '\n';
  else
    print_report(o, scenario, run, f, peak, ctx);
  return mp4_ok ? ExitStatus::ok : ExitStatus::write_failed;
}

}  // namespace hexaglide::app
