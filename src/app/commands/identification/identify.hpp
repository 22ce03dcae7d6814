#pragma once
/// `hexaglide identify`: the masses and friction of the robot from a logged motion, an
/// excitation trajectory worth logging (--plan), and the log a robot would give (--simulate)
/// (docs/interface.md "identify", docs/model.md "Identification: masses and friction from a
/// logged motion").
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/identification/excitation.hpp"
#include "hexaglide/identification/log_motion.hpp"

namespace hexaglide::app {

/// The longest --plan (s): its trajectory at the plan's 1 kHz is as long as `id` reads
/// (kMaxTrajectorySamples).
inline constexpr double kMaxExcitationDuration = 999.0;
/// The most harmonics --harmonics takes (12 (K - 1) coefficients to choose).
inline constexpr int kMaxExcitationHarmonics = 20;
/// The most candidates --evaluations lets the plan judge (about 10 ms each).
inline constexpr int kMaxExcitationEvaluations = 100000;

struct IdentifyOptions {
  std::filesystem::path log;              ///< --log FILE: the log to identify from
  std::filesystem::path validate;         ///< --validate FILE: a log to check the identified robot on (optional)
  std::string parameters;                 ///< --parameters LIST as typed; empty: all 34
  double cutoff = kDefaultReadingCutoff;  ///< --cutoff HZ: the readings' filter
  std::optional<double> plan;             ///< --plan T (s)
  int harmonics = kDefaultExcitationHarmonics;
  int evaluations = ExcitationOptions{}.max_evaluations;  ///< --evaluations N: the plan's budget
  std::filesystem::path simulate;                         ///< --simulate TRUE_ROBOT
  std::filesystem::path trajectory;                       ///< --trajectory FILE (with --simulate)
  double noise = 0.0;                                     ///< --noise N: the forces' standard deviation (N)
  std::uint32_t seed = 1;                                 ///< --seed S: of --simulate's noise and --plan's search
};

/// Bad flags: not exactly one of --log, --plan, --simulate; flags of another mode; --plan not
/// in (0, kMaxExcitationDuration]; --harmonics not in 2..kMaxExcitationHarmonics; --evaluations
/// not in 1..kMaxExcitationEvaluations; --noise
/// below 0; --cutoff not above 0. Nothing when they are fine.
std::optional<std::string> find_identify_error(const IdentifyOptions& options);

/// Runs the mode chosen. Identification writes identified_robot.json, identification.csv and
/// identification.png; --plan excitation.csv; --simulate log.csv. Bad input is InputError
/// (status 2, nothing written); readings the robot cannot reach, a pose of --trajectory the
/// true robot cannot reach, identified values that make no robot, no excitation within the
/// limits: status 1, nothing written.
ExitStatus run_identify(const IdentifyOptions& options, Context& ctx);

/// `hexaglide identify`'s flags (commands/identification/identify_cli.cpp).
Command setup_identify(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
