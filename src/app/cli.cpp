#include "cli.hpp"

#include <CLI/CLI.hpp>
#include <functional>
#include <istream>
#include <limits>
#include <memory>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "commands/ball/ball.hpp"
#include "commands/kinematics/batch_fk.hpp"
#include "commands/kinematics/batch_ik.hpp"
#include "commands/workspace/certify.hpp"
#include "commands/kinematics/draw.hpp"
#include "commands/dynamics/fd.hpp"
#include "commands/kinematics/fk.hpp"
#include "commands/dynamics/id.hpp"
#include "commands/kinematics/jacobian.hpp"
#include "commands/dynamics/path.hpp"
#include "commands/workspace/singularities.hpp"
#include "commands/kinematics/video.hpp"
#include "commands/workspace/workspace.hpp"
#include "input/line_editor.hpp"
#include "man_page.hpp"
#include "menu.hpp"
#include "output/pictures.hpp"
#include "output/report_format.hpp"
#include "input/robot_file.hpp"
#include "input/value_checks.hpp"
#include "input/values.hpp"

namespace hexaglide::app {
namespace {

using Runner = std::function<ExitStatus(Context&)>;

/// A subcommand: its CLI11 app and what runs when it was chosen (after CLI11 is done, so that
/// a bad value is reported by the value parser, naming the flag).
struct Command {
  CLI::App* app;
  Runner run;
};

/// A flag kept as text and parsed by the value parser after CLI11 (interface.md "What a value
/// may be"). Kept as one string so that CLI11 never splits `200,100,400,pi/6,0,0` at commas.
struct TextFlag {
  std::string text;
  CLI::Option* option = nullptr;
  bool given() const { return option != nullptr && option->count() > 0; }
};

void add(CLI::App* sub, const std::string& name, TextFlag& flag, const std::string& help) {
  flag.option = sub->add_option(name, flag.text, help);
}

/// Parses a flag's text with `parse`, naming the flag in a bad value's message.
template <class Parse>
auto parsed(const std::string& flag_name, const TextFlag& flag, Parse&& parse) {
  try {
    return parse(std::string_view(flag.text));
  } catch (const ValueError& e) {
    throw InputError(flag_name + ": " + e.what());
  }
}

Pose pose_flag(const std::string& name, const TextFlag& flag, const Pose& fallback) {
  if (!flag.given()) return fallback;
  return parsed(name, flag, [](std::string_view t) { return parse_pose(t); });
}

Vector3 vector3_flag(const std::string& name, const TextFlag& flag, const Vector3& fallback) {
  if (!flag.given()) return fallback;
  return parsed(name, flag, [](std::string_view t) { return parse_vector3(t); });
}

double positive_flag(const std::string& name, const TextFlag& flag, double fallback, double max) {
  if (!flag.given()) return fallback;
  return parsed(name, flag, [max](std::string_view t) { return parse_positive(t, max); });
}

int count_flag(const std::string& name, const TextFlag& flag, int fallback, int min, int max) {
  if (!flag.given()) return fallback;
  return parsed(name, flag, [min, max](std::string_view t) { return parse_count(t, min, max); });
}

Vector2 vector2_flag(const std::string& name, const TextFlag& flag, const Vector2& fallback) {
  if (!flag.given()) return fallback;
  return parsed(name, flag, [](std::string_view t) {
    const std::vector<double> v = parse_vector(t, 2);
    return Vector2(v[0], v[1]);
  });
}

/// A value in [0, max].
double nonnegative_flag(const std::string& name, const TextFlag& flag, double fallback, double max) {
  if (!flag.given()) return fallback;
  return parsed(name, flag, [max](std::string_view t) {
    const double v = parse_scalar(t);
    if (v < 0.0) throw ValueError("must not be negative, got " + shortest(v));
    if (v > max) throw ValueError("must be at most " + shortest(max) + ", got " + shortest(v));
    return v;
  });
}

/// Iteration limit of forward kinematics at the most (the error history is reserved up front).
constexpr int kMaxIterations = 100000;

/// interface.md "Options for every subcommand", on the root (for the menu) and each subcommand;
/// all bind the same CommonOptions.
void add_common_options(CLI::App* app, CommonOptions& common) {
  app->add_option("--robot", common.robot_file, "Robot parameters (JSON); default: the thesis' robot");
  app->add_option("-o,--output-dir", common.output_dir, "Where files go")->capture_default_str();
  app->add_flag("--json", common.json, "Print one JSON object on standard output instead of the report");
  app->add_option("--width", common.width, "Image width in pixels")
      ->check(CLI::Range(kMinImageSide, kMaxImageSide))
      ->capture_default_str();
  app->add_option("--height", common.height, "Image height in pixels")
      ->check(CLI::Range(kMinImageSide, kMaxImageSide))
      ->capture_default_str();
  app->add_flag("--no-images", common.no_images, "Compute and report, render nothing");
  app->set_version_flag("--version", std::string("hexaglide ") + HEXAGLIDE_VERSION);
}

CLI::App* subcommand(CLI::App& app, CommonOptions& common, const std::string& name, const std::string& help) {
  CLI::App* sub = app.add_subcommand(name, help);
  add_common_options(sub, common);
  return sub;
}

/// The FK solver's flags, shared by `fk --actuators` and `fk --actuators-file`.
struct SolverFlags {
  std::string method = "newton";
  TextFlag tolerance, max_iterations, initial_pose;
};

FkOptions solver_options(const SolverFlags& f) {
  FkOptions o;
  o.method = f.method == "seed" ? FkMethod::seed : FkMethod::newton;
  o.tolerance = positive_flag("--tolerance", f.tolerance, o.tolerance, 1e3);
  o.max_iterations = count_flag("--max-iterations", f.max_iterations, o.max_iterations, 1, kMaxIterations);
  o.initial_pose = pose_flag("--initial-pose", f.initial_pose, o.initial_pose);
  return o;
}

Command setup_fk(CLI::App& app, CommonOptions& common) {
  struct Flags {
    TextFlag actuators;
    std::string actuators_file;
    SolverFlags solver;
    bool compare = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = subcommand(app, common, "fk",
                             "Option 2: the platform pose from the six actuator positions (--actuators): writes "
                             "fk_error.png (error against iteration; also when it does not converge) and "
                             "fk_3d.png (the robot at the solution, when it converged); or poses for a log "
                             "of them (--actuators-file, no pictures)");
  add(sub, "--actuators", f->actuators, "Z6: the six slider heights zb1..zb6 (mm)");
  CLI::Option* file =
      sub->add_option("--actuators-file", f->actuators_file, "CSV t,z1,...,z6: writes fk_poses.csv");
  file->excludes(f->actuators.option);
  sub->add_option("--method", f->solver.method, "newton (analytic derivative) or seed (the thesis' damped iteration)")
      ->check(CLI::IsMember({"newton", "seed"}))
      ->capture_default_str();
  add(sub, "--tolerance", f->solver.tolerance, "Stop when the residual norm is at most this (mm); default 1e-9");
  add(sub, "--max-iterations", f->solver.max_iterations, "Steps allowed at the most; default 100");
  add(sub, "--initial-pose", f->solver.initial_pose, "POSE where the iteration starts; default the reference pose");
  CLI::Option* compare = sub->add_flag(
      "--compare", f->compare,
      "Also run the other method and draw both error curves in fk_error.png (the report is --method's)");
  compare->excludes(file);
  return {sub, [f](Context& ctx) {
            if (!f->actuators_file.empty()) {
              FkBatchOptions o;
              o.actuators_file = f->actuators_file;
              o.solver = solver_options(f->solver);
              return run_fk_batch(o, ctx);
            }
            if (!f->actuators.given()) throw InputError("fk needs --actuators Z6 or --actuators-file FILE");
            FkCommandOptions o;
            o.actuators = parsed("--actuators", f->actuators, [](std::string_view t) { return parse_heights(t); });
            o.solver = solver_options(f->solver);
            o.compare = f->compare;
            return run_fk(o, ctx);
          }};
}

/// A subcommand whose only flag is `--pose` (jacobian, draw): `Options` has a member `pose`.
template <class Options>
Command setup_pose_command(CLI::App& app, CommonOptions& common, const std::string& name, const std::string& help,
                           ExitStatus (*run)(const Options&, Context&)) {
  auto pose = std::make_shared<TextFlag>();
  CLI::App* sub = subcommand(app, common, name, help);
  add(sub, "--pose", *pose, "POSE x,y,z,rx,ry,rz (mm, rad); default the reference pose 0,0,400,0,0,0");
  return {sub, [pose, run](Context& ctx) {
            Options o;
            o.pose = pose_flag("--pose", *pose, o.pose);
            return run(o, ctx);
          }};
}

Command setup_ik(CLI::App& app, CommonOptions& common) {
  auto trajectory = std::make_shared<std::string>();
  CLI::App* sub = subcommand(app, common, "ik", "Slider heights for a pose trajectory: writes ik_actuators.csv");
  sub->add_option("--trajectory", *trajectory, "CSV starting with t,x,y,z,rx,ry,rz (s, mm, rad)")->required();
  return {sub, [trajectory](Context& ctx) { return run_ik_batch(IkBatchOptions{*trajectory}, ctx); }};
}

Command setup_video(CLI::App& app, CommonOptions& common) {
  struct Flags {
    TextFlag to, frames, fps;
    std::string trajectory;
    bool mp4 = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = subcommand(app, common, "video",
                             "Option 3: frames video/frame_0001.png ... of the robot moving from the reference pose "
                             "to --to and back (or along --trajectory); the frames of an earlier video in the "
                             "output directory are removed first");
  add(sub, "--to", f->to, "POSE: the final pose; default the reference pose");
  add(sub, "--frames", f->frames, "Number of frames, 2 to " + std::to_string(kMaxFrames) + "; default 60");
  CLI::Option* trajectory = sub->add_option(
      "--trajectory", f->trajectory,
      "A pose trajectory CSV (t,x,y,z,rx,ry,rz first) to animate instead: one frame per row");
  trajectory->excludes(f->to.option)->excludes(f->frames.option);
  add(sub, "--fps", f->fps, "Frames per second of video.mp4; default 30");
  sub->add_flag("--mp4", f->mp4, "Also encode video.mp4 with ffmpeg from PATH (status 3 when it is missing)");
  return {sub, [f](Context& ctx) {
            VideoOptions o;
            o.to = pose_flag("--to", f->to, o.to);
            o.frames = count_flag("--frames", f->frames, o.frames, 2, kMaxFrames);
            o.fps = positive_flag("--fps", f->fps, o.fps, 1000.0);
            o.trajectory = f->trajectory;
            o.mp4 = f->mp4;
            return run_video(o, ctx);
          }};
}

Command setup_workspace(CLI::App& app, CommonOptions& common) {
  struct Flags {
    TextFlag orientation, step;
    bool points = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = subcommand(app, common, "workspace",
                             "Option 5: the workspace for a fixed orientation: points, volume, bounds and worst "
                             "conditioning; writes workspace.ply (its boundary) and workspace.png");
  add(sub, "--orientation", f->orientation, "R3: rx, ry, rz (rad); default 0,0,0");
  add(sub, "--step", f->step, "Grid step (mm), up to 1000; default 10");
  sub->add_flag("--points", f->points, "Also write workspace_points.csv (x,y,z,condition of every grid point inside)");
  return {sub, [f](Context& ctx) {
            WorkspaceOptions o;
            o.orientation = vector3_flag("--orientation", f->orientation, o.orientation);
            o.step = positive_flag("--step", f->step, o.step, 1000.0);
            o.points = f->points;
            return run_workspace(o, ctx);
          }};
}

Command setup_singularities(CLI::App& app, CommonOptions& common) {
  struct Flags {
    TextFlag max_angle, step;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = subcommand(
      app, common, "singularities",
      "The pose nearest to a direct singularity over the workspace and every orientation with a rotation up to "
      "--max-angle about any axis (sampled, then refined): checks the thesis' claim that none is met within pi/6");
  add(sub, "--max-angle", f->max_angle, "RAD: the largest rotation angle, in (0, pi]; default pi/6");
  add(sub, "--step", f->step, "Grid step of the positions (mm), up to 1000; default 20");
  return {sub, [f](Context& ctx) {
            SingularitiesOptions o;
            o.max_angle = positive_flag("--max-angle", f->max_angle, o.max_angle, std::numbers::pi);
            o.step = positive_flag("--step", f->step, o.step, 1000.0);
            return run_singularities(o, ctx);
          }};
}

/// The flags of `fd`, shared by `path`.
struct FdFlags {
  TextFlag forces, time, dt, initial_pose;
  std::string forces_file;
};

void add_fd_flags(CLI::App* sub, FdFlags& f) {
  add(sub, "--forces", f.forces, "F6: six force expressions in t (N)");
  sub->add_option("--forces-file", f.forces_file, "CSV t,f1,...,f6 (s, N), linearly interpolated")
      ->excludes(f.forces.option);
  add(sub, "--time", f.time, "Simulation time (s); default 1, or the whole --forces-file");
  add(sub, "--dt", f.dt, "Time step (s); default 0.001");
  add(sub, "--initial-pose", f.initial_pose, "POSE to start at rest at; default the reference pose");
}

FdOptions fd_options(const FdFlags& f) {
  FdOptions o;
  if (f.forces.given()) {
    // Checked here, so that a bad expression is reported naming the flag, before the run.
    parsed("--forces", f.forces, [](std::string_view t) { return ForceProfile::parse(t, 6); });
    o.forces = f.forces.text;
  } else if (f.forces_file.empty()) {
    throw InputError("--forces F6 or --forces-file FILE is required");
  }
  o.forces_file = f.forces_file;
  if (f.time.given()) o.time = positive_flag("--time", f.time, 1.0, 1e6);
  // Without --time a forces file's length is known only once it is read: run_fd checks dt then.
  o.dt = positive_flag("--dt", f.dt, o.dt, o.time.value_or(1e6));
  o.initial_pose = pose_flag("--initial-pose", f.initial_pose, o.initial_pose);
  return o;
}

Command setup_fd(CLI::App& app, CommonOptions& common) {
  struct Flags {
    FdFlags fd;
    TextFlag fps;
    bool mp4 = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = subcommand(app, common, "fd",
                             "Option 6: forward dynamics from actuator forces: writes fd_trajectory.csv and "
                             "fd_frames/frame_0001.png ... (--fps per second of simulated time)");
  add_fd_flags(sub, f->fd);
  add(sub, "--fps", f->fps, "Frames per second of simulated time (and of fd.mp4); default 30");
  sub->add_flag("--mp4", f->mp4, "Also encode fd.mp4 with ffmpeg from PATH (status 3 when it is missing)");
  return {sub, [f](Context& ctx) {
            FdOptions o = fd_options(f->fd);
            o.fps = positive_flag("--fps", f->fps, o.fps, 1000.0);
            o.mp4 = f->mp4;
            return run_fd(o, ctx);
          }};
}

Command setup_path(CLI::App& app, CommonOptions& common) {
  struct Flags {
    FdFlags fd;
    TextFlag point;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = subcommand(app, common, "path", "Option 7: the path of a platform point under forward dynamics: writes path.csv and path.png");
  add_fd_flags(sub, f->fd);
  add(sub, "--point", f->point, "P3: the point in platform coordinates (mm); default 0,0,0");
  return {sub, [f](Context& ctx) {
            PathOptions o;
            o.fd = fd_options(f->fd);
            o.point = vector3_flag("--point", f->point, o.point);
            return run_path(o, ctx);
          }};
}

Command setup_id(CLI::App& app, CommonOptions& common) {
  auto trajectory = std::make_shared<std::string>();
  CLI::App* sub = subcommand(app, common, "id", "Option 8: inverse dynamics: the actuator forces for a pose trajectory: writes id_forces.csv and id_forces.png");
  sub->add_option("--trajectory", *trajectory,
                  "Pose trajectory CSV (t,x,y,z,rx,ry,rz first); default the sample " + sample_trajectory());
  return {sub, [trajectory](Context& ctx) { return run_id(IdOptions{*trajectory}, ctx); }};
}

/// A value of `flag` in [min, max) (min_open: (min, max)), e.g. an angle in rad.
double ranged_flag(const std::string& name, const TextFlag& flag, double fallback, double min, double max,
                   bool min_open, const std::string& range_text) {
  if (!flag.given()) return fallback;
  return parsed(name, flag, [&](std::string_view t) {
    const double v = parse_scalar(t);
    if (!((min_open ? v > min : v >= min) && v < max)) throw ValueError("must be in " + range_text + ", got " + std::string(t));
    return v;
  });
}

Command setup_certify(CLI::App& app, CommonOptions& common) {
  struct Flags {
    TextFlag max_angle, tolerance, region, min_bar_angle, max_boxes, time_limit, threads;
    bool find_limit = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = subcommand(app, common, "certify",
                             "Proves that no direct singularity (det(Phi_q) = 0) exists in the workspace with the "
                             "rotation angle within --max-angle, or finds a pose of the other sign (interval "
                             "branch and bound); --find-limit bisects on the angle. Writes certify.png");
  add(sub, "--max-angle", f->max_angle, "RAD: the rotation-angle limit (about any axis), in (0, pi); default pi/6");
  CLI::Option* find = sub->add_flag("--find-limit", f->find_limit,
                                    "Bisect on the limit: the largest angle certified and the smallest witness angle");
  find->excludes(f->max_angle.option);
  add(sub, "--tolerance", f->tolerance, "RAD: with --find-limit, the width of the interval wanted; default 0.01");
  f->tolerance.option->needs(find);
  add(sub, "--region", f->region,
      "XMIN,XMAX,YMIN,YMAX: the positions of the platform centre examined (mm); default the base hexagon's box");
  add(sub, "--min-bar-angle", f->min_bar_angle,
      "RAD: only poses where every bar is at least this far from horizontal, in [0, pi/2); default 0");
  add(sub, "--max-boxes", f->max_boxes, "Budget: boxes examined at most (over all steps of --find-limit)");
  add(sub, "--time-limit", f->time_limit, "Budget: seconds at most (over all steps of --find-limit); default 600");
  add(sub, "--threads", f->threads, "Worker threads, 0 for one per core; default 0");
  return {sub, [f](Context& ctx) {
            CertifyCommandOptions o;
            constexpr double pi = std::numbers::pi;
            o.find_limit = f->find_limit;
            o.max_angle = ranged_flag("--max-angle", f->max_angle, o.max_angle, 0.0, pi, true, "(0, pi) rad");
            o.tolerance = ranged_flag("--tolerance", f->tolerance, o.tolerance, 0.0, pi, true, "(0, pi) rad");
            o.min_bar_angle =
                ranged_flag("--min-bar-angle", f->min_bar_angle, o.min_bar_angle, 0.0, pi / 2.0, false, "[0, pi/2) rad");
            if (f->region.given()) {
              const std::vector<double> v =
                  parsed("--region", f->region, [](std::string_view t) { return parse_vector(t, 4); });
              o.region = CertifyRegion{{v[0], v[1]}, {v[2], v[3]}};
              CertifyOptions check;
              check.region = o.region;
              if (std::optional<std::string> e = find_certify_option_error(check)) throw InputError("--region: " + *e);
            }
            o.max_boxes = count_flag("--max-boxes", f->max_boxes, static_cast<int>(std::min<std::int64_t>(
                                                                      o.max_boxes, std::numeric_limits<int>::max())),
                                     1, std::numeric_limits<int>::max());
            o.time_limit = positive_flag("--time-limit", f->time_limit, o.time_limit, 1e6);
            o.threads = count_flag("--threads", f->threads, o.threads, 0, 256);
            return run_certify(o, ctx);
          }};
}

Command setup_ball(CLI::App& app, CommonOptions& common) {
  struct Flags {
    TextFlag start, start_velocity, target, path_radius, path_period, kick, kick_time, time, fps, camera_fps, latency,
        noise, level_error, max_tilt, max_slider_speed, max_slider_acceleration;
    std::string path, controller = "lqi", trajectory;
    bool mp4 = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = subcommand(app, common, "ball",
                             "A ball on the platform balanced by the reference controller (LQI, through the camera and "
                             "the robot's kinematics at 1 kHz), or on a platform that follows a trajectory or stays "
                             "still: writes ball.csv, ball.png, ball_frames/ (and ball.mp4) and prints the figures");
  add(sub, "--start", f->start, "XY: the ball's contact point at t = 0 (mm, platform coordinates); default 0,0");
  add(sub, "--start-velocity", f->start_velocity, "VXY: its velocity over the plate at t = 0 (mm/s); default 0,0");
  add(sub, "--target", f->target, "XY: the point to hold the ball at (mm, platform coordinates); default 0,0");
  CLI::Option* path = sub->add_option(
      "--path", f->path, "circle, figure8 (about the face's centre) or FILE (CSV t,x,y: s, mm) for the ball to follow");
  path->excludes(f->target.option);
  add(sub, "--path-radius", f->path_radius, "Radius of the circle or half width of the figure eight (mm); default 100");
  add(sub, "--path-period", f->path_period, "Time of one round of the circle or figure eight (s); default 4");
  add(sub, "--kick", f->kick, "VXY: a kick that changes the ball's velocity by this (mm/s) at --kick-time");
  add(sub, "--kick-time", f->kick_time, "When the kick comes (s)");
  f->kick.option->needs(f->kick_time.option);
  f->kick_time.option->needs(f->kick.option);
  sub->add_option("--controller", f->controller, "lqi (the reference controller) or off (no control)")
      ->check(CLI::IsMember({"lqi", "off"}))
      ->capture_default_str();
  sub->add_option("--trajectory", f->trajectory,
                  "With --controller off: a pose trajectory CSV (t,x,y,z,rx,ry,rz first) the platform follows; "
                  "default: the platform stays at the reference pose");
  add(sub, "--time", f->time, "Simulated time (s), at most " + shortest(kMaxBallTime) + "; default 10");
  add(sub, "--fps", f->fps, "Frames per second of simulated time in ball_frames/ and ball.mp4; default 30");
  sub->add_flag("--mp4", f->mp4, "Also encode ball.mp4 with ffmpeg from PATH (status 3 when it is missing)");
  add(sub, "--camera-fps", f->camera_fps, "The camera's frame rate (frames/s); default 60");
  add(sub, "--latency", f->latency, "The camera's latency, in frames; default 2");
  add(sub, "--noise", f->noise, "The camera's noise, standard deviation per coordinate (mm); default 0.5");
  add(sub, "--max-tilt", f->max_tilt, "The controller's largest tilt of the plate (rad); default 0.15");
  add(sub, "--max-slider-speed", f->max_slider_speed, "The controller's largest slider speed (mm/s); default 400");
  add(sub, "--max-slider-acceleration", f->max_slider_acceleration,
      "The controller's largest slider acceleration (mm/s^2); default 5000");
  add(sub, "--level-error", f->level_error,
      "RX,RY: the platform's real orientation is off the commanded one by Rx(RX) Ry(RY) (rad), unknown to the "
      "controller; default 0,0");
  return {sub, [f](Context& ctx) {
            BallOptions o;
            o.start = vector2_flag("--start", f->start, o.start);
            o.start_velocity = vector2_flag("--start-velocity", f->start_velocity, o.start_velocity);
            if (f->target.given()) o.target = vector2_flag("--target", f->target, Vector2::Zero());
            if (f->path == "circle") {
              o.path = BallPathKind::circle;
            } else if (f->path == "figure8") {
              o.path = BallPathKind::figure_eight;
            } else if (!f->path.empty()) {
              o.path = BallPathKind::file;
              o.path_file = f->path;
            }
            o.path_radius = positive_flag("--path-radius", f->path_radius, o.path_radius, 1e4);
            o.path_period = positive_flag("--path-period", f->path_period, o.path_period, 1e6);
            if (f->kick.given()) o.kick = vector2_flag("--kick", f->kick, Vector2::Zero());
            o.kick_time = nonnegative_flag("--kick-time", f->kick_time, o.kick_time, kMaxBallTime);
            o.controlled = f->controller == "lqi";
            o.trajectory = f->trajectory;
            o.time = positive_flag("--time", f->time, o.time, kMaxBallTime);
            o.fps = positive_flag("--fps", f->fps, o.fps, 1000.0);
            o.mp4 = f->mp4;
            o.camera.frame_rate = positive_flag("--camera-fps", f->camera_fps, o.camera.frame_rate, 1000.0);
            o.camera.latency_frames = nonnegative_flag("--latency", f->latency, o.camera.latency_frames, 1000.0);
            if (o.camera.latency_frames / o.camera.frame_rate > 10.0)
              throw InputError("--latency: " + shortest(o.camera.latency_frames) + " frames at " +
                               shortest(o.camera.frame_rate) + " frames/s is more than 10 s");
            o.camera.noise = nonnegative_flag("--noise", f->noise, o.camera.noise, 100.0);
            o.level_error = vector2_flag("--level-error", f->level_error, o.level_error);
            o.max_tilt = positive_flag("--max-tilt", f->max_tilt, o.max_tilt, 1.0);
            o.max_slider_speed = positive_flag("--max-slider-speed", f->max_slider_speed, o.max_slider_speed, 1e5);
            o.max_slider_acceleration =
                positive_flag("--max-slider-acceleration", f->max_slider_acceleration, o.max_slider_acceleration, 1e7);
            if (o.level_error.cwiseAbs().maxCoeff() > 0.1)
              throw InputError("--level-error: each angle must be within 0.1 rad, got " +
                               shortest(o.level_error.cwiseAbs().maxCoeff()));
            return run_ball(o, ctx);
          }};
}

}  // namespace

int run_cli(int argc, const char* const* argv, std::istream& in, std::ostream& out, std::ostream& err,
            bool stdin_is_terminal, bool stderr_is_terminal, bool edit_lines) {
  CLI::App app{"hexaglide: kinematic and dynamic analysis of the Hexaglide parallel robot (the thesis' MainHexaglide).\n"
               "Without a subcommand: the interactive menu.",
               "hexaglide"};
  // The footer ends --help and makes the last sections of the manual page (man_page.hpp:
  // a paragraph "Heading: text" is a section).
  app.footer(
      "Exit status: 0 done; 1 no solution (an unreachable pose, forward kinematics that did not converge, an "
      "entry not built yet); 2 bad input (a flag, a value, a file, robot parameters); 3 an output could not be "
      "written (also: the pictures cannot be made). The piped menu exits with the highest status it met.\n\n"
      "Environment: HEXAGLIDE_OSMESA names the OSMesa library the pictures are drawn with (default " +
      std::string(HEXAGLIDE_OSMESA_SONAME) +
      ", Debian package libosmesa6; it is loaded by the first picture only). XDG_STATE_HOME (or HOME): the menu "
      "at a terminal keeps its answers in $XDG_STATE_HOME/hexaglide/, else ~/.local/state/hexaglide/, one "
      "history per kind of prompt, recalled with the up arrow. The line editor reads ~/.editrc.\n\n"
      "Files: the sample trajectories are in share/hexaglide/assets/trajectories/ of the installation (beside the "
      "program's bin/; /usr/share/hexaglide/assets/ for the Debian package).\n\n"
      "License: BSD-3-Clause.");
  CommonOptions common;
  add_common_options(&app, common);
  app.require_subcommand(0, 1);
  bool man = false;
  app.add_flag("--man", man, "Print the manual page (troff), made from this help")->group("");

  const Runner menu = [&in, stdin_is_terminal, edit_lines](Context& ctx) {
    if (ctx.common.json) throw InputError("--json is for the subcommands; the menu prints its report");
    // Piped input never sets libedit up (nor writes a history): transcripts stay byte for byte.
    std::unique_ptr<LineEditor> editor;
    if (stdin_is_terminal && edit_lines) editor = LineEditor::open(history_directory());
    Prompter prompter(in, ctx.out, ctx.err, stdin_is_terminal, editor.get());
    return run_menu(ctx, prompter);
  };
  std::vector<Command> commands;
  commands.push_back({subcommand(app, common, "menu", "The interactive menu (the default)"), menu});
  commands.push_back(
      setup_pose_command(app, common, "draw",
                         "Option 1: the slider heights at a pose, and draw_3d.png (perspective view) and "
                         "draw_top.png (plan view) of the robot there",
                         &run_draw));
  commands.push_back(setup_fk(app, common));
  commands.push_back(setup_video(app, common));
  commands.push_back(
      setup_pose_command(app, common, "jacobian", "Option 4: the Jacobian matrix Jac at a pose", &run_jacobian));
  commands.push_back(setup_workspace(app, common));
  commands.push_back(setup_singularities(app, common));
  commands.push_back(setup_fd(app, common));
  commands.push_back(setup_path(app, common));
  commands.push_back(setup_id(app, common));
  commands.push_back(setup_ik(app, common));
  commands.push_back(setup_certify(app, common));
  commands.push_back(setup_ball(app, common));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with code 0 in CLI11; every other one is a bad flag.
    const int code = app.exit(e, out, err);
    return code == 0 ? 0 : static_cast<int>(ExitStatus::bad_input);
  }
  if (man) {
    out << man_page(app, HEXAGLIDE_VERSION);
    return 0;
  }
  const Runner* run = &menu;
  for (const Command& c : commands)
    if (c.app->parsed()) run = &c.run;
  const ExitStatus status = run_guarded(err, [&] {
    Context ctx(load_robot(common.robot_file), common, out, err);
    ctx.err_is_terminal = stderr_is_terminal;
    return (*run)(ctx);
  });
  return static_cast<int>(with_report_written(status, out, err));
}

}  // namespace hexaglide::app
