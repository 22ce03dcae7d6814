#include "io/tolerances_file.hpp"

#include <cmath>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "io/errors.hpp"
#include "io/json_file.hpp"
#include "io/report_format.hpp"

namespace hexaglide::io {
namespace {

/// What a key of the file stands for: a group (every leg's), a leg's group or one parameter,
/// in this order of precedence (`level`).
struct KeyMatch {
  int level = 0;
  GeometryGroup group = GeometryGroup::bar_length;
  int leg = -1;        ///< -1: every leg
  int component = -1;  ///< -1: every component

  bool matches(const GeometryParameter& p) const {
    return p.group == group && (leg < 0 || p.leg == leg) && (component < 0 || p.component == component);
  }
};

std::optional<KeyMatch> match_key(std::string_view key) {
  if (const std::optional<GeometryGroup> g = group_named(key)) return KeyMatch{0, *g};
  if (const std::optional<GeometryParameter> p = parameter_named(key))
    return KeyMatch{2, p->group, p->leg, p->component};
  // "legs.N.group" for a group of several components: both (or all three) of leg N's.
  constexpr std::string_view prefix = "legs.";
  if (key.starts_with(prefix) && key.size() > prefix.size() + 2 && key[prefix.size() + 1] == '.') {
    const int leg = key[prefix.size()] - '1';
    const std::optional<GeometryGroup> g = group_named(key.substr(prefix.size() + 2));
    if (leg >= 0 && leg < kLegs && g) return KeyMatch{1, *g, leg};
  }
  return std::nullopt;
}

}  // namespace

Tolerances parse_tolerances(std::string_view json_text, std::string_view source) {
  const nlohmann::json root = parse_json_text(json_text, source);
  const std::string where(source);
  if (!root.is_object())
    throw InputError(where + ": expected an object of standard deviations by group or name, e.g. " +
                     "{\"bar_length\": 0.05, \"legs.3.bar_length\": 0.2}, got " + root.type_name());
  const std::vector<GeometryParameter> all = parameters_of(kGeometryGroups);
  std::vector<double> sd(all.size(), 0.0);
  std::vector<int> level(all.size(), -1);
  for (const auto& [key, value] : root.items()) {
    const std::optional<KeyMatch> match = match_key(key);
    if (!match) {
      std::string groups;
      for (const GeometryGroup g : kGeometryGroups) (groups += groups.empty() ? "" : ", ") += group_name(g);
      throw InputError(where + ": " + key + ": not a parameter group (" + groups +
                       "), a leg's group (legs.3.rail_point) or a parameter's name (legs.3.bar_length, "
                       "legs.1.rail_point.x, legs.6.platform_joint.z)");
    }
    if (!value.is_number())
      throw InputError(where + ": " + key +
                       ": expected a standard deviation (a number: mm, rad for rail_direction), got " +
                       value.type_name());
    const double v = value.get<double>();
    if (!(std::isfinite(v) && v >= 0.0))
      throw InputError(where + ": " + key + ": a standard deviation must be a finite number >= 0, not " + shortest(v));
    for (std::size_t k = 0; k < all.size(); ++k)
      if (match->matches(all[k]) && match->level >= level[k]) {
        sd[k] = v;
        level[k] = match->level;
      }
  }
  Tolerances t;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (sd[k] > 0.0) {
      t.parameters.push_back(all[k]);
      t.sd.push_back(sd[k]);
    }
  if (t.parameters.empty())
    throw InputError(where + ": every standard deviation is zero (or none is given): there is no error to propagate");
  return t;
}

Tolerances load_tolerances(const std::filesystem::path& file) {
  return parse_tolerances(read_parameter_file(file, "tolerances file"), file.string());
}

}  // namespace hexaglide::io
