#pragma once
// hexaglide in a pseudo-terminal, as in a user's terminal emulator: keys typed into it, what
// the screen receives read back (terminal_e2e_test.cpp, progress_e2e_test.cpp). No sleeps and
// no retries: a test reads until the text it expects has come, with a generous deadline only
// as a guard against a hang.
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <termios.h>
#include <unistd.h>
#include <utmp.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <string_view>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "temp_dir.hpp"

namespace hexaglide::app::testing {

/// hexaglide in a pseudo-terminal of 120 x 40, in `dir`, with the state folder `dir/state`.
/// Keys are typed the moment they are asked for, or ahead: the program keeps the terminal
/// prepared for the whole session, so that no key depends on when it is typed (docs/tests.md).
/// `before`: shell commands run first in the terminal, the program not yet started ("sleep 0.5;
/// ": keys typed meanwhile are typed ahead, into the terminal's cooked mode).
class Terminal {
 public:
  Terminal(const TempDir& dir, const std::string& args, const std::string& before = "") {
    winsize size{};
    size.ws_row = 40;
    size.ws_col = 120;
    int slave = -1;
    if (::openpty(&master_, &slave, nullptr, nullptr, &size) != 0) return;
    ::tcgetattr(slave, &initial_);  // before the program can change anything
    pid_ = ::fork();
    if (pid_ == 0) {
      ::close(master_);
      ::login_tty(slave);
      ::chdir(dir.path().c_str());
      ::setenv("XDG_STATE_HOME", (dir.path() / "state").c_str(), 1);
      ::setenv("HOME", dir.path().c_str(), 1);  // no ~/.editrc of the machine's user
      ::setenv("TERM", "xterm", 1);
      const std::string command = before + "exec '" HEXAGLIDE_BINARY "' " + args;
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(slave);  // the program's end then reads as EIO on the master
  }
  ~Terminal() {
    if (pid_ > 0 && status_ < 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (master_ >= 0) ::close(master_);
  }
  Terminal(const Terminal&) = delete;
  Terminal& operator=(const Terminal&) = delete;

  bool started() const { return pid_ > 0; }

  /// Types `keys`.
  void type(std::string_view keys) {
    ASSERT_EQ(::write(master_, keys.data(), keys.size()), static_cast<ssize_t>(keys.size()));
  }

  /// Waits for `prompt`, then types `keys` at once; false when the prompt did not come.
  bool answer(std::string_view prompt, std::string_view keys) {
    if (!wait_for(prompt)) return false;
    type(keys);
    return true;
  }

  /// Reads what the program writes until `text` has come (counting from what has not been
  /// waited for yet) or 20 s have passed; true when it came.
  bool wait_for(std::string_view text) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    for (;;) {
      const std::size_t at = screen_.find(text, seen_);
      if (at != std::string::npos) {
        seen_ = at + text.size();
        return true;
      }
      const int ms = left(deadline);
      if (ms == 0 || !read_some(ms)) return false;
    }
  }

  /// Waits up to `limit` for the program to end (reading what it still writes) and returns its
  /// exit status; -1 when it is still running then (it is killed: a test fails, it never hangs).
  int exit_status(std::chrono::milliseconds limit = std::chrono::seconds(20)) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (read_some(left(deadline))) {
    }
    int raw = 0;
    while (::waitpid(pid_, &raw, WNOHANG) == 0) {
      if (left(deadline) == 0) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
        status_ = -1;
        return status_;
      }
      ::usleep(5000);
    }
    status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    return status_;
  }

  /// The terminal's settings before the program started.
  const termios& initial_settings() const { return initial_; }

  /// The terminal's settings now (those of its program's side: Linux answers a pseudo-terminal
  /// master's tcgetattr with its slave's).
  termios settings() const {
    termios now{};
    ::tcgetattr(master_, &now);
    return now;
  }

  /// Everything written so far.
  const std::string& screen() const { return screen_; }

 private:
  /// Appends what arrives within `timeout_ms`; false at the end (the program closed the terminal).
  bool read_some(int timeout_ms) {
    pollfd p{master_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return false;
    char buffer[4096];
    const ssize_t n = ::read(master_, buffer, sizeof buffer);
    if (n <= 0) return false;  // EIO once the program has ended
    screen_.append(buffer, static_cast<std::size_t>(n));
    return true;
  }

  /// Milliseconds until `deadline`, 0 once it has passed.
  static int left(std::chrono::steady_clock::time_point deadline) {
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    return static_cast<int>(std::max<std::chrono::milliseconds::rep>(ms.count(), 0));
  }

  pid_t pid_ = -1;
  int master_ = -1;
  termios initial_{};
  int status_ = -1;
  std::string screen_;
  std::size_t seen_ = 0;
};

}  // namespace hexaglide::app::testing
