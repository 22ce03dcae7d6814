#pragma once
/// The one reader of time-stamped CSV files: pose trajectories (`video`, `id`, `ik`,
/// `ball --trajectory`) and the ball's path (`ball --path`), with one policy and one message
/// format (docs/interface.md "Files", "Exit status"): finite values, times that increase
/// strictly, a command's own bounds on the number of rows; every fault an InputError (status 2)
/// naming the file and line. An unreachable pose of a trajectory is status 1, said by
/// unreachable_row_message.
#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hexaglide/model/robot.hpp"
#include "hexaglide/workspace/pose_check.hpp"
#include "io/csv.hpp"

namespace hexaglide::app {

/// How many rows a command takes, and why it takes no more or no fewer (said in the message).
struct RowBounds {
  std::size_t min_rows = 1;
  std::string_view min_why = {};  ///< after "at least N are needed ", e.g. "to differentiate the motion"
  std::size_t max_rows = std::numeric_limits<std::size_t>::max();
  std::string_view max_why = {};  ///< after "more than N rows", e.g. ": a video has at most that many frames"
};

/// Streams the rows of a CSV file whose header starts with `columns` (the first is t, s):
/// constant memory whatever the file's length.
class TimedRowReader {
 public:
  /// Opens `file` and checks its header; `columns` must outlive the reader. `buffer_size`: as
  /// CsvReader's.
  TimedRowReader(const std::filesystem::path& file, std::span<const std::string_view> columns, RowBounds bounds,
                 std::size_t buffer_size = io::kLineBufferSize);
  /// Reads the next row into `values` (size columns.size()); false at the end of the file, after
  /// checking that it had enough rows. Throws InputError for a malformed row, a time that does
  /// not come after the previous one, or one row too many.
  bool next(std::span<double> values);
  /// Rows read so far.
  std::size_t rows() const { return rows_; }
  /// Line number of the row last read.
  std::size_t line_number() const { return in_.line_number(); }
  /// "FILE:LINE: " for messages about the row last read.
  std::string where() const { return in_.where(); }
  const std::filesystem::path& file() const { return in_.file(); }

 private:
  io::CsvReader in_;
  RowBounds bounds_;
  std::size_t rows_ = 0;
  double previous_ = -std::numeric_limits<double>::infinity();
};

/// A pose trajectory read whole: times, poses and the file line of each.
struct PoseTrajectory {
  std::filesystem::path file;
  std::vector<double> t;
  std::vector<Pose> q;
  std::vector<std::size_t> lines;
};

/// Reads a pose trajectory (columns kPoseColumns) whole, with TimedRowReader's checks.
PoseTrajectory read_pose_trajectory(const std::filesystem::path& file, const RowBounds& bounds);

/// The one message for an unreachable pose of a trajectory file (status 1):
/// "FILE:LINE: pose [x, y, z, rx, ry, rz] unreachable: REASON; nothing written".
std::string unreachable_row_message(const std::string& where, const Pose& q, const PoseCheck& check);

/// The message for the first pose of `trajectory` that fails check_pose with `options`;
/// nothing when every pose passes.
std::optional<std::string> find_unreachable_pose(const Robot& robot, const PoseTrajectory& trajectory,
                                                 const PoseCheckOptions& options = {});

}  // namespace hexaglide::app
