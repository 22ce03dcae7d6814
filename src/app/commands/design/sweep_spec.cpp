#include "commands/design/sweep_spec.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <random>
#include <set>
#include <sstream>

#include "commands/dynamics/id.hpp"
#include "commands/workspace/singularities.hpp"
#include "commands/workspace/workspace.hpp"
#include "exit_status.hpp"
#include "hexaglide/calibration/geometry_parameters.hpp"
#include "io/report_format.hpp"
#include "io/robot_file.hpp"

namespace hexaglide::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

constexpr std::size_t kMaxSpecSize = std::size_t{1} << 24;

/// Messages name the SPEC file and the dotted key: "study.json: vary.bar_length: ...", the
/// root as the robot file's messages name it: "study.json: the top level: ...".
struct Where {
  std::string file;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(file + ": " + (key.empty() ? std::string("the top level") : key) + ": " + what);
  }
};

/// Refuses a non-object and keys outside `known`.
void check_keys(const ordered_json& object, const std::string& key, const std::set<std::string>& known,
                const Where& at) {
  if (!object.is_object()) at.fail(key, std::string("expected an object, got ") + object.type_name());
  for (const auto& [name, unused] : object.items()) {
    if (known.count(name)) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    throw InputError(at.file + ": unknown key '" + (key.empty() ? name : key + "." + name) + "' (known keys" +
                     (key.empty() ? "" : " of " + key) + ": " + list + ")");
  }
}

double number(const ordered_json& v, const std::string& key, const Where& at) {
  if (!v.is_number()) at.fail(key, std::string("expected a number, got ") + v.type_name());
  const double x = v.get<double>();
  if (!std::isfinite(x)) at.fail(key, "expected a finite number");
  return x;
}

double number_in(const ordered_json& v, const std::string& key, double lo, double hi, bool lo_open, const Where& at) {
  const double x = number(v, key, at);
  if ((lo_open ? !(x > lo) : !(x >= lo)) || !(x <= hi))
    at.fail(key, "must be in " + std::string(lo_open ? "(" : "[") + shortest(lo) + ", " + shortest(hi) + "], got " +
                     shortest(x));
  return x;
}

std::int64_t integer_in(const ordered_json& v, const std::string& key, std::int64_t lo, std::int64_t hi,
                        const Where& at) {
  const double x = number(v, key, at);
  if (x != std::floor(x) || x < static_cast<double>(lo) || x > static_cast<double>(hi))
    at.fail(key, "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
                     shortest(x));
  return static_cast<std::int64_t>(x);
}

Vector2 point2(const ordered_json& v, const std::string& key, const Where& at) {
  if (!v.is_array() || v.size() != 2) at.fail(key, "expected [x, y] (mm)");
  return {number(v[0], key, at), number(v[1], key, at)};
}

fs::path relative_to(const fs::path& spec, const ordered_json& v, const std::string& key, const Where& at) {
  if (!v.is_string() || v.get<std::string>().empty()) at.fail(key, "expected a file name");
  const fs::path p = v.get<std::string>();
  return p.is_absolute() ? p : spec.parent_path() / p;
}

