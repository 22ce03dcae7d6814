#pragma once
/// `hexaglide accuracy --tolerances FILE [--orientation R3] [--step MM]`: the pose error that the
/// machine's tolerances buy over a constant-orientation workspace (docs/accuracy.md).
#include <filesystem>
#include <optional>
#include <string>

#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/calibration/accuracy.hpp"
#include "input/value_checks.hpp"

namespace hexaglide::app {

struct AccuracyOptions {
  std::filesystem::path tolerances;       ///< `--tolerances FILE` (docs/interface.md "Robot parameters")
  Vector3 orientation = Vector3::Zero();  ///< `--orientation`: rx, ry, rz (rad)
  double step = 10.0;                     ///< `--step`: the workspace grid's step (mm)
};

/// The tolerances by group, "bar_length 0.05 mm (6), rail_point 0.1 to 0.3 mm (12)": each
/// group's range of standard deviations and how many parameters it has.
std::string tolerances_text(const Tolerances& tolerances);

/// What is wrong with `options` (the step), or nothing.
std::optional<OptionError> find_accuracy_option_error(const AccuracyOptions& options);

/// Reads the tolerances, maps the pose error (map_accuracy), prints the RMS and worst figures,
/// the parameters that dominate and the Monte Carlo check of the linearisation (or the JSON
/// object of docs/interface.md), and writes accuracy.csv and accuracy.png (unless --no-images).
/// A bad tolerances file or step is status 2 before anything is written; an orientation at which
/// nothing is reachable is status 1. A robot of its own legs, tilted rails too, is mapped as built.
ExitStatus run_accuracy(const AccuracyOptions& options, Context& ctx);

/// The picture: position RMS over x-y sections at a few heights (commands/calibration/accuracy_picture.cpp).
void write_accuracy_picture(Context& ctx, const AccuracyMap& map, const Tolerances& tolerances);

/// `hexaglide accuracy`'s flags (commands/calibration/accuracy_cli.cpp).
Command setup_accuracy(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
