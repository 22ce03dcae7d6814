#include "io/csv.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>

#include "io/errors.hpp"
#include "io/text.hpp"

namespace hexaglide::io {
namespace {

/// A field quoted for a message, shortened so a 1 MB field does not flood the terminal.
std::string shown(std::string_view field) {
  constexpr std::size_t kMax = 40;
  // Appended piece by piece: `"'" + std::string(...)` trips GCC 12's false -Wrestrict (PR 105329).
  std::string s(1, '\'');
  if (field.size() <= kMax) return (s += field) += '\'';
  s += field.substr(0, kMax);
  return s += "...' (" + std::to_string(field.size()) + " characters)";
}

std::string join(std::span<const std::string_view> names) {
  std::string s;
  for (std::string_view n : names) (s += s.empty() ? "" : ",") += n;
  return s;
}

}  // namespace

LineReader::LineReader(const std::filesystem::path& file, std::size_t buffer_size)
    : file_(file), stream_(nullptr, &std::fclose), buffer_(buffer_size) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError("cannot read '" + file.string() + "': it is a directory");
  stream_.reset(std::fopen(file.c_str(), "rb"));
  if (!stream_) throw InputError("cannot read '" + file.string() + "': " + std::strerror(errno));
}

bool LineReader::refill() {
  if (eof_) return false;
  // Move the unfinished line to the front, then fill the rest of the buffer.
  const std::size_t pending = end_ - begin_;
  if (pending == buffer_.size())
    throw InputError(file_.string() + ":" + std::to_string(line_number_ + 1) + ": line longer than " +
                     std::to_string(buffer_.size()) + " bytes");
  std::memmove(buffer_.data(), buffer_.data() + begin_, pending);
  begin_ = 0;
  end_ = pending;
  const std::size_t n = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, stream_.get());
  end_ += n;
  if (n == 0) {
    if (std::ferror(stream_.get())) throw InputError("cannot read '" + file_.string() + "': " + std::strerror(errno));
    eof_ = true;
  }
  return n > 0;
}

bool LineReader::next(std::string_view& line) {
  std::size_t scanned = begin_;
  for (;;) {
    const void* nl = std::memchr(buffer_.data() + scanned, '\n', end_ - scanned);
    if (nl != nullptr) {
      const std::size_t at = static_cast<std::size_t>(static_cast<const char*>(nl) - buffer_.data());
      line = std::string_view(buffer_.data() + begin_, at - begin_);
      begin_ = at + 1;
      break;
    }
    const std::size_t scanned_len = end_ - begin_;
    if (!refill()) {
      if (begin_ == end_) return false;
      line = std::string_view(buffer_.data() + begin_, end_ - begin_);  // last line, no '\n'
      begin_ = end_;
      break;
    }
    scanned = begin_ + scanned_len;
  }
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  ++line_number_;
  return true;
}

std::size_t split_fields(std::string_view line, std::span<std::string_view> fields) {
  std::size_t count = 0;
  for (;;) {
    const std::size_t comma = line.find(',');
    if (count < fields.size()) fields[count] = trim_blanks(line.substr(0, comma));
    ++count;
    if (comma == std::string_view::npos) return count;
    line.remove_prefix(comma + 1);
  }
}

bool parse_csv_number(std::string_view field, double& value) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty()) return false;
  // from_chars (general format) does not take "0x" but does take "inf" and "nan": reject those
  // by requiring a finite result.
  const auto result = std::from_chars(field.data(), field.data() + field.size(), value);
  return result.ec == std::errc() && result.ptr == field.data() + field.size() && std::isfinite(value);
}

CsvReader::CsvReader(const std::filesystem::path& file, std::span<const std::string_view> columns,
                     std::size_t buffer_size)
    : lines_(file, buffer_size), columns_(columns), fields_(columns.size()) {
  std::string_view header;
  if (!next_content_line(header))
    throw InputError(file.string() + ": no header line: expected one starting with " + join(columns));
  std::vector<std::string_view> names(columns.size());
  header_fields_ = split_fields(header, names);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i >= header_fields_ || names[i] != columns[i])
      fail("the header must start with " + join(columns) + " (column " + std::to_string(i + 1) + " is " +
           (i < header_fields_ ? shown(names[i]) : std::string("missing")) + ")");
  }
}

bool CsvReader::next_content_line(std::string_view& line) {
  while (lines_.next(line)) {
    const std::string_view content = trim_blanks(line);
    if (!content.empty() && content.front() != '#') return true;
  }
  return false;
}

bool CsvReader::next(std::span<double> values) {
  std::string_view line;
  if (!next_content_line(line)) return false;
  const std::size_t count = split_fields(line, fields_);
  if (count != header_fields_)
    fail("expected " + std::to_string(header_fields_) + " columns as in the header, got " + std::to_string(count));
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (!parse_csv_number(fields_[i], values[i])) {
      const std::string_view f = fields_[i];
      fail("column " + std::to_string(i + 1) + " (" + std::string(columns_[i]) +
           "): " + (f.empty() ? std::string("empty") : shown(f) + " is not a finite number"));
    }
  }
  return true;
}

std::string CsvReader::where() const { return file().string() + ":" + std::to_string(line_number()) + ": "; }

void CsvReader::fail(const std::string& message) const { throw InputError(where() + message); }

}  // namespace hexaglide::io
