#include "commands/design/sweep.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <mutex>
#include <ostream>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "commands/design/sweep_csv.hpp"
#include "commands/design/sweep_design.hpp"
#include "commands/design/sweep_picture.hpp"
#include "commands/design/sweep_spec.hpp"
#include "io/report_format.hpp"
#include "output/pictures.hpp"
#include "output/progress_line.hpp"

namespace hexaglide::app {
namespace {

namespace fs = std::filesystem;

/// A study's table, as sweep.csv holds it.
struct Study {
  std::vector<std::string> columns;  ///< design, the varied keys, the figures, error
  std::vector<SweepCsvRow> rows;     ///< in increasing design
  std::string plot_x, plot_y;
  std::size_t designs = 0;  ///< of the whole study (a shard has some of them)
};

std::string header_line(const std::vector<std::string>& columns) {
  std::string line;
  for (const std::string& c : columns) (line += line.empty() ? "" : ",") += csv_field(c);
  return line + '\n';
}

std::size_t failed_rows(const Study& s) {
  std::size_t n = 0;
  for (const SweepCsvRow& r : s.rows) n += r.cells.back().empty() ? 0 : 1;
  return n;
}

/// Writes sweep.csv, then sweep.png unless --no-images or `shard` (a shard draws nothing: the
/// merge draws the study's picture, and a cluster node need not have OSMesa). The CSV is the
/// result: a picture that cannot be made or written leaves it in place, written and announced;
/// its error is said on ctx.err and its status (3) returned, for after the report.
ExitStatus write_study(Context& ctx, const Study& study, const std::optional<ShardHeader>& shard) {
  AtomicFile file = ctx.output.open("sweep.csv");
  std::string text;
  if (shard) text += shard_comment(*shard) + '\n';
  text += header_line(study.columns);
  for (const SweepCsvRow& r : study.rows) text += csv_line(r);
  file.write(text);
  file.commit();
  if (shard || ctx.common.no_images) return ExitStatus::ok;
  try {
    write_png(ctx, "sweep.png",
              renderer(ctx).draw_plot_with_panels(sweep_figure(study.columns, study.rows, study.plot_x, study.plot_y)));
  } catch (...) {
    const ExitStatus status = status_of_current_exception(ctx.err);
    ctx.err << "sweep: " << (ctx.output.dir() / "sweep.csv").string()
            << " is written and kept; only sweep.png is missing\n";
    return status;
  }
  return ExitStatus::ok;
}

/// The designs of the shard, computed on `jobs` threads taking the next design in turn; a
/// worker's exception (a bug) stops the others at their next design and is rethrown here.
/// `progress` is told the designs done, from this thread (after each design it computes).
std::vector<DesignRow> compute_designs(const SweepSpec& spec, const std::vector<std::size_t>& designs, int jobs,
                                       const ProgressSink& progress) {
  std::vector<DesignRow> rows(designs.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto total = static_cast<std::int64_t>(designs.size());
  const auto work = [&](bool reports) {
    for (std::size_t i; (i = next++) < designs.size();) {
      try {
        rows[i] = compute_design(spec, designs[i]);
      } catch (...) {
        const std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next = designs.size();
      }
      ++done;
      if (reports && progress) progress({"sweep: designs", static_cast<std::int64_t>(done.load()), total});
    }
  };
  std::vector<std::thread> pool;
  const auto threads = static_cast<std::size_t>(std::max(1, jobs));
  for (std::size_t t = 1; t < std::min(threads, designs.size()); ++t) pool.emplace_back(work, false);
  if (progress) progress({"sweep: designs", 0, total});
  work(true);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return rows;
}

/// The report; `timing` (seconds of the whole run, and of the designs' figures alone, summed
/// over the threads) for a study computed here, not merged.
void report_study(Context& ctx, const Study& study, const std::string& what,
                  const std::optional<std::pair<double, double>>& timing = std::nullopt) {
  const std::size_t failed = failed_rows(study);
  if (ctx.common.json) {
    nlohmann::json j{{"designs", study.rows.size()}, {"failed", failed}};
    if (timing) {
      j["seconds"] = timing->first;
      j["figure_seconds"] = timing->second;
    }
    j["files"] = ctx.output.written();
    ctx.out << j.dump(2) << '\n';
    return;
  }
  ctx.out << what << ": " << study.rows.size() << (study.rows.size() == 1 ? " design" : " designs");
  if (failed > 0) ctx.out << ", " << failed << " with a reason in the column error";
  ctx.out << ".\n";
}

ExitStatus run_merge(const SweepOptions& options, Context& ctx) {
  std::vector<ShardCsv> shards;
  for (const fs::path& file : options.merge) shards.push_back(read_shard_csv(file));
  const ShardCsv& first = shards.front();
  std::map<int, fs::path> seen;
  for (std::size_t k = 0; k < shards.size(); ++k) {
    const ShardCsv& s = shards[k];
    const std::string name = options.merge[k].string();
    if (s.header.shards != first.header.shards || s.header.designs != first.header.designs ||
        s.columns != first.columns || s.header.plot_x != first.header.plot_x || s.header.plot_y != first.header.plot_y)
      throw InputError("sweep --merge: " + name + " is not a shard of the same study as " + options.merge[0].string() +
                       " (its shards, designs or columns differ)");
    if (const auto [at, inserted] = seen.emplace(s.header.shard, options.merge[k]); !inserted)
      throw InputError("sweep --merge: shard " + std::to_string(s.header.shard) + " of " +
                       std::to_string(s.header.shards) + " is given twice: " + at->second.string() + " and " + name);
  }
  std::vector<int> missing;
  for (int k = 1; k <= first.header.shards; ++k)
    if (!seen.count(k)) missing.push_back(k);
  if (!missing.empty()) {
    std::string list;
    for (std::size_t i = 0; i < missing.size(); ++i) list += (i == 0 ? "" : ", ") + std::to_string(missing[i]);
    throw InputError("sweep --merge: shard" + std::string(missing.size() == 1 ? " " : "s ") + list + " of " +
                     std::to_string(first.header.shards) + (missing.size() == 1 ? " is" : " are") + " missing");
  }
  Study study{first.columns, {}, first.header.plot_x, first.header.plot_y, first.header.designs};
  std::vector<std::optional<SweepCsvRow>> by_design(first.header.designs);
  for (const ShardCsv& s : shards)
    for (const SweepCsvRow& r : s.rows) {
      if (static_cast<int>(r.design % static_cast<std::size_t>(s.header.shards)) + 1 != s.header.shard ||
          by_design[r.design])
        throw InputError("sweep --merge: design " + std::to_string(r.design) + " is not shard " +
                         std::to_string(s.header.shard) + "'s, or is there twice");
      by_design[r.design] = r;
    }
  for (std::size_t d = 0; d < by_design.size(); ++d) {
    if (!by_design[d])
      throw InputError("sweep --merge: design " + std::to_string(d) + " is in no CSV (shard " +
                       std::to_string(d % static_cast<std::size_t>(first.header.shards) + 1) + "'s is cut short?)");
    study.rows.push_back(std::move(*by_design[d]));
  }
  const ExitStatus pictured = write_study(ctx, study, std::nullopt);
  report_study(ctx, study, "Merged " + std::to_string(shards.size()) + " shards");
  return pictured;
}

}  // namespace

std::optional<OptionError> find_sweep_option_error(const SweepOptions& o) {
  if (auto e = check_count("jobs", o.jobs, 0, kMaxSweepJobs)) return e;
  if (o.shards < 1 || o.shard < 1 || o.shard > o.shards)
    return OptionError{"shard", "must be K/N with 1 <= K <= N",
                       std::to_string(o.shard) + "/" + std::to_string(o.shards)};
  return std::nullopt;
}

ExitStatus run_sweep(const SweepOptions& options, Context& ctx) {
  throw_if_invalid(find_sweep_option_error(options));
  if (!options.merge.empty()) return run_merge(options, ctx);
  const auto start = std::chrono::steady_clock::now();
  const SweepSpec spec = read_sweep_spec(options.spec, ctx.common.robot_file);

  std::vector<std::size_t> designs;
  for (std::size_t d = static_cast<std::size_t>(options.shard - 1); d < spec.designs.size();
       d += static_cast<std::size_t>(options.shards))
    designs.push_back(d);
  const int jobs =
      options.jobs > 0 ? options.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::vector<DesignRow> computed = [&] {
    ProgressLine line(ctx);  // erased before the files are announced
    return compute_designs(spec, designs, jobs, line.sink());
  }();

  Study study;
  study.columns.emplace_back("design");
  study.columns.insert(study.columns.end(), spec.keys.begin(), spec.keys.end());
  for (const FigureColumn& c : figure_columns(spec)) study.columns.push_back(c.name);
  study.columns.emplace_back("error");
  study.plot_x = spec.plot[0];
  study.plot_y = spec.plot[1];
  study.designs = spec.designs.size();
  for (std::size_t i = 0; i < designs.size(); ++i) {
    SweepCsvRow row{designs[i], {}};
    for (double v : spec.designs[designs[i]]) row.cells.push_back(shortest(v));
    row.cells.insert(row.cells.end(), computed[i].cells.begin(), computed[i].cells.end());
    row.cells.push_back(computed[i].error);
    study.rows.push_back(std::move(row));
  }
  std::optional<ShardHeader> shard;
  if (options.sharded)
    shard = ShardHeader{options.shard, options.shards, spec.designs.size(), spec.plot[0], spec.plot[1]};
  const ExitStatus pictured = write_study(ctx, study, shard);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string what = "Sweep of " + options.spec.string();
  if (shard)
    what += ", shard " + std::to_string(options.shard) + "/" + std::to_string(options.shards) + " of " +
            std::to_string(spec.designs.size()) + " designs";
  // The threads that ran (no more than the designs), and the plural for that number.
  const std::size_t threads = std::min<std::size_t>(jobs, std::max<std::size_t>(designs.size(), 1));
  what += " (" + fixed(seconds, 2) + " s on " + std::to_string(threads) + (threads == 1 ? " thread)" : " threads)");
  double figure_seconds = 0;
  for (const DesignRow& r : computed) figure_seconds += r.figure_seconds;
  report_study(ctx, study, what, std::pair{seconds, figure_seconds});
  return pictured;
}

}  // namespace hexaglide::app
