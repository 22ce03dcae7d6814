#pragma once
/// Rows of numbers for the streaming CSV writers (ik_actuators.csv, fk_poses.csv), formatted
/// and written on a second thread while the caller computes the next rows: the shortest
/// round-trip text of a double (std::to_chars) costs as much as the kinematics of its row.
/// The bytes are exactly those of BufferedWriter::put for each value, ',' between values,
/// '\n' after each row. Nothing is allocated per row.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

#include "output/output_files.hpp"

namespace hexaglide::app {

class CsvRowWriter {
 public:
  /// Rows of `columns` values go to `out` (which must outlive the writer); the columns whose
  /// bit is set in `integer_columns` (bit 0: the first) hold whole numbers, written as ints.
  /// With one processor, rows are formatted on the calling thread.
  CsvRowWriter(BufferedWriter& out, std::size_t columns, std::uint64_t integer_columns = 0);
  /// Stops the writer thread; rows not finished are dropped (the caller discards the file).
  ~CsvRowWriter();
  CsvRowWriter(const CsvRowWriter&) = delete;
  CsvRowWriter& operator=(const CsvRowWriter&) = delete;

  /// Appends one row (row.size() == columns). Throws what writing an earlier row threw
  /// (OutputError).
  void add(std::span<const double> row);
  /// Writes every row added to `out` (then flush `out` and commit its file). Throws as add().
  void finish();

 private:
  /// Rows handed over at a time: one wake-up of the writer per this many rows.
  static constexpr std::size_t kBlockRows = 4096;

  void format(const std::vector<double>& block, std::size_t rows);
  void hand_over();  // gives the filled block to the writer, takes the other one
  void writer_loop();
  void rethrow_failure();

  BufferedWriter& out_;
  std::size_t columns_;
  std::uint64_t integer_columns_;
  std::vector<double> filling_, writing_;  // kBlockRows * columns each, allocated once
  std::size_t filled_rows_ = 0;
  std::size_t writing_rows_ = 0;  // rows of writing_ the writer has still to format; 0: idle
  bool stop_ = false;
  std::exception_ptr failure_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::thread thread_;  // not joinable when rows are formatted inline
};

}  // namespace hexaglide::app
