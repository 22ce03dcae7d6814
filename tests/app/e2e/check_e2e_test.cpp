// `hexaglide check` as a user runs it (docs/interface.md "check"): the verdict and its files,
// its figures against what ik, jacobian and id say of the same poses, --retime, bad input.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "csv_table.hpp"
#include "json_keys.hpp"
#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

using nlohmann::json;

const std::string kLab = std::string("--robot '") + HEXAGLIDE_ASSETS_DIR + "/robots/lab.json' ";
const std::string kQuotedCircle = std::string("'") + HEXAGLIDE_ASSETS_DIR + "/trajectories/circle.csv'";
const char* kAllLimits =
    "t,reach,rail,prism,floor,condition,slider_speed,slider_acceleration,force,slider_joint_angle,"
    "platform_joint_angle,bar_bar_distance,bar_rail_distance";

/// A smooth motion, 1 ms rows over `duration` s, with a tilt, at `speed` times the base rate.
std::string motion(double duration, double speed) {
  std::ostringstream s;
  s.precision(17);
  s << "t,x,y,z,rx,ry,rz\n";
  const int n = static_cast<int>(std::lround(duration / 1e-3));
  for (int k = 0; k <= n; ++k) {
    const double t = k * 1e-3, w = speed * t;
    s << t << ',' << 40 * std::sin(3 * w) << ',' << -30 * std::sin(2 * w) << ',' << 420 + 25 * std::sin(w) << ','
      << 0.08 * std::sin(2 * w) << ',' << -0.05 * std::sin(w) << ',' << 0.06 * std::sin(3 * w) << '\n';
  }
  return s.str();
}

TEST(CheckE2e, TheSampleCircleIsFeasibleOnTheLabRobot) {
  TempDir dir;
  const Outcome r = run(dir, kLab + "check --json --trajectory " + kQuotedCircle);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(keys(j), (std::set<std::string>{"samples", "feasible", "first_violation", "worst", "files"}));
  EXPECT_TRUE(j["feasible"].get<bool>());
  EXPECT_TRUE(j["first_violation"].is_null());
  EXPECT_EQ(j["samples"], 8001);  // 401 rows 20 ms apart, 1 ms between
  EXPECT_EQ(j["worst"].size(), 12u);
  for (const auto& [name, w] : j["worst"].items()) {
    EXPECT_LE(w["use"].get<double>(), 1.0) << name;
    EXPECT_GE(w["t"].get<double>(), 0.0) << name;
  }
  EXPECT_EQ(j["files"].size(), 2u);
  const Table csv = table_of(dir / "hexaglide_output/check.csv");
  EXPECT_EQ(csv.header, kAllLimits);
  EXPECT_EQ(csv.rows.size(), 8001u);
  EXPECT_TRUE(std::filesystem::exists(dir / "hexaglide_output/check.png"));
  // The thesis' robot sets no speed, force, joint or collision limit: those are not checked.
  const Outcome thesis = run(dir, "check --no-images --trajectory " + kQuotedCircle + " -o thesis");
  ASSERT_EQ(thesis.status, 0) << thesis.err;
  EXPECT_EQ(table_of(dir / "thesis/check.csv").header, "t,reach,rail,prism,floor,condition");
  EXPECT_NE(thesis.out.find("Feasible: every limit holds at every sample."), std::string::npos) << thesis.out;
}

