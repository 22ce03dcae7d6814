#include "cli.hpp"

#include <CLI/CLI.hpp>
#include <functional>
#include <istream>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "commands/batch_fk.hpp"
#include "commands/batch_ik.hpp"
#include "commands/draw.hpp"
#include "commands/fk.hpp"
#include "commands/jacobian.hpp"
#include "commands/video.hpp"
#include "commands/not_built.hpp"
#include "man_page.hpp"
#include "menu.hpp"
#include "output/pictures.hpp"
#include "input/line_editor.hpp"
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
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = subcommand(app, common, "workspace", "Option 5: the workspace for a fixed orientation (not built yet)");
  add(sub, "--orientation", f->orientation, "R3: rx, ry, rz (rad); default 0,0,0");
  add(sub, "--step", f->step, "Grid step (mm); default 10");
  return {sub, [f](Context& ctx) {
            WorkspaceOptions o;
            o.orientation = vector3_flag("--orientation", f->orientation, o.orientation);
            o.step = positive_flag("--step", f->step, o.step, 1000.0);
            return run_workspace(o, ctx);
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
  add(sub, "--time", f.time, "Simulation time (s); default 1");
  add(sub, "--dt", f.dt, "Time step (s); default 0.001");
  add(sub, "--initial-pose", f.initial_pose, "POSE to start at rest at; default the reference pose");
}

FdOptions fd_options(const FdFlags& f) {
  FdOptions o;
  if (f.forces.given()) {
    // Checked now so a typo is reported even while the simulation is not built.
    parsed("--forces", f.forces, [](std::string_view t) { return ForceProfile::parse(t, 6); });
    o.forces = f.forces.text;
  } else if (f.forces_file.empty()) {
    throw InputError("--forces F6 or --forces-file FILE is required");
  }
  o.forces_file = f.forces_file;
  o.time = positive_flag("--time", f.time, o.time, 1e6);
  o.dt = positive_flag("--dt", f.dt, o.dt, o.time);
  o.initial_pose = pose_flag("--initial-pose", f.initial_pose, o.initial_pose);
  return o;
}

Command setup_fd(CLI::App& app, CommonOptions& common) {
  auto f = std::make_shared<FdFlags>();
  CLI::App* sub = subcommand(app, common, "fd", "Option 6: forward dynamics from actuator forces (not built yet)");
  add_fd_flags(sub, *f);
  return {sub, [f](Context& ctx) { return run_fd(fd_options(*f), ctx); }};
}

Command setup_path(CLI::App& app, CommonOptions& common) {
  struct Flags {
    FdFlags fd;
    TextFlag point;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = subcommand(app, common, "path", "Option 7: the path of a platform point (not built yet)");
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
  CLI::App* sub = subcommand(app, common, "id", "Option 8: actuator forces for a pose trajectory (not built yet)");
  sub->add_option("--trajectory", *trajectory, "Pose trajectory CSV; default the sample in assets/");
  return {sub, [trajectory](Context& ctx) { return run_id(IdOptions{*trajectory}, ctx); }};
}

}  // namespace

int run_cli(int argc, const char* const* argv, std::istream& in, std::ostream& out, std::ostream& err,
            bool stdin_is_terminal, bool stderr_is_terminal, bool edit_lines) {
  CLI::App app{"hexaglide: kinematic analysis of the Hexaglide parallel robot (the thesis' MainHexaglide).\n"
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
  commands.push_back(setup_fd(app, common));
  commands.push_back(setup_path(app, common));
  commands.push_back(setup_id(app, common));
  commands.push_back(setup_ik(app, common));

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
  return static_cast<int>(run_guarded(err, [&] {
    Context ctx(load_robot(common.robot_file), common, out, err);
    ctx.err_is_terminal = stderr_is_terminal;
    return (*run)(ctx);
  }));
}

}  // namespace hexaglide::app
