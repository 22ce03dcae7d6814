#pragma once
/// Range checks on top of the value parser, shared by the flags and the menu's prompts.
/// Each throws ValueError with what is wrong, e.g. "must be positive, got -1".
#include <string_view>

namespace hexaglide::app {

/// A value (parse_scalar) in (0, max].
double parse_positive(std::string_view text, double max);

/// A whole number (parse_scalar, so "1e3" is 1000) in [min, max].
int parse_count(std::string_view text, int min, int max);

}  // namespace hexaglide::app
