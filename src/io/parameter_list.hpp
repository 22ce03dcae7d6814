#pragma once
/// `calibrate --parameters LIST` and `identify --parameters LIST` (docs/interface.md), and the
/// Python module's `parameters`.
#include <string_view>
#include <vector>

#include "hexaglide/calibration/geometry_parameters.hpp"

namespace hexaglide::io {

/// The parameters of a list of group names and single names (docs/model.md "The machine as
/// built"), comma-separated, in the catalogue's order. InputError naming what is unknown.
std::vector<GeometryParameter> parse_parameter_list(std::string_view list);

/// The indices of theta (hexaglide/identification/dynamic_parameters.hpp) a list of names and
/// groups selects (dynamic_parameters_selected_by: "platform", "platform.inertia", "friction",
/// "bar_mass", "legs.3", "legs.3.slider_mass"), comma-separated, in the catalogue's order.
/// InputError naming what is unknown.
std::vector<int> parse_dynamic_parameter_list(std::string_view list);

}  // namespace hexaglide::io
