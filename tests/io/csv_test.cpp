// The streaming CSV reader: lines, fields, numbers and every malformed-file message.
#include "io/csv.hpp"

#include <array>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/errors.hpp"
#include "temp_dir.hpp"

namespace hexaglide::io {
namespace {

using testing::TempDir;

constexpr std::array<std::string_view, 3> kColumns{"t", "a", "b"};

std::vector<std::string> all_lines(const std::filesystem::path& p, std::size_t buffer) {
  LineReader reader(p, buffer);
  std::vector<std::string> lines;
  std::string_view line;
  while (reader.next(line)) lines.emplace_back(line);
  return lines;
}

TEST(LineReader, SplitsLinesAcrossBufferRefills) {
  TempDir dir;
  const auto p = dir.write("f.csv", "first line\r\nsecond\n\nlast without newline");
  for (std::size_t buffer : {4096u, 25u, 21u}) {
    EXPECT_EQ(all_lines(p, buffer), (std::vector<std::string>{"first line", "second", "", "last without newline"}))
        << "buffer " << buffer;
  }
}

TEST(LineReader, LineLongerThanTheBufferIsAnError) {
  TempDir dir;
  const auto p = dir.write("f.csv", "ok\n" + std::string(100, 'x') + "\n");
  try {
    all_lines(p, 64);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("f.csv:2: line longer than 64 bytes"), std::string::npos) << e.what();
  }
}

TEST(LineReader, MissingFileIsBadInput) { EXPECT_THROW(LineReader("/nonexistent/f.csv"), InputError); }

TEST(CsvNumber, AcceptsWhatWritersPrintAndNothingElse) {
  double v = 0.0;
  EXPECT_TRUE(parse_csv_number("1.5", v));
  EXPECT_EQ(v, 1.5);
  EXPECT_TRUE(parse_csv_number("-2e-3", v));
  EXPECT_EQ(v, -2e-3);
  EXPECT_TRUE(parse_csv_number("+7", v));
  EXPECT_EQ(v, 7.0);
  for (const char* bad : {"", "abc", "1.5x", "nan", "inf", "-inf", "1e400", "0x10", "+", "1 2"})
    EXPECT_FALSE(parse_csv_number(bad, v)) << bad;
}

TEST(CsvFields, CountsAndTrims) {
  std::array<std::string_view, 2> f;
  EXPECT_EQ(split_fields(" 1 , 2,3,4", f), 4u);
  EXPECT_EQ(f[0], "1");
  EXPECT_EQ(f[1], "2");
  EXPECT_EQ(split_fields("", f), 1u);
}

/// The message of the InputError reading `text` throws ("" when it reads fine).
std::string error_of(const std::string& text) {
  TempDir dir;
  const auto p = dir.write("in.csv", text);
  try {
    CsvReader reader(p, kColumns);
    std::array<double, 3> row;
    while (reader.next(row)) {
    }
  } catch (const InputError& e) {
    std::string m = e.what();
    return m.substr(m.find("in.csv"));
  }
  return "";
}

TEST(CsvReader, ReadsRowsSkippingCommentsAndBlankLinesIgnoringExtraColumns) {
  TempDir dir;
  const auto p = dir.write("in.csv", "# comment\nt,a,b,extra\n0,1,2,x\n\n  # another\n0.5, -1 ,2e3,y\n");
  CsvReader reader(p, kColumns);
  std::array<double, 3> row;
  ASSERT_TRUE(reader.next(row));
  EXPECT_EQ(row, (std::array<double, 3>{0, 1, 2}));
  EXPECT_EQ(reader.line_number(), 3u);
  ASSERT_TRUE(reader.next(row));
  EXPECT_EQ(row, (std::array<double, 3>{0.5, -1, 2000}));
  EXPECT_EQ(reader.line_number(), 6u);
  EXPECT_FALSE(reader.next(row));
}

TEST(CsvReader, MalformedFilesNameFileLineAndProblem) {
  EXPECT_EQ(error_of(""), "in.csv: no header line: expected one starting with t,a,b");
  EXPECT_EQ(error_of("# only a comment\n"), "in.csv: no header line: expected one starting with t,a,b");
  EXPECT_EQ(error_of("0,1,2\n"), "in.csv:1: the header must start with t,a,b (column 1 is '0')");
  EXPECT_EQ(error_of("t,a\n"), "in.csv:1: the header must start with t,a,b (column 3 is missing)");
  EXPECT_EQ(error_of("t,a,b\n0,1\n"), "in.csv:2: expected 3 columns as in the header, got 2");
  EXPECT_EQ(error_of("t,a,b\n0,1,2,3\n"), "in.csv:2: expected 3 columns as in the header, got 4");
  EXPECT_EQ(error_of("t,a,b\n0,1,2\n0,x,2\n"), "in.csv:3: column 2 (a): 'x' is not a finite number");
  EXPECT_EQ(error_of("t,a,b\n0,1,nan\n"), "in.csv:2: column 3 (b): 'nan' is not a finite number");
  EXPECT_EQ(error_of("t,a,b\n0,1,1e400\n"), "in.csv:2: column 3 (b): '1e400' is not a finite number");
  EXPECT_EQ(error_of("t,a,b\n0,,2\n"), "in.csv:2: column 2 (a): empty");
  EXPECT_EQ(error_of("t,a,b\n0,1,2\n"), "");
}

}  // namespace
}  // namespace hexaglide::io
