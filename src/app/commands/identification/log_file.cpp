#include "commands/identification/log_file.hpp"

#include "commands/dynamics/id.hpp"
#include "input/timed_rows.hpp"

namespace hexaglide::app {

std::string LogFile::where(int k) const {
  if (k < 0) return file.string() + ": ";
  return file.string() + ":" + std::to_string(lines[static_cast<std::size_t>(k)]) + ": ";
}

LogFile read_log(const std::filesystem::path& file) {
  LogFile log;
  log.file = file;
  TimedRowReader in(
      file, kLogColumns,
      {.min_rows = 8, .min_why = "to filter and differentiate the motion", .max_rows = kMaxTrajectorySamples});
  std::array<double, kLogColumns.size()> row{};
  while (in.next(row)) {
    log.t.push_back(row[0]);
    log.z.emplace_back(Eigen::Map<const Vector6>(row.data() + 1));
    log.forces.emplace_back(Eigen::Map<const Vector6>(row.data() + 7));
    log.lines.push_back(in.line_number());
  }
  return log;
}

void write_log(AtomicFile& file, const std::vector<LogRow>& rows) {
  BufferedWriter csv(file);
  for (std::size_t c = 0; c < kLogColumns.size(); ++c) {
    csv.put(kLogColumns[c]);
    csv.put(c + 1 < kLogColumns.size() ? ',' : '\n');
  }
  for (const LogRow& r : rows) {
    csv.put(r.t);
    for (int i = 0; i < kLegs; ++i) {
      csv.put(',');
      csv.put(r.z[i]);
    }
    for (int i = 0; i < kLegs; ++i) {
      csv.put(',');
      csv.put(r.forces[i]);
    }
    csv.put('\n');
  }
  csv.flush();
  file.commit();
}

}  // namespace hexaglide::app
