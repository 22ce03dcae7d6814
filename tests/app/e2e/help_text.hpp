#pragma once
// Reading `--help` as a user does: the names a section lists.
#include <sstream>
#include <string>
#include <vector>

namespace hexaglide::app::testing {

/// The words at the start of the lines of --help's section `heading` ("Subcommands:",
/// "Options:"), up to the blank line that ends it.
inline std::vector<std::string> listed(const std::string& help, const std::string& heading) {
  std::vector<std::string> names;
  const std::size_t at = help.find("\n" + heading + "\n");
  if (at == std::string::npos) return names;
  std::istringstream lines(help.substr(at + heading.size() + 2));
  std::string line;
  while (std::getline(lines, line) && !line.empty()) {
    if (line.rfind("  ", 0) != 0 || line[2] == ' ') continue;  // a wrapped description
    names.push_back(line.substr(2, line.find_first_of(" =", 2) - 2));
  }
  return names;
}

}  // namespace hexaglide::app::testing
