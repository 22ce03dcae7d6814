#pragma once
/// Reading the menu's answers (docs/interface.md "The menu"): one line per prompt, the default
/// shown at the end in brackets and taken for an empty line, each line echoed when piped.
#include <cstddef>
#include <exception>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

#include "exit_status.hpp"
#include "input/values.hpp"
#include "io/text.hpp"

namespace hexaglide::app {

class LineEditor;

/// Ctrl-C at a prompt, or Ctrl-D at an option's prompt (at a terminal, with line editing):
/// the menu abandons the option and shows itself again; Ctrl-C at the menu's own prompt
/// leaves. Not an error: no status of its own.
class PromptInterrupted : public std::exception {
 public:
  const char* what() const noexcept override { return "interrupted at a prompt"; }
};

class Prompter {
 public:
  /// Longest answer read (characters); a longer line is a bad value, and its rest is skipped.
  static constexpr std::size_t kMaxLine = 64 * 1024;

  /// `interactive`: standard input is a terminal. When it is not, every line read is echoed
  /// after its prompt so that a transcript reads like a session. `editor` (interactive only;
  /// may be null): lines are read through it, with editing and history, instead of from `in`.
  Prompter(std::istream& in, std::ostream& out, std::ostream& err, bool interactive, LineEditor* editor = nullptr);

  bool interactive() const { return interactive_; }

  /// Prints `prompt` and reads one line (without its end of line), or nothing at end of input.
  /// A line longer than kMaxLine is returned cut there, with `too_long` set. `history`: the
  /// editor's history kind (empty: history_kind(prompt)). Throws PromptInterrupted on Ctrl-C
  /// in the editor.
  std::optional<std::string> read_line(std::string_view prompt, bool* too_long = nullptr,
                                       std::string_view history = {});

  /// Asks "`question` [`default_text`]: " until `parse` (text -> T, throwing ValueError)
  /// accepts the answer; an empty answer is `default_text`. At a terminal a bad value is
  /// reported and the question asked again; when piped it throws InputError (status 2). End
  /// of input throws EndOfInput; Ctrl-C or Ctrl-D in the editor PromptInterrupted. Each
  /// question has the history of its kind (history_kind(question)).
  template <class Parse>
  auto ask(std::string_view question, std::string_view default_text, Parse&& parse)
      -> decltype(parse(std::string_view{})) {
    const std::string prompt = std::string(question) + " [" + std::string(default_text) + "]: ";
    for (;;) {
      const std::string line = read_answer(prompt, question);
      try {
        return parse(trim_blanks(line).empty() ? default_text : std::string_view(line));
      } catch (const ValueError& e) {
        bad_value(e.what());
      }
    }
  }

  /// Reports a bad value: at a terminal "bad value: MESSAGE; try again" on `err` (the caller
  /// asks again), else throws InputError("bad value: MESSAGE").
  void bad_value(const std::string& message);

 private:
  /// A line for `ask`: throws EndOfInput at the end of input (PromptInterrupted for the
  /// editor's Ctrl-D); a too long line is a bad value.
  std::string read_answer(const std::string& prompt, std::string_view question);

  std::istream& in_;
  std::ostream& out_;
  std::ostream& err_;
  bool interactive_;
  LineEditor* editor_;
};

}  // namespace hexaglide::app
