#pragma once
/// The known name closest to a mistyped one, for "did you mean --pose?" (docs/interface.md
/// "Exit status": a mistyped flag or subcommand is bad input that names the closest one).
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace hexaglide::app {

/// The number of single-character insertions, deletions, substitutions and swaps of two
/// neighbours that turn `a` into `b` (the optimal string alignment distance).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The name of `known` fewest edits away from `typed`, if at most a third of its characters
/// (at least one) must change: a typo, not another word. Ties go to the first.
std::optional<std::string> closest_name(std::string_view typed, std::span<const std::string> known);

}  // namespace hexaglide::app