// At the rows (1 ms apart: the samples), check's figures are ik's slider heights, id's
// forces (by finite differences there, by the spline here: both second order, the same to
// 0.01 N of about 20) and the condition number jacobian warns with.
TEST(CheckE2e, ItsFiguresAreThoseOfIkIdAndJacobian) {
  TempDir dir;
  dir.write("m.csv", motion(2.0, 3.0));
  ASSERT_EQ(run(dir, kLab + "check --no-images --trajectory m.csv").status, 0);
  ASSERT_EQ(run(dir, "ik --trajectory m.csv").status, 0);
  ASSERT_EQ(run(dir, kLab + "id --no-images --trajectory m.csv").status, 0);
  const Table c = table_of(dir / "hexaglide_output/check.csv");
  const Table z = table_of(dir / "hexaglide_output/ik_actuators.csv");
  const Table f = table_of(dir / "hexaglide_output/id_forces.csv");
  ASSERT_EQ(c.rows.size(), z.rows.size());
  ASSERT_EQ(c.rows.size(), f.rows.size());
  double rail = 0.0, force = 0.0;
  for (std::size_t k = 0; k < c.rows.size(); ++k) {
    double far = 0.0, strongest = 0.0;
    for (int i = 1; i <= 6; ++i) {
      far = std::max(far, std::abs(z.rows[k][i] - (300.0 + 750.0)) / 750.0);
      strongest = std::max(strongest, std::abs(f.rows[k][i]));
    }
    rail = std::max(rail, std::abs(c.rows[k][2] - far));
    if (k >= 10 && k + 10 < c.rows.size()) force = std::max(force, std::abs(c.rows[k][8] * 140.0 - strongest));
  }
  EXPECT_LT(rail, 1e-12);
  EXPECT_LT(force, 1e-2) << "N";
  // With a condition-number limit just below the motion's worst, the motion crosses it;
  // jacobian at the first row past it warns with the value check reports.
  const json lab = json::parse(run(dir, kLab + "check --no-images --json --trajectory m.csv -o lab").out);
  const double worst = lab["worst"]["condition"]["use"].get<double>() * 100.0;
  std::ostringstream tight;
  tight.precision(17);
  tight << R"({"max_condition_number": )" << 0.999 * worst << "}";
  dir.write("tight.json", tight.str());
  const Outcome r = run(dir, "--robot tight.json check --no-images --json --trajectory m.csv -o tight");
  ASSERT_EQ(r.status, 0) << r.err;
  const json v = json::parse(r.out)["first_violation"];
  ASSERT_EQ(v["limit"], "condition");
  const auto row = static_cast<std::size_t>(std::lround(v["t"].get<double>() / 1e-3));
  const Table m = table_of(dir / "m.csv");
  std::ostringstream pose;
  pose.precision(17);
  for (int i = 1; i <= 6; ++i) pose << (i > 1 ? "," : "") << m.rows[row][static_cast<std::size_t>(i)];
  const Outcome jac = run(dir, "--robot tight.json jacobian --pose " + pose.str());
  ASSERT_EQ(jac.status, 0) << jac.err;
  std::ostringstream value;
  value.setf(std::ios::fixed);
  value.precision(1);
  value << v["value"].get<double>();
  EXPECT_NE(jac.err.find("condition number " + value.str()), std::string::npos) << jac.err << " vs " << value.str();
}

