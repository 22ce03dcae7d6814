#include "menu.hpp"

#include <array>
#include <ostream>
#include <span>
#include <string>

#include "commands/kinematics/draw.hpp"
#include "commands/dynamics/fd.hpp"
#include "commands/kinematics/fk.hpp"
#include "commands/dynamics/id.hpp"
#include "commands/kinematics/jacobian.hpp"
#include "commands/dynamics/path.hpp"
#include "commands/kinematics/video.hpp"
#include "commands/workspace/workspace.hpp"
#include "input/text.hpp"
#include "output/report_format.hpp"
#include "input/value_checks.hpp"
#include "input/values.hpp"

namespace hexaglide::app {

const std::string_view kMenuText =
    "INDEX\n"
    "1.Draw Hexaglide using inverse kinematics\n"
    "2.Forward Kinematics: calculate the platform position knowing the position of the actuators\n"
    "3.Video Hexaglide\n"
    "4.Jacobian Kinematic Matrix\n"
    "5.Workspace for a fixed orientation\n"
    "6.Forward Dynamics: calculate the movement of the platform knowing the forces of the actuators\n"
    "7.Forward Dynamics: path of a point of the platform\n"
    "8.Inverse Dynamics: calculate forces of the actuators knowing the movement of the platform\n"
    "0.Exit\n";

namespace {

/// The three rotation prompts of a pose (and of option 5's orientation).
Vector3 ask_rotation(Prompter& prompter) {
  Vector3 r;
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    r[i] = prompter.ask("Enter the platform " + std::string(axes[i]) + " rotation in radians", "0",
                        [](std::string_view text) { return parse_scalar(text); });
  return r;
}

}  // namespace

Pose ask_pose(Prompter& prompter) {
  // Every default stands in brackets at the end of its prompt; a vector default is written as
  // it would be typed, so the displacement prompt ends "[[0, 0, 400]]: ".
  const Vector3 displacement =
      prompter.ask("Enter the platform displacement in mm as follows [dispx, dispy, dispz]", "[0, 0, 400]",
                   [](std::string_view text) { return parse_vector3(text); });
  return Pose(displacement, ask_rotation(prompter));
}

namespace {

/// Options 6 and 7's prompts (interface.md): forces, simulation time, time step. The default
/// forces hold the platform still at the reference pose: tau_i = -m g / 6 (geometry.md).
FdOptions ask_fd(const Context& ctx, Prompter& prompter) {
  const RobotParameters& p = ctx.robot.parameters();
  std::array<double, kLegs> hold;
  hold.fill(-p.platform.mass * p.gravity / 6.0);
  const std::string default_forces = typed(hold);
  FdOptions o;
  o.forces = prompter.ask("Enter the actuator forces in N as functions of time t in s as follows [f1, f2, f3, f4, f5, f6]",
                          default_forces, [](std::string_view text) {
                            ForceProfile::parse(text, 6);  // checked now, kept as typed
                            return std::string(text);
                          });
  o.time = prompter.ask("Enter the simulation time in s", "1",
                        [](std::string_view text) { return parse_positive(text, 1e6); });
  const double max_dt = *o.time;
  o.dt = prompter.ask("Enter the time step in s", "0.001",
                      [max_dt](std::string_view text) { return parse_positive(text, max_dt); });
  return o;
}

/// Runs menu entry `choice` (1..8) and returns its status; exceptions propagate to the guard.
ExitStatus run_entry(int choice, Context& ctx, Prompter& prompter) {
  switch (choice) {
    case 1: {
      DrawOptions options;
      options.pose = ask_pose(prompter);
      return run_draw(options, ctx);
    }
    case 2: {
      FkCommandOptions options;
      options.actuators = prompter.ask(
          "Enter the actuator positions in mm as follows [zb1, zb2, zb3, zb4, zb5, zb6]",
          typed(std::span(thesis_example_heights().data(), kLegs)), [](std::string_view text) { return parse_heights(text); });
      options.compare = true;  // the thesis' method beside Newton in fk_error.png
      return run_fk(options, ctx);
    }
    case 3: {
      VideoOptions options;
      options.to = ask_pose(prompter);
      options.frames = prompter.ask("Enter the number of frames", "60",
                                    [](std::string_view text) { return parse_count(text, 2, kMaxFrames); });
      return run_video(options, ctx);
    }
    case 4: {
      JacobianOptions options;
      options.pose = ask_pose(prompter);
      return run_jacobian(options, ctx);
    }
    case 5: {
      WorkspaceOptions options;
      options.orientation = ask_rotation(prompter);
      options.step = prompter.ask("Enter the grid step in mm", "10",
                                  [](std::string_view text) { return parse_positive(text, 1000.0); });
      return run_workspace(options, ctx);
    }
    // Options 6 to 8 ask their pinned prompts before they say they are not built yet, so that
    // a transcript written for them stays in step with the menu.
    case 6: return run_fd(ask_fd(ctx, prompter), ctx);
    case 7: {
      PathOptions options;
      options.fd = ask_fd(ctx, prompter);
      options.point = prompter.ask("Enter the point of the platform in mm, in platform coordinates, as follows [px, py, pz]",
                                   "[0, 0, 0]", [](std::string_view text) { return parse_vector3(text); });
      return run_path(options, ctx);
    }
    case 8: {
      IdOptions options;
      options.trajectory = prompter.ask("Enter the trajectory file", sample_trajectory(),
                                        [](std::string_view text) { return std::string(text); });
      return run_id(options, ctx);
    }
  }
  return ExitStatus::internal;
}

}  // namespace

ExitStatus run_menu(Context& ctx, Prompter& prompter) {
  ExitStatus met = ExitStatus::ok;
  // interface.md: leaving is status 0; piped, the highest status met.
  auto leave = [&] { return prompter.interactive() ? ExitStatus::ok : met; };
  for (;;) {
    ctx.out << kMenuText;
    int choice = -1;
    while (choice < 0) {
      bool too_long = false;
      std::optional<std::string> line;
      try {
        line = prompter.read_line(kMenuPrompt, &too_long, "menu");
      } catch (const PromptInterrupted&) {
        return leave();  // Ctrl-C at the menu itself leaves, as Ctrl-D does
      }
      if (!line) return leave();
      const std::string_view answer = trim_blanks(*line);
      if (answer.empty()) continue;  // an empty line at the menu asks again
      if (answer == "0" || answer == "q" || answer == "exit") return leave();
      if (!too_long && answer.size() == 1 && answer[0] >= '1' && answer[0] <= '8') {
        choice = answer[0] - '0';
        break;
      }
      const std::string message = "unknown option '" + std::string(answer.substr(0, 40)) +
                                  (answer.size() > 40 ? "...'" : "'") + ": choose 1 to 8, or 0, q or exit to leave";
      if (!prompter.interactive()) throw InputError(message);  // the CLI's guard makes it status 2
      ctx.err << message << '\n';
    }
    bool end_of_input = false, interrupted = false;
    const ExitStatus status = run_guarded(ctx.err, [&] {
      try {
        return run_entry(choice, ctx, prompter);
      } catch (const EndOfInput&) {
        end_of_input = true;
        throw;
      } catch (const PromptInterrupted&) {
        interrupted = true;  // Ctrl-C at one of the option's prompts: back to the menu
        return ExitStatus::ok;
      }
    });
    met = worst(met, status);
    if (end_of_input) return status;
    if (interrupted) continue;
    // At a terminal the user sees the message and chooses again; piped, only a result without
    // a solution lets the transcript go on (interface.md "Exit status").
    if (!prompter.interactive() && static_cast<int>(status) > static_cast<int>(ExitStatus::no_solution)) return status;
    ctx.out << '\n';
  }
}

}  // namespace hexaglide::app
