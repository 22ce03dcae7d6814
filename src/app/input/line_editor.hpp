#pragma once
/// Line editing for the menu's prompts at a terminal, with libedit (BSD licence; GNU
/// readline would make the program GPL): arrow keys and the usual emacs keys on the line, the
/// up arrow recalls earlier answers to the same kind of prompt, kept across runs in
/// `history_directory()`. Only made when standard input and output are terminals: piped input
/// never initialises libedit and writes no history.
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace hexaglide::app {

class LineEditor {
 public:
  enum class Outcome {
    line,          ///< a line was read (without its end of line)
    end_of_input,  ///< Ctrl-D on an empty line, or the terminal went away
    interrupted,   ///< Ctrl-C while editing
  };

  /// Sets libedit up on the process' standard input and output (emacs keys, ~/.editrc read),
  /// or nothing when it cannot be (the caller reads plain lines then). The terminal stays
  /// non-canonical and silent until the editor is destroyed, which puts its settings back (so
  /// does SIGINT, SIGTERM or SIGHUP ending the run): keys typed between prompts wait, as bytes,
  /// for the next one (docs/interface.md, "The menu").
  /// `history_dir`: where the histories are kept, one file per kind (created on the first
  /// answer, mode 0700); empty: histories live only as long as the editor.
  static std::unique_ptr<LineEditor> open(std::filesystem::path history_dir);
  ~LineEditor();
  LineEditor(const LineEditor&) = delete;
  LineEditor& operator=(const LineEditor&) = delete;

  /// Shows `prompt` and lets the user edit one line, the up arrow going through the earlier
  /// answers of `kind` (a file name: letters, digits, '_'). A line that is not blank is added
  /// to that history and saved at once. While it waits, SIGINT (Ctrl-C) ends the edit as
  /// `interrupted`; SIGTERM and SIGHUP restore the terminal, then go to the handlers that were
  /// there before (which remove temporary files and end the run). Every signal disposition and
  /// the signal mask are as before when it returns.
  Outcome read(std::string_view prompt, std::string_view kind, std::string& line);

 private:
  struct Impl;
  explicit LineEditor(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Where the histories go: `$XDG_STATE_HOME/hexaglide` when that variable is an absolute path,
/// else `$HOME/.local/state/hexaglide` (the XDG base directory rules); empty when neither is set.
std::filesystem::path history_directory();

/// The history kind of a prompt: its question shortened to a file name, so that every prompt
/// of the same kind shares one history ("Enter the platform displacement in mm as follows
/// [dispx, dispy, dispz]" -> "platform_displacement", "Enter the number of frames" ->
/// "number_of_frames"): "Enter the " dropped, cut before " in ", " as ", ',', ':' or '[',
/// lower case, every other character '_'. Never empty.
std::string history_kind(std::string_view question);

}  // namespace hexaglide::app
