#pragma once
// A CSV file as the tests read back what a run wrote: its header line and its rows of numbers
// (`# comments` and blank lines skipped; "nan" reads as NaN).
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "temp_dir.hpp"

namespace hexaglide::app::testing {

struct Table {
  std::string header;
  std::vector<std::vector<double>> rows;
};

inline Table table_of(const std::filesystem::path& p) {
  std::istringstream in(read_file(p));
  Table t;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (t.header.empty()) {
      t.header = line;
      continue;
    }
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(std::stod(f));
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace hexaglide::app::testing
