#include "menu.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <initializer_list>
#include <ostream>
#include <span>
#include <string>

#include "commands/dynamics/fd.hpp"
#include "commands/dynamics/id.hpp"
#include "commands/dynamics/path.hpp"
#include "commands/kinematics/draw.hpp"
#include "commands/kinematics/fk.hpp"
#include "commands/kinematics/jacobian.hpp"
#include "commands/kinematics/video.hpp"
#include "commands/workspace/workspace.hpp"
#include "input/value_checks.hpp"
#include "input/values.hpp"
#include "io/report_format.hpp"
#include "io/text.hpp"
#include "output/output_files.hpp"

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

/// A prompt's parser: the answer parsed by `parse`, put into a copy of `options` at `member`,
/// and checked by the options' own `find_error` (their find_..._error, as for the command
/// line): a value it refuses is a ValueError quoting the answer, and the prompt asks again.
template <class Options, class Member, class Parse, class FindError>
auto checked(const Options& options, Member Options::*member, Parse parse, FindError find_error) {
  return [copy = options, member, parse, find_error](std::string_view text) mutable {
    copy.*member = parse(text);
    if (const std::optional<OptionError> e = find_error(copy)) throw ValueError(describe_value(*e, trim_blanks(text)));
    return copy.*member;
  };
}

/// The three rotation prompts of a pose (and of option 5's orientation), with `defaults`.
Vector3 ask_rotation(Prompter& prompter, const Vector3& defaults) {
  Vector3 r;
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    r[i] = prompter.ask("Enter the platform " + std::string(axes[i]) + " rotation in radians", shortest(defaults[i]),
                        [](std::string_view text) { return parse_scalar(text); });
  return r;
}

}  // namespace

Pose ask_pose(Prompter& prompter, const Pose& defaults) {
  // Every default stands in brackets at the end of its prompt; a vector default is written as
  // it would be typed, so the displacement prompt ends "[[0, 0, 400]]: ".
  const Vector3 displacement =
      prompter.ask("Enter the platform displacement in mm as follows [dispx, dispy, dispz]",
                   typed(std::span(defaults.data(), 3)), [](std::string_view text) { return parse_vector3(text); });
  return Pose(displacement, ask_rotation(prompter, defaults.tail<3>()));
}

