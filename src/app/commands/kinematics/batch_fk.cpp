#include "commands/kinematics/batch_fk.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <ostream>
#include <string_view>

#include "commands/kinematics/fk.hpp"
#include "hexaglide/workspace/pose_check.hpp"
#include "io/csv.hpp"
#include "io/report_format.hpp"
#include "output/csv_rows.hpp"

namespace hexaglide::app {

namespace {
/// Failures printed one by one at the most; the rest are counted.
constexpr std::size_t kMaxFailuresShown = 10;
}  // namespace

std::optional<OptionError> find_fk_batch_option_error(const FkBatchOptions& options) {
  return find_fk_solver_error(options.solver);
}

ExitStatus run_fk_batch(const FkBatchOptions& options, Context& ctx) {
  throw_if_invalid(find_fk_batch_option_error(options));
  check_initial_pose(ctx.robot, options.solver);
  CsvReader in(options.actuators_file, kActuatorColumns);
  AtomicFile file = ctx.output.open("fk_poses.csv");
  BufferedWriter out(file);
  out.put("t,x,y,z,rx,ry,rz,iterations,error,reachable\n");
  // Formatted on a second thread while the next samples are solved; columns 8 (iterations) and
  // 10 (reachable, 0 or 1) are whole numbers.
  CsvRowWriter rows(out, 10, (std::uint64_t{1} << 7) | (std::uint64_t{1} << 9));

  FkOptions solver = options.solver;
  FkResult result;
  // Reserved once: solve_forward_kinematics then allocates nothing per line.
  result.errors.reserve(static_cast<std::size_t>(solver.max_iterations) + 1);
  std::array<double, 7> row{};
  std::size_t samples = 0, failed = 0, off_rail = 0, first_off_rail_line = 0, unreachable = 0,
              first_unreachable_line = 0;
  int max_iterations = 0;
  double max_error = 0.0;
  while (in.next(row)) {
    const SliderHeights z(Eigen::Map<const Vector6>(row.data() + 1));
    bool on_rails = true;
    for (int i = 0; i < kLegs; ++i) on_rails = on_rails && ctx.robot.leg(i).on_rail(z[i]);
    if (!on_rails) {
      if (off_rail++ == 0) first_off_rail_line = in.line_number();
    }
    solve_forward_kinematics(ctx.robot, z, solver, result);
    // The initial pose was checked, later starts are converged poses and the reader only
    // passes finite heights, so `errors` is not empty; NaN marks the row if it ever were.
    const double error = result.errors.empty() ? std::numeric_limits<double>::quiet_NaN() : result.errors.back();
    ++samples;
    max_iterations = std::max(max_iterations, result.iterations);
    max_error = std::max(max_error, error);
    if (result.converged()) {
      solver.initial_pose = result.pose;
    } else {
      if (failed++ < kMaxFailuresShown)
        ctx.err << in.where() << "forward kinematics: " << describe(result.status) << " (error " << format_error(error)
                << " mm after " << result.iterations << " iterations)\n";
    }
    // A converged pose can still be one the robot cannot take (docs/interface.md "fk"): the
    // pose check says, as fk's JSON does for one pose.
    const bool reachable = result.converged() && check_pose(ctx.robot, result.pose, result.ik).inside();
    if (result.converged() && !reachable && unreachable++ == 0) first_unreachable_line = in.line_number();
    rows.add(std::array<double, 10>{row[0], result.pose[0], result.pose[1], result.pose[2], result.pose[3],
                                    result.pose[4], result.pose[5], static_cast<double>(result.iterations), error,
                                    reachable ? 1.0 : 0.0});
  }
  rows.finish();
  out.flush();
  file.commit();
  if (failed > kMaxFailuresShown)
    ctx.err << "... and " << failed - kMaxFailuresShown << " more samples that did not converge\n";
  if (off_rail > 0)
    ctx.err << "warning: " << off_rail << " samples have heights outside the rails (the first at line "
            << first_off_rail_line << "); solved anyway\n";
  if (unreachable > 0)
    ctx.err << "warning: " << unreachable << " poses found are outside the workspace (the first at line "
            << first_unreachable_line << "): reachable is 0 in fk_poses.csv\n";
  if (ctx.common.json) {
    ctx.out << nlohmann::json{{"samples", samples},
                              {"max_iterations", max_iterations},
                              {"max_error", max_error},
                              {"failed", failed},
                              {"files", ctx.output.written()}}
                   .dump(2)
            << '\n';
  } else {
    ctx.out << "Forward kinematics of " << samples << " samples: " << failed << " did not converge; at most "
            << max_iterations << " iterations, largest error " << format_error(max_error) << " mm.\n";
  }
  if (failed > 0) {
    ctx.err << failed << " of " << samples << " samples did not converge\n";
    return ExitStatus::no_solution;
  }
  return ExitStatus::ok;
}

}  // namespace hexaglide::app
