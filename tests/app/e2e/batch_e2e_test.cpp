// Batch ik and fk: the round trip on the shipped trajectory, failures, malformed files, and
// output files written whole or not at all.
#include <cmath>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

using nlohmann::json;

const std::string kCircle = HEXAGLIDE_ASSETS_DIR "/trajectories/circle.csv";

/// Rows of numbers of a CSV (the header and # comments skipped).
std::vector<std::vector<double>> rows_of(const std::filesystem::path& p) {
  std::istringstream in(read_file(p));
  std::vector<std::vector<double>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(std::stod(f));
    rows.push_back(row);
  }
  return rows;
}

TEST(BatchE2e, IkThenFkGivesTheTrajectoryBack) {
  TempDir dir;
  const Outcome ik = run(dir, "ik --trajectory '" + kCircle + "' -o out");
  ASSERT_EQ(ik.status, 0) << ik.err;
  EXPECT_NE(ik.out.find("Wrote out/ik_actuators.csv\n"), std::string::npos) << ik.out;
  EXPECT_EQ(read_file(dir / "out/ik_actuators.csv").substr(0, 20), "t,z1,z2,z3,z4,z5,z6\n");

  const Outcome fk = run(dir, "fk --json --actuators-file out/ik_actuators.csv -o out");
  ASSERT_EQ(fk.status, 0) << fk.err;
  const json j = json::parse(fk.out);
  EXPECT_EQ(j["samples"], 401);
  EXPECT_EQ(j["failed"], 0);
  EXPECT_LE(j["max_error"].get<double>(), 1e-9);
  EXPECT_GE(j["max_iterations"].get<int>(), 1);
  EXPECT_EQ(j["files"], json::array({"out/fk_poses.csv"}));

  const auto poses = rows_of(kCircle);
  const auto solved = rows_of(dir / "out/fk_poses.csv");
  ASSERT_EQ(poses.size(), 401u);
  ASSERT_EQ(solved.size(), poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    ASSERT_EQ(solved[k].size(), 10u);
    EXPECT_EQ(solved[k][0], poses[k][0]) << "t is kept exactly";
    for (int c = 1; c <= 6; ++c) EXPECT_NEAR(solved[k][c], poses[k][c], 1e-8) << "row " << k << " column " << c;
    EXPECT_LE(solved[k][8], 1e-9);
    EXPECT_EQ(solved[k][9], 1.0) << "the circle's poses are all in the workspace";
  }
}

// Each row of ik_actuators.csv is IK of its pose computed here, to the last bit (the file
// holds the shortest text that reads back exactly); the shipped sample log agrees too.
TEST(BatchE2e, IkWritesTheHeightsOfEachPose) {
  TempDir dir;
  const Outcome ik = run(dir, "ik --json --trajectory '" + kCircle + "'");
  ASSERT_EQ(ik.status, 0) << ik.err;
  EXPECT_EQ(json::parse(ik.out), (json{{"samples", 401}, {"files", {"hexaglide_output/ik_actuators.csv"}}}));
  const Robot robot;
  const auto poses = rows_of(kCircle);
  const auto computed = rows_of(dir / "hexaglide_output/ik_actuators.csv");
  const auto shipped = rows_of(HEXAGLIDE_ASSETS_DIR "/trajectories/circle_actuators.csv");
  ASSERT_EQ(poses.size(), 401u);
  ASSERT_EQ(computed.size(), poses.size());
  ASSERT_EQ(shipped.size(), poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    ASSERT_EQ(computed[k].size(), 7u) << "row " << k;
    const Pose q(poses[k][1], poses[k][2], poses[k][3], poses[k][4], poses[k][5], poses[k][6]);
    const IkResult expected = inverse_kinematics(robot, q);
    ASSERT_TRUE(expected.reachable()) << "row " << k;
    EXPECT_EQ(computed[k][0], poses[k][0]) << "t is kept exactly";
    for (int i = 0; i < kLegs; ++i) {
      EXPECT_EQ(computed[k][1 + i], expected.z[i]) << "row " << k << " z" << i + 1;
      EXPECT_NEAR(shipped[k][1 + i], expected.z[i], 1e-9) << "row " << k << " z" << i + 1;
    }
  }
}

TEST(BatchE2e, UnreachablePoseStopsWithItsLineAndLeavesNoFile) {
  TempDir dir;
  dir.write("traj.csv",
            "# a comment\nt,x,y,z,rx,ry,rz,note\n0,0,0,400,0,0,0,a\n0.1,0,0,1500,0,0,0,b\n0.2,0,0,400,0,0,0,c\n");
  const Outcome r = run(dir, "ik --trajectory traj.csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "traj.csv:4: pose [0.0000, 0.0000, 1500.0000, 0.0000, 0.0000, 0.0000] unreachable: legs 1, 2, 3, 4, 5, 6: "
            "slider above its rail; nothing written\n");
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(entries(dir / "hexaglide_output"), 0) << "no file, not even a temporary one";
}

