#pragma once
/// The command line (docs/interface.md "Subcommands"): CLI11 set-up of every subcommand, each an
/// options struct filled from its flags and handed to its run_x(); the menu by default.
#include <iosfwd>

namespace hexaglide::app {

/// Runs hexaglide with `argv` and returns the process exit status (docs/interface.md "Exit
/// status"). `stdin_is_terminal` decides how the menu reads (re-ask or stop, echo or not);
/// `stderr_is_terminal` whether long runs show a progress line on `err`; `edit_lines` (both
/// standard input and output are terminals, and `in` and `out` are they): the menu reads its
/// answers with line editing and history (input/line_editor.hpp).
int run_cli(int argc, const char* const* argv, std::istream& in, std::ostream& out, std::ostream& err,
            bool stdin_is_terminal, bool stderr_is_terminal = false, bool edit_lines = false);

}  // namespace hexaglide::app
