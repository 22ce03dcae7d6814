#include "output/progress_line.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "output/interrupt_cleanup.hpp"

namespace hexaglide::app {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string duration_text(double seconds) {
  char text[32];
  const double s = std::max(seconds, 0.0);
  if (s < 9.95) {
    std::snprintf(text, sizeof text, "%.1f s", s);
  } else if (s < 59.5) {
    std::snprintf(text, sizeof text, "%.0f s", s);
  } else if (s < 3600.0 - 0.5) {
    const long whole = std::lround(s);
    std::snprintf(text, sizeof text, "%ld min %02ld s", whole / 60, whole % 60);
  } else {
    const long minutes = std::lround(s / 60.0);
    std::snprintf(text, sizeof text, "%ld h %02ld min", minutes / 60, minutes % 60);
  }
  return text;
}

std::string progress_text(const Progress& p, double elapsed, double stage_elapsed) {
  std::string s(p.what);
  s += ' ';
  s += std::to_string(p.done);
  if (p.total > 0) {
    s += '/';
    s += std::to_string(p.total);
    s += " (" + std::to_string(static_cast<int>(100.0 * static_cast<double>(p.done) / static_cast<double>(p.total))) +
         "%)";
  }
  s += ", " + duration_text(elapsed);
  // The rate of this stage so far, extrapolated to its end.
  if (p.total > 0 && p.done > 0 && p.done <= p.total && stage_elapsed > 0.0)
    s += ", about " +
         duration_text(stage_elapsed * static_cast<double>(p.total - p.done) / static_cast<double>(p.done)) + " left";
  return s;
}

ProgressLine::ProgressLine(const Context& ctx) : ProgressLine(ctx.err, ctx.err_is_terminal && !ctx.common.json) {}

ProgressLine::ProgressLine(std::ostream& err, bool shown, SecondsClock clock)
    : err_(err), shown_(shown), clock_(std::move(clock)), start_(clock_()), stage_start_(start_) {}

ProgressLine::~ProgressLine() {
  try {
    clear();
  } catch (...) {  // a stream that throws: nothing more can be said on it
  }
}

void ProgressLine::update(const Progress& p) {
  if (!shown_) return;
  const double now = clock_();
  // A new stage (another what, or a count that starts again) is timed from here; the first
  // from the line's start, when the work began.
  if (!staged_ || p.what != stage_ || p.done < stage_done_) {
    if (staged_) stage_start_ = now;
    staged_ = true;
    stage_.assign(p.what);
  }
  stage_done_ = p.done;
  if (drawn_ ? now - last_draw_ < kRedraw : now - start_ < kQuiet) return;
  std::string text = progress_text(p, now - start_, now - stage_start_);
  if (text.size() > kMaxWidth) text.resize(kMaxWidth);
  // An interruption meanwhile erases the line before the process ends (interrupt_cleanup.hpp).
  mark_progress_line(true);
  err_ << '\r' << text << "\033[K" << std::flush;
  drawn_ = true;
  last_draw_ = now;
}

ProgressSink ProgressLine::sink() {
  if (!shown_) return {};
  return [this](const Progress& p) { update(p); };
}

void ProgressLine::clear() {
  if (!drawn_) return;
  drawn_ = false;
  err_ << "\r\033[K" << std::flush;
  mark_progress_line(false);
}

}  // namespace hexaglide::app