TEST(BatchE2e, MalformedCsvIsTwoWithFileAndLine) {
  TempDir dir;
  struct Case {
    std::string text, message;
  };
  for (const Case& c :
       {Case{"x,y\n0,1\n", "bad.csv:1: the header must start with t,x,y,z,rx,ry,rz"},
        Case{"t,x,y,z,rx,ry,rz\n0,0,0,400,0,0\n", "bad.csv:2: expected 7 columns as in the header, got 6"},
        Case{"t,x,y,z,rx,ry,rz\n0,0,0,400,0,0,0\n1,0,0,abc,0,0,0\n",
             "bad.csv:3: column 4 (z): 'abc' is not a finite number"},
        Case{"t,x,y,z,rx,ry,rz\n0,0,0,inf,0,0,0\n", "bad.csv:2: column 4 (z): 'inf' is not a finite number"},
        Case{"", "bad.csv: no header line"}}) {
    dir.write("bad.csv", c.text);
    const Outcome r = run(dir, "ik --trajectory bad.csv -o out");
    EXPECT_EQ(r.status, 2) << c.text;
    EXPECT_EQ(r.err.rfind("error: " + c.message, 0), 0u) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out/ik_actuators.csv"));
  }
  EXPECT_EQ(run(dir, "ik --trajectory missing.csv").status, 2);
  EXPECT_EQ(run(dir, "ik").status, 2);
}

TEST(BatchE2e, FkSampleThatFailsIsReportedWrittenAndCounted) {
  TempDir dir;
  // Line 3 is the reference pose's heights; line 4 asks for sliders no pose can give.
  dir.write("log.csv",
            "t,z1,z2,z3,z4,z5,z6\n# reference\n0,1157.646,1157.646,1157.646,1157.646,1157.646,1157.646\n"
            "0.1,300,1800,300,1800,300,1800\n0.2,1157.646,1157.646,1157.646,1157.646,1157.646,1157.646\n");
  const Outcome r = run(dir, "fk --json --actuators-file log.csv");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("log.csv:4: forward kinematics: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 of 3 samples did not converge"), std::string::npos) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["failed"], 1);
  EXPECT_EQ(j["samples"], 3);
  const auto rows = rows_of(dir / "hexaglide_output/fk_poses.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_GT(rows[1][8], 1e-9) << "the failed row carries its error";
  EXPECT_LE(rows[2][8], 1e-9) << "the run went on from the last good pose";
  EXPECT_EQ(rows[0][9], 1.0) << "the reference pose";
  EXPECT_EQ(rows[1][9], 0.0) << "no pose: not reachable";
  EXPECT_EQ(rows[2][9], 1.0);
}

// fk_poses.csv says which poses found the robot can take (docs/interface.md "Files"): heights
// below the rails converge to a pose under the floor, reachable 0, and the run says so.
TEST(BatchE2e, FkMarksAConvergedPoseOutsideTheWorkspaceUnreachable) {
  TempDir dir;
  dir.write("log.csv",
            "t,z1,z2,z3,z4,z5,z6\n0,1157.646,1157.646,1157.646,1157.646,1157.646,1157.646\n0.1,1,2,3,4,5,6\n");
  const Outcome r = run(dir, "fk --actuators-file log.csv");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: 1 poses found are outside the workspace (the first at line 3): reachable is 0 in "
                       "fk_poses.csv"),
            std::string::npos)
      << r.err;
  const auto rows = rows_of(dir / "hexaglide_output/fk_poses.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0][9], 1.0);
  EXPECT_LE(rows[1][8], 1e-9) << "converged";
  EXPECT_EQ(rows[1][9], 0.0);
}

TEST(BatchE2e, UnwritableOutputIsThreeAndNamesThePath) {
  TempDir dir;
  dir.write("file", "not a directory");
  const Outcome r = run(dir, "ik --trajectory '" + kCircle + "' -o file/sub");
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.err.find("file/sub"), std::string::npos) << r.err;
  // The final name taken by a directory: the rename fails, the temporary file goes.
  std::filesystem::create_directories(dir / "out/ik_actuators.csv");
  const Outcome taken = run(dir, "ik --trajectory '" + kCircle + "' -o out");
  EXPECT_EQ(taken.status, 3);
  EXPECT_NE(taken.err.find("out/ik_actuators.csv"), std::string::npos) << taken.err;
  EXPECT_EQ(entries(dir / "out"), 1);
}

}  // namespace
}  // namespace hexaglide::app::testing
