#include "commands/calibration/measurement_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "exit_status.hpp"
#include "io/csv.hpp"

namespace hexaglide::app {
namespace {

constexpr std::array<std::string_view, 6> kReadingColumns{"z1", "z2", "z3", "z4", "z5", "z6"};
constexpr std::array<std::string_view, 6> kPoseNames{"x", "y", "z", "rx", "ry", "rz"};
constexpr std::array<std::string_view, 4> kTargetColumns{"target", "px", "py", "pz"};
/// The most columns a measurement file's header may have (other columns are ignored).
constexpr std::size_t kMaxColumns = 256;

bool content(std::string_view line) {
  const std::size_t first = line.find_first_not_of(" \t");
  return first != std::string_view::npos && line[first] != '#';
}

}  // namespace

MeasurementFile read_measurements(const std::filesystem::path& file) {
  MeasurementFile out;
  out.file = file;
  LineReader lines(file);
  std::string_view line;
  const auto where = [&] { return file.string() + ":" + std::to_string(lines.line_number()) + ": "; };
  while (lines.next(line) && !content(line)) {
  }
  if (!content(line))
    throw InputError(file.string() + ": no header line: expected z1,...,z6 with x,y,z,rx,ry,rz or target,px,py,pz");
  std::vector<std::string_view> fields(kMaxColumns);
  const std::size_t count = split_fields(line, fields);
  if (count > kMaxColumns) throw InputError(where() + "more than " + std::to_string(kMaxColumns) + " columns");
  std::vector<std::string> header(fields.begin(), fields.begin() + static_cast<std::ptrdiff_t>(count));
  const auto column = [&](std::string_view name) -> std::optional<std::size_t> {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) return std::nullopt;
    return static_cast<std::size_t>(it - header.begin());
  };
  std::array<std::size_t, 6> z{};
  for (std::size_t i = 0; i < 6; ++i) {
    const auto c = column(kReadingColumns[i]);
    if (!c) throw InputError(where() + "the header has no column " + std::string(kReadingColumns[i]));
    z[i] = *c;
  }
  std::array<std::size_t, 6> pose{};
  std::array<std::size_t, 4> target{};
  bool whole = true, has_target = true;
  for (std::size_t i = 0; i < 6; ++i) {
    const auto c = column(kPoseNames[i]);
    whole = whole && c.has_value();
    if (c) pose[i] = *c;
  }
  for (std::size_t i = 0; i < 4; ++i) {
    const auto c = column(kTargetColumns[i]);
    has_target = has_target && c.has_value();
    if (c) target[i] = *c;
  }
  if (whole == has_target)
    throw InputError(where() + (whole ? "the header has both x,y,z,rx,ry,rz and target,px,py,pz: give one"
                                      : "the header needs x,y,z,rx,ry,rz (whole poses) or target,px,py,pz (targets)"));
  const auto number = [&](std::size_t c, std::string_view name) {
    double value = 0.0;
    if (!parse_csv_number(fields[c], value))
      throw InputError(
          where() + "column " + std::to_string(c + 1) + " (" + std::string(name) + "): " +
          (fields[c].empty() ? std::string("empty") : "'" + std::string(fields[c]) + "' is not a finite number"));
    return value;
  };
  while (lines.next(line)) {
    if (!content(line)) continue;
    const std::size_t n = split_fields(line, fields);
    if (n != header.size())
      throw InputError(where() + "expected " + std::to_string(header.size()) + " columns as in the header, got " +
                       std::to_string(n));
    CalibrationMeasurement m;
    for (std::size_t i = 0; i < 6; ++i) m.z[static_cast<Eigen::Index>(i)] = number(z[i], kReadingColumns[i]);
    if (whole) {
      Pose q;
      for (std::size_t i = 0; i < 6; ++i) q[static_cast<Eigen::Index>(i)] = number(pose[i], kPoseNames[i]);
      m.pose = q;
    } else {
      const double id = number(target[0], "target");
      if (id != std::floor(id) || std::abs(id) > 1e9)
        throw InputError(where() + "column " + std::to_string(target[0] + 1) + " (target): an id is a whole number");
      m.target = static_cast<int>(id);
      for (std::size_t i = 0; i < 3; ++i)
        m.p_target[static_cast<Eigen::Index>(i)] = number(target[i + 1], kTargetColumns[i + 1]);
    }
    out.measurements.push_back(m);
    out.lines.push_back(lines.line_number());
  }
  if (out.measurements.empty()) throw InputError(file.string() + ": no measurement");
  return out;
}

PoseFile read_poses(const std::filesystem::path& file) {
  PoseFile out;
  CsvReader in(file, kPoseNames);
  std::array<double, 6> row{};
  while (in.next(row)) {
    out.poses.emplace_back(Eigen::Map<const Vector6>(row.data()));
    out.lines.push_back(in.line_number());
  }
  if (out.poses.empty()) throw InputError(file.string() + ": no pose");
  return out;
}

}  // namespace hexaglide::app