/// Sets `legs.N.FIELD` (docs/interface.md "Design studies": a leg's own value) in `root`, giving
/// it a `legs` array of six empty objects if it has none. A point's or a direction's component is
/// named as calibrate names it (`legs.2.rail_point.x`, `legs.6.rail_direction.y` a slope,
/// `legs.1.platform_joint.z`) and set by set_parameter, the field's other components keeping the
/// robot's values so far (this design's keys before it set on the base); every other field is a
/// number written as given, and the robot file's reader names one it does not know.
void set_leg_key(nlohmann::json& root, const std::string& key, double value) {
  const std::string rest = key.substr(std::strlen("legs."));
  const std::size_t dot = rest.find('.');
  const std::string number = rest.substr(0, dot);
  if (number.size() != 1 || number[0] < '1' || number[0] > '6')
    throw RobotKeyError("robot: legs." + number + ": a leg is named by its number, 1 to 6");
  if (dot == std::string::npos) throw RobotKeyError("robot: " + key + " holds a leg's keys, not a value");
  const std::size_t leg = static_cast<std::size_t>(number[0] - '1');
  const std::string field = rest.substr(dot + 1, rest.find('.', dot + 1) - dot - 1);
  const std::string path = rest.substr(dot + 1);
  if (!root.contains("legs")) root["legs"] = nlohmann::json::array();
  while (root["legs"].size() < static_cast<std::size_t>(kLegs)) root["legs"].push_back(nlohmann::json::object());
  nlohmann::json& object = root["legs"].at(leg);  // the base is a robot: six objects
  const std::optional<GeometryParameter> component = parameter_named(key);
  if (component && group_size(component->group) > 1) {
    RobotParameters p = robot_parameters_from_json(root, "robot");
    set_parameter(p, Robot(p), *component, value);
    const LegOverrides& o = p.leg_overrides[leg];
    const Vector3& v = component->group == GeometryGroup::rail_point       ? *o.rail_point
                       : component->group == GeometryGroup::rail_direction ? *o.rail_direction
                                                                           : *o.platform_joint;
    object[field] = {v.x(), v.y(), v.z()};
    return;
  }
  if (field == "rail_point" || field == "rail_direction" || field == "platform_joint")
    throw RobotKeyError("robot: " + key + " is not a value: vary a component, legs." + number + "." + field +
                        (field == "platform_joint" ? ".x, .y or .z" : ".x or .y") +
                        (field == "rail_point"       ? " (across the rail)"
                         : field == "rail_direction" ? " (a slope)"
                                                     : ""));
  if (path != field) throw RobotKeyError("robot: legs." + number + "." + field + " holds a value, not keys");
  object[field] = value;
}

/// Sets the dotted key of a robot file's JSON to `value`, or throws RobotKeyError when a part
/// of it holds a value, not a group of keys.
void set_dotted(nlohmann::json& root, const std::string& key, double value) {
  if (key == "legs") throw RobotKeyError("robot: legs holds the six legs' keys, not a value");
  if (key.rfind("legs.", 0) == 0) return set_leg_key(root, key, value);
  nlohmann::json* node = &root;
  std::size_t start = 0;
  for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
    node = &(*node)[key.substr(start, dot - start)];
    if (!node->is_null() && !node->is_object())
      throw RobotKeyError("robot: " + key.substr(0, dot) + " holds a value, not keys");
    start = dot + 1;
  }
  if (!node->is_null() && !node->is_object()) throw RobotKeyError("robot: " + key + " is not a key");
  (*node)[key.substr(start)] = value;
}

struct Varied {
  std::string key;
  std::vector<double> values;  ///< a list's, or a range's points
  bool range = false;
  double from = 0, to = 0;
};

Varied read_varied(const std::string& key, const ordered_json& v, bool sampled, const Where& at) {
  const std::string where = "vary." + key;
  Varied r{key, {}, false, 0, 0};
  if (v.is_array()) {
    if (v.empty()) at.fail(where, "the list of values is empty");
    if (v.size() > kMaxDesigns) at.fail(where, "more than " + std::to_string(kMaxDesigns) + " values");
    for (const auto& x : v) r.values.push_back(number(x, where, at));
    return r;
  }
  if (!v.is_object()) at.fail(where, "expected a list of values or a range {\"from\", \"to\", \"step\"}");
  check_keys(v, where, {"from", "to", "step"}, at);
  if (!v.contains("from") || !v.contains("to")) at.fail(where, "a range needs \"from\" and \"to\"");
  r.range = true;
  r.from = number(v["from"], where + ".from", at);
  r.to = number(v["to"], where + ".to", at);
  if (r.from > r.to)
    at.fail(where, "the range from " + shortest(r.from) + " to " + shortest(r.to) + " is empty (from > to)");
  if (sampled) return r;  // a Latin hypercube takes points anywhere in [from, to]
  if (!v.contains("step")) at.fail(where, "a range needs a \"step\" (or a \"sample\" to draw its points)");
  const double step = number(v["step"], where + ".step", at);
  if (!(step > 0)) at.fail(where + ".step", "must be positive, got " + shortest(step));
  const double count = std::floor((r.to - r.from) / step * (1 + 1e-12) + 1e-9) + 1;
  if (!(count <= static_cast<double>(kMaxDesigns)))
    at.fail(where, "the range has more than " + std::to_string(kMaxDesigns) + " values");
  for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k) r.values.push_back(r.from + k * step);
  return r;
}

