// Progress on long work (docs/interface.md "Progress"): at a terminal a long run says on
// standard error what it is doing, how far it has got and the time left, in one line redrawn
// in place and erased before the report; piped, or with --json, nothing of it; Ctrl-C erases
// it as the run ends.
#include <signal.h>

#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "run.hpp"
#include "terminal.hpp"

namespace hexaglide::app::testing {
namespace {

constexpr std::string_view kErase = "\r\x1b[K";
/// A workspace grid step whose grid takes well over the half second before the line is first
/// drawn: about 1.8 s here at 1 mm (0.8 s at 1.5 mm, too close), and under the sanitizers,
/// which make each grid point several times slower, at 2 mm.
#ifdef HEXAGLIDE_TESTS_SANITIZED
constexpr std::string_view kFineStep = "2";
#else
constexpr std::string_view kFineStep = "1";
#endif
constexpr std::string_view kMenuPrompt = "Choose an option: ";
constexpr std::string_view kStepPrompt = "Enter the grid step in mm [10]: ";
constexpr std::string_view kRotationPrompts[] = {
    "Enter the platform x rotation in radians [0]: ", "Enter the platform y rotation in radians [0]: ",
    "Enter the platform z rotation in radians [0]: "};

/// Whether the last progress line `what` on `screen` is erased before `after` (the text that
/// follows it).
bool erased_before(const std::string& screen, std::string_view what, std::string_view after) {
  const std::size_t last = screen.rfind(what);
  if (last == std::string::npos) return false;
  const std::size_t erase = screen.find(kErase, last), next = screen.find(after, last);
  return erase != std::string::npos && (after.empty() || (next != std::string::npos && erase < next));
}

TEST(ProgressE2e, TheMenusWorkspaceAtAFineStepShowsHowFarItIsAndErasesItBeforeTheReport) {
  TempDir dir;
  Terminal t(dir, "-o out --no-images");
  ASSERT_TRUE(t.started());
  ASSERT_TRUE(t.answer(kMenuPrompt, "5\r")) << t.screen();
  for (const std::string_view prompt : kRotationPrompts) ASSERT_TRUE(t.answer(prompt, "\r")) << t.screen();
  ASSERT_TRUE(t.answer(kStepPrompt, std::string(kFineStep) + "\r")) << t.screen();
  // The rows done of the grid's, the time so far and the time left, redrawn in place.
  ASSERT_TRUE(t.wait_for("\rworkspace: grid rows ")) << t.screen();
  ASSERT_TRUE(t.wait_for(" left\x1b[K")) << t.screen();
  ASSERT_TRUE(t.wait_for("Wrote out/workspace.ply")) << t.screen();
  ASSERT_TRUE(t.answer(kMenuPrompt, "0\r")) << t.screen();
  EXPECT_EQ(t.exit_status(), 0) << t.screen();
  EXPECT_TRUE(erased_before(t.screen(), "workspace: grid rows ", "Wrote out/workspace.ply")) << t.screen();
}

TEST(ProgressE2e, PipedOrWithJsonTheSameRunShowsNone) {
  TempDir dir;
  const Outcome piped = run(dir, "-o out --no-images", "5\n\n\n\n" + std::string(kFineStep) + "\n0\n");
  ASSERT_EQ(piped.status, 0) << piped.err;
  ASSERT_NE(piped.out.find("grid step = " + std::string(kFineStep) + " mm"), std::string::npos) << piped.out;
  for (const std::string* s : {&piped.out, &piped.err}) {
    EXPECT_EQ(s->find("grid rows"), std::string::npos) << *s;
    EXPECT_EQ(s->find('\r'), std::string::npos) << *s;
    EXPECT_EQ(s->find('\x1b'), std::string::npos) << *s;
  }
  // With --json at a terminal: standard error is the terminal, and still nothing.
  Terminal t(dir, "workspace --step " + std::string(kFineStep) + " --no-images --json -o out");
  ASSERT_TRUE(t.started());
  ASSERT_TRUE(t.wait_for("\"points\": ")) << t.screen();
  EXPECT_EQ(t.exit_status(), 0) << t.screen();
  EXPECT_EQ(t.screen().find("grid rows"), std::string::npos) << t.screen();
  EXPECT_EQ(t.screen().find('\x1b'), std::string::npos) << t.screen();
}

TEST(ProgressE2e, CtrlCDuringTheFramesErasesTheLineAsTheRunEnds) {
  TempDir dir;
  Terminal t(dir, "video --frames 2000 --width 64 --height 48 -o out");
  ASSERT_TRUE(t.started());
  ASSERT_TRUE(t.wait_for("\rvideo: frames ")) << t.screen();
  t.type("\x03");
  EXPECT_EQ(t.exit_status(), 128 + SIGINT) << t.screen();
  EXPECT_TRUE(erased_before(t.screen(), "video: frames ", "")) << t.screen();
  // Nothing drawn after the erase: the shell's prompt comes on a clean line.
  EXPECT_TRUE(t.screen().ends_with(kErase)) << t.screen();
}

}  // namespace
}  // namespace hexaglide::app::testing
