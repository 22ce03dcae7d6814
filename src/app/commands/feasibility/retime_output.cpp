#include "commands/feasibility/retime_output.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "commands/feasibility/check_output.hpp"
#include "hexaglide/feasibility/retime.hpp"
#include "input/timed_rows.hpp"
#include "io/report_format.hpp"
#include "output/csv_rows.hpp"
#include "output/pictures.hpp"

namespace hexaglide::app {
namespace {

/// Most rows `check --retime` takes: the path and its grid are held in memory.
constexpr std::size_t kMaxRetimeRows = 100'000;

std::string_view fault_reason(RetimeFault fault) {
  switch (fault) {
    case RetimeFault::none: return "none";
    case RetimeFault::impassable: return "impassable";
    case RetimeFault::stuck: return "stuck";
    case RetimeFault::unresolved: return "unresolved";
    case RetimeFault::too_long: return "too_long";
  }
  return "unknown";
}

/// "1 round", "3 rounds".
std::string rounds(int n) { return std::to_string(n) + (n == 1 ? " round" : " rounds"); }

std::string binding_text(const CheckedLimits& binding) {
  std::string text;
  for (Limit l : kRetimedLimits) {
    if (!binding[static_cast<std::size_t>(l)]) continue;
    if (!text.empty()) text += ", ";
    text += limit_name(l);
  }
  return text.empty() ? "none" : text;
}

void write_retimed(Context& ctx, const Retimed& r) {
  AtomicFile file = ctx.output.open("retimed.csv");
  BufferedWriter out(file);
  out.put("t,x,y,z,rx,ry,rz\n");
  CsvRowWriter csv(out, 7);
  std::array<double, 7> row{};
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    row[0] = r.t[k];
    for (int c = 0; c < 6; ++c) row[static_cast<std::size_t>(c) + 1] = r.q[k][c];
    csv.add(row);
  }
  csv.finish();
  out.flush();
  file.commit();
}

/// check_retime.png: the retimed path speed against s, in black over the speed each limit alone
/// allows (in the limit's colour), and under the axis a row per limit marking where it binds.
/// Cut at 2.5 times the result's speed at its 90th percentile: where the path rests the path
/// speed soars (its sliders barely move), and a curve's peak there would flatten the rest.
render::Plot retime_plot(const std::string& name, const Retimed& r) {
  render::Plot plot;
  plot.title =
      "Retiming of " + name + ": " + rounded(r.original_duration, 3) + " s to " + rounded(r.duration, 3) + " s";
  plot.x_label = "s (the time of the original trajectory, s)";
  plot.y_label = "path speed ds/dt (1: the original's)";
  plot.legend = render::Plot::Corner::outside_right;
  const bool dots = r.s.size() <= 60;
  std::vector<double> speeds(r.s_dot);
  std::sort(speeds.begin(), speeds.end());
  const double typical = speeds.empty() ? 1.0 : speeds[speeds.size() * 9 / 10];
  const double cut = typical > 0.0 ? 2.5 * typical : 1.0;
  const auto clipped = [cut](double v) { return v <= cut ? v : std::numeric_limits<double>::quiet_NaN(); };
  for (std::size_t k = 0; k < kRetimedLimits.size(); ++k) {
    const Limit limit = kRetimedLimits[k];
    render::Series s;
    s.name = "allowed by " + std::string(limit_name(limit)) + " alone";
    s.colour = limit_colour(limit);
    s.markers = dots;
    bool any = false;
    for (std::size_t j = 0; j < r.s.size(); ++j) {
      const double v = r.speed_allowed_by[k][j];
      if (std::isnan(v)) continue;
      s.x.push_back(r.s[j]);
      // Past the cut a gap (NaN), so that the curve leaves the picture where it goes up.
      s.y.push_back(clipped(v));
      any = any || v <= cut;
    }
    if (any) plot.series.push_back(std::move(s));
  }
  // Where each limit binds: a row of its own under the axis's 0.
  double row = -0.04 * cut;
  for (std::size_t k = 0; k < kRetimedLimits.size(); ++k) {
    const Limit limit = kRetimedLimits[k];
    if (!r.binding[static_cast<std::size_t>(limit)]) continue;
    render::Series bound{
        std::string(limit_name(limit)) + " binds (its row below 0)", {}, {}, limit_colour(limit), false, true, 2.5};
    bool was = false;
    for (std::size_t j = 0; j < r.s.size(); ++j)
      add_to_stretches(bound, r.s[j], row, (r.binding_at[j] >> static_cast<unsigned>(limit)) & 1u, was);
    plot.series.push_back(std::move(bound));
    row -= 0.04 * cut;
  }
  render::Series result{"the retimed motion", r.s, {}, render::Rgb{20, 20, 20}, dots, true, 1.6};
  for (double v : r.s_dot) result.y.push_back(clipped(v));
  plot.series.push_back(std::move(result));
  // Not drawn: takes the axis to the cut.
  plot.series.push_back({"", {r.s.front()}, {cut}, std::nullopt, false, false});
  return plot;
}

}  // namespace

