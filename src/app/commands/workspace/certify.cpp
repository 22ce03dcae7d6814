#include "commands/workspace/certify.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>

#include "hexaglide/render/certify_map.hpp"
#include "io/report_format.hpp"
#include "output/pictures.hpp"
#include "output/progress_line.hpp"

namespace hexaglide::app {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

/// "0.3261 rad (18.68 deg)": an angle that bounds nothing (a pose's own), to nearest.
std::string angle_text(double rad) { return fixed(rad, 4) + " rad (" + fixed(rad / kDegree, 2) + " deg)"; }

/// `rad` in degrees, as a double on `side` of the exact value: computed in long double (x86-64's
/// 64-bit significand: three roundings of 2^-64 relative, for pi, 180 / pi and the product),
/// widened by 4 of its ulps towards that side, then rounded to a double towards it.
double degrees_bound(double rad, BoundSide side) {
  const bool down = side == BoundSide::lower;
  long double deg = static_cast<long double>(rad) * (180.0L / std::numbers::pi_v<long double>);
  for (int k = 0; k < 4; ++k) deg = std::nextafter(deg, down ? -HUGE_VALL : HUGE_VALL);
  double d = static_cast<double>(deg);
  if (down ? d > deg : d < deg) d = std::nextafter(d, down ? -HUGE_VAL : HUGE_VAL);
  return d;
}

/// A proven bound on a rotation angle, "0.3238 rad (18.55 deg)", each figure rounded to its
/// side (fixed_bound).
std::string bound_text(double rad, BoundSide side) {
  return fixed_bound(rad, 4, side) + " rad (" + fixed_bound(degrees_bound(rad, side), 2, side) + " deg)";
}

/// The side of the first singular angle that a limit certified at with `answer` is proven to
/// lie on: CERTIFIED, every angle up to it is free (a lower bound); SINGULAR, a singularity
/// lies at an angle up to it (an upper bound); UNKNOWN proves nothing.
std::optional<BoundSide> proven_side(CertifyAnswer answer) {
  switch (answer) {
    case CertifyAnswer::certified: return BoundSide::lower;
    case CertifyAnswer::singular: return BoundSide::upper;
    case CertifyAnswer::unknown: break;
  }
  return std::nullopt;
}

/// A limit found by --find-limit's bisection, with the degrees: rounded to its proven side,
/// else to nearest.
std::string limit_text(double rad, CertifyAnswer answer) {
  const std::optional<BoundSide> side = proven_side(answer);
  return side ? bound_text(rad, *side) : angle_text(rad);
}

/// The same in rad alone, for the picture's subtitle: "0.3238 rad".
std::string limit_rad(double rad, CertifyAnswer answer) {
  const std::optional<BoundSide> side = proven_side(answer);
  return (side ? fixed_bound(rad, 4, *side) : fixed(rad, 4)) + " rad";
}

/// A limit the user gave (`--max-angle`, `--min-bar-angle`) as typed: the shortest text that
/// reads back as exactly the limit certified ("0.3", "pi/6"), so that nothing is rounded.
std::string given_text(double rad) { return typed_angle(rad) + " rad"; }

/// A length as typed when it is short (100, -12.5), else to 2 decimals (830.52).
std::string length_text(double mm) {
  const std::string s = shortest(mm);
  return s.size() <= 8 ? s : fixed(mm, 2);
}

std::string region_text(const CertifyRegion& r) {
  return "x from " + length_text(r.x.lower) + " to " + length_text(r.x.upper) + " mm, y from " +
         length_text(r.y.lower) + " to " + length_text(r.y.upper) + " mm";
}

std::string sign_word(double v) { return v > 0 ? "positive" : "negative"; }

/// "[a, b] mm^3" with 6 significant digits.
std::string det_range_text(const Range& r) {
  char text[96];
  std::snprintf(text, sizeof text, "[%.6g, %.6g] mm^3", r.lower, r.upper);
  return text;
}

void print_counts(std::ostream& out, const CertifyResult& r) {
  const CertifyStatistics& s = r.stats;
  out << "Boxes: " << s.boxes << " examined in " << fixed(r.seconds, 2) << " s (" << s.certified << " certified, "
      << s.outside << " outside the workspace, " << s.undecided << " undecided, " << s.unexamined
      << " not examined; signs told by the regularity test " << s.by_regularity << ", by the determinant's bound "
      << s.by_mean_value << "; " << s.samples << " random poses tried first)\n";
}

void print_witness(std::ostream& out, const CertifyWitness& w, const char* indent) {
  out << indent << "witness pose " << describe_pose(w.pose) << "\n"
      << indent << "every digit, for --pose: " << typed(std::span(w.pose.data(), 6)) << "\n"
      << indent << "the witness pose's own rotation angle " << angle_text(w.angle) << "; det(Phi_q) in "
      << det_range_text(w.det_phi_q);
  if (w.is_reference)
    out << " (contains 0)\n";
  else
    out << " (" << sign_word(w.det_phi_q.lower) << "), scaled det " << w.scaled_det_phi_q << "\n";
}

/// The proof of a singular answer: the segment, its ends to every digit, their det ranges.
void print_segment(std::ostream& out, const CertifySegment& g, const char* indent) {
  out << indent << "singular segment: every pose on it is inside the workspace (proven over " << g.boxes
      << (g.boxes == 1 ? " box" : " boxes") << "), and det(Phi_q) has opposite signs at its ends, so it vanishes "
      << "between them\n"
      << indent << "  from " << describe_pose(g.from) << ", det(Phi_q) in " << det_range_text(g.det_from) << "\n"
      << indent << "  to   " << describe_pose(g.to) << ", det(Phi_q) in " << det_range_text(g.det_to) << "\n"
      << indent << "  every digit, for --pose: " << typed(std::span(g.from.data(), 6)) << " and "
      << typed(std::span(g.to.data(), 6)) << "\n"
      << indent << "  (straight in x, y, z and the Gibbs vector, from " << typed(std::span(g.gibbs_from.data(), 3))
      << " to " << typed(std::span(g.gibbs_to.data(), 3)) << "); largest rotation angle on it at most "
      << bound_text(g.angle, BoundSide::upper) << " (the proven bound; the witness pose's own angle is not)\n";
}

/// `limit`: how the certification's limit is printed (given_text or limit_text).
void print_answer(std::ostream& out, const CertifyResult& r, const std::string& limit) {
  out << "Answer: ";
  switch (r.answer) {
    case CertifyAnswer::certified:
      out << "CERTIFIED: no direct singularity. det(Phi_q) is " << sign_word(r.reference_det.lower)
          << ", as at the reference pose, at every pose of the workspace with C in the region and a rotation angle "
             "of at most "
          << limit << " (proof, docs/commands.md \"certify\")\n";
      break;
    case CertifyAnswer::singular:
      out << "SINGULAR: "
          << (r.witness->is_reference ? r.note
                                      : "a direct singularity within the limit is proven: a pose of the workspace "
                                        "has det(Phi_q) of the other sign than the reference pose (another assembly "
                                        "mode), and on a segment of the workspace det(Phi_q) changes sign")
          << "\n";
      print_witness(out, *r.witness, "  ");
      print_segment(out, *r.singular_segment, "  ");
      break;
    case CertifyAnswer::unknown:
      out << "UNKNOWN: " << r.note << " (" << r.stats.undecided << " undecided, " << r.stats.unexamined
          << " not examined); raise --time-limit or --max-boxes, or shrink --region\n";
      if (r.witness) print_witness(out, *r.witness, "  ");
      break;
  }
}

/// certify.png of `r` (the last certification), the singular segment (else the witness) marked;
/// `limit` is r.max_angle as the report prints it (rad).
void write_picture(Context& ctx, const CertifyResult& r, const std::optional<CertifyWitness>& witness,
                   const std::optional<CertifySegment>& segment, const std::string& title, const std::string& limit) {
  render::CertifyMap map;
  map.title = title;
  map.subtitle = std::string(describe(r.answer)) + " at " + limit + ": ";
  if (r.stats.boxes == 0 && r.witness && !r.witness->is_reference)
    map.subtitle += "witness found among the " + std::to_string(r.stats.samples) + " random poses tried first, " +
                    fixed(r.seconds, 1) + " s (no box examined)";
  else
    map.subtitle += std::to_string(r.stats.boxes) + " boxes, " + fixed(r.seconds, 1) + " s; " +
                    std::to_string(r.stats.certified) + " certified, " + std::to_string(r.stats.outside) +
                    " outside, " + std::to_string(r.stats.undecided) + " undecided, " +
                    std::to_string(r.stats.unexamined) + " not examined";
  map.region = r.region;
  map.tiles = r.tiles;
  if (segment) {
    map.witness_xy = Vector2(segment->from[0], segment->from[1]);
    map.witness_label = "singular, angles <= " + fixed_bound(segment->angle, 4, BoundSide::upper) + " rad";
    map.witness_legend = "singular segment (proven)";
  } else if (witness) {
    map.witness_xy = Vector2(witness->pose[0], witness->pose[1]);
  }
  write_png(ctx, "certify.png", renderer(ctx).draw_certify_map(ctx.robot, map));
}

nlohmann::json witness_json(const std::optional<CertifyWitness>& w) { return w ? to_json(w->pose) : nlohmann::json(); }

/// The witness pose's own rotation angle (JSON `witness_pose_angle`): not `witness_angle`, the
/// segment's, which is the bound.
nlohmann::json witness_pose_angle_json(const std::optional<CertifyWitness>& w) {
  return w ? nlohmann::json(w->angle) : nlohmann::json();
}

nlohmann::json segment_json(const std::optional<CertifySegment>& g) {
  if (!g) return nlohmann::json();
  return {{"from", to_json(g->from)},
          {"to", to_json(g->to)},
          {"from_gibbs", {g->gibbs_from.x(), g->gibbs_from.y(), g->gibbs_from.z()}},
          {"to_gibbs", {g->gibbs_to.x(), g->gibbs_to.y(), g->gibbs_to.z()}},
          {"angle", g->angle},
          {"det_from", {g->det_from.lower, g->det_from.upper}},
          {"det_to", {g->det_to.lower, g->det_to.upper}}};
}

nlohmann::json region_json(const CertifyRegion& r) {
  return {{"x", {r.x.lower, r.x.upper}}, {"y", {r.y.lower, r.y.upper}}};
}

ExitStatus run_once(const CertifyCommandOptions& options, Context& ctx) {
  const CertifyResult r = [&] {
    ProgressLine line(ctx);  // erased before the report
    return certify_no_direct_singularity(ctx.robot, options.limit.certify, line.sink());
  }();
  const std::string limit = given_text(r.max_angle);
  if (!ctx.common.json) {
    ctx.out << "Certifying that det(Phi_q) does not vanish in the workspace with the rotation angle at most " << limit
            << ", C in " << region_text(r.region);
    if (r.min_bar_angle > 0) ctx.out << ", every bar at least " << given_text(r.min_bar_angle) << " from horizontal";
    ctx.out << "\nReference pose: det(Phi_q) in " << det_range_text(r.reference_det) << "\n";
    print_counts(ctx.out, r);
    print_answer(ctx.out, r, limit);
  }
  if (!ctx.common.no_images)
    write_picture(ctx, r, r.witness, r.singular_segment,
                  "certify: rotation angle up to " + limit + ", boxes projected on (x, y)", limit);
  if (ctx.common.json) {
    nlohmann::json j{{"answer", describe(r.answer)},
                     {"max_angle", r.max_angle},
                     {"boxes", r.stats.boxes},
                     {"witness_pose", witness_json(r.witness)},
                     {"witness_pose_angle", witness_pose_angle_json(r.witness)},
                     {"singular_segment", segment_json(r.singular_segment)},
                     {"seconds", r.seconds},
                     {"region", region_json(r.region)},
                     {"min_bar_angle", r.min_bar_angle},
                     {"undecided", r.stats.undecided},
                     {"unexamined", r.stats.unexamined},
                     {"files", ctx.output.written()}};
    ctx.out << j.dump(2) << '\n';
  }
  return ExitStatus::ok;
}

ExitStatus run_search(const CertifyCommandOptions& options, Context& ctx) {
  const LimitResult r = [&] {
    ProgressLine line(ctx);  // each angle tried, its boxes; erased before the report
    return find_certified_limit(ctx.robot, options.limit, line.sink());
  }();
  const CertifyResult& last = r.last;
  if (!ctx.common.json) {
    ctx.out << "Searching the largest rotation angle free of direct singularities, C in " << region_text(last.region);
    if (last.min_bar_angle > 0)
      ctx.out << ", every bar at least " << given_text(last.min_bar_angle) << " from horizontal";
    ctx.out << " (to " << fixed(options.limit.tolerance, 4) << " rad)\n";
    int n = 0;
    for (const LimitStep& s : r.steps) {
      ctx.out << "  step " << ++n << ": limit " << limit_text(s.max_angle, s.answer) << ": " << describe(s.answer);
      if (s.answer == CertifyAnswer::singular)
        ctx.out << " (a singular segment at angles up to " << fixed_bound(s.singular_angle, 4, BoundSide::upper)
                << " rad)";
      ctx.out << ", " << s.boxes << " boxes, " << fixed(s.seconds, 2) << " s\n";
    }
    ctx.out << "Boxes: " << r.boxes << " examined in " << fixed(r.seconds, 2) << " s\n";
    if (r.certified_angle)
      ctx.out << "Certified angle: " << bound_text(*r.certified_angle, BoundSide::lower)
              << ": every rotation up to it is proven free of direct singularities\n";
    else
      ctx.out << "Certified angle: none\n";
    if (r.singular_segment) {
      ctx.out << "Singular angle:  " << bound_text(r.singular_segment->angle, BoundSide::upper)
              << (r.witness->is_reference ? ": beside the reference pose itself\n"
                                          : ": a direct singularity is proven on a segment of the workspace with "
                                            "rotation angles up to it (the segment's angle, JSON witness_angle; the "
                                            "witness pose's own is JSON witness_pose_angle)\n");
      print_witness(ctx.out, *r.witness, "  ");
      print_segment(ctx.out, *r.singular_segment, "  ");
    } else {
      ctx.out << "Singular angle:  none proven\n";
    }
    if (r.certified_angle && r.singular_segment)
      ctx.out << "Interval: [" << fixed_bound(*r.certified_angle, 4, BoundSide::lower) << ", "
              << fixed_bound(r.singular_segment->angle, 4, BoundSide::upper) << "] rad, at most "
              << fixed_bound(std::nextafter(r.singular_segment->angle - *r.certified_angle, HUGE_VAL), 4,
                             BoundSide::upper)
              << " rad wide\n";
    if (!r.note.empty()) ctx.out << "Note: " << r.note << "\n";
  }
  if (!ctx.common.no_images)
    write_picture(ctx, last, r.witness, r.singular_segment,
                  "certify --find-limit: the last certification's boxes on (x, y) and the singularity",
                  limit_rad(last.max_angle, last.answer));
  if (ctx.common.json) {
    nlohmann::json j{
        {"answer", describe(r.certified_angle ? CertifyAnswer::certified : last.answer)},
        {"max_angle", r.certified_angle.value_or(last.max_angle)},
        {"boxes", r.boxes},
        {"witness_pose", witness_json(r.witness)},
        {"witness_pose_angle", witness_pose_angle_json(r.witness)},
        {"certified_angle", r.certified_angle ? nlohmann::json(*r.certified_angle) : nlohmann::json()},
        {"singular_segment", segment_json(r.singular_segment)},
        {"witness_angle", r.singular_segment ? nlohmann::json(r.singular_segment->angle) : nlohmann::json()},
        {"seconds", r.seconds},
        {"converged", r.converged},
        {"region", region_json(last.region)},
        {"min_bar_angle", last.min_bar_angle},
        {"files", ctx.output.written()}};
    ctx.out << j.dump(2) << '\n';
  }
  return ExitStatus::ok;
}

}  // namespace

