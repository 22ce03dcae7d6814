#pragma once
/// How the core writes a number into a message.
#include <string>

namespace hexaglide::detail {

/// A value in a message: four significant digits ("0.5236", "1e-05"), not std::to_string's six
/// decimals, which print a small moment as 0.000000.
std::string short_text(double value);

/// A count held in a double (grid columns) in a message: every digit up to 1e15 ("318615591",
/// not "318615591.000000" nor "3.186e+08"), short_text beyond.
std::string count_text(double value);

}  // namespace hexaglide::detail