/// Every combination, in the order of the keys, the last varying fastest.
std::vector<std::vector<double>> grid_designs(const std::vector<Varied>& varied, const Where& at) {
  double count = 1;
  for (const Varied& v : varied) count *= static_cast<double>(v.values.size());
  if (count > static_cast<double>(kMaxDesigns))
    at.fail("vary", "the combinations make " + shortest(count) + " designs, more than " + std::to_string(kMaxDesigns));
  std::vector<std::vector<double>> designs;
  std::vector<std::size_t> index(varied.size(), 0);
  for (std::size_t d = 0; d < static_cast<std::size_t>(count); ++d) {
    std::vector<double> values;
    for (std::size_t k = 0; k < varied.size(); ++k) values.push_back(varied[k].values[index[k]]);
    designs.push_back(std::move(values));
    for (std::size_t k = varied.size(); k-- > 0;) {
      if (++index[k] < varied[k].values.size()) break;
      index[k] = 0;
    }
  }
  return designs;
}

/// N points of a Latin hypercube over the ranges: in each dimension, one point in each of N
/// equal strata, the strata shuffled and the point placed in its stratum at random. From
/// std::mt19937_64 (its output is fixed by the standard) by integer arithmetic only, so that a
/// seed gives the same designs on every machine.
std::vector<std::vector<double>> latin_hypercube(const std::vector<Varied>& varied, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  const auto unit = [&generator] { return static_cast<double>(generator() >> 11) * 0x1.0p-53; };
  std::vector<std::vector<double>> designs(n, std::vector<double>(varied.size()));
  for (std::size_t k = 0; k < varied.size(); ++k) {
    std::vector<std::size_t> strata(n);
    for (std::size_t i = 0; i < n; ++i) strata[i] = i;
    for (std::size_t i = n; i-- > 1;) std::swap(strata[i], strata[generator() % (i + 1)]);
    const Varied& v = varied[k];
    for (std::size_t i = 0; i < n; ++i)
      designs[i][k] = v.from + (v.to - v.from) * ((static_cast<double>(strata[i]) + unit()) / static_cast<double>(n));
  }
  return designs;
}

WorkspaceFigures read_workspace(const ordered_json& v, const Where& at) {
  check_keys(v, "figures.workspace", {"orientations", "step"}, at);
  WorkspaceFigures w;
  if (v.contains("step")) w.step = number_in(v["step"], "figures.workspace.step", 0, kMaxWorkspaceStep, true, at);
  if (!v.contains("orientations")) {
    w.orientations.push_back(Vector3::Zero());
    return w;
  }
  const ordered_json& list = v["orientations"];
  const std::string key = "figures.workspace.orientations";
  if (!list.is_array() || list.empty() || list.size() > 100) at.fail(key, "expected a list of 1 to 100 [rx, ry, rz]");
  for (const auto& r : list) {
    if (!r.is_array() || r.size() != 3) at.fail(key, "expected [rx, ry, rz] (rad), got " + r.dump());
    w.orientations.emplace_back(number(r[0], key, at), number(r[1], key, at), number(r[2], key, at));
  }
  return w;
}

