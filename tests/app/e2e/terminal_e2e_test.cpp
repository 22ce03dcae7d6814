// The menu at a terminal: hexaglide runs in a pseudo-terminal as in a user's
// terminal emulator, keys are typed into it (arrows as the escape sequences a terminal sends),
// and what the screen receives is read back. Line editing with libedit, the up arrow
// recalling the answers of an earlier run (history files under $XDG_STATE_HOME/hexaglide),
// Ctrl-C at a prompt back to the menu, Ctrl-C or Ctrl-D at the menu leaving; piped input
// writes no history.
#include <signal.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "run.hpp"
#include "terminal.hpp"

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
constexpr std::string_view kVideoDisplacementPrompt =
    "Enter the platform displacement in mm as follows [dispx, dispy, dispz] [[100, 50, 450]]: ";
constexpr std::string_view kVideoRotationXPrompt = "Enter the platform x rotation in radians [0.1]: ";
constexpr std::string_view kVideoRotationZPrompt = "Enter the platform z rotation in radians [0.2]: ";
constexpr std::string_view kFramesPrompt = "Enter the number of frames [60]: ";
constexpr std::string_view kStepPrompt = "Enter the grid step in mm [10]: ";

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

/// The terminal is left as the program found it: cooked, echoing, Ctrl-D its end of file (a
/// shell reads its next command with these; docs/interface.md, "The menu").
void expect_settings_restored(const Terminal& t) {
  const termios before = t.initial_settings(), after = t.settings();
  EXPECT_NE(before.c_lflag & ICANON, 0U) << "a new pseudo-terminal is in cooked mode";
  EXPECT_EQ(after.c_lflag, before.c_lflag)
      << "ICANON " << (after.c_lflag & ICANON) << ", ECHO " << (after.c_lflag & ECHO);
  EXPECT_EQ(after.c_iflag, before.c_iflag);
  EXPECT_EQ(after.c_oflag, before.c_oflag);
  EXPECT_EQ(after.c_cc[VEOF], before.c_cc[VEOF]);
  EXPECT_EQ(after.c_cc[VMIN], before.c_cc[VMIN]);
}

/// Option 5 at a 3 mm step (1 to 3 s here, more under the sanitizers): the long option during
/// which keys are typed. Returns once its line has been read, so that what is typed next
/// reaches the terminal while the option computes.
void start_option_5(Terminal& t) {
  ASSERT_TRUE(t.answer(kMenuPrompt, "5\r")) << t.screen();
  for (const std::string_view prompt : {kRotationXPrompt, kRotationYPrompt, kRotationZPrompt})
    ASSERT_TRUE(t.answer(prompt, "\r")) << t.screen();
  ASSERT_TRUE(t.answer(kStepPrompt, "3\r")) << t.screen();
  ASSERT_TRUE(t.wait_for("3\r\n")) << t.screen();  // the line is read; the option starts
  ::usleep(200000);                                // well inside the option's second or more
}

TEST(TerminalE2e, ACtrlDTypedBeforeTheFirstPromptLeaves) {
  TempDir dir;
  Terminal t(dir, "-o out", "sleep 0.5; ");
  t.type(kCtrlD);  // typed ahead: the program is not running yet, the terminal is cooked
  ASSERT_TRUE(t.wait_for(kMenuPrompt)) << t.screen();
  EXPECT_EQ(t.exit_status(std::chrono::seconds(1)), 0) << "Ctrl-D leaves within a second:\n" << t.screen();
  expect_settings_restored(t);
}

TEST(TerminalE2e, AnswersAndACtrlDTypedBeforeTheFirstPromptAreTaken) {
  TempDir dir;
  Terminal t(dir, "-o out", "sleep 0.5; ");
  t.type(std::string("4\r[200 100 400]\rpi/6\r\r\r") + kCtrlD);  // option 4, Fig. 5.2's pose, then leave
  ASSERT_TRUE(t.wait_for("det(Phi_q) = -3.59609e+07")) << t.screen();
  ASSERT_TRUE(t.wait_for(kMenuPrompt)) << t.screen();
  EXPECT_EQ(t.exit_status(std::chrono::seconds(1)), 0) << t.screen();
  expect_settings_restored(t);
}

