// The value parser (docs/interface.md "What a value may be") on arbitrary bytes: scalars, vectors,
// poses, heights, the range checks and force profiles. Every input either parses or throws
// ValueError (nothing else escapes), and what parses keeps its promises: finite values, the
// same values whichever entry point reads them, counts enforced, messages short and naming a
// column inside the text.
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "input/value_checks.hpp"
#include "input/values.hpp"

namespace {

using hexaglide::app::ForceProfile;
using hexaglide::app::ValueError;

/// A message says what and where in a few words: bounded, no NUL or escape byte that could
/// reach the terminal, and "at column N" inside the text (or just past it).
void check_message(const ValueError& e, std::size_t text_size) {
  const std::string message = e.what();
  HEXAGLIDE_FUZZ_CHECK(!message.empty());
  HEXAGLIDE_FUZZ_CHECK(message.size() <= 400);
  HEXAGLIDE_FUZZ_CHECK(message.find('\0') == std::string::npos);
  HEXAGLIDE_FUZZ_CHECK(message.find('\x1b') == std::string::npos);
  const std::size_t at = message.find("at column ");
  if (at != std::string::npos) {
    const unsigned long column = std::strtoul(message.c_str() + at + 10, nullptr, 10);
    HEXAGLIDE_FUZZ_CHECK(column >= 1 && column <= text_size + 1);
  }
}

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

/// parse_vector(text, expected) as the values or, when it throws ValueError, nothing.
std::vector<double> vector_or_empty(std::string_view text, std::size_t expected) {
  try {
    return hexaglide::app::parse_vector(text, expected);
  } catch (const ValueError& e) {
    check_message(e, text.size());
    return {};
  }
}

void check_force_profile(std::string_view text, std::size_t expected, const std::vector<double>& constants) {
  try {
    const ForceProfile profile = ForceProfile::parse(text, expected);
    HEXAGLIDE_FUZZ_CHECK(profile.size() == expected);
    HEXAGLIDE_FUZZ_CHECK(profile.text() == text);
    for (const double t : {0.0, 0.37, 1e3}) {
      try {
        const hexaglide::Vector6 f = profile.evaluate(t);
        for (int i = 0; i < 6; ++i) HEXAGLIDE_FUZZ_CHECK(std::isfinite(f[i]));
        for (std::size_t i = expected; i < 6; ++i) HEXAGLIDE_FUZZ_CHECK(f[static_cast<int>(i)] == 0.0);
        // Without t, the profile is the vector the plain parser reads.
        if (!constants.empty())
          for (std::size_t i = 0; i < expected; ++i) HEXAGLIDE_FUZZ_CHECK(f[static_cast<int>(i)] == constants[i]);
      } catch (const ValueError& e) {
        check_message(e, text.size());
        HEXAGLIDE_FUZZ_CHECK(constants.empty());  // constants were finite when parsed
      }
    }
  } catch (const ValueError& e) {
    check_message(e, text.size());
    HEXAGLIDE_FUZZ_CHECK(constants.empty());  // what parses as numbers parses as forces
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = hexaglide::fuzz::as_text(data, size);
  const std::vector<double> values = vector_or_empty(text, 0);
  for (const double v : values) HEXAGLIDE_FUZZ_CHECK(std::isfinite(v));
  const std::size_t n = values.size();
  if (n > 0) {
    // The count is checked, and the same text gives the same values bit for bit.
    const std::vector<double> again = vector_or_empty(text, n);
    HEXAGLIDE_FUZZ_CHECK(again.size() == n);
    for (std::size_t i = 0; i < n; ++i) HEXAGLIDE_FUZZ_CHECK(same(again[i], values[i]));
    HEXAGLIDE_FUZZ_CHECK(vector_or_empty(text, n + 1).empty());
  }

  try {
    const double v = hexaglide::app::parse_scalar(text);
    HEXAGLIDE_FUZZ_CHECK(n == 1 && v == values[0]);
    // The options' checks refuse exactly what is out of range (value_checks.hpp).
    HEXAGLIDE_FUZZ_CHECK(hexaglide::app::check_positive("step", v, 1e6).has_value() == !(v > 0.0 && v <= 1e6));
    try {
      const int c = hexaglide::app::parse_int(text);
      HEXAGLIDE_FUZZ_CHECK(v == std::floor(v));
      HEXAGLIDE_FUZZ_CHECK(std::abs(v) > 2e9 || c == v);
      HEXAGLIDE_FUZZ_CHECK(hexaglide::app::check_count("frames", c, 2, 100000).has_value() == !(v >= 2 && v <= 100000));
    } catch (const ValueError& e) {
      check_message(e, size);
      HEXAGLIDE_FUZZ_CHECK(v != std::floor(v));
    }
  } catch (const ValueError& e) {
    check_message(e, size);
    HEXAGLIDE_FUZZ_CHECK(n != 1);
  }

  try {
    const hexaglide::Pose q = hexaglide::app::parse_pose(text);
    HEXAGLIDE_FUZZ_CHECK(n == 6);
    for (int i = 0; i < 6; ++i) HEXAGLIDE_FUZZ_CHECK(q[i] == values[static_cast<std::size_t>(i)]);
    const hexaglide::SliderHeights z = hexaglide::app::parse_heights(text);
    HEXAGLIDE_FUZZ_CHECK(z == q);
  } catch (const ValueError& e) {
    check_message(e, size);
    HEXAGLIDE_FUZZ_CHECK(n != 6);
  }

  try {
    const hexaglide::Vector3 p = hexaglide::app::parse_vector3(text);
    HEXAGLIDE_FUZZ_CHECK(n == 3 && p[0] == values[0] && p[1] == values[1] && p[2] == values[2]);
  } catch (const ValueError& e) {
    check_message(e, size);
    HEXAGLIDE_FUZZ_CHECK(n != 3);
  }

  // Force profiles: of the size the plain parser found (the same values when there is no t),
  // and of six, which is what fd asks for.
  if (n >= 1 && n <= 6) check_force_profile(text, n, values);
  if (n != 6) check_force_profile(text, 6, {});
  return 0;
}
