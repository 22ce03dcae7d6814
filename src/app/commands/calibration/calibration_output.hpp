#pragma once
/// What `calibrate` writes (docs/interface.md "Files"): the calibrated robot file, the table
/// of parameters and the picture of residuals and changes.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "context.hpp"
#include "hexaglide/calibration/calibration.hpp"
#include "hexaglide/render/plot.hpp"

namespace hexaglide::app {

/// The robot file `robot_file` (the thesis' robot when empty) with `legs` holding every leg's
/// geometry of `identified` (each leg's other keys kept): numbers written so that they read
/// back to the same doubles, so that the file loads back to exactly `identified`'s legs.
std::string calibrated_robot_json(const std::filesystem::path& robot_file, const RobotParameters& identified);

/// calibration.csv: parameter,nominal,identified,sd (sd empty for one left at nominal).
std::string calibration_csv(const CalibrationResult& result);

/// calibration.png's figure: each measurement's residual before and after (log scale), and
/// each parameter's change with its 95% interval (mm; the rails' slopes in mrad).
render::PlotWithPanels calibration_figure(const CalibrationResult& result);

}  // namespace hexaglide::app
