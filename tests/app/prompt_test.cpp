// The menu's reading at a terminal (re-ask) and piped (echo, stop), in-process.
#include <cstdlib>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "input/line_editor.hpp"
#include "input/values.hpp"
#include "menu.hpp"

namespace hexaglide::app {
namespace {

Vector3 ask3(Prompter& p) {
  return p.ask("Enter a point", "[0, 0, 400]", [](std::string_view t) { return parse_vector3(t); });
}

TEST(Prompter, AtATerminalABadValueIsAskedAgain) {
  std::istringstream in("[1 2\n1,2,3\n");
  std::ostringstream out, err;
  Prompter p(in, out, err, /*interactive=*/true);
  EXPECT_EQ(ask3(p), Vector3(1, 2, 3));
  EXPECT_EQ(out.str(), "Enter a point [[0, 0, 400]]: Enter a point [[0, 0, 400]]: ") << "no echo at a terminal";
  EXPECT_EQ(err.str(), "bad value: missing ']' at column 5; try again\n");
}

TEST(Prompter, PipedEchoesAndStopsAtABadValue) {
  std::istringstream in("  \n[1 2\n");
  std::ostringstream out, err;
  Prompter p(in, out, err, /*interactive=*/false);
  EXPECT_EQ(ask3(p), Vector3(0, 0, 400)) << "a blank line is the default";
  EXPECT_EQ(out.str(), "Enter a point [[0, 0, 400]]:   \n");
  try {
    ask3(p);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "bad value: missing ']' at column 5");
  }
}

TEST(Prompter, EndOfInputIsItsOwnError) {
  std::istringstream in("");
  std::ostringstream out, err;
  Prompter p(in, out, err, true);
  EXPECT_THROW(ask3(p), EndOfInput);
}

TEST(Prompter, WindowsLineEndsAreAccepted) {
  std::istringstream in("1,2,3\r\n");
  std::ostringstream out, err;
  Prompter p(in, out, err, false);
  EXPECT_EQ(ask3(p), Vector3(1, 2, 3));
}

TEST(Menu, AtATerminalMistakesAreForgivenAndLeavingIsZero) {
  // An unknown choice, a bad value asked again, an unreachable pose, then q.
  std::istringstream in("9\n4\n[1 2\n2000,0,400\n\n\n\n4\n\n\n\n\nq\n");
  std::ostringstream out, err;
  Context ctx(Robot(), CommonOptions{}, out, err);
  Prompter p(in, out, err, true);
  EXPECT_EQ(run_menu(ctx, p), ExitStatus::ok);
  EXPECT_NE(err.str().find("unknown option '9'"), std::string::npos);
  EXPECT_NE(err.str().find("bad value: missing ']'"), std::string::npos);
  EXPECT_NE(err.str().find("Pose unreachable"), std::string::npos);
  EXPECT_NE(out.str().find("Jac =\n"), std::string::npos);
}

TEST(Menu, PipedTheHighestStatusMetIsTheExitStatus) {
  std::istringstream in("4\n2000,0,400\n\n\n\n0\n");
  std::ostringstream out, err;
  Context ctx(Robot(), CommonOptions{}, out, err);
  Prompter p(in, out, err, false);
  EXPECT_EQ(run_menu(ctx, p), ExitStatus::no_solution);
}

// History kinds: the prompts of one kind share a history file, every pinned prompt of the
// menu (docs/interface.md) has a kind of its own, and any question makes a plain file name.
TEST(HistoryKind, ThePinnedPromptsHaveAKindEach) {
  EXPECT_EQ(history_kind("Enter the platform displacement in mm as follows [dispx, dispy, dispz]"),
            "platform_displacement");
  EXPECT_EQ(history_kind("Enter the platform x rotation in radians"), "platform_x_rotation");
  EXPECT_EQ(history_kind("Enter the platform z rotation in radians"), "platform_z_rotation");
  EXPECT_EQ(history_kind("Enter the actuator positions in mm as follows [zb1, zb2, zb3, zb4, zb5, zb6]"),
            "actuator_positions");
  EXPECT_EQ(history_kind("Enter the number of frames"), "number_of_frames");
  EXPECT_EQ(history_kind("Enter the grid step in mm"), "grid_step");
  EXPECT_EQ(
      history_kind("Enter the actuator forces in N as functions of time t in s as follows [f1, f2, f3, f4, f5, f6]"),
      "actuator_forces");
  EXPECT_EQ(history_kind("Enter the simulation time in s"), "simulation_time");
  EXPECT_EQ(history_kind("Enter the time step in s"), "time_step");
  EXPECT_EQ(history_kind("Enter the point of the platform in mm, in platform coordinates, as follows [px, py, pz]"),
            "point_of_the_platform");
  EXPECT_EQ(history_kind("Enter the trajectory file"), "trajectory_file");
}

TEST(HistoryKind, AnyQuestionIsAPlainFileName) {
  EXPECT_EQ(history_kind(""), "answers");
  EXPECT_EQ(history_kind("../../etc/passwd"), "etc_passwd");
  EXPECT_EQ(history_kind("Ünïcode? Yes!"), "n_code_yes");
  const std::string long_kind = history_kind(std::string(500, 'a'));
  EXPECT_EQ(long_kind, std::string(48, 'a'));
}

TEST(HistoryDirectory, FollowsTheXdgRules) {
  const char* saved_state = std::getenv("XDG_STATE_HOME");
  const char* saved_home = std::getenv("HOME");
  const std::string state = saved_state ? saved_state : "", home = saved_home ? saved_home : "";
  ::setenv("HOME", "/home/ana", 1);
  ::setenv("XDG_STATE_HOME", "/var/state", 1);
  EXPECT_EQ(history_directory(), "/var/state/hexaglide");
  ::setenv("XDG_STATE_HOME", "relative/state", 1);  // not absolute: ignored (XDG)
  EXPECT_EQ(history_directory(), "/home/ana/.local/state/hexaglide");
  ::unsetenv("XDG_STATE_HOME");
  EXPECT_EQ(history_directory(), "/home/ana/.local/state/hexaglide");
  ::unsetenv("HOME");
  EXPECT_EQ(history_directory(), "");
  if (saved_state) ::setenv("XDG_STATE_HOME", state.c_str(), 1);
  if (saved_home) ::setenv("HOME", home.c_str(), 1);
}

}  // namespace
}  // namespace hexaglide::app
