// The batch commands allocate nothing per line (docs/interface.md: they stream files of millions
// of lines): a run over 2000 lines makes exactly as many allocations as one over 10.
// Built apart from app_tests because it interposes malloc (tests/core/allocation_counter).
#include <cmath>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "../core/allocation_counter.hpp"
#include "commands/feasibility/check.hpp"
#include "commands/kinematics/batch_fk.hpp"
#include "commands/kinematics/batch_ik.hpp"
#include "hexaglide/feasibility/trajectory_check.hpp"
#include "temp_dir.hpp"

namespace hexaglide::app {
namespace {

using testing::TempDir;

/// A smooth pose trajectory of `n` lines.
std::string trajectory(int n) {
  std::ostringstream s;
  s << "t,x,y,z,rx,ry,rz\n";
  for (int k = 0; k < n; ++k) {
    const double w = 0.01 * k;
    s << 0.001 * k << ',' << 100 * std::cos(w) << ',' << 100 * std::sin(w) << ",450,0.05," << 0.02 * std::sin(w)
      << ",0\n";
  }
  return s.str();
}

/// Allocations made by `run` on a trajectory of `n` lines (ik, then fk on its output).
template <class Run>
std::size_t allocations_for(int n, Run&& run) {
  TempDir dir;
  dir.write("traj.csv", trajectory(n));
  std::ostringstream out, err;
  CommonOptions common;
  common.output_dir = dir / "out";
  Context ctx(Robot(), common, out, err);
  ExitStatus status = run_ik_batch(IkBatchOptions{dir / "traj.csv"}, ctx);  // makes the fk input
  EXPECT_EQ(status, ExitStatus::ok) << err.str();
  const std::filesystem::path z = dir / "out" / "ik_actuators.csv";
  std::filesystem::rename(z, dir / "z.csv");
  Context fresh(Robot(), common, out, err);
  const hexaglide::testing::AllocationCounter counter;
  status = run(dir, fresh);
  const std::size_t count = counter.count();
  EXPECT_EQ(status, ExitStatus::ok) << err.str();
  return count;
}

TEST(BatchAllocations, IkAllocatesNothingPerLine) {
  auto ik = [](const TempDir& dir, Context& ctx) { return run_ik_batch(IkBatchOptions{dir / "traj.csv"}, ctx); };
  const std::size_t small = allocations_for(10, ik);
  EXPECT_GT(small, 0u) << "the counter sees the file and its buffers";
  EXPECT_EQ(small, allocations_for(2000, ik));
}

TEST(BatchAllocations, FkAllocatesNothingPerLine) {
  auto fk = [](const TempDir& dir, Context& ctx) {
    FkBatchOptions o;
    o.actuators_file = dir / "z.csv";
    return run_fk_batch(o, ctx);
  };
  const std::size_t small = allocations_for(10, fk);
  EXPECT_GT(small, 0u) << "the counter sees the file and its buffers";
  EXPECT_EQ(small, allocations_for(2000, fk));
}

// check streams too: its estimates need a few rows about each (trajectory_check.hpp), kept in a
// window allocated once, so nothing is allocated per line whatever the file's length.
TEST(BatchAllocations, CheckAllocatesNothingPerLine) {
  const auto allocations = [](int n) {
    TempDir dir;
    dir.write("traj.csv", trajectory(n));
    std::ostringstream out, err;
    CommonOptions common;
    common.output_dir = dir / "out";
    common.no_images = true;
    Context ctx(Robot(), common, out, err);
    const hexaglide::testing::AllocationCounter counter;
    const ExitStatus status = run_check(CheckOptions{dir / "traj.csv", false}, ctx);
    const std::size_t count = counter.count();
    EXPECT_EQ(status, ExitStatus::ok) << err.str();
    return count;
  };
  // From 20,000 rows on the file's buffers have all been made (check.csv's writer, the
  // picture's envelope of uses).
  const std::size_t small = allocations(20000), large = allocations(100000);
  EXPECT_GT(small, 0u) << "the counter sees the file and its buffers";
  EXPECT_EQ(large, small);
}

}  // namespace
}  // namespace hexaglide::app