SingularityScanOptions read_singularities(const ordered_json& v, const Where& at) {
  check_keys(v, "figures.singularities", {"max_angle", "step"}, at);
  SingularityScanOptions s;
  if (v.contains("max_angle"))
    s.max_angle = number_in(v["max_angle"], "figures.singularities.max_angle", 0, kMaxScanAngle, true, at);
  if (v.contains("step")) s.step = number_in(v["step"], "figures.singularities.step", 0, kMaxWorkspaceStep, true, at);
  return s;
}

LimitOptions read_certify(const ordered_json& v, const Where& at) {
  check_keys(v, "figures.certify", {"tolerance", "max_boxes", "min_bar_angle"}, at);
  LimitOptions l;
  if (v.contains("tolerance"))
    l.tolerance = number_in(v["tolerance"], "figures.certify.tolerance", 0, std::numbers::pi, true, at);
  if (v.contains("max_boxes"))
    l.certify.max_boxes = integer_in(v["max_boxes"], "figures.certify.max_boxes", 1, 2'000'000'000, at);
  if (v.contains("min_bar_angle"))
    l.certify.min_bar_angle =
        number_in(v["min_bar_angle"], "figures.certify.min_bar_angle", 0, std::numbers::pi / 2 - 1e-9, false, at);
  // The designs share the cores (sweep --jobs), each certification runs on one.
  l.certify.threads = 1;
  l.certify.record_tiles = false;
  return l;
}

BallOptions read_ball(const fs::path& spec, const ordered_json& v, const Where& at) {
  check_keys(v, "figures.ball", {"target", "path", "path_radius", "path_period", "time", "start"}, at);
  BallOptions o;
  if (v.contains("target")) o.target = point2(v["target"], "figures.ball.target", at);
  if (v.contains("path")) {
    const ordered_json& p = v["path"];
    if (!p.is_string()) at.fail("figures.ball.path", "expected circle, figure8 or a file name");
    const std::string name = p.get<std::string>();
    if (name == "circle") {
      o.path = BallPathKind::circle;
    } else if (name == "figure8") {
      o.path = BallPathKind::figure_eight;
    } else {
      o.path = BallPathKind::file;
      o.path_file = relative_to(spec, p, "figures.ball.path", at);
    }
    if (o.target) at.fail("figures.ball", "a target and a path cannot go together");
  }
  if (v.contains("path_radius")) o.path_radius = number(v["path_radius"], "figures.ball.path_radius", at);
  if (v.contains("path_period")) o.path_period = number(v["path_period"], "figures.ball.path_period", at);
  if (v.contains("time")) o.time = number(v["time"], "figures.ball.time", at);
  if (v.contains("start")) o.start = point2(v["start"], "figures.ball.start", at);
  if (const auto e = find_ball_option_error(o)) at.fail("figures.ball", describe(*e, ""));
  return o;
}

std::string read_text(const fs::path& file) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw InputError("cannot read '" + file.string() + "': it is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot read '" + file.string() + "': " + std::strerror(errno));
  std::string text(kMaxSpecSize + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxSpecSize) throw InputError("'" + file.string() + "' is larger than 16 MiB");
  return text;
}

template <class Json>
Json parse_json(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    std::string message = e.what();
    const std::size_t at = message.find("] ");
    if (at != std::string::npos) message.erase(0, at + 2);
    throw InputError(source + ": not valid JSON: " + message);
  }
}

}  // namespace

std::string without_source(const std::string& message) {
  const std::size_t at = message.find(": ");
  return at == std::string::npos ? message : message.substr(at + 2);
}

nlohmann::json design_json(const SweepSpec& spec, const std::vector<double>& values) {
  nlohmann::json j = spec.base;
  for (std::size_t k = 0; k < spec.keys.size(); ++k) set_dotted(j, spec.keys[k], values[k]);
  return j;
}

namespace {

const std::vector<std::string> kIdFigureColumns{"id_max_abs_force", "id_rms_force", "id_max_abs_slider_speed"};
const std::vector<std::string> kBallFigureColumns{"ball_settling_time", "ball_rms_error", "ball_path_rms_error",
                                                  "ball_peak_tilt", "ball_peak_slider_speed"};

}  // namespace

