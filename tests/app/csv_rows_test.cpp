// CsvRowWriter formats on a second thread exactly what BufferedWriter::put writes value by
// value: the same bytes for rows of every kind of double (and whole-number columns), across
// many blocks, and a writer dropped halfway stops cleanly.
#include "output/csv_rows.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "output/output_files.hpp"
#include "temp_dir.hpp"

namespace hexaglide::app {
namespace {

using testing::read_file;
using testing::TempDir;

constexpr std::size_t kRowColumns = 9;
constexpr std::uint64_t kIntegerColumns = std::uint64_t{1} << 7;

/// Rows of doubles of every kind: whole, tiny, huge, negative zero, random bits.
std::vector<std::array<double, kRowColumns>> sample_rows(int n) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> uniform(-2000.0, 2000.0);
  const double specials[] = {0.0,
                             -0.0,
                             1.0,
                             0.001,
                             1e-300,
                             -2.2250738585072014e-308,
                             1e300,
                             1157.6460293184947,
                             std::numeric_limits<double>::denorm_min(),
                             123456789012345678.0};
  std::vector<std::array<double, kRowColumns>> rows(static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) {
    for (std::size_t c = 0; c < kRowColumns; ++c) {
      const double v = r % 7 == 0 ? specials[(static_cast<std::size_t>(r) + c) % 10] : uniform(rng);
      rows[static_cast<std::size_t>(r)][c] = c == 7 ? std::floor(std::abs(v)) : v;
    }
  }
  return rows;
}

TEST(CsvRowWriter, WritesTheBytesOfBufferedWriter) {
  TempDir dir;
  OutputDir out(dir.path(), nullptr);
  const auto rows = sample_rows(10007);  // two full blocks and a part
  {
    AtomicFile file = out.open("direct.csv");
    BufferedWriter w(file);
    for (const auto& row : rows) {
      for (std::size_t c = 0; c < kRowColumns; ++c) {
        if (c > 0) w.put(',');
        if (c == 7)
          w.put(static_cast<int>(row[c]));
        else
          w.put(row[c]);
      }
      w.put('\n');
    }
    w.flush();
    file.commit();
  }
  {
    AtomicFile file = out.open("rows.csv");
    BufferedWriter w(file);
    CsvRowWriter writer(w, kRowColumns, kIntegerColumns);
    for (const auto& row : rows) writer.add(row);
    writer.finish();
    w.flush();
    file.commit();
  }
  const std::string direct = read_file(dir / "direct.csv");
  EXPECT_GT(direct.size(), 10007u * 9u);
  EXPECT_EQ(read_file(dir / "rows.csv"), direct);
}

TEST(CsvRowWriter, ADroppedWriterStopsCleanly) {
  TempDir dir;
  OutputDir out(dir.path(), nullptr);
  AtomicFile file = out.open("dropped.csv");
  BufferedWriter w(file);
  {
    CsvRowWriter writer(w, kRowColumns, kIntegerColumns);
    for (const auto& row : sample_rows(9000)) writer.add(row);
  }  // no finish(): the run failed; the destructor joins without writing the rest
  SUCCEED();
}

}  // namespace
}  // namespace hexaglide::app
