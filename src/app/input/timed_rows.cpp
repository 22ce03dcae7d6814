// The one reader of time-stamped CSV files: timed_rows.hpp.
#include "input/timed_rows.hpp"

#include <array>

#include "exit_status.hpp"
#include "io/report_format.hpp"

namespace hexaglide::app {

TimedRowReader::TimedRowReader(const std::filesystem::path& file, std::span<const std::string_view> columns,
                               RowBounds bounds, std::size_t buffer_size)
    : in_(file, columns, buffer_size), bounds_(bounds) {}

bool TimedRowReader::next(std::span<double> values) {
  if (!in_.next(values)) {
    if (rows_ == 0) throw InputError(file().string() + ": no rows (only the header, comments or blank lines)");
    if (rows_ < bounds_.min_rows)
      throw InputError(file().string() + ": " + std::to_string(rows_) + (rows_ == 1 ? " row" : " rows") +
                       ": at least " + std::to_string(bounds_.min_rows) + " are needed " +
                       std::string(bounds_.min_why));
    return false;
  }
  if (rows_ == bounds_.max_rows)
    throw InputError(where() + "more than " + std::to_string(bounds_.max_rows) + " rows" +
                     std::string(bounds_.max_why));
  if (!(values[0] > previous_))
    throw InputError(where() + "t = " + shortest(values[0]) + " s does not come after the previous row's t = " +
                     shortest(previous_) + " s: the times must increase strictly");
  previous_ = values[0];
  ++rows_;
  return true;
}

PoseTrajectory read_pose_trajectory(const std::filesystem::path& file, const RowBounds& bounds) {
  PoseTrajectory tr;
  tr.file = file;
  TimedRowReader in(file, kPoseColumns, bounds);
  std::array<double, 7> row{};
  while (in.next(row)) {
    tr.t.push_back(row[0]);
    tr.q.emplace_back(Eigen::Map<const Vector6>(row.data() + 1));
    tr.lines.push_back(in.line_number());
  }
  return tr;
}

std::string unreachable_row_message(const std::string& where, const Pose& q, const PoseCheck& check) {
  return where + "pose " + format_vector(q, 4) + " unreachable: " + unreachable_reason(check) + "; nothing written";
}

std::optional<std::string> find_unreachable_pose(const Robot& robot, const PoseTrajectory& trajectory,
                                                 const PoseCheckOptions& options) {
  for (std::size_t k = 0; k < trajectory.q.size(); ++k) {
    const PoseCheck check = check_pose(robot, trajectory.q[k], options);
    if (!check.inside())
      return unreachable_row_message(trajectory.file.string() + ":" + std::to_string(trajectory.lines[k]) + ": ",
                                     trajectory.q[k], check);
  }
  return std::nullopt;
}

}  // namespace hexaglide::app
