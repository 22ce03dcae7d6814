#include "commands/dynamics/path.hpp"

#include <ostream>
#include <vector>

#include "hexaglide/render/renderer.hpp"
#include "io/report_format.hpp"
#include "output/pictures.hpp"

namespace hexaglide::app {
namespace {

/// "(x, y, z)" with at most 2 decimals. Appended piece by piece: GCC 12 warns falsely
/// (-Wrestrict, PR 105329) on "(" + std::string.
std::string short_point(const Vector3& p) {
  std::string s(1, '(');
  for (int k = 0; k < 3; ++k) (s += rounded(p[k], 2)) += k < 2 ? ", " : ")";
  return s;
}

}  // namespace

std::optional<OptionError> find_path_option_error(const PathOptions& options) {
  return find_fd_option_error(options.fd);
}

ExitStatus run_path(const PathOptions& options, Context& ctx) {
  throw_if_invalid(find_path_option_error(options));
  Simulation sim = set_up_simulation(options.fd);
  if (!initial_pose_inside(sim, options.fd, ctx)) return ExitStatus::no_solution;
  AtomicFile file = ctx.output.open("path.csv");
  BufferedWriter csv(file);
  csv.put("t,px,py,pz\n");
  render::PointPath path;
  const ForwardDynamicsSummary summary = run_simulation(sim, options.fd, ctx, [&](const DynamicsSample& s) {
    const Vector3 p_W = s.state.p_WC + s.state.R_WP() * options.point;
    csv.put(s.t);
    for (int k = 0; k < 3; ++k) {
      csv.put(',');
      csv.put(p_W[k]);
    }
    csv.put('\n');
    path.t.push_back(s.t);
    path.p_W.push_back(p_W);
  });
  csv.flush();
  file.commit();

  if (!ctx.common.json) {
    report_simulation(sim, options.fd, summary, ctx);
    ctx.out << "Point " << format_vector(options.point, 4) << " (platform frame, mm): from "
            << format_vector(path.p_W.front(), 4) << " to " << format_vector(path.p_W.back(), 4) << " (world, mm).\n";
  }
  if (!ctx.common.no_images) {
    const Pose q = summary.final_state.pose();
    path.title = "Path of the platform point " + short_point(options.point) + " mm, t = 0 to " +
                 rounded(summary.final_time, 4) + " s";
    write_png(ctx, "path.png", renderer(ctx).draw_path(ctx.robot, q, inverse_kinematics(ctx.robot, q), path));
  }
  if (ctx.common.json) {
    nlohmann::json j = simulation_json(summary);
    j["point"] = {options.point.x(), options.point.y(), options.point.z()};
    j["files"] = ctx.output.written();
    ctx.out << j.dump(2) << '\n';
  }
  return ExitStatus::ok;
}

}  // namespace hexaglide::app
