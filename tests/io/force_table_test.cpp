// The CSV force profile of fd --forces-file: linear interpolation, its ends, and its checks.
#include "io/force_table.hpp"

#include <random>
#include <string>

#include <gtest/gtest.h>

#include "io/errors.hpp"
#include "temp_dir.hpp"

namespace hexaglide::io {
namespace {

using testing::TempDir;

ForceTable three_rows() {
  return ForceTable({0.0, 1.0, 3.0}, {Vector6::Constant(0.0), Vector6::LinSpaced(1.0, 6.0), Vector6::Constant(-2.0)});
}

TEST(ForceTable, InterpolatesLinearlyAndHoldsItsEnds) {
  ForceTable f = three_rows();
  EXPECT_EQ(f.forces(0.0), Vector6::Zero());
  EXPECT_EQ(f.forces(1.0), Vector6::LinSpaced(1.0, 6.0));
  EXPECT_LE((f.forces(0.25) - 0.25 * Vector6::LinSpaced(1.0, 6.0)).norm(), 1e-15);
  EXPECT_LE((f.forces(2.0) - 0.5 * (Vector6::LinSpaced(1.0, 6.0) + Vector6::Constant(-2.0))).norm(), 1e-15);
  EXPECT_EQ(f.forces(3.0), Vector6::Constant(-2.0));
  EXPECT_EQ(f.forces(-1.0), Vector6::Zero()) << "before the first row: its forces";
  EXPECT_EQ(f.forces(7.0), Vector6::Constant(-2.0)) << "after the last row: its forces";
  EXPECT_DOUBLE_EQ(f.start_time(), 0.0);
  EXPECT_DOUBLE_EQ(f.end_time(), 3.0);
}

TEST(ForceTable, AnyOrderOfTimesGivesTheSameAsAFreshSearch) {
  // The table walks on from its last segment; jumps back and far must not fool it.
  std::vector<double> t;
  std::vector<Vector6> f;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double time = 0.0;
  for (int k = 0; k < 200; ++k) {
    t.push_back(time);
    f.push_back(Vector6::Constant(u(rng)) + Vector6::LinSpaced(0.0, 5.0) * time);
    time += 0.01 + 0.05 * u(rng);
  }
  ForceTable walked(t, f);
  for (int trial = 0; trial < 2000; ++trial) {
    const double x = trial < 1000 ? t.back() * trial / 1000.0 : -0.1 + 1.2 * t.back() * u(rng);
    ForceTable fresh(t, f);
    EXPECT_EQ(walked.forces(x), fresh.forces(x)) << "t = " << x;
  }
}

TEST(ForceTable, ReadsTheFormatIdWrites) {
  TempDir dir;
  dir.write("f.csv", "# forces\nt,f1,f2,f3,f4,f5,f6,extra\n0,1,2,3,4,5,6,x\n\n0.5,-1,-2,-3,-4,-5,-6,y\n");
  ForceTable f = ForceTable::read(dir / "f.csv");
  EXPECT_EQ(f.size(), 2u);
  EXPECT_LE(f.forces(0.25).norm(), 1e-15);
}

TEST(ForceTable, BadFilesAreNamedWithTheirLine) {
  TempDir dir;
  struct Case {
    std::string text, message;
  };
  for (const Case& c : {
           Case{"", "f.csv: no header line"},
           Case{"t,f1,f2,f3,f4,f5\n0,1,2,3,4,5\n",
                "f.csv:1: the header must start with t,f1,f2,f3,f4,f5,f6 (column 7 is missing)"},
           Case{"t,f1,f2,f3,f4,f5,f6\n0,1,2,3,4,5,six\n1,1,1,1,1,1,1\n",
                "f.csv:2: column 7 (f6): 'six' is not a finite number"},
           Case{"t,f1,f2,f3,f4,f5,f6\n0,1,2,3,4,5,nan\n", "f.csv:2: column 7 (f6): 'nan' is not a finite number"},
           Case{"t,f1,f2,f3,f4,f5,f6\n0,1,2,3,4,5,6\n0,1,2,3,4,5,6\n",
                "f.csv:3: t = 0 s does not come after the previous row's t = 0 s"},
           Case{"t,f1,f2,f3,f4,f5,f6\n1,1,2,3,4,5,6\n0.5,1,2,3,4,5,6\n",
                "f.csv:3: t = 0.5 s does not come after the previous row's t = 1 s"},
           Case{"t,f1,f2,f3,f4,f5,f6\n0,1,2,3,4,5,6\n", "f.csv: only one row of forces"},
           Case{"t,f1,f2,f3,f4,f5,f6\n0,1,2,3,4,5\n", "f.csv:2: expected 7 columns as in the header, got 6"},
       }) {
    const std::filesystem::path p = dir.write("f.csv", c.text);
    try {
      ForceTable::read(p);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(c.message), std::string::npos) << what;
    }
  }
  EXPECT_THROW(ForceTable::read(dir.path()), InputError) << "a directory";
  EXPECT_THROW(ForceTable::read(dir / "missing.csv"), InputError);
}

}  // namespace
}  // namespace hexaglide::io
