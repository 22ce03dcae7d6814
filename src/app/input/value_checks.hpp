#pragma once
/// The checks of option values that every command's find_..._error is made of (so the
/// command line, the menu and a library caller all meet the same bounds and messages), and
/// the error they give: which option, what is wrong, the value refused.
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "exit_status.hpp"

namespace hexaglide::app {

/// What is wrong with one option of a command's options.
struct OptionError {
  /// Its flag's name without the dashes: "step" for --step; empty for an error of several
  /// options together, which `problem` names.
  std::string option;
  std::string problem;  ///< what is wrong: "must be at most 1000"
  /// The value refused, as the check writes it ("2000", six significant digits); empty:
  /// `problem` says it all.
  std::string value;
  /// Quote the value as the user typed it instead, where the command line or the menu knows
  /// it: an angle typed as "pi/2" is refused as "pi/2" (check_interval).
  bool quote_typed = false;
};

/// "must be at most 1000, got 2000": the problem and the value (`typed` instead of e.value
/// for quote_typed, when not empty), as a prompt shows it.
std::string describe_value(const OptionError& e, std::string_view typed = {});
/// "--step: must be at most 1000, got 2000" (without an option: describe_value).
std::string describe(const OptionError& e, std::string_view typed = {});

/// What a command's run function throws for what its options' find_..._error found, or for
/// a value it can refuse only once it computes (a grid too fine for memory, a file that is no
/// trajectory, a force not finite at some t): bad input (status 2) that still knows the
/// option, so that the command line can quote the flag as it was typed and the menu can say it
/// without a flag and ask that option's question again (docs/interface.md "The menu").
class OptionInputError : public InputError {
 public:
  /// what() is describe(e).
  explicit OptionInputError(OptionError e) : InputError(describe(e)), error(std::move(e)) {}
  /// what() is `command_line_message`, the command line's own wording (it may name several
  /// flags); e.problem says the same without flags, for the menu.
  OptionInputError(OptionError e, const std::string& command_line_message)
      : InputError(command_line_message), error(std::move(e)) {}
  OptionError error;
};

/// Throws OptionInputError when there is an error.
void throw_if_invalid(const std::optional<OptionError>& error);

/// `value` of `option` in (0, max]: "must be positive" or "must be at most MAX".
std::optional<OptionError> check_positive(std::string_view option, double value, double max);
/// In [0, max]: "must not be negative" or "must be at most MAX".
std::optional<OptionError> check_nonnegative(std::string_view option, double value, double max);
/// In [min, max]: "must be from MIN to MAX".
std::optional<OptionError> check_count(std::string_view option, long long value, long long min, long long max);
/// In the interval from `min` to `max`, each end open or closed, which `interval` names as
/// the message shows it ("(0, pi) rad"): "must be in (0, pi) rad", quoting the value typed.
std::optional<OptionError> check_interval(std::string_view option, double value, double min, bool min_open, double max,
                                          bool max_open, std::string_view interval);

/// A whole number (parse_scalar, so "1e3" is 1000); ValueError "must be a whole number, got
/// 2.5". One beyond the range of long long is saturated (every count's check refuses it).
long long parse_whole(std::string_view text);
/// The same as an int, saturated to int's range.
int parse_int(std::string_view text);

}  // namespace hexaglide::app
