#include "input/value_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "input/values.hpp"
#include "io/report_format.hpp"

namespace hexaglide::app {
namespace {

/// A value as a message shows it.
std::string shown(double v) { return significant(v); }

OptionError error_of(std::string_view option, std::string problem, double value) {
  return OptionError{std::string(option), std::move(problem), shown(value)};
}

}  // namespace

std::string describe_value(const OptionError& e, std::string_view typed) {
  if (e.value.empty()) return e.problem;
  return e.problem + ", got " + std::string(e.quote_typed && !typed.empty() ? typed : std::string_view(e.value));
}

std::string describe(const OptionError& e, std::string_view typed) {
  if (e.option.empty()) return describe_value(e, typed);
  return "--" + e.option + ": " + describe_value(e, typed);
}

void throw_if_invalid(const std::optional<OptionError>& error) {
  if (error) throw OptionInputError(*error);
}

std::optional<OptionError> check_positive(std::string_view option, double value, double max) {
  if (!(value > 0.0)) return error_of(option, "must be positive", value);
  if (!(value <= max)) return error_of(option, "must be at most " + shown(max), value);
  return std::nullopt;
}

std::optional<OptionError> check_nonnegative(std::string_view option, double value, double max) {
  if (!(value >= 0.0)) return error_of(option, "must not be negative", value);
  if (!(value <= max)) return error_of(option, "must be at most " + shown(max), value);
  return std::nullopt;
}

std::optional<OptionError> check_count(std::string_view option, long long value, long long min, long long max) {
  if (value < min || value > max)
    return error_of(option, "must be from " + std::to_string(min) + " to " + std::to_string(max),
                    static_cast<double>(value));
  return std::nullopt;
}

std::optional<OptionError> check_interval(std::string_view option, double value, double min, bool min_open, double max,
                                          bool max_open, std::string_view interval) {
  const bool above_min = min_open ? value > min : value >= min;
  const bool below_max = max_open ? value < max : value <= max;
  if (above_min && below_max) return std::nullopt;
  OptionError e = error_of(option, "must be in " + std::string(interval), value);
  e.quote_typed = true;
  return e;
}

long long parse_whole(std::string_view text) {
  const double v = parse_scalar(text);
  if (v != std::floor(v)) throw ValueError("must be a whole number, got " + shown(v));
  // 2^63 is exactly representable; every double at or above it is out of range.
  constexpr double kLimit = 9223372036854775808.0;
  if (v >= kLimit) return std::numeric_limits<long long>::max();
  if (v < -kLimit) return std::numeric_limits<long long>::min();
  return static_cast<long long>(v);
}

int parse_int(std::string_view text) {
  return static_cast<int>(
      std::clamp<long long>(parse_whole(text), std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
}

}  // namespace hexaglide::app