std::optional<OptionError> find_certify_command_error(const CertifyCommandOptions& options) {
  constexpr double pi = std::numbers::pi;
  const CertifyOptions& c = options.limit.certify;
  if (auto e = check_interval("max-angle", c.max_angle, 0.0, true, pi, true, "(0, pi) rad")) return e;
  if (auto e = check_interval("tolerance", options.limit.tolerance, 0.0, true, pi, true, "(0, pi) rad")) return e;
  if (auto e = check_interval("min-bar-angle", c.min_bar_angle, 0.0, false, pi / 2.0, true, "[0, pi/2) rad")) return e;
  if (c.region) {
    CertifyOptions region_only;
    region_only.region = c.region;
    if (std::optional<std::string> e = find_certify_option_error(region_only)) return OptionError{"region", *e, ""};
  }
  if (auto e = check_count("max-boxes", c.max_boxes, 1, kMaxCertifyBoxes)) return e;
  if (auto e = check_positive("time-limit", c.time_limit, kMaxCertifyTimeLimit)) return e;
  return check_count("threads", c.threads, 0, kMaxCertifyThreads);
}

ExitStatus run_certify(const CertifyCommandOptions& options, Context& ctx) {
  throw_if_invalid(find_certify_command_error(options));
  // The rest of the core's options (their defaults, for the command line).
  if (std::optional<std::string> e = find_certify_option_error(options.limit.certify)) throw InputError(*e);
  if (std::optional<std::string> e = find_certify_robot_error(ctx.robot)) throw InputError(*e);
  return options.find_limit ? run_search(options, ctx) : run_once(options, ctx);
}

}  // namespace hexaglide::app
