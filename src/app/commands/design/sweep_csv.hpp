#pragma once
/// sweep.csv (docs/interface.md "Design studies"): its header, its rows, and a shard's CSV read
/// back for `sweep --merge`.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hexaglide::app {

/// One row: the design's index, then its cells (parameters, figures, error) as written.
struct SweepCsvRow {
  std::size_t design = 0;
  std::vector<std::string> cells;
};

/// What a shard's comment line says: "# shard K/N of D designs; plot X, Y".
struct ShardHeader {
  int shard = 1, shards = 1;
  std::size_t designs = 0;
  std::string plot_x, plot_y;
};

/// "# shard K/N of D designs; plot X, Y" (no newline).
std::string shard_comment(const ShardHeader& h);

/// A CSV field: as it is, or in double quotes (doubled inside) when it has a comma, a quote or
/// a line break.
std::string csv_field(const std::string& text);

/// The line of `row` (with its newline).
std::string csv_line(const SweepCsvRow& row);

/// A shard's CSV as `sweep --merge` reads it: its comment, its header line (the column names)
/// and its rows. Throws InputError naming the file and line when it is not one.
struct ShardCsv {
  ShardHeader header;
  std::vector<std::string> columns;
  std::vector<SweepCsvRow> rows;
};
ShardCsv read_shard_csv(const std::filesystem::path& file);

}  // namespace hexaglide::app
