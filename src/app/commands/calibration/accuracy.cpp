#include "commands/calibration/accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <ostream>
#include <string>
#include <vector>

#include "commands/workspace/workspace.hpp"
#include "io/report_format.hpp"
#include "io/tolerances_file.hpp"
#include "output/output_files.hpp"
#include "output/progress_line.hpp"

namespace hexaglide::app {

namespace {

/// Parameters named in the report and the JSON key `dominant`, the largest contributions first.
constexpr std::size_t kDominant = 5;

/// Machines drawn at each pose of the Monte Carlo check (its RMS within a few per cent).
constexpr int kMonteCarloDraws = 200;

struct Dominant {
  std::string name;
  double share = 0.0;  ///< of the mean squared position error
  double rms = 0.0;    ///< its own RMS position error over the map (mm)
};

/// The parameters (or groups) by their contribution to the mean squared position error.
std::vector<Dominant> dominant(const AccuracyMap& map, const Tolerances& t, bool by_group) {
  std::vector<Dominant> out;
  const double total = map.position_rms * map.position_rms;
  for (std::size_t k = 0; k < t.parameters.size(); ++k) {
    const std::string name =
        by_group ? std::string(group_name(t.parameters[k].group)) : parameter_name(t.parameters[k]);
    auto it = std::find_if(out.begin(), out.end(), [&](const Dominant& d) { return d.name == name; });
    if (it == out.end()) it = out.insert(out.end(), Dominant{name});
    it->rms += map.position_contribution[k];  // a sum of squares until the end
  }
  for (Dominant& d : out) {
    d.share = total > 0.0 ? d.rms / total : 0.0;
    d.rms = std::sqrt(d.rms);
  }
  std::stable_sort(out.begin(), out.end(), [](const Dominant& a, const Dominant& b) { return a.share > b.share; });
  return out;
}

nlohmann::json pose_json(const Pose& q) { return nlohmann::json::array({q[0], q[1], q[2], q[3], q[4], q[5]}); }

/// accuracy.csv: x,y,z,position_rms,position_worst,angle_rms,angle_worst of every point, streamed.
void write_csv(Context& ctx, const AccuracyMap& map) {
  AtomicFile file = ctx.output.open("accuracy.csv");
  BufferedWriter out(file);
  out.put("x,y,z,position_rms,position_worst,angle_rms,angle_worst\n");
  for (const AccuracyPoint& p : map.points) {
    for (const double v : {p.position.x(), p.position.y(), p.position.z(), p.error.position_rms, p.error.position_worst,
                           p.error.angle_rms}) {
      out.put(v);
      out.put(',');
    }
    out.put(p.error.angle_worst);
    out.put('\n');
  }
  out.flush();
  file.commit();
}

/// The poses of the Monte Carlo check: the map's point nearest its middle and the two worst.
std::vector<Pose> check_poses(const AccuracyMap& map) {
  Vector3 middle = Vector3::Zero();
  for (const AccuracyPoint& p : map.points) middle += p.position / static_cast<double>(map.points.size());
  const AccuracyPoint* nearest = &map.points.front();
  for (const AccuracyPoint& p : map.points)
    if ((p.position - middle).norm() < (nearest->position - middle).norm()) nearest = &p;
  const Vector3& r = map.orientation;
  std::vector<Pose> poses{Pose(nearest->position, r), map.position_worst.pose};
  if (map.angle_worst.pose != map.position_worst.pose) poses.push_back(map.angle_worst.pose);
  return poses;
}

std::string point_text(const Vector3& p) {
  return "(" + fixed(p.x(), 0) + ", " + fixed(p.y(), 0) + ", " + fixed(p.z(), 0) + ") mm";
}

}  // namespace

std::string tolerances_text(const Tolerances& t) {
  std::string s;
  for (const GeometryGroup g : kGeometryGroups) {
    std::vector<double> sds;
    for (std::size_t k = 0; k < t.parameters.size(); ++k)
      if (t.parameters[k].group == g) sds.push_back(t.sd[k]);
    if (sds.empty()) continue;
    const auto [lo, hi] = std::minmax_element(sds.begin(), sds.end());
    const std::string unit = g == GeometryGroup::rail_direction ? " rad" : " mm";
    (s += s.empty() ? "" : ", ") += std::string(group_name(g)) + " " + shortest(*lo) +
                                    (*hi > *lo ? " to " + shortest(*hi) : "") + unit + " (" +
                                    std::to_string(sds.size()) + ")";
  }
  return s;
}

std::optional<OptionError> find_accuracy_option_error(const AccuracyOptions& options) {
  return check_positive("step", options.step, kMaxWorkspaceStep);
}

ExitStatus run_accuracy(const AccuracyOptions& options, Context& ctx) {
  throw_if_invalid(find_accuracy_option_error(options));
  const Tolerances tolerances = load_tolerances(options.tolerances);
  check_grid_step(ctx.robot, options.step);
  const AccuracyMap map = [&] {
    ProgressLine line(ctx);  // erased before the report
    return map_accuracy(ctx.robot, tolerances, options.orientation, options.step, line.sink());
  }();
  if (map.empty()) {
    ctx.err << "No position is in the workspace at orientation " << format_vector(options.orientation, 4)
            << " rad: no grid point of step " << shortest(options.step) << " mm passes the pose check"
            << (map.singular > 0 ? " away from a direct singularity" : "") << "\n";
    if (ctx.common.json)
      ctx.out << nlohmann::json{{"position_rms", nullptr},
                                {"position_worst", nullptr},
                                {"angle_rms", nullptr},
                                {"angle_worst", nullptr},
                                {"dominant", nlohmann::json::array()},
                                {"files", ctx.output.written()}}
                     .dump(2)
              << '\n';
    return ExitStatus::no_solution;
  }
  write_csv(ctx, map);
  if (!ctx.common.no_images) write_accuracy_picture(ctx, map, tolerances);
  const std::vector<Dominant> parameters = dominant(map, tolerances, false);
  const std::size_t shown = std::min(kDominant, parameters.size());

  if (ctx.common.json) {
    nlohmann::json top = nlohmann::json::array();
    for (std::size_t k = 0; k < shown; ++k)
      top.push_back({{"name", parameters[k].name}, {"share", parameters[k].share}, {"rms", parameters[k].rms}});
    ctx.out << nlohmann::json{{"position_rms", map.position_rms},
                              {"position_worst",
                               {{"value", map.position_worst.value}, {"pose", pose_json(map.position_worst.pose)}}},
                              {"angle_rms", map.angle_rms},
                              {"angle_worst",
                               {{"value", map.angle_worst.value}, {"pose", pose_json(map.angle_worst.pose)}}},
                              {"dominant", top},
                              {"files", ctx.output.written()}}
                   .dump(2)
            << '\n';
    return ExitStatus::ok;
  }
  ctx.out << "Accuracy: the pose error the tolerances buy (linear model: the controller commands the nominal "
             "readings)\n"
          << "  tolerances (standard deviations, " << options.tolerances.string()
          << "): " << tolerances_text(tolerances) << "\n"
          << "  orientation (rx, ry, rz) = " << format_vector(options.orientation, 4) << " rad, grid step "
          << shortest(options.step) << " mm: " << map.points.size() << " points of the workspace";
  if (map.singular > 0) ctx.out << " (and " << map.singular << " at a direct singularity, left out)";
  ctx.out << "\n"
          << "Position error of the platform centre C (mm):\n"
          << "  RMS over the map = " << fixed(map.position_rms, 4) << " (each point's: the RMS of |dC|)\n"
          << "  worst = " << fixed(map.position_worst.value, 4)
          << " (3 sigma along the point's worst direction) at\n    " << describe_pose(map.position_worst.pose) << "\n"
          << "Orientation error (rad, the rotation angle):\n"
          << "  RMS over the map = " << format_error(map.angle_rms) << "\n"
          << "  worst = " << format_error(map.angle_worst.value) << " (3 sigma) at\n    "
          << describe_pose(map.angle_worst.pose) << "\n"
          << "What dominates the mean squared position error:\n";
  for (std::size_t k = 0; k < shown; ++k)
    ctx.out << "  " << parameters[k].name << ": " << fixed(100.0 * parameters[k].share, 1) << "% (alone "
            << fixed(parameters[k].rms, 4) << " mm RMS)\n";
  ctx.out << "  by group:";
  for (const Dominant& g : dominant(map, tolerances, true))
    ctx.out << " " << g.name << " " << fixed(100.0 * g.share, 1) << "%";
  ctx.out << "\nThe linear model checked by Monte Carlo (" << kMonteCarloDraws
          << " machines drawn at each pose, forward kinematics from the nominal readings):\n";
  std::uint32_t seed = 1;
  for (const Pose& q : check_poses(map)) {
    PoseErrorModel model(ctx.robot, tolerances);
    const PoseError linear = *model.evaluate(q);
    const MonteCarloPoseError mc = monte_carlo_pose_error(ctx.robot, tolerances, q, kMonteCarloDraws, seed++);
    ctx.out << "  at " << point_text(q.position()) << ": position RMS " << fixed(mc.position_rms, 4) << " mm (linear "
            << fixed(linear.position_rms, 4) << "), angle RMS " << format_error(mc.angle_rms) << " rad (linear "
            << format_error(linear.angle_rms) << ")";
    if (mc.solved < mc.draws)
      ctx.out << "; " << mc.draws - mc.solved << " draws left out (no robot, or forward kinematics did not converge)";
    ctx.out << "\n";
  }
  return ExitStatus::ok;
}

}  // namespace hexaglide::app
