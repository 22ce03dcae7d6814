#pragma once
/// What `identify` writes (docs/interface.md "Files"): the identified robot file, the table of
/// base parameters and the picture of forces and intervals.
#include <filesystem>
#include <string>
#include <vector>

#include "commands/identification/log_file.hpp"
#include "hexaglide/identification/identification.hpp"
#include "hexaglide/render/plot.hpp"

namespace hexaglide::app {

/// The robot file `robot_file` (the thesis' robot when empty) with the dynamics of
/// `identified` written in: `platform.mass`, `platform.centre_of_mass`, `platform.inertia` and
/// each leg's `slider_mass`, `bar_mass`, `viscous_friction`, `coulomb_friction` (every other
/// key kept), numbers that read back to the same doubles.
std::string identified_robot_json(const std::filesystem::path& robot_file, const RobotParameters& identified);

/// identification.csv: parameter,identified,sd, a row per base parameter named as its
/// combination, then a row per parameter not separable with identified and sd empty.
std::string identification_csv(const IdentificationResult& result);

/// identification.png's figure: the forces of `log` (dots, each leg its colour) and those
/// `predicted` by the identified robot (black) over time; each base parameter's 95% interval
/// relative to its scale on `robot` (%, dynamic_parameter_scale).
render::PlotWithPanels identification_figure(const Robot& robot, const IdentificationResult& result, const LogFile& log,
                                             const std::vector<Vector6>& predicted);

}  // namespace hexaglide::app
