#pragma once
/// The interactive menu of the thesis' MainHexaglide (docs/interface.md "The menu").
#include <string_view>

#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/kinematics/pose.hpp"
#include "input/prompt.hpp"

namespace hexaglide::app {

/// The menu's text, exactly as docs/interface.md pins it, ending with the line before the prompt.
extern const std::string_view kMenuText;
/// The prompt after the menu.
inline constexpr std::string_view kMenuPrompt = "Choose an option: ";

/// Asks the pose prompts (docs/interface.md: displacement, then the x, y, z rotations), each
/// with the value of `defaults` as its default.
Pose ask_pose(Prompter& prompter, const Pose& defaults);

/// Shows the menu, runs the chosen options (each through the same run_x as its subcommand),
/// and shows the menu again, until `0`, `q`, `exit` or the end of input. Returns 0 at a
/// terminal; piped, the highest status met (a status-1 result goes on; bad input or an
/// unwritable output stops the run with its status; an unknown choice throws InputError).
/// At a terminal an answer an option refuses once it computes is asked again, the others
/// kept. End of input inside an option stops with status 2 (Ctrl-D in the line editor goes
/// back to the menu, as Ctrl-C does).
ExitStatus run_menu(Context& ctx, Prompter& prompter);

}  // namespace hexaglide::app
