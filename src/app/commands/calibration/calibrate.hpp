#pragma once
/// `hexaglide calibrate`: the robot as built from measured static poses, the poses worth
/// measuring (--plan), and what an instrument would measure (--simulate) (docs/interface.md
/// "Subcommands", docs/model.md "Calibration: the geometry from measurements",
/// docs/calibration.md).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/calibration/calibration.hpp"

namespace hexaglide::app {

struct CalibrateOptions {
  std::filesystem::path measurements;  ///< the measurements to calibrate from
  std::filesystem::path validate;      ///< measurements to check the result on (optional)
  std::filesystem::path prior;         ///< JSON: prior standard deviations by group or name
  std::optional<int> plan;             ///< --plan N
  std::filesystem::path simulate;      ///< --simulate TRUE_ROBOT
  std::filesystem::path poses;         ///< --poses FILE (with --simulate)
  std::string parameters;              ///< --parameters LIST as typed; empty: the defaults
  MeasurementNoise noise;
  std::uint32_t seed = 1;
};

/// Bad flags: not exactly one of --measurements, --plan, --simulate; --simulate without
/// --poses; a noise not above 0. Nothing when they are fine.
std::optional<std::string> find_calibrate_error(const CalibrateOptions& options);

/// Runs the mode chosen. Calibration writes calibrated_robot.json, calibration.csv and
/// calibration.png; --plan calibration_poses.csv; --simulate measurements.csv. Bad input is
/// InputError (status 2, nothing written); a pose in --poses the true robot cannot reach, or
/// readings without a pose, status 1.
ExitStatus run_calibrate(const CalibrateOptions& options, Context& ctx);

/// `hexaglide calibrate`'s flags (commands/calibration/calibrate_cli.cpp).
Command setup_calibrate(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
