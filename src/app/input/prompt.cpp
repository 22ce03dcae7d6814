#include "input/prompt.hpp"

#include <istream>
#include <ostream>

#include "input/line_editor.hpp"

namespace hexaglide::app {

Prompter::Prompter(std::istream& in, std::ostream& out, std::ostream& err, bool interactive, LineEditor* editor)
    : in_(in), out_(out), err_(err), interactive_(interactive), editor_(interactive ? editor : nullptr) {}

std::optional<std::string> Prompter::read_line(std::string_view prompt, bool* too_long, std::string_view history) {
  if (editor_ != nullptr) {
    out_ << std::flush;  // what the option printed comes before the prompt, which libedit writes
    std::string line;
    switch (editor_->read(prompt, history.empty() ? history_kind(prompt) : std::string(history), line)) {
      case LineEditor::Outcome::interrupted: throw PromptInterrupted();
      case LineEditor::Outcome::end_of_input: return std::nullopt;
      case LineEditor::Outcome::line: break;
    }
    const bool cut = line.size() > kMaxLine;
    if (cut) line.resize(kMaxLine);
    if (too_long != nullptr) *too_long = cut;
    return line;
  }
  out_ << prompt << std::flush;
  // Read through the stream buffer so that a line of any length costs at most kMaxLine bytes.
  std::streambuf* buf = in_.rdbuf();
  std::string line;
  bool any = false, cut = false;
  for (;;) {
    const int c = buf->sbumpc();
    if (c == std::char_traits<char>::eof()) break;
    any = true;
    if (c == '\n') break;
    if (line.size() < kMaxLine)
      line.push_back(static_cast<char>(c));
    else
      cut = true;
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (too_long != nullptr) *too_long = cut;
  if (!any) {
    out_ << '\n';  // the prompt had no end of line; the shell's prompt starts on a new one
    return std::nullopt;
  }
  if (!interactive_) {
    constexpr std::size_t kMaxEcho = 200;
    if (line.size() <= kMaxEcho && !cut)
      out_ << line << '\n';
    else
      out_ << line.substr(0, kMaxEcho) << "... (a longer line)\n";
  }
  return line;
}

std::string Prompter::read_answer(const std::string& prompt, std::string_view question) {
  for (;;) {
    bool too_long = false;
    std::optional<std::string> line =
        read_line(prompt, &too_long, editor_ != nullptr ? history_kind(question) : std::string());
    if (!line) {
      // Ctrl-D in the editor goes back to the menu as Ctrl-C does (docs/interface.md "The
      // menu"); the menu's own read then sees a terminal that went away as the end.
      if (editor_ != nullptr) throw PromptInterrupted();
      throw EndOfInput("end of input in the middle of an option, at: " + std::string(question));
    }
    if (!too_long) return *std::move(line);
    bad_value("the line is longer than " + std::to_string(kMaxLine) + " characters");
  }
}

void Prompter::bad_value(const std::string& message) {
  if (!interactive_) throw InputError("bad value: " + message);
  err_ << "bad value: " << message << "; try again\n";
}

}  // namespace hexaglide::app
