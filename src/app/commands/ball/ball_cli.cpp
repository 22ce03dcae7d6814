// `hexaglide ball`: its flags.
#include <string>

#include "commands/ball/ball.hpp"
#include "commands/flags.hpp"
#include "io/report_format.hpp"

namespace hexaglide::app {

Command setup_ball(const AddSubcommand& add_subcommand) {
  struct Flags {
    TextFlag start, start_velocity, target, path_radius, path_period, kick, kick_time, time, fps, camera_fps, latency,
        noise, level_error, max_tilt, max_slider_speed, max_slider_acceleration;
    std::string path, controller = "lqi", trajectory;
    bool mp4 = false, no_png = false;
  };
  auto f = std::make_shared<Flags>();
  const BallOptions defaults;
  CLI::App* sub =
      add_subcommand("ball",
                     "A ball on the platform balanced by the reference controller (LQI, through the camera "
                     "and the robot's kinematics at 1 kHz), or on a platform that follows a trajectory or "
                     "stays still: writes ball.csv and ball.png, with --fps or --mp4 the frames ball_frames/ (and "
                     "ball.mp4), and prints the figures");
  add_text_flag(sub, "--start", f->start,
                "The ball's contact point at t = 0 (mm, platform coordinates); default " + flag_value(defaults.start),
                "XY");
  add_text_flag(sub, "--start-velocity", f->start_velocity,
                "Its velocity over the plate at t = 0 (mm/s); default " + flag_value(defaults.start_velocity), "VXY");
  add_text_flag(sub, "--target", f->target,
                "The point to hold the ball at (mm, platform coordinates); default " + flag_value(kDefaultBallTarget),
                "XY");
  CLI::Option* path =
      add_text_option(sub, "--path", f->path,
                      "circle, figure8 (about the face's centre) or FILE (CSV t,x,y: s, mm) for the ball to follow",
                      "circle|figure8|FILE");
  excludes(path, f->target.option);
  add_text_flag(
      sub, "--path-radius", f->path_radius,
      "Radius of the circle or half width of the figure eight (mm); default " + typed_number(defaults.path_radius),
      "MM");
  add_text_flag(sub, "--path-period", f->path_period,
                "Time of one round of the circle or figure eight (s); default " + typed_number(defaults.path_period),
                "S");
  add_text_flag(sub, "--kick", f->kick, "A kick that changes the ball's velocity by this (mm/s) at --kick-time", "VXY");
  add_text_flag(sub, "--kick-time", f->kick_time, "When the kick comes (s)", "S");
  needs(f->kick.option, f->kick_time.option);
  needs(f->kick_time.option, f->kick.option);
  add_choice(sub, "--controller", f->controller, "lqi (the reference controller) or off (no control)", {"lqi", "off"});
  add_text_option(sub, "--trajectory", f->trajectory,
                  "With --controller off: a pose trajectory CSV (t,x,y,z,rx,ry,rz first) the platform follows; "
                  "default: the platform stays at the reference pose",
                  "FILE");
  add_text_flag(
      sub, "--time", f->time,
      "Simulated time (s), at most " + typed_number(kMaxBallTime) + "; default " + typed_number(defaults.time), "T");
  add_text_flag(sub, "--fps", f->fps,
                "Writes the frames ball_frames/, this many per second of simulated time (and of ball.mp4); "
                "with --mp4 alone " +
                    typed_number(defaults.fps),
                "F");
  add_mp4_switches(sub, f->mp4, f->no_png, "ball.mp4");
  add_text_flag(sub, "--camera-fps", f->camera_fps,
                "The camera's frame rate (frames/s); default " + typed_number(defaults.camera.frame_rate), "F");
  add_text_flag(sub, "--latency", f->latency,
                "The camera's latency, in frames; default " + typed_number(defaults.camera.latency_frames), "FRAMES");
  add_text_flag(
      sub, "--noise", f->noise,
      "The camera's noise, standard deviation per coordinate (mm); default " + typed_number(defaults.camera.noise),
      "MM");
  add_text_flag(
      sub, "--max-tilt", f->max_tilt,
      "The controller's largest tilt of the plate (rad); default " + typed_number(defaults.controller.max_tilt), "RAD");
  add_text_flag(
      sub, "--max-slider-speed", f->max_slider_speed,
      "The controller's largest slider speed (mm/s); default " + typed_number(defaults.controller.max_slider_speed),
      "MM/S");
  add_text_flag(sub, "--max-slider-acceleration", f->max_slider_acceleration,
                "The controller's largest slider acceleration (mm/s^2); default " +
                    typed_number(defaults.controller.max_slider_acceleration),
                "MM/S2");
  add_text_flag(sub, "--level-error", f->level_error,
                "The platform's real orientation is off the commanded one by Rx(RX) Ry(RY) (rad), unknown to "
                "the controller; default " +
                    flag_value(defaults.level_error),
                "RX,RY");
  return {sub, [f](Context& ctx) {
            BallOptions o;
            o.start = vector2_flag(f->start, o.start);
            o.start_velocity = vector2_flag(f->start_velocity, o.start_velocity);
            if (f->target.given()) o.target = vector2_flag(f->target, kDefaultBallTarget);
            if (f->path == "circle") {
              o.path = BallPathKind::circle;
            } else if (f->path == "figure8") {
              o.path = BallPathKind::figure_eight;
            } else if (!f->path.empty()) {
              o.path = BallPathKind::file;
              o.path_file = f->path;
            }
            o.path_radius = number_flag(f->path_radius, o.path_radius);
            o.path_period = number_flag(f->path_period, o.path_period);
            if (f->kick.given()) o.kick = vector2_flag(f->kick, Vector2::Zero());
            o.kick_time = number_flag(f->kick_time, o.kick_time);
            o.controlled = f->controller == "lqi";
            o.trajectory = f->trajectory;
            o.time = number_flag(f->time, o.time);
            o.fps = number_flag(f->fps, o.fps);
            o.frames = f->fps.given();
            o.mp4 = f->mp4;
            o.no_png = f->no_png;
            o.camera.frame_rate = number_flag(f->camera_fps, o.camera.frame_rate);
            o.camera.latency_frames = number_flag(f->latency, o.camera.latency_frames);
            o.camera.noise = number_flag(f->noise, o.camera.noise);
            o.level_error = vector2_flag(f->level_error, o.level_error);
            o.controller.max_tilt = number_flag(f->max_tilt, o.controller.max_tilt);
            o.controller.max_slider_speed = number_flag(f->max_slider_speed, o.controller.max_slider_speed);
            o.controller.max_slider_acceleration =
                number_flag(f->max_slider_acceleration, o.controller.max_slider_acceleration);
            return run_ball(o, ctx);
          }};
}

}  // namespace hexaglide::app
