#pragma once
/// `--tolerances FILE` (docs/interface.md "Robot parameters"): the standard deviations of the
/// machine-as-built parameters, by group or by name.
#include <filesystem>
#include <string_view>

#include "hexaglide/calibration/accuracy.hpp"

namespace hexaglide::io {

/// Tolerances from JSON text: an object whose keys are a group ("bar_length": every leg's), a
/// leg's group ("legs.3.rail_point": both of its components) or a parameter's name
/// ("legs.3.bar_length", "legs.1.rail_point.x"), each a standard deviation (mm; rad for
/// rail_direction) that is finite and >= 0; a leg's group overrides the group, a name both.
/// The parameters come in parameters_of's order, those of standard deviation 0 left out.
/// Throws InputError naming `source` and the key: text that is not JSON, not an object, an
/// unknown key, a value that is not a number, negative or not finite, or nothing positive.
Tolerances parse_tolerances(std::string_view json_text, std::string_view source);

/// The same from a file; a missing or unreadable file is an InputError too.
Tolerances load_tolerances(const std::filesystem::path& file);

}  // namespace hexaglide::io
