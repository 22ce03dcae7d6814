#include "input/line_editor.hpp"

#include <histedit.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <clocale>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cwchar>
#include <map>
#include <optional>

#include <sys/ioctl.h>
#include <sys/stat.h>

#include "output/interrupt_cleanup.hpp"

namespace hexaglide::app {
namespace {

/// Answers kept per kind; older ones are dropped when a history is saved.
constexpr int kHistorySize = 500;

// The signals a prompt handles while it waits (see SignalScope). They are blocked except
// inside ppoll(), so one that comes is seen by read_char() before the next read().
constexpr std::array kPromptSignals{SIGINT, SIGTERM, SIGHUP, SIGWINCH, SIGCONT};

volatile std::sig_atomic_t g_signal = 0;     // SIGINT, SIGTERM or SIGHUP, once one came
volatile std::sig_atomic_t g_resized = 0;    // SIGWINCH came: the terminal has a new size
volatile std::sig_atomic_t g_continued = 0;  // SIGCONT came: back from Ctrl-Z, redraw the line
sigset_t g_wait_mask;                        // the mask inside ppoll(): the caller's

extern "C" void on_prompt_signal(int signal) {
  if (signal == SIGWINCH)
    g_resized = 1;
  else if (signal == SIGCONT)
    g_continued = 1;
  else
    g_signal = signal;
}

/// Our handlers for kPromptSignals for the duration of one read, the caller's dispositions and
/// mask saved and put back (interrupt_cleanup's handlers are there outside prompts).
class SignalScope {
 public:
  SignalScope() {
    g_signal = 0;
    g_resized = 0;
    g_continued = 0;
    sigset_t block;
    sigemptyset(&block);
    for (const int s : kPromptSignals) sigaddset(&block, s);
    sigprocmask(SIG_BLOCK, &block, &saved_mask_);
    g_wait_mask = saved_mask_;
    for (const int s : kPromptSignals) sigdelset(&g_wait_mask, s);
    struct sigaction action = {};
    action.sa_handler = on_prompt_signal;
    action.sa_mask = block;
    action.sa_flags = 0;  // no SA_RESTART: ppoll() returns EINTR
    for (std::size_t i = 0; i < kPromptSignals.size(); ++i) sigaction(kPromptSignals[i], &action, &saved_[i]);
  }
  ~SignalScope() {
    for (std::size_t i = 0; i < kPromptSignals.size(); ++i) sigaction(kPromptSignals[i], &saved_[i], nullptr);
    sigprocmask(SIG_SETMASK, &saved_mask_, nullptr);
  }
  SignalScope(const SignalScope&) = delete;
  SignalScope& operator=(const SignalScope&) = delete;

