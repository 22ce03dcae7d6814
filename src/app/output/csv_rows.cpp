#include "output/csv_rows.hpp"

#include <cmath>

namespace hexaglide::app {

CsvRowWriter::CsvRowWriter(BufferedWriter& out, std::size_t columns, std::uint64_t integer_columns)
    : out_(out),
      columns_(columns),
      integer_columns_(integer_columns),
      filling_(kBlockRows * columns),
      writing_(kBlockRows * columns) {
  if (std::thread::hardware_concurrency() > 1) thread_ = std::thread([this] { writer_loop(); });
}

CsvRowWriter::~CsvRowWriter() {
  if (!thread_.joinable()) return;
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
    writing_rows_ = 0;  // not written: the file is being discarded
  }
  changed_.notify_all();
  thread_.join();
}

void CsvRowWriter::format(const std::vector<double>& block, std::size_t rows) {
  for (std::size_t r = 0; r < rows; ++r) {
    const double* row = &block[r * columns_];
    for (std::size_t c = 0; c < columns_; ++c) {
      if (c > 0) out_.put(',');
      if ((integer_columns_ >> c) & 1U)
        out_.put(static_cast<int>(row[c]));
      else
        out_.put(row[c]);
    }
    out_.put('\n');
  }
}

void CsvRowWriter::writer_loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stop_ || writing_rows_ > 0; });
    if (writing_rows_ == 0) return;  // stopped
    const std::size_t rows = writing_rows_;
    lock.unlock();
    std::exception_ptr failure;
    try {
      format(writing_, rows);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    if (failure && !failure_) failure_ = failure;
    writing_rows_ = 0;
    changed_.notify_all();
  }
}

void CsvRowWriter::rethrow_failure() {
  if (failure_) std::rethrow_exception(failure_);
}

void CsvRowWriter::hand_over() {
  if (!thread_.joinable()) {
    format(filling_, filled_rows_);
    filled_rows_ = 0;
    return;
  }
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return writing_rows_ == 0; });  // the writer is done with the other block
    rethrow_failure();
    filling_.swap(writing_);
    writing_rows_ = filled_rows_;
  }
  changed_.notify_all();
  filled_rows_ = 0;
}

void CsvRowWriter::add(std::span<const double> row) {
  std::copy(row.begin(), row.end(), filling_.begin() + static_cast<std::ptrdiff_t>(filled_rows_ * columns_));
  if (++filled_rows_ == kBlockRows) hand_over();
}

void CsvRowWriter::finish() {
  if (filled_rows_ > 0) hand_over();
  if (!thread_.joinable()) return;
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return writing_rows_ == 0; });
  rethrow_failure();
}

}  // namespace hexaglide::app