PoseTrajectory read_path_to_retime(const std::filesystem::path& file) {
  return read_pose_trajectory(file, {.min_rows = 2,
                                     .min_why = "to interpolate the motion",
                                     .max_rows = kMaxRetimeRows,
                                     .max_why = ": --retime holds the path in memory"});
}

RetimeReport retime_and_report(Context& ctx, const PoseTrajectory& tr, const LimitEvaluator& evaluator) {
  const std::filesystem::path& file = tr.file;
  RetimeOptions options;
  options.speeds_allowed = !ctx.common.no_images;
  const Retimed r = retime(evaluator, tr.t, tr.q, options);
  RetimeReport report;
  if (!r.retimed()) {
    const LimitUse& u = r.fault_use;
    report.retimed = nullptr;
    report.not_retimed = {{"reason", fault_reason(r.fault)}, {"s", r.fault_s},   {"limit", limit_name(r.fault_limit)},
                          {"legs", legs_json(u.legs)},       {"value", u.value}, {"bound", u.bound}};
    const std::string where = "at s = " + rounded(r.fault_s, 4) + " s of the path";
    const std::string figures = with_unit(r.fault_limit, u.value) + " against " + with_unit(r.fault_limit, u.bound);
    switch (r.fault) {
      case RetimeFault::impassable:
        report.text = "Not retimed: " + where + " the pose itself breaks " + std::string(limit_name(r.fault_limit)) +
                      " (" + figures + "), which no speed can pass.\n";
        break;
      case RetimeFault::too_long:
        report.text = "Not retimed: within these limits the motion would last " + significant(u.value, 6) +
                      " s, longer than " + significant(u.bound, 6) + " s.\n";
        break;
      case RetimeFault::stuck:
        report.text = "Not retimed: " + where + " no speed passes: holding the platform there at rest needs " +
                      figures + (r.fault_limit == Limit::motor_torque ? " of a motor" : " of an actuator") +
                      " (at rest the rails' friction is 0), more than its " +
                      (r.fault_limit == Limit::motor_torque ? "drives.max_torque" : "max_force") + ".\n";
        break;
      default:
        report.text = "Not retimed: after " + rounds(r.refinements) + " of refinement the result still breaks " +
                      std::string(limit_name(r.fault_limit)) + " " + where + " (" + figures + ").\n";
    }
    return report;
  }
  write_retimed(ctx, r);
  if (!ctx.common.no_images)
    write_png(ctx, "check_retime.png", renderer(ctx).draw_plot(retime_plot(file.filename().string(), r)));
  nlohmann::json binding = nlohmann::json::array();
  for (Limit l : kRetimedLimits)
    if (r.binding[static_cast<std::size_t>(l)]) binding.push_back(limit_name(l));
  report.retimed = {{"duration", r.duration},
                    {"original_duration", r.original_duration},
                    {"grid_duration", r.grid_duration},
                    {"binding", binding},
                    {"samples", r.t.size()},
                    {"grid_points", r.s.size()},
                    {"refinements", r.refinements},
                    {"starts_at_rest", r.starts_at_rest},
                    {"ends_at_rest", r.ends_at_rest}};
  report.not_retimed = nullptr;
  report.text = std::string(r.starts_at_rest && r.ends_at_rest ? "Retimed from rest to rest: "
                                                               : "Retimed, no faster than the input at its ends: ") +
                rounded(r.original_duration, 4) + " s become " + rounded(r.duration, 4) +
                " s (time-optimal on a grid of " + std::to_string(r.s.size()) + " points, " + rounds(r.refinements) +
                " of refinement); binding: " + binding_text(r.binding) + ". Re-checked at its " +
                std::to_string(r.t.size()) +
                " rows, every input row among them, at most 1 ms apart: every limit holds.\n";
  return report;
}

}  // namespace hexaglide::app