 private:
  sigset_t saved_mask_;
  std::array<struct sigaction, kPromptSignals.size()> saved_{};
};

/// One byte from the terminal, waiting in ppoll() with the prompt's signals unblocked: 1, 0 at
/// the end (a hang-up), -1 when a signal ends the edit or on an error.
int read_terminal_byte(EditLine* el, char& byte) {
  for (;;) {
    if (g_signal != 0) {
      errno = EINTR;
      return -1;
    }
    pollfd input{STDIN_FILENO, POLLIN, 0};
    if (::ppoll(&input, 1, nullptr, &g_wait_mask) < 0) {
      if (errno != EINTR) return -1;
      if (g_resized != 0) {
        g_resized = 0;
        el_resize(el);
      }
      if (g_continued != 0) {
        g_continued = 0;
        el_set(el, EL_REFRESH);  // the shell drew its own prompt while we were stopped
      }
      continue;
    }
    // A Ctrl-C between the wake-up and the read flushes the input (ISIG without NOFLSH) and its
    // SIGINT waits, blocked outside ppoll: a read then would wait for ever. In raw mode, read
    // only what is there (the pending signal then ends the next ppoll); a hang-up, or cooked
    // mode's end of file, is read as it is.
    if ((input.revents & (POLLHUP | POLLERR)) == 0) {
      termios mode{};
      int available = 0;
      if (::tcgetattr(STDIN_FILENO, &mode) == 0 && (mode.c_lflag & ICANON) == 0 &&
          ::ioctl(STDIN_FILENO, FIONREAD, &available) == 0 && available == 0)
        continue;
    }
    const ssize_t n = ::read(STDIN_FILENO, &byte, 1);
    if (n >= 0) return static_cast<int>(n);
    if (errno != EINTR && errno != EAGAIN) return -1;
  }
}

/// True when `c` ends a line in cooked mode `mode` (newline, VEOL, VEOL2).
bool ends_line(char c, const termios& mode) {
  const auto is = [c](cc_t key) { return key != _POSIX_VDISABLE && static_cast<cc_t>(c) == key; };
  return c == '\n' || is(mode.c_cc[VEOL]) || is(mode.c_cc[VEOL2]);
}

/// Reads the complete lines that the terminal's cooked mode `cooked` holds (keys typed before
/// the menu started), each end-of-file mark as the Ctrl-D that was typed. In cooked mode a
/// Ctrl-D is no byte but a mark that ends a line; Linux keeps it as a NUL, which becomes an
/// ordinary byte once the terminal is non-canonical, and libedit reads NUL as ed-quoted-insert
/// (Linux's _POSIX_VDISABLE is NUL): the Ctrl-D was lost and the next one inserted. VEOF is
/// disabled first, so that a Ctrl-D typed meanwhile stays a byte.
std::string take_cooked_lines(termios cooked) {
  cooked.c_cc[VEOF] = _POSIX_VDISABLE;
  if (::tcsetattr(STDIN_FILENO, TCSANOW, &cooked) != 0) return {};
  std::string keys;
  for (int line = 0; line < 4096; ++line) {  // a mark takes a byte of the queue (4096 on Linux)
    pollfd input{STDIN_FILENO, POLLIN, 0};   // readable in cooked mode: a complete line
    if (::poll(&input, 1, 0) != 1 || (input.revents & (POLLHUP | POLLERR)) != 0) break;
    char buffer[8192];  // more than a line can hold: a read ends at its line's end
    const ssize_t n = ::read(STDIN_FILENO, buffer, sizeof buffer);
    if (n < 0) break;
    keys.append(buffer, static_cast<std::size_t>(n));
    if (n == 0 || !ends_line(buffer[n - 1], cooked)) keys += '\x04';
  }
  return keys;
}

}  // namespace

struct LineEditor::Impl {
  EditLine* el = nullptr;
  std::filesystem::path dir;
  std::string prompt;
  std::map<std::string, History*, std::less<>> histories;
  bool dir_made = false;
  std::string typed_ahead;  ///< keys take_cooked_lines() read, given to libedit first
  std::size_t typed_ahead_used = 0;
  std::optional<termios> original;  ///< the terminal's settings before the menu, put back after it
  std::optional<ScopedTerminalSettings> restore_on_interrupt;

  /// Keeps the terminal non-canonical and silent between prompts too, not only while libedit
  /// edits: libedit's "execute" mode, the one it leaves between prompts (setty -x, editrc(5)).
  /// A key typed while an option computes then stays a byte in the queue, Ctrl-D included,
  /// and libedit reads it, and shows it, at the next prompt (docs/interface.md, "The menu").
  void prepare_terminal(const termios& settings) {
    original = settings;
    restore_on_interrupt.emplace(STDIN_FILENO, settings);
    typed_ahead = take_cooked_lines(settings);
    if (el_set(el, EL_SETTY, "-x", "-icanon", "-echo", nullptr) != 0)
      ::tcsetattr(STDIN_FILENO, TCSADRAIN, &settings);  // cooked mode as before, VEOF back
  }

  /// libedit's character reader (EL_GETCFN): the keys typed before the menu, then the
  /// terminal's, decoded as the locale says (UTF-8 file names stay whole).
  int read_char(wchar_t* wc) {
    std::mbstate_t state{};
    for (;;) {
      char byte = 0;
      if (g_signal == 0 && typed_ahead_used < typed_ahead.size()) {
        byte = typed_ahead[typed_ahead_used++];
      } else if (const int n = read_terminal_byte(el, byte); n <= 0) {
        return n;
      }
      const std::size_t used = std::mbrtowc(wc, &byte, 1, &state);
      if (used == static_cast<std::size_t>(-2)) continue;  // more bytes of the same character
      if (used == static_cast<std::size_t>(-1)) {          // not a character here: keep the byte
        *wc = static_cast<wchar_t>(static_cast<unsigned char>(byte));
      } else if (used == 0) {
        *wc = L'\0';
      }
      return 1;
    }
  }

  std::filesystem::path file_of(std::string_view kind) const { return dir / (std::string(kind) + ".history"); }

  /// The history of `kind`, loaded from its file the first time.
  History* history_of(std::string_view kind) {
    const auto found = histories.find(kind);
    if (found != histories.end()) return found->second;
    History* h = history_init();
    HistEvent event;
    history(h, &event, H_SETSIZE, kHistorySize);
    history(h, &event, H_SETUNIQUE, 1);                                   // the same answer twice in a row is kept once
    if (!dir.empty()) history(h, &event, H_LOAD, file_of(kind).c_str());  // none yet: fine
    histories.emplace(std::string(kind), h);
    return h;
  }

