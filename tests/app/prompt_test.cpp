// The menu's reading at a terminal (re-ask) and piped (echo, stop), in-process.
#include <gtest/gtest.h>

#include <sstream>

#include "menu.hpp"
#include "input/values.hpp"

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

}  // namespace
}  // namespace hexaglide::app
