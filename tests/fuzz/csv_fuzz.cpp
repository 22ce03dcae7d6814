// A CSV format read with CsvReader (src/io/csv.hpp) on arbitrary bytes: the columns are
// HEXAGLIDE_CSV_COLUMNS, one harness per format (tests/fuzz/CMakeLists.txt). Every file is
// either read to its end or rejected with an InputError "FILE:LINE: ..." at a line the file
// has; rows are finite numbers. The line reader under it is checked against a plain split of
// the bytes, with a buffer small enough (chosen by the input) to refill in every position.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "input/timed_rows.hpp"
#include "io/csv.hpp"
#include "io/errors.hpp"

namespace {

namespace fs = std::filesystem;
using hexaglide::io::InputError;

const fs::path& scratch_file() {
  static const fs::path path = hexaglide::fuzz::scratch_file_path("csv");
  return path;
}

/// The lines of `bytes` as LineReader promises them: split at '\n', one '\r' before it (or at
/// the end) dropped, no empty last line after a final '\n'.
std::vector<std::string_view> reference_lines(std::string_view bytes, std::size_t& longest) {
  std::vector<std::string_view> lines;
  longest = 0;
  while (!bytes.empty()) {
    const std::size_t nl = bytes.find('\n');
    std::string_view line = bytes.substr(0, nl);
    longest = std::max(longest, line.size());
    bytes.remove_prefix(nl == std::string_view::npos ? bytes.size() : nl + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
  }
  return lines;
}

/// The line number in "FILE:LINE: ..." (0 when the message has none).
std::size_t line_of(const std::string& message) {
  const std::string prefix = scratch_file().string() + ":";
  if (message.compare(0, prefix.size(), prefix) != 0) return 0;
  return std::strtoul(message.c_str() + prefix.size(), nullptr, 10);
}

void check_line_reader(std::string_view bytes, std::size_t buffer_size) {
  std::size_t longest = 0;
  const std::vector<std::string_view> expected = reference_lines(bytes, longest);
  std::size_t read = 0;
  try {
    hexaglide::io::LineReader reader(scratch_file(), buffer_size);
    std::string_view line;
    while (reader.next(line)) {
      HEXAGLIDE_FUZZ_CHECK(read < expected.size());
      HEXAGLIDE_FUZZ_CHECK(line == expected[read]);
      ++read;
      HEXAGLIDE_FUZZ_CHECK(reader.line_number() == read);
    }
    HEXAGLIDE_FUZZ_CHECK(read == expected.size());
    HEXAGLIDE_FUZZ_CHECK(longest < buffer_size);
  } catch (const InputError& e) {
    // Only a line that does not fit the buffer stops the reader, at that line.
    HEXAGLIDE_FUZZ_CHECK(longest >= buffer_size);
    HEXAGLIDE_FUZZ_CHECK(std::string(e.what()).find("line longer than") != std::string::npos);
    HEXAGLIDE_FUZZ_CHECK(line_of(e.what()) == read + 1);
    HEXAGLIDE_FUZZ_CHECK(read < expected.size() && expected[read].size() + 1 >= buffer_size);
  }
}

void check_csv_reader(std::string_view bytes, std::size_t buffer_size) {
  constexpr auto& columns = hexaglide::io::HEXAGLIDE_CSV_COLUMNS;
  std::size_t longest = 0;
  const std::size_t line_count = reference_lines(bytes, longest).size();
  std::array<double, columns.size()> row{};
  std::size_t rows = 0;
  try {
    hexaglide::io::CsvReader reader(scratch_file(), columns, buffer_size);
    while (reader.next(row)) {
      ++rows;
      for (const double v : row) HEXAGLIDE_FUZZ_CHECK(std::isfinite(v));
      HEXAGLIDE_FUZZ_CHECK(reader.line_number() >= rows + 1 && reader.line_number() <= line_count);
    }
  } catch (const InputError& e) {
    const std::string message = e.what();
    HEXAGLIDE_FUZZ_CHECK(message.compare(0, scratch_file().string().size(), scratch_file().string()) == 0);
    HEXAGLIDE_FUZZ_CHECK(message.size() <= 600);
    const std::size_t line = line_of(message);
    HEXAGLIDE_FUZZ_CHECK(line <= line_count);
    if (rows == 0 && line == 0) {
      // Only a file without a header line is rejected without a line number.
      HEXAGLIDE_FUZZ_CHECK(message.find("no header line") != std::string::npos);
    } else {
      HEXAGLIDE_FUZZ_CHECK(line >= 1);
    }
  }
}

/// The same bytes through the one reader of time-stamped files (every format here starts with
/// t): what it accepts has finite values and strictly increasing times; what it refuses is an
/// InputError naming the file, and a file CsvReader reads whole is refused only for its times.
void check_timed_reader(std::string_view bytes, std::size_t buffer_size) {
  constexpr auto& columns = hexaglide::io::HEXAGLIDE_CSV_COLUMNS;
  static_assert(columns[0] == "t");
  std::array<double, columns.size()> row{};
  std::size_t rows = 0;
  double previous = -INFINITY;
  try {
    hexaglide::app::TimedRowReader reader(scratch_file(), columns, {.min_rows = 2, .max_rows = 50}, buffer_size);
    while (reader.next(row)) {
      ++rows;
      for (const double v : row) HEXAGLIDE_FUZZ_CHECK(std::isfinite(v));
      HEXAGLIDE_FUZZ_CHECK(row[0] > previous);
      previous = row[0];
    }
    HEXAGLIDE_FUZZ_CHECK(rows >= 2 && rows == reader.rows());
  } catch (const InputError& e) {
    const std::string message = e.what();
    HEXAGLIDE_FUZZ_CHECK(message.compare(0, scratch_file().string().size(), scratch_file().string()) == 0);
    HEXAGLIDE_FUZZ_CHECK(message.size() <= 600);
    HEXAGLIDE_FUZZ_CHECK(rows <= 50);
    std::size_t longest = 0;
    HEXAGLIDE_FUZZ_CHECK(line_of(message) <= reference_lines(bytes, longest).size());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = hexaglide::fuzz::as_text(data, size);
  hexaglide::fuzz::write_file(scratch_file(), bytes);
  // The CSV reader with a 4 kB buffer (the default 1 MB costs more than the parsing of a small
  // input; lines longer than the buffer are rejected as they are at 1 MB), the line reader
  // alone with 1 to 64 bytes, chosen by the last byte, so refills fall everywhere.
  check_csv_reader(bytes, 4096);
  check_timed_reader(bytes, 4096);
  check_line_reader(bytes, size == 0 ? 1 : 1 + data[size - 1] % 64);
  return 0;
}