TEST(TerminalE2e, ACtrlDTypedWhileAnOptionComputesLeavesWhenItEnds) {
  TempDir dir;
  Terminal t(dir, "-o out");
  ASSERT_NO_FATAL_FAILURE(start_option_5(t));
  t.type(kCtrlD);
  ASSERT_TRUE(t.wait_for("Wrote out/workspace.ply")) << t.screen();
  ASSERT_TRUE(t.wait_for(kMenuPrompt)) << t.screen();
  EXPECT_EQ(t.exit_status(std::chrono::seconds(1)), 0) << "Ctrl-D leaves within a second:\n" << t.screen();
  expect_settings_restored(t);
}

TEST(TerminalE2e, AnswersTypedWhileAnOptionComputesAreTaken) {
  TempDir dir;
  Terminal t(dir, "-o out");
  ASSERT_NO_FATAL_FAILURE(start_option_5(t));
  t.type(std::string("4\r[200 100 400]\rpi/6\r\r\r") + kCtrlD);
  ASSERT_TRUE(t.wait_for("Wrote out/workspace.ply")) << t.screen();
  ASSERT_TRUE(t.wait_for("det(Phi_q) = -3.59609e+07")) << "option 4 with the typed pose:\n" << t.screen();
  ASSERT_TRUE(t.wait_for(kMenuPrompt)) << t.screen();
  EXPECT_EQ(t.exit_status(std::chrono::seconds(1)), 0) << t.screen();
  EXPECT_EQ(t.screen().find("bad value"), std::string::npos) << t.screen();
}

/// Option 4 at the menu's prompt, every default taken, until its report: the menu still works.
void run_option_4_with_the_defaults(Terminal& t) {
  ASSERT_TRUE(t.answer(kMenuPrompt, "4\r")) << t.screen();
  for (const std::string_view prompt : {kDisplacementPrompt, kRotationXPrompt, kRotationYPrompt, kRotationZPrompt})
    ASSERT_TRUE(t.answer(prompt, "\r")) << t.screen();
  ASSERT_TRUE(t.wait_for("condition number = ")) << t.screen();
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
  ASSERT_NO_FATAL_FAILURE(run_option_4_with_the_defaults(t));
  ASSERT_TRUE(t.answer(kMenuPrompt, kCtrlC)) << t.screen();
  EXPECT_EQ(t.exit_status(), 0) << "Ctrl-C at the menu leaves:\n" << t.screen();
  EXPECT_EQ(t.screen().find("error"), std::string::npos) << t.screen();
}

TEST(TerminalE2e, CtrlCOutsideAPromptStillEndsTheRunAndCleansUp) {
  TempDir dir;
  Terminal t(dir, "-o out --width 64 --height 48");
  ASSERT_TRUE(t.answer(kMenuPrompt, "3\r")) << t.screen();
  // Option 3's defaults: the motion to (100, 50, 450, 0.1, 0, 0.2) and back.
  for (const std::string_view prompt :
       {kVideoDisplacementPrompt, kVideoRotationXPrompt, kRotationYPrompt, kVideoRotationZPrompt})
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
  expect_settings_restored(t);
  std::error_code ec;
  for (fs::directory_iterator it(dir / "out", ec), end; !ec && it != end; it.increment(ec))
    EXPECT_NE(it->path().filename().string().front(), '.') << "a temporary file was left: " << it->path();
  EXPECT_FALSE(fs::exists(dir / "out/video")) << "no half-written video";
}

