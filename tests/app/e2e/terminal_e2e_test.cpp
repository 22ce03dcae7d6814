// The menu at a terminal: hexaglide runs in a pseudo-terminal as in a user's
// terminal emulator, keys are typed into it (arrows as the escape sequences a terminal sends),
// and what the screen receives is read back. Line editing with libedit, the up arrow
// recalling the answers of an earlier run (history files under $XDG_STATE_HOME/hexaglide),
// Ctrl-C at a prompt back to the menu, Ctrl-C or Ctrl-D at the menu leaving; piped input
// writes no history.
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kUp = "\x1b[A";
constexpr const char* kLeft = "\x1b[D";
constexpr const char* kBackspace = "\x7f";
constexpr const char* kCtrlC = "\x03";
constexpr const char* kCtrlD = "\x04";
constexpr std::string_view kMenuPrompt = "Choose an option: ";
constexpr std::string_view kDisplacementPrompt =
    "Enter the platform displacement in mm as follows [dispx, dispy, dispz] [[0, 0, 400]]: ";
constexpr std::string_view kRotationXPrompt = "Enter the platform x rotation in radians [0]: ";
constexpr std::string_view kRotationYPrompt = "Enter the platform y rotation in radians [0]: ";
constexpr std::string_view kRotationZPrompt = "Enter the platform z rotation in radians [0]: ";
constexpr std::string_view kFramesPrompt = "Enter the number of frames [60]: ";

