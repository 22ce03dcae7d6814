#pragma once
/// `hexaglide singularities [--max-angle RAD] [--step MM]`: the singularity scan over the
/// workspace and every orientation with a rotation up to the angle (thesis section 7.2's claim,
/// checked; include/hexaglide/workspace/singularity_scan.hpp).
#include <numbers>
#include <optional>

#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/workspace/singularity_scan.hpp"
#include "input/value_checks.hpp"

namespace hexaglide::app {

/// The largest rotation angle the scan takes (rad): a half turn about any axis reaches every
/// orientation.
inline constexpr double kMaxScanAngle = std::numbers::pi;

struct SingularitiesOptions {
  /// `--max-angle` (rad, in (0, kMaxScanAngle]) and `--step` (mm, at most kMaxWorkspaceStep);
  /// the rest of the scan as the core's defaults.
  SingularityScanOptions scan;
};

/// What is wrong with `options` (the angle, the step), or nothing.
std::optional<OptionError> find_singularities_option_error(const SingularitiesOptions& options);

/// Runs scan_singularities and prints the worst condition number and smallest |det| of the
/// scaled Phi_q found with their poses, whether the thesis' claim holds at max_angle, and the
/// first singular angle found (or the JSON object of docs/interface.md). A max angle outside
/// (0, pi] or a step that makes no grid is bad input (status 2); nothing reachable at the
/// level orientation is status 1. A singular pose found is a result (status 0).
ExitStatus run_singularities(const SingularitiesOptions& options, Context& ctx);

/// `hexaglide singularities`' flags (commands/workspace/singularities_cli.cpp).
Command setup_singularities(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