namespace {

/// One question of an option: the option it answers, as OptionError names it ("step"), and
/// how to ask it (the answer goes into the option's options).
struct Question {
  std::string_view option;
  std::function<void()> ask;
};

/// Asks `questions` in order, then returns `run()`. At a terminal, when the run refuses an
/// answer as bad input (an OptionInputError naming one of the questions: a grid step too fine,
/// a file that is no trajectory, a force not finite), it is said as a bad value is, that
/// question is asked again, the other answers kept, and the option runs again
/// (docs/interface.md "The menu"). Piped, the refusal propagates (status 2, as before).
ExitStatus ask_then_run(Prompter& prompter, std::initializer_list<Question> questions,
                        const std::function<ExitStatus()>& run) {
  for (const Question& q : questions) q.ask();
  for (;;) {
    try {
      return run();
    } catch (const OptionInputError& e) {
      const auto refused = std::find_if(questions.begin(), questions.end(),
                                        [&](const Question& q) { return q.option == e.error.option; });
      if (!prompter.interactive() || refused == questions.end()) throw;
      prompter.bad_value(describe_value(e.error));
      refused->ask();
    }
  }
}

/// Options 6 and 7's questions (docs/interface.md), answered into `o`: forces, simulation
/// time, time step. The default forces hold the platform still at the reference pose:
/// tau_i = -m g / 6 (docs/model.md "Rigid-body dynamics of the platform").
std::array<Question, 3> fd_questions(const Context& ctx, Prompter& prompter, FdOptions& o) {
  const RobotParameters& p = ctx.robot.parameters();
  std::array<double, kLegs> hold;
  hold.fill(-p.platform.mass * p.gravity / 6.0);
  // Kept as typed: find_fd_option_error parses them, run_fd compiles them.
  const auto as_typed = [](std::string_view text) { return std::string(text); };
  // Each checked against the answers given so far (a time step at most the time).
  return {
      Question{"forces",
               [&prompter, &o, hold, as_typed] {
                 o.forces = prompter.ask(
                     "Enter the actuator forces in N as functions of time t in s as follows [f1, f2, f3, f4, f5, f6]",
                     typed(hold), checked(o, &FdOptions::forces, as_typed, find_fd_option_error));
               }},
      Question{"time",
               [&prompter, &o] {
                 o.time = prompter.ask("Enter the simulation time in s", shortest(kDefaultSimulationTime),
                                       checked(o, &FdOptions::time, parse_scalar, find_fd_option_error));
               }},
      Question{"dt", [&prompter, &o] {
                 o.dt = prompter.ask("Enter the time step in s", shortest(FdOptions().dt),
                                     checked(o, &FdOptions::dt, parse_scalar, find_fd_option_error));
               }}};
}

/// Runs menu entry `choice` (1..8) and returns its status; exceptions propagate to the guard.
ExitStatus run_entry(int choice, Context& ctx, Prompter& prompter) {
  switch (choice) {
    case 1: {
      DrawOptions options;
      options.pose = ask_pose(prompter, options.pose);
      return run_draw(options, ctx);
    }
    case 2: {
      FkCommandOptions options;
      options.actuators = prompter.ask("Enter the actuator positions in mm as follows [zb1, zb2, zb3, zb4, zb5, zb6]",
                                       typed(std::span(options.actuators.data(), kLegs)),
                                       [](std::string_view text) { return parse_heights(text); });
      options.compare = true;  // the thesis' method beside Newton in fk_error.png
      return run_fk(options, ctx);
    }
    case 3: {
      VideoOptions options;
      options.to = ask_pose(prompter, options.to);
      options.frames = prompter.ask("Enter the number of frames", std::to_string(options.frames),
                                    checked(options, &VideoOptions::frames, parse_int, find_video_option_error));
      return run_video(options, ctx);
    }
    case 4: {
      JacobianOptions options;
      options.pose = ask_pose(prompter, options.pose);
      return run_jacobian(options, ctx);
    }
    case 5: {
      WorkspaceOptions options;
      options.orientation = ask_rotation(prompter, options.orientation);
      const std::string default_step = shortest(options.step);
      const Question step{"step", [&] {
                            options.step = prompter.ask(
                                "Enter the grid step in mm", default_step,
                                checked(options, &WorkspaceOptions::step, parse_scalar, find_workspace_option_error));
                          }};
      return ask_then_run(prompter, {step}, [&] { return run_workspace(options, ctx); });
    }
    case 6: {
      FdOptions options;
      options.frames = true;  // the option's animation, as the thesis' option 6 shows it
      const std::array<Question, 3> fd = fd_questions(ctx, prompter, options);
      return ask_then_run(prompter, {fd[0], fd[1], fd[2]}, [&] { return run_fd(options, ctx); });
    }
    case 7: {
      PathOptions options;
      const std::array<Question, 3> fd = fd_questions(ctx, prompter, options.fd);
      const std::string origin = typed(std::span(options.point.data(), 3));
      const Question point{
          "point", [&] {
            options.point =
                prompter.ask("Enter the point of the platform in mm, in platform coordinates, as follows [px, py, pz]",
                             origin, [](std::string_view text) { return parse_vector3(text); });
          }};
      return ask_then_run(prompter, {fd[0], fd[1], fd[2], point}, [&] { return run_path(options, ctx); });
    }
    case 8: {
      IdOptions options;
      const Question trajectory{"trajectory", [&] {
                                  options.trajectory =
                                      prompter.ask("Enter the trajectory file", sample_trajectory(),
                                                   [](std::string_view text) { return std::string(text); });
                                }};
      return ask_then_run(prompter, {trajectory}, [&] { return run_id(options, ctx); });
    }
  }
  return ExitStatus::internal;
}

}  // namespace

ExitStatus run_menu(Context& ctx, Prompter& prompter) {
  ExitStatus met = ExitStatus::ok;
  // docs/interface.md: leaving is status 0; piped, the highest status met.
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
        return announcing_written(ctx.output, [&] { return run_entry(choice, ctx, prompter); });
      } catch (const EndOfInput&) {
        end_of_input = true;
        throw;
      } catch (const PromptInterrupted&) {
        interrupted = true;  // Ctrl-C or Ctrl-D at one of the option's prompts: back to the menu
        return ExitStatus::ok;
      } catch (const OptionInputError& e) {
        // The menu user typed answers, not flags: the message names none (docs/interface.md
        // "The menu").
        throw InputError(describe_value(e.error));
      }
    });
    met = worst(met, status);
    if (end_of_input) return status;
    if (interrupted) continue;
    // At a terminal the user sees the message and chooses again; piped, only a result without
    // a solution lets the transcript go on (docs/interface.md "Exit status").
    if (!prompter.interactive() && static_cast<int>(status) > static_cast<int>(ExitStatus::no_solution)) return status;
    ctx.out << '\n';
  }
}

}  // namespace hexaglide::app
