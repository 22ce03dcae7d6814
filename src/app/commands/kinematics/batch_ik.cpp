#include "commands/kinematics/batch_ik.hpp"

#include <array>
#include <ostream>
#include <string_view>

#include "hexaglide/workspace/pose_check.hpp"
#include "input/timed_rows.hpp"
#include "io/report_format.hpp"
#include "output/csv_rows.hpp"

namespace hexaglide::app {

ExitStatus run_ik_batch(const IkBatchOptions& options, Context& ctx) {
  TimedRowReader in(options.trajectory, kPoseColumns, {});
  AtomicFile file = ctx.output.open("ik_actuators.csv");
  BufferedWriter out(file);
  out.put("t,z1,z2,z3,z4,z5,z6\n");
  CsvRowWriter rows(out, 7);  // formatted on a second thread while the next poses are solved
  std::array<double, 7> row{};
  std::size_t samples = 0;
  while (in.next(row)) {
    const Pose q(Eigen::Map<const Vector6>(row.data() + 1));
    const PoseCheck check = check_pose(ctx.robot, q);
    if (!check.inside()) {
      // `file` is discarded on return: no partial ik_actuators.csv is left behind.
      ctx.err << unreachable_row_message(in.where(), q, check) << '\n';
      return ExitStatus::no_solution;
    }
    const IkResult& ik = check.ik;
    std::array<double, 7> heights{row[0]};
    for (int i = 0; i < kLegs; ++i) heights[static_cast<std::size_t>(i) + 1] = ik.z[i];
    rows.add(heights);
    ++samples;
  }
  rows.finish();
  out.flush();
  file.commit();
  if (ctx.common.json) {
    ctx.out << nlohmann::json{{"samples", samples}, {"files", ctx.output.written()}}.dump(2) << '\n';
  } else {
    ctx.out << "Inverse kinematics of " << samples << " poses.\n";
  }
  return ExitStatus::ok;
}

}  // namespace hexaglide::app
