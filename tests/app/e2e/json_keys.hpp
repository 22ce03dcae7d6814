#pragma once
// The keys of a JSON object, to compare with docs/interface.md's lists.
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace hexaglide::app::testing {

inline std::set<std::string> keys(const nlohmann::json& j) {
  std::set<std::string> k;
  for (const auto& [key, value] : j.items()) k.insert(key);
  return k;
}

}  // namespace hexaglide::app::testing
