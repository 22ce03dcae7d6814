#pragma once
/// Streaming CSV input for the batch commands (docs/interface.md "Files": one header line, lines
/// starting with `#` are comments; long files are streamed in constant memory).
#include <array>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hexaglide::io {

/// Bytes of the line buffer of LineReader and CsvReader unless told otherwise: the longest line read.
inline constexpr std::size_t kLineBufferSize = std::size_t{1} << 20;

/// Reads a file line by line through one fixed buffer: constant memory whatever the file's
/// length. Lines are returned without their "\n" or "\r\n"; a line longer than the buffer is
/// an error.
class LineReader {
 public:
  /// Opens `file`; throws InputError naming it when it cannot be read.
  explicit LineReader(const std::filesystem::path& file, std::size_t buffer_size = kLineBufferSize);
  /// The next line, valid until the next call; false at the end of the file.
  bool next(std::string_view& line);
  /// 1-based number of the line last returned.
  std::size_t line_number() const { return line_number_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  bool refill();

  std::filesystem::path file_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> stream_;
  std::vector<char> buffer_;
  std::size_t begin_ = 0;  // first unread byte
  std::size_t end_ = 0;    // one past the last valid byte
  bool eof_ = false;
  std::size_t line_number_ = 0;
};

/// Splits `line` at commas into `fields` (each trimmed of blanks) and returns how many fields
/// the line has, also when there are more than fields.size() (those are not stored).
std::size_t split_fields(std::string_view line, std::span<std::string_view> fields);

/// Parses a finite decimal number (an optional sign, digits, '.', exponent: what a CSV writer
/// prints). Returns false for anything else, including nan, inf and out-of-range values.
bool parse_csv_number(std::string_view field, double& value);

/// The leading columns of a pose trajectory (docs/interface.md "Files"): s, mm, rad.
inline constexpr std::array<std::string_view, 7> kPoseColumns{"t", "x", "y", "z", "rx", "ry", "rz"};
/// The leading columns of a log of slider heights (the input of `fk --actuators-file`): s, mm.
inline constexpr std::array<std::string_view, 7> kActuatorColumns{"t", "z1", "z2", "z3", "z4", "z5", "z6"};
/// The leading columns of the ball's reference path (`ball --path FILE`): s, mm on the platform.
inline constexpr std::array<std::string_view, 3> kBallPathColumns{"t", "x", "y"};

/// A CSV file whose header starts with given column names, read row by row: the first
/// `columns.size()` fields of each row as numbers; further columns are ignored. Blank lines and
/// lines starting with `#` are skipped. Every error is an InputError `FILE:LINE: message`.
class CsvReader {
 public:
  /// Opens `file` and checks its header; `columns` must outlive the reader. `buffer_size`:
  /// the longest line (the fuzzing harness makes it small, to reach every refill quickly).
  CsvReader(const std::filesystem::path& file, std::span<const std::string_view> columns,
            std::size_t buffer_size = kLineBufferSize);
  /// Reads the next row into `values` (size columns.size()); false at the end of the file.
  bool next(std::span<double> values);
  /// Line number of the row last read (1-based, counting every line of the file).
  std::size_t line_number() const { return lines_.line_number(); }
  const std::filesystem::path& file() const { return lines_.file(); }
  /// "FILE:LINE: " for messages about the row last read.
  std::string where() const;

 private:
  [[noreturn]] void fail(const std::string& message) const;
  bool next_content_line(std::string_view& line);

  LineReader lines_;
  std::span<const std::string_view> columns_;
  std::size_t header_fields_ = 0;
  std::vector<std::string_view> fields_;
};

}  // namespace hexaglide::io