std::optional<FigureColumn> figure_column(const std::string& name) {
  // Room and margins are better larger; forces, speeds, times and errors smaller.
  for (const char* prefix : {"workspace_volume_", "workspace_points_"})
    if (name.rfind(prefix, 0) == 0 && name.size() > std::strlen(prefix) &&
        name.find_first_not_of("0123456789", std::strlen(prefix)) == std::string::npos)
      return FigureColumn{name, true, name.rfind("workspace_volume_", 0) == 0 ? "mm^3" : ""};
  if (name == "first_singular_angle" || name == "certified_angle") return FigureColumn{name, true, "rad"};
  for (const auto* names : {&kIdFigureColumns, &kBallFigureColumns})
    if (std::find(names->begin(), names->end(), name) != names->end()) {
      const auto ends = [&](std::string_view tail) { return name.ends_with(tail); };
      const std::string unit = ends("_force")   ? "N"
                               : ends("_speed") ? "mm/s"
                               : ends("_time")  ? "s"
                               : ends("_tilt")  ? "rad"
                                                : "mm";  // the ball's errors
      return FigureColumn{name, false, unit};
    }
  return std::nullopt;
}

std::string parameter_unit(const std::string& key) {
  const auto ends = [&](std::string_view tail) { return key.ends_with(tail); };
  if (ends("mass")) return "kg";
  if (ends("viscous_friction")) return "N s/m";
  if (ends("coulomb_friction") || ends("max_force")) return "N";
  if (ends("max_speed")) return "mm/s";
  if (ends("max_acceleration")) return "mm/s^2";
  if (ends("_angle")) return "rad";
  if (ends("gravity")) return "m/s^2";
  for (const char* length :
       {"length", "radius", "offset", "bottom", "position", "thickness", "diameter", "rail_point.x", "rail_point.y",
        "rail_point.z", "platform_joint.x", "platform_joint.y", "platform_joint.z", "encoder_offset", "screw_lead"})
    if (ends(length)) return "mm";
  return "";
}

std::vector<FigureColumn> figure_columns(const SweepSpec& spec) {
  std::vector<std::string> names;
  if (spec.workspace)
    for (std::size_t k = 0; k < spec.workspace->orientations.size(); ++k) {
      names.push_back("workspace_volume_" + std::to_string(k));
      names.push_back("workspace_points_" + std::to_string(k));
    }
  if (spec.singularities) names.emplace_back("first_singular_angle");
  if (spec.certify) names.emplace_back("certified_angle");
  if (spec.id) names.insert(names.end(), kIdFigureColumns.begin(), kIdFigureColumns.end());
  if (spec.ball) names.insert(names.end(), kBallFigureColumns.begin(), kBallFigureColumns.end());
  std::vector<FigureColumn> columns;
  for (const std::string& n : names) columns.push_back(*figure_column(n));
  return columns;
}