/// hexaglide in a pseudo-terminal of 120 x 40, in `dir`, with the state folder `dir/state`.
/// Keys are typed as a user types them: an answer a moment after its prompt is on the screen.
/// (Typed ahead, or the instant the prompt shows, a key can reach the terminal while it is still
/// in cooked mode, before libedit sets it raw for the line: there Ctrl-D is the line
/// discipline's end of file, and was seen to be lost.)
class Terminal {
 public:
  Terminal(const TempDir& dir, const std::string& args) {
    winsize size{};
    size.ws_row = 40;
    size.ws_col = 120;
    pid_ = ::forkpty(&master_, nullptr, nullptr, &size);
    if (pid_ == 0) {
      ::chdir(dir.path().c_str());
      ::setenv("XDG_STATE_HOME", (dir.path() / "state").c_str(), 1);
      ::setenv("HOME", dir.path().c_str(), 1);  // no ~/.editrc of the machine's user
      ::setenv("TERM", "xterm", 1);
      ::execl("/bin/sh", "sh", "-c", ("exec '" HEXAGLIDE_BINARY "' " + args).c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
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

  /// Waits for `prompt`, then, 0.1 s later (a quick typist), types `keys`; false when the
  /// prompt did not come.
  bool answer(std::string_view prompt, std::string_view keys) {
    if (!wait_for(prompt)) return false;
    ::usleep(100000);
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
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0 || !read_some(static_cast<int>(left.count()))) return false;
    }
  }

  /// Waits for the program to end (reading what it still writes) and returns its exit status;
  /// -1 when it is still running 20 s after it last wrote (it is then killed: a test fails,
  /// it never hangs).
  int exit_status() {
    while (read_some(20000)) {
    }
    int raw = 0;
    for (int i = 0; i < 100 && ::waitpid(pid_, &raw, WNOHANG) == 0; ++i) ::usleep(50000);
    if (::waitpid(pid_, &raw, WNOHANG) == 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
      status_ = -1;
      return status_;
    }
    status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    return status_;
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

  pid_t pid_ = -1;
  int master_ = -1;
  int status_ = -1;
  std::string screen_;
  std::size_t seen_ = 0;
};

/// The rows of "Jac =" as the report prints them (six lines after "Jac =\r\n" or "Jac =\n").
std::string jac_rows(const std::string& text) {
  const std::size_t at = text.find("Jac =");
  if (at == std::string::npos) return "";
  std::string rows;
  std::size_t line = text.find('\n', at) + 1;
  for (int i = 0; i < 6 && line != 0; ++i) {
    const std::size_t end = text.find('\n', line);
    std::string row = text.substr(line, end - line);
    if (!row.empty() && row.back() == '\r') row.pop_back();
    rows += row + "\n";
    line = end + 1;
  }
  return rows;
}

TEST(TerminalE2e, AnUpArrowRecallsAPoseOfAnEarlierRunToEdit) {
  TempDir dir;
  {
    Terminal first(dir, "-o out");
    ASSERT_TRUE(first.started());
    ASSERT_TRUE(first.answer(kMenuPrompt, "4\r")) << first.screen();
    ASSERT_TRUE(first.answer(kDisplacementPrompt, "[200 100 400]\r")) << first.screen();
    ASSERT_TRUE(first.answer(kRotationXPrompt, "pi/6\r")) << first.screen();
    ASSERT_TRUE(first.answer(kRotationYPrompt, "\r")) << first.screen();
    ASSERT_TRUE(first.answer(kRotationZPrompt, "\r")) << first.screen();
    ASSERT_TRUE(first.wait_for("det(Phi_q) = -3.59609e+07")) << first.screen();
    ASSERT_TRUE(first.answer(kMenuPrompt, "0\r")) << first.screen();
    EXPECT_EQ(first.exit_status(), 0) << first.screen();
  }
  EXPECT_TRUE(fs::exists(dir / "state/hexaglide/platform_displacement.history"));
  EXPECT_EQ(fs::status(dir / "state/hexaglide").permissions() & fs::perms::all, fs::perms::owner_all)
      << "the state folder is private (XDG)";

  // A new run: the up arrow brings "[200 100 400]" back, the cursor goes left past ']', three
  // backspaces and "500" make it "[200 100 500]"; the x rotation is recalled as it was.
  Terminal second(dir, "-o out");
  ASSERT_TRUE(second.answer(kMenuPrompt, "4\r")) << second.screen();
  ASSERT_TRUE(second.answer(kDisplacementPrompt, kUp)) << second.screen();
  ASSERT_TRUE(second.wait_for("[200 100 400]")) << "recalled:\n" << second.screen();
  second.type(std::string(kLeft) + kBackspace + kBackspace + kBackspace + "500\r");
  ASSERT_TRUE(second.answer(kRotationXPrompt, kUp)) << second.screen();
  ASSERT_TRUE(second.wait_for("pi/6")) << second.screen();
  second.type("\r");
  ASSERT_TRUE(second.answer(kRotationYPrompt, "\r")) << second.screen();
  ASSERT_TRUE(second.answer(kRotationZPrompt, "\r")) << second.screen();
  ASSERT_TRUE(second.wait_for("Pose [x, y, z, rx, ry, rz] = [200.0000, 100.0000, 500.0000, 0.5236, 0.0000, 0.0000]"))
      << second.screen();
  ASSERT_TRUE(second.answer(kMenuPrompt, kCtrlD)) << second.screen();
  EXPECT_EQ(second.exit_status(), 0) << "Ctrl-D at the menu leaves:\n" << second.screen();

  // The edited pose is the one computed: the same Jac as the subcommand's.
  const Outcome reference = run(dir, "jacobian --pose 200,100,500,pi/6,0,0");
  ASSERT_EQ(reference.status, 0) << reference.err;
  ASSERT_NE(jac_rows(reference.out), "");
  EXPECT_EQ(jac_rows(second.screen()), jac_rows(reference.out));
}

TEST(TerminalE2e, CtrlCAtAPromptReturnsToTheMenuAndAtTheMenuLeaves) {
  TempDir dir;
  Terminal t(dir, "-o out");
  ASSERT_TRUE(t.answer(kMenuPrompt, "4\r")) << t.screen();
  ASSERT_TRUE(t.answer(kDisplacementPrompt, "[12 ")) << t.screen();
  t.type(kCtrlC);
  ASSERT_TRUE(t.wait_for("^C")) << t.screen();
  ASSERT_TRUE(t.wait_for("INDEX")) << "the menu again:\n" << t.screen();
  // The menu still works after it: option 4 with the defaults.
  ASSERT_TRUE(t.answer(kMenuPrompt, "4\r")) << t.screen();
  for (const std::string_view prompt : {kDisplacementPrompt, kRotationXPrompt, kRotationYPrompt, kRotationZPrompt})
    ASSERT_TRUE(t.answer(prompt, "\r")) << t.screen();
  ASSERT_TRUE(t.wait_for("condition number = ")) << t.screen();
  ASSERT_TRUE(t.answer(kMenuPrompt, kCtrlC)) << t.screen();
  EXPECT_EQ(t.exit_status(), 0) << "Ctrl-C at the menu leaves:\n" << t.screen();
  EXPECT_EQ(t.screen().find("error"), std::string::npos) << t.screen();
}

TEST(TerminalE2e, CtrlCOutsideAPromptStillEndsTheRunAndCleansUp) {
  TempDir dir;
  Terminal t(dir, "-o out --width 64 --height 48");
  ASSERT_TRUE(t.answer(kMenuPrompt, "3\r")) << t.screen();
  for (const std::string_view prompt : {kDisplacementPrompt, kRotationXPrompt, kRotationYPrompt, kRotationZPrompt})
    ASSERT_TRUE(t.answer(prompt, "\r")) << t.screen();
  ASSERT_TRUE(t.answer(kFramesPrompt, "2000\r")) << t.screen();  // long enough to be interrupted
  // Interrupt once frames are being written (counted on disk, whatever the report says): into
  // the hidden folder (.video.tmp.*) that replaces out/video when all are written.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int frames = 0;
  while (frames < 3 && std::chrono::steady_clock::now() < deadline) {
    frames = 0;
    std::error_code ec;
    for (fs::directory_iterator d(dir / "out", ec), end; !ec && d != end; d.increment(ec)) {
      if (!d->path().filename().string().starts_with(".video.tmp.")) continue;
      std::error_code ec2;
      for (fs::directory_iterator it(d->path(), ec2); !ec2 && it != end; it.increment(ec2)) ++frames;
    }
    if (frames < 3) ::usleep(2000);
  }
  ASSERT_GE(frames, 3) << t.screen();
  t.type(kCtrlC);
  const int status = t.exit_status();
  if (status == 0) GTEST_SKIP() << "the video finished before the interrupt";
  EXPECT_EQ(status, 128 + SIGINT) << "ended by the interrupt, as before line editing:\n" << t.screen();
  std::error_code ec;
  for (fs::directory_iterator it(dir / "out", ec), end; !ec && it != end; it.increment(ec))
    EXPECT_NE(it->path().filename().string().front(), '.') << "a temporary file was left: " << it->path();
  EXPECT_FALSE(fs::exists(dir / "out/video")) << "no half-written video";
}

TEST(TerminalE2e, PipedInputWritesNoHistory) {
  TempDir dir;
  const Outcome r = run(dir, "-o out", "4\n[200 100 400]\npi/6\n\n\n0\n",
                        "XDG_STATE_HOME='" + (dir / "state").string() + "' HOME='" + dir.path().string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("det(Phi_q) = -3.59609e+07"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "state"));
  EXPECT_FALSE(fs::exists(dir / ".local"));
}

}  // namespace
}  // namespace hexaglide::app::testing