/// The line of `report` that starts with `label`, without its end of line ("" when none).
std::string report_line(const std::string& report, std::string_view label) {
  const std::size_t at = report.find(label);
  if (at == std::string::npos) return "";
  std::string line = report.substr(at, report.find('\n', at) - at);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

// docs/interface.md "The menu": an answer the option refuses only once it computes is
// explained and asked again, the answers before it kept.
TEST(TerminalE2e, AGridStepTooFineIsAskedAgainWithTheRotationsKept) {
  TempDir dir;
  Terminal t(dir, "-o out --no-images");
  ASSERT_TRUE(t.answer(kMenuPrompt, "5\r")) << t.screen();
  ASSERT_TRUE(t.answer(kRotationXPrompt, "0.1\r")) << t.screen();
  ASSERT_TRUE(t.answer(kRotationYPrompt, "\r")) << t.screen();
  ASSERT_TRUE(t.answer(kRotationZPrompt, "\r")) << t.screen();
  ASSERT_TRUE(t.answer(kStepPrompt, "0.1\r")) << t.screen();
  ASSERT_TRUE(
      t.wait_for("bad value: grid step 0.1 mm: the grid would have 3.19e+08 columns, more than the "
                 "10000000 that fit in memory; use a step of at least 0.57 mm; try again"))
      << t.screen();
  ASSERT_TRUE(t.answer(kStepPrompt, "50\r")) << "the step asked again, its default shown:\n" << t.screen();
  ASSERT_TRUE(t.wait_for("Wrote out/workspace.ply")) << t.screen();
  ASSERT_TRUE(t.answer(kMenuPrompt, kCtrlD)) << t.screen();
  EXPECT_EQ(t.exit_status(), 0) << t.screen();
  EXPECT_EQ(count(t.screen(), std::string(kRotationXPrompt)), 1) << "the rotations are not asked again";
  // The rotation kept is the one computed: the subcommand's figures at (0.1, 0, 0) and 50 mm.
  const Outcome reference = run(dir, "workspace --orientation 0.1,0,0 --step 50 --no-images -o ref");
  ASSERT_EQ(reference.status, 0) << reference.err;
  for (const std::string_view label : {"  orientation (rx, ry, rz) = ", "  points inside = ", "  volume = "}) {
    ASSERT_NE(report_line(reference.out, label), "") << reference.out;
    EXPECT_EQ(report_line(t.screen(), label), report_line(reference.out, label));
  }
  EXPECT_EQ(t.screen().find("--step"), std::string::npos) << t.screen();
}

constexpr std::string_view kTrajectoryPrompt = "Enter the trajectory file [";

/// Option 8 at a terminal: `file` is refused with `message` (its start) and asked again; the default
/// (the sample circle) is then computed as `id` computes it.
void expect_trajectory_asked_again(const std::string& file, const std::string& message) {
  TempDir dir;
  ::mkdir((dir / "folder").c_str(), 0700);
  Terminal t(dir, "-o out --no-images");
  ASSERT_TRUE(t.answer(kMenuPrompt, "8\r")) << t.screen();
  ASSERT_TRUE(t.answer(kTrajectoryPrompt, file + "\r")) << t.screen();
  ASSERT_TRUE(t.wait_for("bad value: " + message)) << t.screen();
  ASSERT_TRUE(t.wait_for("; try again")) << t.screen();
  ASSERT_TRUE(t.answer(kTrajectoryPrompt, "\r")) << "the file asked again:\n" << t.screen();
  ASSERT_TRUE(t.wait_for("Wrote out/id_forces.csv")) << t.screen();
  ASSERT_TRUE(t.answer(kMenuPrompt, "0\r")) << t.screen();
  EXPECT_EQ(t.exit_status(), 0) << t.screen();
  const Outcome reference = run(dir, "id --no-images -o ref");
  ASSERT_EQ(reference.status, 0) << reference.err;
  EXPECT_EQ(read_file(dir / "out/id_forces.csv"), read_file(dir / "ref/id_forces.csv"));
  EXPECT_EQ(t.screen().find("--trajectory"), std::string::npos) << t.screen();
}

TEST(TerminalE2e, AMissingTrajectoryFileIsAskedAgain) {
  expect_trajectory_asked_again("nowhere.csv", "cannot read 'nowhere.csv': No such file or directory");
}

TEST(TerminalE2e, ADirectoryForATrajectoryFileIsAskedAgain) {
  expect_trajectory_asked_again("folder", "cannot read 'folder': it is a directory");
}

TEST(TerminalE2e, AFileThatIsNoTrajectoryIsAskedAgain) {
  // What the first column says is the machine's own first account.
  expect_trajectory_asked_again("/etc/passwd",
                                "/etc/passwd:1: the header must start with t,x,y,z,rx,ry,rz (column 1 is '");
}

TEST(TerminalE2e, ForcesNotFiniteAreAskedAgainWithTheTimesKept) {
  TempDir dir;
  Terminal t(dir, "-o out --no-images");
  ASSERT_TRUE(t.answer(kMenuPrompt, "6\r")) << t.screen();
  constexpr std::string_view kForces = "Enter the actuator forces in N as functions of time t in s as follows";
  ASSERT_TRUE(t.answer(kForces, "[log(t), 0, 0, 0, 0, 0]\r")) << t.screen();
  ASSERT_TRUE(t.answer("Enter the simulation time in s [1]: ", "0.2\r")) << t.screen();
  ASSERT_TRUE(t.answer("Enter the time step in s [0.001]: ", "0.01\r")) << t.screen();
  ASSERT_TRUE(
      t.wait_for("bad value: force 1 is not finite at t = 0: 'log(t)' (the run stopped there; nothing "
                 "written); try again"))
      << t.screen();
  ASSERT_TRUE(t.answer(kForces, "\r")) << "the forces asked again:\n" << t.screen();  // the holding forces
  ASSERT_TRUE(t.wait_for("t = 0 to 0.2 s in steps of 0.01 s.")) << "the times kept:\n" << t.screen();
  ASSERT_TRUE(t.answer(kMenuPrompt, "0\r")) << t.screen();
  EXPECT_EQ(t.exit_status(), 0) << t.screen();
  EXPECT_EQ(count(t.screen(), "Enter the simulation time in s"), 1) << t.screen();
  EXPECT_EQ(t.screen().find("--forces"), std::string::npos) << t.screen();
  const Outcome reference = run(dir,
                                "fd --forces -4.905,-4.905,-4.905,-4.905,-4.905,-4.905 --time 0.2 --dt 0.01 "
                                "--no-images -o ref");
  ASSERT_EQ(reference.status, 0) << reference.err;
  EXPECT_EQ(read_file(dir / "out/fd_trajectory.csv"), read_file(dir / "ref/fd_trajectory.csv"));
}

TEST(TerminalE2e, CtrlDAtAnOptionsPromptReturnsToTheMenu) {
  TempDir dir;
  Terminal t(dir, "-o out");
  ASSERT_TRUE(t.answer(kMenuPrompt, "4\r")) << t.screen();
  ASSERT_TRUE(t.answer(kDisplacementPrompt, "[200 100 400]\r")) << t.screen();
  ASSERT_TRUE(t.answer(kRotationXPrompt, kCtrlD)) << t.screen();
  ASSERT_TRUE(t.wait_for("INDEX")) << "the menu again:\n" << t.screen();
  // The menu still works after it: option 4 with the defaults, then Ctrl-D at the menu leaves.
  ASSERT_NO_FATAL_FAILURE(run_option_4_with_the_defaults(t));
  ASSERT_TRUE(t.answer(kMenuPrompt, kCtrlD)) << t.screen();
  EXPECT_EQ(t.exit_status(), 0) << t.screen();
  EXPECT_EQ(t.screen().find("error"), std::string::npos) << t.screen();
  EXPECT_EQ(count(t.screen(), "Jac ="), 1) << "the abandoned option computed nothing:\n" << t.screen();
  expect_settings_restored(t);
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