TEST(CheckE2e, AFastMotionIsNotFeasibleAndSaysWhereItFirstFails) {
  TempDir dir;
  dir.write("fast.csv", motion(2.0, 12.0));
  const Outcome r = run(dir, kLab + "check --trajectory fast.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Not feasible: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("The first, at t = "), std::string::npos) << r.out;
  const Outcome j = run(dir, kLab + "check --no-images --json --trajectory fast.csv");
  const json v = json::parse(j.out);
  EXPECT_FALSE(v["feasible"].get<bool>());
  EXPECT_EQ(keys(v["first_violation"]), (std::set<std::string>{"t", "limit", "legs", "value", "bound"}));
  EXPECT_GT(v["first_violation"]["value"].get<double>(), v["first_violation"]["bound"].get<double>());
  const Table csv = table_of(dir / "hexaglide_output/check.csv");
  // The first violation is the first row where a use passes 1.
  std::size_t first = 0;
  const auto broken = [](const std::vector<double>& row) {
    for (std::size_t c = 1; c < row.size(); ++c)
      if (row[c] > 1.0) return true;
    return false;
  };
  while (!broken(csv.rows[first])) ++first;
  EXPECT_DOUBLE_EQ(v["first_violation"]["t"].get<double>(), csv.rows[first][0]);
}

// The circle on a robot whose sliders may go no faster than 40 mm/s: too fast as it is,
// retimed slower; the retimed file checks feasible on its own.
TEST(CheckE2e, RetimeWritesATrajectoryThatChecksFeasible) {
  TempDir dir;
  dir.write("slow.json", R"({"actuators": {"max_speed": 40, "max_acceleration": 500}})");
  const Outcome r = run(dir, "--robot slow.json check --json --retime --trajectory " + kQuotedCircle);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_FALSE(j["feasible"].get<bool>());
  ASSERT_TRUE(j["retimed"].is_object()) << r.out;
  EXPECT_TRUE(j["not_retimed"].is_null());
  EXPECT_EQ(keys(j["retimed"]),
            (std::set<std::string>{"duration", "original_duration", "grid_duration", "binding", "samples",
                                   "grid_points", "refinements", "starts_at_rest", "ends_at_rest"}));
  EXPECT_EQ(j["retimed"]["original_duration"], 8.0);
  // The sample circle starts and ends at rest: so does its retiming.
  EXPECT_TRUE(j["retimed"]["starts_at_rest"].get<bool>());
  EXPECT_TRUE(j["retimed"]["ends_at_rest"].get<bool>());
  EXPECT_GT(j["retimed"]["duration"].get<double>(), 8.0);
  EXPECT_NE(std::find(j["retimed"]["binding"].begin(), j["retimed"]["binding"].end(), "slider_speed"),
            j["retimed"]["binding"].end());
  EXPECT_EQ(j["files"].size(), 4u);
  const Table retimed = table_of(dir / "hexaglide_output/retimed.csv");
  EXPECT_EQ(retimed.header, "t,x,y,z,rx,ry,rz");
  EXPECT_EQ(retimed.rows.size(), j["retimed"]["samples"].get<std::size_t>());
  EXPECT_TRUE(std::filesystem::exists(dir / "hexaglide_output/check_retime.png"));
  const Outcome again = run(dir,
                            "--robot slow.json check --json --no-images -o again --trajectory "
                            "hexaglide_output/retimed.csv");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_TRUE(json::parse(again.out)["feasible"].get<bool>()) << again.out;
}

// The reproduction of issue 30: a path of two rows (100 mm up in 1 s) was retimed to 0.008 s
// and lost its start. Its retimed file begins and ends at the two input poses, moves there at
// no more than the input's 100 mm/s, and the report says it does not start from rest.
TEST(CheckE2e, ATwoRowPathIsRetimedFromItsFirstRowToItsLast) {
  TempDir dir;
  dir.write("two.csv", "t,x,y,z,rx,ry,rz\n0,0,0,400,0,0,0\n1,0,0,500,0,0,0\n");
  const Outcome r = run(dir, kLab + "check --retime --no-images --trajectory two.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Retimed, no faster than the input at its ends: 1 s become "), std::string::npos) << r.out;
  const Table retimed = table_of(dir / "hexaglide_output/retimed.csv");
  ASSERT_GE(retimed.rows.size(), 3u);
  const std::vector<double> first{0, 0, 0, 400, 0, 0, 0};
  EXPECT_EQ(retimed.rows.front(), first);
  const std::vector<double>& last = retimed.rows.back();
  for (std::size_t c = 1; c < last.size(); ++c) EXPECT_NEAR(last[c], c == 3 ? 500.0 : 0.0, 1e-9) << c;
  // At its ends at most the input's 100 mm/s: over the first and last intervals of the file
  // (a pure rise moves every slider as z), at most that plus half of lab.json's 10,000 mm/s^2
  // over the interval's time; the 0.008 s retiming moved at 12,500 mm/s.
  const auto& a = retimed.rows;
  const std::size_t n = a.size();
  const auto chord_at_most = [](double dz, double dt) { return dz / dt <= (100.0 + 5000.0 * dt) * (1 + 1e-9); };
  EXPECT_TRUE(chord_at_most(a[1][3] - a[0][3], a[1][0] - a[0][0]));
  EXPECT_TRUE(chord_at_most(a[n - 1][3] - a[n - 2][3], a[n - 1][0] - a[n - 2][0]));
  EXPECT_LT(a[n - 1][0], 0.3);  // 0.232 s as fast as lab.json allows (tests/core/feasibility)
}

