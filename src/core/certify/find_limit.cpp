// find_certified_limit: bisection on the rotation-angle limit, each step one certification.
#include "hexaglide/certify/find_limit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace hexaglide {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

LimitResult find_certified_limit(const Robot& robot, const LimitOptions& options, const ProgressSink& progress) {
  if (!(options.tolerance > 0.0 && options.tolerance < std::numbers::pi))
    throw std::invalid_argument("the tolerance must be in (0, pi) rad, got " + std::to_string(options.tolerance));
  CertifyOptions base = options.certify;
  base.max_angle = std::numbers::pi / 6.0;
  if (std::optional<std::string> e = find_certify_option_error(base)) throw std::invalid_argument(*e);

  const Clock::time_point start = Clock::now();
  LimitResult out;
  // lo: the largest angle certified; hi: the smallest singular angle; open: the smallest angle
  // whose certification stayed undecided (nothing proven either way there).
  double lo = 0.0, hi = std::numbers::pi, open = std::numbers::pi;
  // The thesis' claim (pi/6) first: it is where the question starts.
  double angle = std::numbers::pi / 6.0;
  bool have_last_certified = false;
  for (int step = 0; step < 64; ++step) {
    const double left = options.certify.time_limit - seconds_since(start);
    const std::int64_t boxes_left = options.certify.max_boxes - out.boxes;
    if (!(left > 0.0) || boxes_left <= 0) {
      out.note = "the budget ran out";
      break;
    }
    CertifyOptions c = base;
    c.max_angle = angle;
    c.time_limit = left;
    c.max_boxes = boxes_left;
    c.seed = base.seed + static_cast<std::uint64_t>(step);
    CertifyResult r = certify_no_direct_singularity(robot, c, progress);
    out.boxes += r.stats.boxes;
    LimitStep s{angle, r.answer, r.stats.boxes, r.seconds, r.singular_segment ? r.singular_segment->angle : 0.0};
    out.steps.push_back(s);
    bool keep = !have_last_certified;
    if (r.answer == CertifyAnswer::certified) {
      lo = std::max(lo, angle);
      out.certified_angle = lo;
      keep = true;
      have_last_certified = true;
    } else if (r.answer == CertifyAnswer::singular) {
      if (r.witness->is_reference) {
        out.witness = r.witness;
        out.singular_segment = r.singular_segment;
        out.note = r.note;
        out.last = std::move(r);
        break;
      }
      if (r.singular_segment->angle < hi) {
        hi = r.singular_segment->angle;
        out.witness = r.witness;
        out.singular_segment = r.singular_segment;
      }
    } else {
      if (r.out_of_budget) {
        out.note = "the budget ran out";
        if (keep) out.last = std::move(r);
        break;
      }
      open = std::min(open, angle);
    }
    if (keep) out.last = std::move(r);
    if (out.singular_segment && hi - lo <= options.tolerance) {
      out.converged = true;
      break;
    }
    // The next limit: just under the singular angle (so that one more certification closes the
    // interval), below an undecided limit, or, with no singularity yet, halfway to pi.
    const double upper = std::min(hi, open);
    double next = out.singular_segment ? hi - 0.9 * options.tolerance : 0.5 * (lo + upper);
    if (next >= open || next <= lo) next = 0.5 * (lo + upper);
    if (!(upper - lo > 1e-6)) {
      out.note = "undecided boxes stayed just above the certified angle";
      break;
    }
    angle = next;
  }
  out.seconds = seconds_since(start);
  return out;
}

}  // namespace hexaglide
