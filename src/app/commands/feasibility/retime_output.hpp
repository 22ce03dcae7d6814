#pragma once
/// `check --retime`: the retiming of the checked trajectory's path (hexaglide/feasibility/
/// retime.hpp), its files (retimed.csv, check_retime.png) and what the report and the JSON say
/// of it (docs/interface.md "Subcommands", "JSON keys").
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "context.hpp"
#include "hexaglide/feasibility/limits.hpp"
#include "input/timed_rows.hpp"

namespace hexaglide::app {

/// What the report prints after the check's verdict, and the JSON key `retimed` (null when the
/// path was not retimed; then `not_retimed` says why).
struct RetimeReport {
  std::string text;
  nlohmann::json retimed;
  nlohmann::json not_retimed;
};

/// The trajectory `file` read whole, as --retime takes it: 2 to 100,000 rows (the path and its
/// grid are held in memory), with the one trajectory reader's checks (InputError).
PoseTrajectory read_path_to_retime(const std::filesystem::path& file);

/// Retimes the path of `trajectory` within the robot's speed, acceleration and force limits;
/// writes retimed.csv and check_retime.png when it could. Precondition: can_retime(ctx.robot).
RetimeReport retime_and_report(Context& ctx, const PoseTrajectory& trajectory, const LimitEvaluator& evaluator);

}  // namespace hexaglide::app
