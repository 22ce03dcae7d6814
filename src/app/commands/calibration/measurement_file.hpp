#pragma once
/// The files of calibration (docs/interface.md "Files"): measurements (`z1..z6` and either
/// `x,y,z,rx,ry,rz` or `target,px,py,pz`, columns found by name, others ignored) and the poses
/// to measure (`x,y,z,rx,ry,rz` first).
#include <filesystem>
#include <vector>

#include "hexaglide/calibration/calibration.hpp"

namespace hexaglide::app {

/// Every measurement of `file` with the line it is on. A file without the columns, a row
/// with a value that is not a finite number, or a target id that is not a whole number is an
/// InputError "FILE:LINE: ...".
struct MeasurementFile {
  std::vector<CalibrationMeasurement> measurements;
  std::vector<std::size_t> lines;
  std::filesystem::path file;
};
MeasurementFile read_measurements(const std::filesystem::path& file);

/// The poses of `file` (a CSV starting with x,y,z,rx,ry,rz), with their lines.
struct PoseFile {
  std::vector<Pose> poses;
  std::vector<std::size_t> lines;
};
PoseFile read_poses(const std::filesystem::path& file);

}  // namespace hexaglide::app
