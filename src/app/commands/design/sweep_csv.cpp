#include "commands/design/sweep_csv.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>

#include "exit_status.hpp"

namespace hexaglide::app {
namespace {

/// The fields of one CSV line (quoted fields as csv_field writes them).
std::optional<std::vector<std::string>> quoted_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c != '"') {
        fields.back() += c;
      } else if (i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else {
        quoted = false;
      }
    } else if (c == '"' && fields.back().empty()) {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  if (quoted) return std::nullopt;
  return fields;
}

bool whole_number(const std::string& text, std::size_t& value) {
  const char* end = text.data() + text.size();
  const auto [at, error] = std::from_chars(text.data(), end, value);
  return error == std::errc() && at == end && !text.empty();
}

}  // namespace

std::string shard_comment(const ShardHeader& h) {
  return "# shard " + std::to_string(h.shard) + "/" + std::to_string(h.shards) + " of " + std::to_string(h.designs) +
         " designs; plot " + h.plot_x + ", " + h.plot_y;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) (quoted += c) += c == '"' ? "\"" : "";
  return quoted + "\"";
}

std::string csv_line(const SweepCsvRow& row) {
  std::string line = std::to_string(row.design);
  for (const std::string& c : row.cells) (line += ',') += csv_field(c);
  return line + '\n';
}

ShardCsv read_shard_csv(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("sweep --merge: cannot read '" + file.string() + "': " + std::strerror(errno));
  const auto fail = [&](int line, const std::string& what) {
    throw InputError("sweep --merge: " + file.string() + ":" + std::to_string(line) + ": " + what);
  };
  ShardCsv csv;
  std::string line;
  int number = 0;
  // "# shard K/N of D designs; plot X, Y"
  if (!std::getline(in, line)) fail(1, "empty: not a shard of a design study");
  ++number;
  {
    int k = 0, n = 0;
    unsigned long long d = 0;
    char x[256] = {}, y[256] = {};
    if (std::sscanf(line.c_str(), "# shard %d/%d of %llu designs; plot %255[^,], %255[^\n]", &k, &n, &d, x, y) < 3 ||
        n < 1 || k < 1 || k > n)
      fail(1, "expected '# shard K/N of D designs; ...' (the CSV of `sweep --shard K/N`), got '" + line.substr(0, 80) +
                  "'");
    csv.header = {k, n, static_cast<std::size_t>(d), x, y};
  }
  if (!std::getline(in, line)) fail(2, "no header line");
  ++number;
  const auto columns = quoted_fields(line);
  if (!columns || columns->size() < 2 || columns->front() != "design" || columns->back() != "error")
    fail(number, "expected the header 'design,...,error'");
  csv.columns = *columns;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    auto fields = quoted_fields(line);
    if (!fields || fields->size() != csv.columns.size())
      fail(number, "expected " + std::to_string(csv.columns.size()) + " fields");
    SweepCsvRow row;
    if (!whole_number(fields->front(), row.design) || row.design >= csv.header.designs)
      fail(number, "design '" + fields->front() + "' is not one of the " + std::to_string(csv.header.designs));
    row.cells.assign(fields->begin() + 1, fields->end());
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

}  // namespace hexaglide::app
