#pragma once
// The keys of a JSON object, to compare with docs/interface.md's lists.
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace hexaglide::app::testing {

inline std::set<std::string> keys(const nlohmann::json& j) {
  std::set<std::string> k;
  for (const auto& [key, value] : j.items()) k.insert(key);
  return k;
}

}  // namespace hexaglide::app::testing