TEST(CheckE2e, APathOutsideTheWorkspaceIsReportedNotRetimed) {
  TempDir dir;
  dir.write("fast.json", R"({"actuators": {"max_speed": 200}})");
  std::string rows = "t,x,y,z,rx,ry,rz\n";
  for (int k = 0; k <= 50; ++k) rows += std::to_string(0.1 * k) + "," + std::to_string(10 * k) + ",0,400,0,0,0\n";
  dir.write("out.csv", rows);
  const Outcome r = run(dir, "--robot fast.json check --retime --no-images --trajectory out.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Not retimed: at s = "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("which no speed can pass"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "hexaglide_output/retimed.csv"));
  const json j = json::parse(run(dir, "--robot fast.json check --retime --no-images --json --trajectory out.csv").out);
  EXPECT_TRUE(j["retimed"].is_null());
  EXPECT_EQ(j["not_retimed"]["reason"], "impassable");
  EXPECT_EQ(j["not_retimed"]["limit"], "reach");
}

TEST(CheckE2e, BadFilesAndLimitsAreTwoNamedAndWriteNothing) {
  TempDir dir;
  dir.write("one.csv", "t,x,y,z,rx,ry,rz\n0,0,0,400,0,0,0\n");
  dir.write("back.csv", "t,x,y,z,rx,ry,rz\n0,0,0,400,0,0,0\n1,0,0,400,0,0,0\n0.5,0,0,400,0,0,0\n");
  std::string many = "t,x,y,z,rx,ry,rz\n";
  for (int k = 0; k <= 100000; ++k) many += std::to_string(k) + ",0,0,400,0,0,0\n";
  dir.write("many.csv", many);
  dir.write("gap.csv", "t,x,y,z,rx,ry,rz\n0,0,0,400,0,0,0\n1e9,0,0,400,0,0,0\n");
  dir.write("neg.json", R"({"actuators": {"max_speed": -5}})");
  dir.write("nan.json", R"({"joints": {"slider_max_angle": "wide"}})");
  dir.write("none.json", R"({"joints": {"slider_max_angle": 0.5}})");
  struct Case {
    std::string args, says;
  } cases[] = {
      {"check", "--trajectory is required"},
      {"check --trajectory missing.csv", "missing.csv"},
      {"check --trajectory one.csv", "at least 2 are needed to interpolate the motion"},
      {"check --trajectory back.csv", "back.csv:4:"},
      {"check --trajectory gap.csv", "gap.csv:3: the trajectory lasts more than 36000 s"},
      {"--robot neg.json check --trajectory " + kQuotedCircle, "actuators.max_speed"},
      {"--robot nan.json check --trajectory " + kQuotedCircle, "joints.slider_max_angle"},
      {"--robot none.json check --retime --trajectory " + kQuotedCircle, "sets no limit to retime within"},
      // Refused before the check writes anything: --retime reads the whole path first.
      {kLab + "check --retime --trajectory many.csv", "many.csv:100002: more than 100000 rows"},
  };
  for (const Case& c : cases) {
    const Outcome r = run(dir, c.args);
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "hexaglide_output/check.csv")) << c.args;
  }
}

}  // namespace
}  // namespace hexaglide::app::testing
