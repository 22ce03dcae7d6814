// `hexaglide sweep SPEC [--jobs N] [--shard K/N] | --merge CSV...`.
#include <charconv>

#include <CLI/CLI.hpp>

#include "commands/design/sweep.hpp"
#include "commands/flags.hpp"

namespace hexaglide::app {
namespace {

/// "K/N" as two whole numbers, or InputError naming --shard.
std::pair<int, int> shard_flag(const std::string& text) {
  const std::size_t slash = text.find('/');
  int k = 0, n = 0;
  const auto whole = [](std::string_view s, int& v) {
    const auto [at, error] = std::from_chars(s.data(), s.data() + s.size(), v);
    return !s.empty() && error == std::errc() && at == s.data() + s.size();
  };
  if (slash == std::string::npos || !whole(std::string_view(text).substr(0, slash), k) ||
      !whole(std::string_view(text).substr(slash + 1), n))
    throw InputError("--shard: expected K/N (the K-th of N parts, 1 <= K <= N), got '" + text + "'");
  return {k, n};
}

}  // namespace

Command setup_sweep(const AddSubcommand& add_subcommand) {
  struct Flags {
    std::string spec, shard;
    TextFlag jobs;
    std::vector<std::string> merge;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = add_subcommand("sweep",
                                 "A design study: the figures of every design SPEC (JSON) describes, robot-file keys "
                                 "varied over lists, ranges or a Latin hypercube; writes sweep.csv and sweep.png");
  CLI::Option* spec = sub->add_option("SPEC", f->spec, "The study's JSON file (docs/interface.md \"Design studies\")")
                          ->type_name("FILE");
  add_text_flag(sub, "--jobs", f->jobs,
                "Worker threads, 1 to " + std::to_string(kMaxSweepJobs) + "; default one per core", "N");
  CLI::Option* shard =
      add_text_option(sub, "--shard", f->shard,
                      "Only the K-th of N disjoint parts of the designs (design d is part "
                      "d mod N + 1); its sweep.csv starts with '# shard K/N', and it draws no sweep.png (the "
                      "merge does)",
                      "K/N");
  CLI::Option* merge =
      sub->add_option("--merge", f->merge, "Join the sweep.csv of every shard into the sweep.csv one run writes")
          ->type_name("CSV");
  excludes(merge, spec);
  excludes(merge, shard);
  excludes(merge, f->jobs.option);
  return {sub, [f, spec, merge](Context& ctx) {
            SweepOptions o;
            if (merge->count() == 0 && spec->count() == 0)
              throw InputError("sweep: give a SPEC (the study's JSON file), or --merge and the shards' CSVs");
            o.spec = f->spec;
            o.jobs = int_flag(f->jobs, o.jobs);
            if (f->jobs.option->count() > 0 && o.jobs < 1)
              throw InputError("--jobs: must be from 1 to " + std::to_string(kMaxSweepJobs) + ", got " + f->jobs.text);
            if (!f->shard.empty()) {
              std::tie(o.shard, o.shards) = shard_flag(f->shard);
              o.sharded = true;
            }
            for (const std::string& m : f->merge) o.merge.emplace_back(m);
            return run_sweep(o, ctx);
          }};
}

}  // namespace hexaglide::app
