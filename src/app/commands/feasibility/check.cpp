#include "commands/feasibility/check.hpp"

#include <array>
#include <ostream>
#include <string>
#include <vector>

#include "commands/feasibility/check_output.hpp"
#include "commands/feasibility/retime_output.hpp"
#include "hexaglide/feasibility/retime.hpp"
#include "hexaglide/feasibility/trajectory_check.hpp"
#include "input/timed_rows.hpp"
#include "io/report_format.hpp"
#include "output/csv_rows.hpp"
#include "output/pictures.hpp"

namespace hexaglide::app {
namespace {

/// The longest trajectory checked (s): a 1 kHz log of 10 hours, 36 million samples.
constexpr double kMaxCheckedDuration = 36000.0;

/// "leg 3", "legs 1 and 2", "bar 2 and rail 3".
std::string legs_text(Limit limit, const Legs& legs) {
  if (limit == Limit::bar_rail_distance && legs.count == 2)
    return "bar " + std::to_string(legs.leg[0]) + " and rail " + std::to_string(legs.leg[1]);
  if (limit == Limit::bar_bar_distance && legs.count == 2)
    return "bars " + std::to_string(legs.leg[0]) + " and " + std::to_string(legs.leg[1]);
  std::string text = legs.count == 1 ? "leg " : "legs ";
  for (std::uint8_t i = 0; i < legs.count; ++i) {
    if (i > 0) text += i + 1 == legs.count ? " and " : ", ";
    text += std::to_string(legs.leg[i]);
  }
  return text;
}

/// What a limit's bound is, in words, for the first violation.
std::string against(const Violation& v) {
  const std::string name(limit_name(v.limit));
  const std::string of = v.use.legs.count == 0 ? "" : " of " + legs_text(v.limit, v.use.legs);
  return name + of + ": " + with_unit(v.limit, v.use.value) + " against " + with_unit(v.limit, v.use.bound);
}

void report(Context& ctx, const CheckOptions& options, std::size_t rows, double t0, double t1,
            const FeasibilityRecord& record) {
  int checked = 0;
  for (bool c : record.checked()) checked += c ? 1 : 0;
  ctx.out << "Check of " << options.trajectory.string() << ": " << rows << " rows, t = " << shortest(t0) << " to "
          << shortest(t1) << " s, " << record.samples() << " samples at most 1 ms apart, against " << checked
          << " limits.\n";
  if (const std::optional<Violation>& v = record.first_violation()) {
    ctx.out << "Not feasible: " << record.violating_samples()
            << " of the samples break a limit. The first, at t = " << shortest(v->t) << " s: " << against(*v) << ".\n";
  } else {
    ctx.out << "Feasible: every limit holds at every sample.\n";
  }
  ctx.out << "limit                  worst use   at t (s)  where\n";
  for (int k = 0; k < kLimitCount; ++k) {
    if (!record.checked()[static_cast<std::size_t>(k)]) continue;
    const Limit limit = limit_at(k);
    const WorstUse& w = record.worst()[static_cast<std::size_t>(k)];
    std::string name(limit_name(limit));
    name.resize(std::max<std::size_t>(name.size() + 1, 21), ' ');
    if (std::isnan(w.t)) {
      ctx.out << name << "        not defined at any sample\n";
      continue;
    }
    std::string use = fixed(w.use, 4), t = fixed(w.t, 3);
    ctx.out << name << std::string(use.size() < 11 ? 11 - use.size() : 0, ' ') << use
            << std::string(t.size() < 11 ? 11 - t.size() : 0, ' ') << t << "  "
            << (w.at.legs.count == 0 ? "" : legs_text(limit, w.at.legs) + ", ") << with_unit(limit, w.at.value)
            << " against " << with_unit(limit, w.at.bound) << '\n';
  }
}

nlohmann::json record_json(const FeasibilityRecord& record) {
  nlohmann::json j{{"samples", record.samples()}, {"feasible", record.feasible()}};
  if (const std::optional<Violation>& v = record.first_violation()) {
    j["first_violation"] = {{"t", v->t},
                            {"limit", limit_name(v->limit)},
                            {"legs", legs_json(v->use.legs)},
                            {"value", v->use.value},
                            {"bound", v->use.bound}};
  } else {
    j["first_violation"] = nullptr;
  }
  nlohmann::json worst = nlohmann::json::object();
  for (int k = 0; k < kLimitCount; ++k) {
    if (!record.checked()[static_cast<std::size_t>(k)]) continue;
    const WorstUse& w = record.worst()[static_cast<std::size_t>(k)];
    const std::string name(limit_name(limit_at(k)));
    if (std::isnan(w.t)) {
      worst[name] = nullptr;
      continue;
    }
    worst[name] = {{"use", w.use}, {"t", w.t}, {"legs", legs_json(w.at.legs)}};
  }
  j["worst"] = worst;
  return j;
}

}  // namespace

ExitStatus run_check(const CheckOptions& options, Context& ctx) {
  if (options.retime && !can_retime(ctx.robot))
    throw InputError(
        "check --retime: the robot file sets no limit to retime within: give actuators.max_speed, "
        "actuators.max_acceleration or actuators.max_force");
  const LimitEvaluator evaluator(ctx.robot);
  TrajectoryChecker checker(evaluator);
  // --retime needs the whole path: read (and judge) the file first, so that a file too long
  // for it is refused before anything is written; without it, the file streams.
  std::optional<PoseTrajectory> whole;
  std::optional<TimedRowReader> in;
  if (options.retime)
    whole = read_path_to_retime(options.trajectory);
  else
    in.emplace(options.trajectory, kPoseColumns, RowBounds{.min_rows = 2, .min_why = "to interpolate the motion"});
  std::vector<std::size_t> columns;  // the checked limits, in order
  for (int k = 0; k < kLimitCount; ++k)
    if (evaluator.checked()[static_cast<std::size_t>(k)]) columns.push_back(static_cast<std::size_t>(k));
  AtomicFile file = ctx.output.open("check.csv");
  BufferedWriter out(file);
  out.put("t");
  for (std::size_t k : columns) {
    out.put(',');
    out.put(limit_name(limit_at(static_cast<int>(k))));
  }
  out.put('\n');
  CsvRowWriter csv(out, columns.size() + 1);
  std::vector<double> line(columns.size() + 1);
  UseEnvelope envelope;
  TrajectorySampler::Sample sample;
  LimitUses uses;
  const auto drain = [&] {
    while (checker.next(sample, uses)) {
      line[0] = sample.t;
      for (std::size_t c = 0; c < columns.size(); ++c) line[c + 1] = uses[columns[c]].use;
      csv.add(line);
      envelope.add(sample.t, uses);
    }
  };
  double t0 = 0.0, t1 = 0.0;
  std::size_t rows = 0;
  // `where` says "FILE:LINE: " only when there is something to say: nothing is allocated per row.
  const auto push = [&](double t, const Pose& q, const auto& where) {
    if (rows++ == 0) t0 = t;
    t1 = t;
    if (t1 - t0 > kMaxCheckedDuration)
      throw InputError(where() + "the trajectory lasts more than " + shortest(kMaxCheckedDuration) +
                       " s (10 hours, 36 million samples at 1 ms, the most check takes); nothing written");
    checker.push(t, q);
    drain();
  };
  if (whole) {
    for (std::size_t k = 0; k < whole->t.size(); ++k)
      push(whole->t[k], whole->q[k],
           [&] { return options.trajectory.string() + ":" + std::to_string(whole->lines[k]) + ": "; });
  } else {
    std::array<double, 7> row{};
    while (in->next(row)) push(row[0], Pose(Eigen::Map<const Vector6>(row.data() + 1)), [&] { return in->where(); });
  }
  checker.finish();
  drain();
  csv.finish();
  out.flush();
  file.commit();
  const FeasibilityRecord& record = checker.record();
  if (!ctx.common.no_images)
    write_png(ctx, "check.png",
              renderer(ctx).draw_plot(check_plot(options.trajectory.filename().string(), envelope, record)));

  nlohmann::json j = record_json(record);
  std::optional<RetimeReport> retimed;
  if (options.retime) {
    retimed = retime_and_report(ctx, *whole, evaluator);
    j["retimed"] = retimed->retimed;
    j["not_retimed"] = retimed->not_retimed;
  }
  if (ctx.common.json) {
    j["files"] = ctx.output.written();
    ctx.out << j.dump(2) << '\n';
  } else {
    report(ctx, options, rows, t0, t1, record);
    if (retimed) ctx.out << retimed->text;
  }
  return ExitStatus::ok;
}

}  // namespace hexaglide::app
