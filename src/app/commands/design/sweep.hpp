#pragma once
/// `hexaglide sweep SPEC [--jobs N] [--shard K/N] | --merge CSV...`: a design study over robot
/// parameters (docs/interface.md "Design studies"; docs/commands.md "sweep").
#include <filesystem>
#include <optional>
#include <vector>

#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"
#include "input/value_checks.hpp"

namespace hexaglide::app {

/// Most worker threads `--jobs` takes.
inline constexpr int kMaxSweepJobs = 256;

struct SweepOptions {
  std::filesystem::path spec;                ///< SPEC (with a study)
  int jobs = 0;                              ///< `--jobs`: worker threads, 0: one per core
  int shard = 1, shards = 1;                 ///< `--shard K/N`: the K-th of N parts (1-based)
  bool sharded = false;                      ///< `--shard` was given: the CSV starts with its comment
  std::vector<std::filesystem::path> merge;  ///< `--merge CSV...`: the shards' CSVs to join
};

/// What is wrong with `options` (the jobs, the shard), or nothing.
std::optional<OptionError> find_sweep_option_error(const SweepOptions& options);

/// Reads SPEC, computes every design of the shard (design d belongs to shard d mod N + 1) on
/// `jobs` threads, writes sweep.csv (a shard's starts with its comment line) and sweep.png
/// (unless --no-images; never for a shard, whose picture the merge draws), and reports the
/// designs and how many failed. With `merge`, joins the shards' CSVs instead: every shard 1..N
/// once, each design once, into the sweep.csv a single run writes (a missing shard, or CSVs of
/// different studies: status 2, named), and its picture. A picture that cannot be made or
/// written is status 3 after the report, the CSV written and kept.
ExitStatus run_sweep(const SweepOptions& options, Context& ctx);

/// `hexaglide sweep`'s flags (commands/design/sweep_cli.cpp).
Command setup_sweep(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