SweepSpec read_sweep_spec(const fs::path& file, const fs::path& robot_file) {
  const Where at{file.string()};
  const ordered_json root = parse_json<ordered_json>(read_text(file), file.string());
  check_keys(root, "", {"robot", "vary", "sample", "figures", "plot"}, at);
  SweepSpec spec;
  spec.file = file;

  const fs::path base_file = root.contains("robot") ? relative_to(file, root["robot"], "robot", at) : robot_file;
  if (!base_file.empty()) {
    spec.base = parse_json<nlohmann::json>(read_text(base_file), base_file.string());
    robot_parameters_from_json(spec.base, base_file.string());  // the base itself must be a robot
  }

  if (!root.contains("vary")) at.fail("vary", "missing: name the robot-file keys to vary");
  const ordered_json& vary = root["vary"];
  if (!vary.is_object() || vary.empty()) at.fail("vary", "expected an object of robot-file keys, none given");
  std::optional<std::pair<std::size_t, std::uint64_t>> sample;
  if (root.contains("sample")) {
    const ordered_json& s = root["sample"];
    check_keys(s, "sample", {"latin_hypercube", "seed"}, at);
    if (!s.contains("latin_hypercube")) at.fail("sample", "needs \"latin_hypercube\": the number of designs");
    const auto n = integer_in(s["latin_hypercube"], "sample.latin_hypercube", 1, kMaxDesigns, at);
    const auto seed = s.contains("seed") ? integer_in(s["seed"], "sample.seed", 0, std::int64_t{1} << 53, at) : 1;
    sample = {static_cast<std::size_t>(n), static_cast<std::uint64_t>(seed)};
  }
  std::vector<Varied> varied;
  for (const auto& [key, value] : vary.items()) {
    Varied v = read_varied(key, value, sample.has_value(), at);
    if (sample && !v.range) at.fail("vary." + key, "a Latin hypercube (sample) draws from ranges, not lists");
    // A key no robot file has, found with a value it may take.
    nlohmann::json trial = spec.base;
    try {
      set_dotted(trial, key, v.range ? v.from : v.values.front());
      robot_parameters_from_json(trial, "robot");
    } catch (const RobotKeyError& e) {
      at.fail("vary", "'" + key + "' is not a robot-file key (" + without_source(e.what()) + ")");
    } catch (const InputError&) {
      // A value that makes no robot is that design's result, not the study's error.
    }
    spec.keys.push_back(key);
    varied.push_back(std::move(v));
  }
  spec.designs = sample ? latin_hypercube(varied, sample->first, sample->second) : grid_designs(varied, at);

  if (!root.contains("figures")) at.fail("figures", "missing: name the figures to compute");
  const ordered_json& figures = root["figures"];
  check_keys(figures, "figures", {"workspace", "singularities", "certify", "id", "ball"}, at);
  if (figures.empty()) at.fail("figures", "none given");
  for (const auto& [name, value] : figures.items()) {
    if (name == "workspace") spec.workspace = read_workspace(value, at);
    if (name == "singularities") spec.singularities = read_singularities(value, at);
    if (name == "certify") spec.certify = read_certify(value, at);
    if (name == "ball") spec.ball = read_ball(file, value, at);
    if (name == "id") {
      check_keys(value, "figures.id", {"trajectory"}, at);
      IdFigures id;
      const bool given = value.contains("trajectory");
      id.file =
          given ? relative_to(file, value["trajectory"], "figures.id.trajectory", at) : fs::path(sample_trajectory());
      try {
        id.trajectory = read_id_trajectory(id.file);
      } catch (const InputError& e) {
        // The file's own message ("cannot read 'x.csv': ...", "x.csv:3: ..."), under its key.
        at.fail(given ? "figures.id.trajectory" : "figures.id (the sample trajectory)", e.what());
      }
      spec.id = std::move(id);
    }
  }

  const std::vector<FigureColumn> columns = figure_columns(spec);
  if (root.contains("plot")) {
    const ordered_json& p = root["plot"];
    if (!p.is_array() || p.size() != 2 || !p[0].is_string() || !p[1].is_string())
      at.fail("plot", "expected two figure names, e.g. [\"" + columns.front().name + "\", \"...\"]");
    for (int k = 0; k < 2; ++k) {
      spec.plot[k] = p[k].get<std::string>();
      bool known = false;
      for (const FigureColumn& c : columns) known = known || c.name == spec.plot[k];
      if (!known) at.fail("plot", "'" + spec.plot[k] + "' is not one of this study's figures");
    }
  } else {
    // The first two figures, a workspace's points (its volume over the grid cell) left out.
    std::vector<std::string> candidates;
    for (const FigureColumn& c : columns)
      if (c.name.rfind("workspace_points_", 0) != 0) candidates.push_back(c.name);
    spec.plot[0] = candidates[0];
    spec.plot[1] = candidates.size() > 1 ? candidates[1] : columns.size() > 1 ? columns[1].name : "";
  }
  return spec;
}

}  // namespace hexaglide::app
