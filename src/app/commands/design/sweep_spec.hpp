#pragma once
/// A design study's SPEC (docs/interface.md "Design studies"): the base robot, the robot-file
/// keys varied and how, and the figures computed for each design.
#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands/ball/ball.hpp"
#include "hexaglide/certify/find_limit.hpp"
#include "hexaglide/workspace/singularity_scan.hpp"
#include "input/timed_rows.hpp"

namespace hexaglide::app {

/// Most designs a study may have (its rows are kept in memory until written).
inline constexpr std::size_t kMaxDesigns = 1'000'000;

/// `figures.workspace`: the workspace's volume and grid points at each orientation.
struct WorkspaceFigures {
  std::vector<Vector3> orientations;  ///< rx, ry, rz (rad); default the level one
  double step = 10.0;                 ///< grid step (mm), as `workspace --step`
};

/// `figures.id`: the sizing `id` reports for a pose trajectory.
struct IdFigures {
  std::filesystem::path file;  ///< as named (relative to the SPEC)
  PoseTrajectory trajectory;   ///< read once, for every design
};

/// A figure column: its name and whether a larger value is the better design.
struct FigureColumn {
  std::string name;
  bool larger_is_better = true;
  std::string unit;  ///< docs/interface.md "Design studies": "mm^3", "rad", "N", "mm/s", "s", "mm", or none
};

/// The figure column named `name` (its direction), or nothing when it is not a figure's name
/// (a varied key, `design`, `error`).
std::optional<FigureColumn> figure_column(const std::string& name);

/// The unit of a varied robot-file key (docs/interface.md "Robot parameters": lengths mm,
/// masses kg, ...), e.g. "mm" for `bar_length` and `legs.3.rail_point.x`; empty for a ratio
/// or a key whose unit is not known.
std::string parameter_unit(const std::string& key);

struct SweepSpec {
  std::filesystem::path file;
  /// The base robot file's JSON object ({} for the thesis' robot), and its name for messages.
  nlohmann::json base = nlohmann::json::object();
  /// The varied keys (dotted, as in the robot file), in the SPEC's order, and each design's
  /// values, in that order.
  std::vector<std::string> keys;
  std::vector<std::vector<double>> designs;
  std::optional<WorkspaceFigures> workspace;
  std::optional<SingularityScanOptions> singularities;
  std::optional<LimitOptions> certify;
  std::optional<IdFigures> id;
  std::optional<BallOptions> ball;
  /// The two figures sweep.png plots against each other (`plot`, default the first two).
  std::array<std::string, 2> plot;
};

/// Reads and checks SPEC (JSON; paths in it relative to it). Throws InputError naming the key
/// for anything that makes no study: an unknown key, a varied key no robot file has, an empty
/// list or range, a Latin hypercube over a list, no figure, a figure's bad option, a trajectory
/// file that cannot be read. `robot_file` (`--robot`) is the base robot when SPEC names none.
SweepSpec read_sweep_spec(const std::filesystem::path& file, const std::filesystem::path& robot_file);

/// The figure columns of sweep.csv, in order (docs/interface.md "Design studies").
std::vector<FigureColumn> figure_columns(const SweepSpec& spec);

/// The text after "SOURCE: " of a robot-file message (robot_file.hpp names its source first).
std::string without_source(const std::string& message);

/// The robot-file JSON of design `values` (spec.keys set on spec.base).
nlohmann::json design_json(const SweepSpec& spec, const std::vector<double>& values);

}  // namespace hexaglide::app
