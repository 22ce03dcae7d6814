#include "io/parameter_list.hpp"

#include <optional>
#include <string>

#include "hexaglide/identification/dynamic_parameters.hpp"
#include "io/errors.hpp"

namespace hexaglide::io {
namespace {

/// The entries of a comma-separated list, each trimmed of spaces, the empty ones left out.
std::vector<std::string_view> list_entries(std::string_view list) {
  std::vector<std::string_view> out;
  while (!list.empty()) {
    const std::size_t comma = list.find(',');
    std::string_view item = list.substr(0, comma);
    list = comma == std::string_view::npos ? std::string_view() : list.substr(comma + 1);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

}  // namespace

std::vector<GeometryParameter> parse_parameter_list(std::string_view list) {
  const std::vector<GeometryParameter> all = parameters_of(kGeometryGroups);
  std::vector<bool> chosen(all.size(), false);
  for (const std::string_view item : list_entries(list)) {
    const std::optional<GeometryGroup> group = group_named(item);
    const std::optional<GeometryParameter> single = parameter_named(item);
    if (!group && !single)
      throw InputError("--parameters: '" + std::string(item) +
                       "' is not a group (rail_point, rail_direction, bar_length, platform_joint, encoder_offset) "
                       "nor a parameter's name (legs.3.bar_length, legs.1.rail_point.x)");
    for (std::size_t j = 0; j < all.size(); ++j)
      if ((group && all[j].group == *group) || (single && all[j] == *single)) chosen[j] = true;
  }
  std::vector<GeometryParameter> out;
  for (std::size_t j = 0; j < all.size(); ++j)
    if (chosen[j]) out.push_back(all[j]);
  if (out.empty()) throw InputError("--parameters: no parameter given");
  return out;
}

std::vector<int> parse_dynamic_parameter_list(std::string_view list) {
  std::vector<bool> chosen(kDynamicParameters, false);
  for (const std::string_view item : list_entries(list)) {
    const std::optional<std::vector<int>> selected = dynamic_parameters_selected_by(item);
    if (!selected)
      throw InputError("--parameters: '" + std::string(item) +
                       "' is not a group (platform, platform.mass, platform.first_moment, platform.inertia, "
                       "slider_mass, bar_mass, viscous_friction, coulomb_friction, friction, legs.1 to legs.6) nor "
                       "a parameter's name (platform.inertia.xy, legs.3.slider_mass)");
    for (const int j : *selected) chosen[static_cast<std::size_t>(j)] = true;
  }
  std::vector<int> out;
  for (int j = 0; j < kDynamicParameters; ++j)
    if (chosen[static_cast<std::size_t>(j)]) out.push_back(j);
  if (out.empty()) throw InputError("--parameters: no parameter given");
  return out;
}

}  // namespace hexaglide::io
