// The progress line (output/progress_line.hpp): its durations, its text, and when it is drawn
// and erased, timed by a clock the test sets (no sleeping).
#include "output/progress_line.hpp"

#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace hexaglide::app {
namespace {

constexpr std::string_view kErase = "\r\033[K";

TEST(ProgressLine, DurationsInTheUnitThatReadsAtAGlance) {
  EXPECT_EQ(duration_text(0.0), "0.0 s");
  EXPECT_EQ(duration_text(0.42), "0.4 s");
  EXPECT_EQ(duration_text(9.9), "9.9 s");
  EXPECT_EQ(duration_text(12.3), "12 s");
  EXPECT_EQ(duration_text(59.4), "59 s");
  EXPECT_EQ(duration_text(185.0), "3 min 05 s");   // 3 * 60 + 5
  EXPECT_EQ(duration_text(7620.0), "2 h 07 min");  // 127 min
  EXPECT_EQ(duration_text(-1.0), "0.0 s");
}

TEST(ProgressLine, TheTextSaysHowFarAndEstimatesTheTimeLeftFromTheRateSoFar) {
  // 1200 of 30000 in 1.2 s: 28800 more at 1000 a second.
  EXPECT_EQ(progress_text({"workspace: grid columns", 1200, 30000}, 1.2, 1.2),
            "workspace: grid columns 1200/30000 (4%), 1.2 s, about 29 s left");
  // The estimate is of the stage: 3 of 4 in its last 30 s of 100 s, 1 more takes 10 s.
  EXPECT_EQ(progress_text({"sweep: designs", 3, 4}, 100.0, 30.0),
            "sweep: designs 3/4 (75%), 1 min 40 s, about 10 s left");
  // Nothing done yet, or no total known: no estimate.
  EXPECT_EQ(progress_text({"frames", 0, 60}, 0.7, 0.7), "frames 0/60 (0%), 0.7 s");
  EXPECT_EQ(progress_text({"certify, angle 0.5236 rad: box", 12000, 0}, 3.2, 3.2),
            "certify, angle 0.5236 rad: box 12000, 3.2 s");
}

/// A line on a string stream, timed by `now`.
struct TimedLine {
  double now = 100.0;
  std::ostringstream err;
  ProgressLine line{err, true, [this] { return now; }};
};

TEST(ProgressLine, FirstDrawnHalfASecondInThenAtMostTenTimesASecondAndErasedAtTheEnd) {
  TimedLine t;
  t.now += 0.4;
  t.line.update({"frames", 1, 10});
  EXPECT_EQ(t.err.str(), "") << "a run shorter than half a second shows nothing";
  t.now += 0.2;  // 0.6 s in
  t.line.update({"frames", 2, 10});
  // 2 frames in the 0.6 s since the stage began: 8 more take 2.4 s.
  const std::string first = "\rframes 2/10 (20%), 0.6 s, about 2.4 s left\033[K";
  EXPECT_EQ(t.err.str(), first);
  t.now += 0.05;
  t.line.update({"frames", 3, 10});
  EXPECT_EQ(t.err.str(), first) << "not redrawn within a tenth of a second";
  t.now += 0.06;
  t.line.update({"frames", 4, 10});
  const std::string second = "\rframes 4/10 (40%), 0.7 s, about 1.1 s left\033[K";
  EXPECT_EQ(t.err.str(), first + second);
  t.line.clear();
  EXPECT_EQ(t.err.str(), first + second + std::string(kErase));
  t.line.clear();
  EXPECT_EQ(t.err.str(), first + second + std::string(kErase)) << "erased once";
}

TEST(ProgressLine, ANewStageIsTimedFromItsStart) {
  TimedLine t;
  t.line.update({"certify, angle 0.5236 rad: box", 0, 0});
  t.now += 10.0;
  t.line.update({"fk --all: boxes", 0, 100});
  t.now += 2.0;
  t.line.update({"fk --all: boxes", 50, 100});
  // 50 in the stage's 2 s, not in the run's 12 s: 50 more take 2 s.
  EXPECT_NE(t.err.str().find("fk --all: boxes 50/100 (50%), 12 s, about 2.0 s left"), std::string::npos) << t.err.str();
}

TEST(ProgressLine, ALineTooLongForATerminalIsCutSoThatItStaysOneRow) {
  TimedLine t;
  t.now += 1.0;
  t.line.update({std::string(200, 'x'), 1, 2});
  EXPECT_EQ(t.err.str(), "\r" + std::string(ProgressLine::kMaxWidth, 'x') + "\033[K");
}

TEST(ProgressLine, NotShownItWritesNothingAndItsSinkIsEmpty) {
  std::ostringstream err;
  double now = 0.0;
  {
    ProgressLine line(err, false, [&] { return now; });
    EXPECT_FALSE(line.sink());
    now = 5.0;
    line.update({"frames", 1, 2});
    line.clear();
  }
  EXPECT_EQ(err.str(), "");
}

TEST(ProgressLine, ItsSinkDrawsAndItsEndErases) {
  std::ostringstream err;
  double now = 0.0;
  {
    ProgressLine line(err, true, [&] { return now; });
    const ProgressSink sink = line.sink();
    ASSERT_TRUE(sink);
    now = 1.0;
    sink({"workspace: grid columns", 1, 4});
    EXPECT_EQ(err.str(), "\rworkspace: grid columns 1/4 (25%), 1.0 s, about 3.0 s left\033[K");
  }
  EXPECT_TRUE(err.str().ends_with(kErase)) << "the destructor erases the line";
}

}  // namespace
}  // namespace hexaglide::app