  /// Saves the history of `kind`, making the folder first (XDG: mode 0700). A folder that
  /// cannot be made (a read-only home) keeps the history for this run only, silently.
  void save(std::string_view kind, History* h) {
    if (dir.empty()) return;
    if (!dir_made) {
      std::error_code ec;
      std::filesystem::create_directories(dir.parent_path(), ec);
      if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST) return;
      dir_made = true;
    }
    HistEvent event;
    history(h, &event, H_SAVE, file_of(kind).c_str());
  }
};

LineEditor::LineEditor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

std::unique_ptr<LineEditor> LineEditor::open(std::filesystem::path history_dir) {
  auto impl = std::make_unique<Impl>();
  impl->dir = std::move(history_dir);
  std::setlocale(LC_CTYPE, "");  // libedit edits characters, not bytes
  termios settings{};
  const bool terminal = ::tcgetattr(STDIN_FILENO, &settings) == 0;
  EditLine* el = el_init("hexaglide", stdin, stdout, stderr);
  if (el == nullptr) return nullptr;
  impl->el = el;
  el_set(el, EL_CLIENTDATA, impl.get());
  el_set(el, EL_EDITOR, "emacs");
  char* (*prompt_of)(EditLine*) = [](EditLine* e) {
    void* data = nullptr;
    el_get(e, EL_CLIENTDATA, &data);
    return static_cast<Impl*>(data)->prompt.data();
  };
  el_set(el, EL_PROMPT, prompt_of);
  int (*read_char)(EditLine*, wchar_t*) = [](EditLine* e, wchar_t* wc) {
    void* data = nullptr;
    el_get(e, EL_CLIENTDATA, &data);
    return static_cast<Impl*>(data)->read_char(wc);
  };
  el_set(el, EL_GETCFN, read_char);
  if (terminal) impl->prepare_terminal(settings);
  el_source(el, nullptr);  // the user's ~/.editrc, as every libedit program reads it
  return std::unique_ptr<LineEditor>(new LineEditor(std::move(impl)));
}

LineEditor::~LineEditor() {
  if (impl_->el != nullptr) el_end(impl_->el);
  // el_end puts back the settings libedit found, but not every libedit version does.
  if (impl_->original) ::tcsetattr(STDIN_FILENO, TCSADRAIN, &*impl_->original);
  impl_->restore_on_interrupt.reset();
  for (auto& [kind, h] : impl_->histories) history_end(h);
}

LineEditor::Outcome LineEditor::read(std::string_view prompt, std::string_view kind, std::string& line) {
  Impl& m = *impl_;
  m.prompt = std::string(prompt);
  History* h = m.history_of(kind);
  el_set(m.el, EL_HIST, history, h);
  std::fflush(stdout);
  int count = 0;
  const char* text = nullptr;
  int signal = 0;
  {
    const SignalScope scope;
    text = el_gets(m.el, &count);
    signal = g_signal;
  }
  if (signal != 0) {
    std::fputs(signal == SIGINT ? "^C\n" : "\n", stdout);  // as a shell shows it; what follows starts below
    std::fflush(stdout);
    if (signal != SIGINT) {
      std::raise(signal);  // to the handler that was there before: clean up, end the run
      return Outcome::end_of_input;
    }
    return Outcome::interrupted;
  }
  if (text == nullptr || count <= 0) {
    std::fputs("\n", stdout);  // the shell's prompt starts on a new line
    return Outcome::end_of_input;
  }
  line.assign(text, static_cast<std::size_t>(count));
  if (!line.empty() && line.back() == '\n') line.pop_back();
  if (line.find_first_not_of(" \t\r") != std::string::npos) {
    HistEvent event;
    history(h, &event, H_ENTER, line.c_str());
    m.save(kind, h);
  }
  return Outcome::line;
}

std::filesystem::path history_directory() {
  const char* state = std::getenv("XDG_STATE_HOME");
  if (state != nullptr && state[0] == '/') return std::filesystem::path(state) / "hexaglide";
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] != '\0') return std::filesystem::path(home) / ".local/state/hexaglide";
  return {};
}

std::string history_kind(std::string_view question) {
  constexpr std::string_view kEnter = "Enter the ";
  if (question.starts_with(kEnter)) question.remove_prefix(kEnter.size());
  std::size_t cut = question.size();
  for (const std::string_view stop : {" in ", " as ", ",", ":", "["}) cut = std::min(cut, question.find(stop));
  question = question.substr(0, cut);
  std::string kind;
  for (const char c : question) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
    if (keep) {
      kind += c;
    } else if (c >= 'A' && c <= 'Z') {
      kind += static_cast<char>(c - 'A' + 'a');
    } else if (!kind.empty() && kind.back() != '_') {
      kind += '_';
    }
    if (kind.size() >= 48) break;
  }
  while (!kind.empty() && kind.back() == '_') kind.pop_back();
  return kind.empty() ? "answers" : kind;
}

}  // namespace hexaglide::app
