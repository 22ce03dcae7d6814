// The core's progress reports (hexaglide/model/progress.hpp): what each long computation says,
// how far, and that it says it from the calling thread only, without changing the result.
#include "hexaglide/model/progress.hpp"

#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "hexaglide/certify/assembly_modes.hpp"
#include "hexaglide/certify/certify.hpp"
#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "hexaglide/workspace/workspace.hpp"

namespace hexaglide {
namespace {

/// Every report a sink received, and the thread it came on.
struct Reports {
  struct Report {
    std::string what;
    std::int64_t done, total;
    std::thread::id thread;
  };
  std::vector<Report> all;
  ProgressSink sink() {
    return [this](const Progress& p) {
      all.push_back({std::string(p.what), p.done, p.total, std::this_thread::get_id()});
    };
  }
};

TEST(Progress, TheWorkspaceReportsEachRowOfItsGridBeforeItAndGivesTheSameWorkspace) {
  const Robot robot;
  const Vector3 rpy(0.1, 0.0, 0.0);
  const double step = 40.0;
  const WorkspaceGrid grid = workspace_grid(robot, step);
  const std::int64_t rows = grid.j_max - grid.j_min + 1;
  Reports r;
  const Workspace with = compute_workspace(robot, rpy, step, r.sink());
  ASSERT_EQ(static_cast<std::int64_t>(r.all.size()), rows);
  for (std::int64_t k = 0; k < rows; ++k) {
    EXPECT_EQ(r.all[k].what, "workspace: grid rows");
    EXPECT_EQ(r.all[k].done, k);
    EXPECT_EQ(r.all[k].total, rows);
  }
  const Workspace without = compute_workspace(robot, rpy, step);
  EXPECT_EQ(with.points, without.points);
  EXPECT_EQ(with.volume, without.volume);
}

TEST(Progress, CertifyReportsItsBoxesFromTheCallingThreadOnlyWhileOthersSearchToo) {
  CertifyOptions o;
  o.max_angle = 0.3;
  o.region = CertifyRegion{{100, 200}, {-50, 50}};
  o.samples = 200;
  o.threads = 3;
  Reports r;
  const CertifyResult result = certify_no_direct_singularity(Robot(), o, r.sink());
  ASSERT_EQ(result.answer, CertifyAnswer::certified) << result.note;
  ASSERT_FALSE(r.all.empty());
  std::int64_t last = 0;
  for (const Reports::Report& p : r.all) {
    EXPECT_EQ(p.thread, std::this_thread::get_id());
    EXPECT_EQ(p.what, "certify, angle 0.3 rad: boxes");
    EXPECT_EQ(p.total, 0) << "a search has no total known beforehand";
    EXPECT_GE(p.done, last);
    EXPECT_LE(p.done, result.stats.boxes);
    last = p.done;
  }
}

TEST(Progress, TheAssemblyModesReportEvery1024thBox) {
  AssemblyModeOptions o;
  o.max_boxes = 5000;  // out of budget: 5000 boxes examined
  Reports r;
  const AssemblyModes modes = all_assembly_modes(Robot(), thesis_example_heights(), o, r.sink());
  ASSERT_TRUE(modes.out_of_budget);
  ASSERT_EQ(modes.boxes, 5000);
  // Before boxes 0, 1024, 2048, 3072 and 4096.
  ASSERT_EQ(r.all.size(), 5U);
  for (std::size_t k = 0; k < r.all.size(); ++k) {
    EXPECT_EQ(r.all[k].what, "assembly modes: boxes");
    EXPECT_EQ(r.all[k].done, static_cast<std::int64_t>(1024 * k));
    EXPECT_EQ(r.all[k].total, 0);
  }
}

}  // namespace
}  // namespace hexaglide
