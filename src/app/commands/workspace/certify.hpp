#pragma once
/// `hexaglide certify [--max-angle RAD | --find-limit] [--region ...] [--min-bar-angle RAD]`:
/// proves, or disproves with a witness, that no direct singularity exists in the workspace
/// within a rotation-angle limit (docs/commands.md "certify").
#include <cstdint>
#include <limits>
#include <optional>

#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/certify/find_limit.hpp"
#include "input/value_checks.hpp"

namespace hexaglide::app {

/// The largest box budget `--max-boxes` takes, and the longest `--time-limit` (s).
inline constexpr std::int64_t kMaxCertifyBoxes = std::numeric_limits<int>::max();
inline constexpr double kMaxCertifyTimeLimit = 1e6;

struct CertifyCommandOptions {
  /// `--find-limit`: bisect on the angle (find_certified_limit) instead of certifying once.
  bool find_limit = false;
  /// limit.certify: what one certification proves and the budget (`--max-angle`, in (0, pi),
  /// not used by --find-limit; `--region`, default the base's box; `--min-bar-angle`, in
  /// [0, pi/2); `--max-boxes`; `--time-limit`; `--threads`); limit.tolerance: --find-limit's
  /// `--tolerance` (rad, in (0, pi)).
  LimitOptions limit;
};

/// What is wrong with `options` as the command takes them (each flag's range; the core's own
/// find_certify_option_error checks the rest), or nothing.
std::optional<OptionError> find_certify_command_error(const CertifyCommandOptions& options);

/// Runs the certifier (or the search for the limit) and prints the boxes examined, the time
/// and the answer (or the JSON object of docs/interface.md "JSON keys"), and writes certify.png.
/// Every answer is a result (status 0); bad options are InputError (status 2).
ExitStatus run_certify(const CertifyCommandOptions& options, Context& ctx);

/// `hexaglide certify`'s flags (commands/workspace/certify_cli.cpp).
Command setup_certify(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
