#pragma once
/// The progress of a long run on standard error at a terminal (docs/interface.md "Progress"):
/// what is being done, how far, the time so far and an estimate of the time left, in one line
/// redrawn in place and erased at the end, so that the report that follows starts clean.
/// Nothing when standard error is not a terminal, nor with --json.
#include <functional>
#include <iosfwd>
#include <string>

#include "context.hpp"
#include "hexaglide/model/progress.hpp"

namespace hexaglide::app {

/// Seconds since some fixed instant: the steady clock's, or a test's own.
using SecondsClock = std::function<double()>;

/// The steady clock in seconds.
double steady_seconds();

/// "0.4 s", "12 s", "3 min 05 s", "2 h 07 min": a duration as the line shows it.
std::string duration_text(double seconds);

/// The line's text for `p`, `elapsed` seconds into the run and `stage_elapsed` seconds into
/// this `what`: "workspace: grid columns 1200/30000 (4%), 1.2 s, about 28 s left". No estimate
/// while nothing is done or the total is not known (`p.total` 0: "..., box 12000, 3.2 s").
std::string progress_text(const Progress& p, double elapsed, double stage_elapsed);

/// One progress line. Used from one thread at a time (the core reports from the calling thread).
class ProgressLine {
 public:
  /// First drawn this long into the run (a quick run shows nothing), then at most every kRedraw.
  static constexpr double kQuiet = 0.5;
  static constexpr double kRedraw = 0.1;
  /// Longest text drawn: a wrapped line could not be redrawn in place.
  static constexpr std::size_t kMaxWidth = 79;

  /// On ctx.err when it is a terminal and the run is not --json.
  explicit ProgressLine(const Context& ctx);
  /// On `err` when `shown`, timed by `clock`.
  ProgressLine(std::ostream& err, bool shown, SecondsClock clock = steady_seconds);
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine();

  /// Redraws the line with `p` (when it is time to).
  void update(const Progress& p);
  /// A sink that updates this line; empty when the line is not shown, so that the core does
  /// not even call it.
  ProgressSink sink();
  /// Erases the line, if drawn (before the report, a warning, the end).
  void clear();

 private:
  std::ostream& err_;
  bool shown_;
  SecondsClock clock_;
  double start_;
  double stage_start_;
  double last_draw_ = 0.0;
  bool drawn_ = false;
  bool staged_ = false;  ///< a stage has begun
  std::string stage_;    ///< the `what` of the stage being timed
  std::int64_t stage_done_ = 0;
};

}  // namespace hexaglide::app
