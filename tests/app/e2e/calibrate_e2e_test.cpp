// `hexaglide calibrate` as a lab user runs it (docs/calibration.md): simulate the measurements
// of a robot as built, calibrate from them, load the calibrated robot back; plan; bad input.
// The oracle for the identified values is the true robot file the test writes.
#include <cmath>
#include <filesystem>
#include <random>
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

/// A robot as built: every leg's bar, encoder zero, rail and joint a little off.
json true_robot() {
  json legs = json::array();
  const double bar[] = {1000.08, 999.93, 1000.05, 999.97, 1000.11, 999.9};
  const double offset[] = {1.2, -0.8, 0.4, -1.5, 0.9, 0.1};
  const double G[6][2] = {{523.3392, -656.85}, {523.3392, 656.85},  {307.1792, 781.65},
                          {-830.5184, 124.8},  {-830.5184, -124.8}, {307.1792, -781.65}};
  for (int i = 0; i < 6; ++i)
    legs.push_back({{"bar_length", bar[i]},
                    {"encoder_offset", offset[i]},
                    {"rail_point", {G[i][0] + 0.2 * (i % 3 - 1), G[i][1] - 0.1 * (i % 2), 300}},
                    {"rail_direction", {0.001 * (i % 3 - 1), 0.0015 * (i % 2), 1}}});
  return {{"legs", legs}};
}

/// Poses well inside the workspace, a CSV x,y,z,rx,ry,rz.
std::string poses_csv(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(-150, 150), z(250, 600), angle(-0.2, 0.2);
  std::ostringstream s;
  s.precision(17);
  s << "x,y,z,rx,ry,rz\n";
  for (int k = 0; k < count; ++k)
    s << xy(rng) << ',' << xy(rng) << ',' << z(rng) << ',' << angle(rng) << ',' << angle(rng) << ',' << angle(rng)
      << '\n';
  return s.str();
}

const std::string kParameters = "--parameters bar_length,encoder_offset,rail_point,rail_direction ";

TEST(CalibrateE2e, SimulateCalibrateAndLoadTheRobotBack) {
  TempDir dir;
  dir.write("true.json", true_robot().dump());
  dir.write("poses.csv", poses_csv(40, 1));
  dir.write("validation_poses.csv", poses_csv(30, 2));
  Outcome r = run(dir, "calibrate --simulate true.json --poses poses.csv --noise 0.01,5e-5 --seed 3 -o sim");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Wrote sim/measurements.csv"), std::string::npos) << r.out;
  const Table measured = table_of(dir / "sim/measurements.csv");
  EXPECT_EQ(measured.header, "x,y,z,rx,ry,rz,z1,z2,z3,z4,z5,z6");
  ASSERT_EQ(measured.rows.size(), 40u);
  ASSERT_EQ(run(dir, "calibrate --simulate true.json --poses validation_poses.csv --seed 4 -o val").status, 0);

  r = run(dir,
          "calibrate --json " + kParameters + "--measurements sim/measurements.csv --validate val/measurements.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(keys(j), (std::set<std::string>{"measurements", "parameters", "unidentifiable", "residual_rms",
                                            "validation_rms", "chi_square_per_dof", "condition_number", "correlated",
                                            "model_explains", "seconds", "files"}));
  EXPECT_EQ(j["measurements"], 40);
  EXPECT_TRUE(j["model_explains"].get<bool>()) << j["chi_square_per_dof"];
  EXPECT_TRUE(j["unidentifiable"].empty());
  EXPECT_LE(j["validation_rms"]["position"].get<double>(), 0.02);
  EXPECT_GT(j["residual_rms"]["before"]["position"].get<double>(), 0.1);
  const json truth = true_robot();
  ASSERT_EQ(j["parameters"].size(), 36u);
  for (const json& p : j["parameters"]) {
    const std::string name = p["name"];
    const int leg = name[5] - '1';
    const std::string field = name.substr(7);
    double true_value = 0;
    if (field == "bar_length") true_value = truth["legs"][leg]["bar_length"];
    if (field == "encoder_offset") true_value = truth["legs"][leg]["encoder_offset"];
    if (field == "rail_point.x") true_value = truth["legs"][leg]["rail_point"][0];
    if (field == "rail_point.y") true_value = truth["legs"][leg]["rail_point"][1];
    if (field == "rail_direction.x") true_value = truth["legs"][leg]["rail_direction"][0];
    if (field == "rail_direction.y") true_value = truth["legs"][leg]["rail_direction"][1];
    EXPECT_LE(std::abs(p["identified"].get<double>() - true_value), 4 * p["sd"].get<double>()) << name;
  }
  // calibrated_robot.json holds the identified values to the last bit, and loads back.
  const json robot = json::parse(read_file(dir / "hexaglide_output/calibrated_robot.json"));
  ASSERT_EQ(robot["legs"].size(), 6u);
  for (const json& p : j["parameters"]) {
    const std::string name = p["name"];
    const int leg = name[5] - '1';
    const std::string field = name.substr(7);
    const double v = p["identified"];
    double written = v;
    if (field == "bar_length") written = robot["legs"][leg]["bar_length"];
    if (field == "rail_point.x") written = robot["legs"][leg]["rail_point"][0];
    if (field == "rail_direction.y") written = robot["legs"][leg]["rail_direction"][1];
    EXPECT_EQ(written, v) << name;
  }
  const std::string csv = read_file(dir / "hexaglide_output/calibration.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "parameter,nominal,identified,sd");
  EXPECT_EQ(count(csv, "\n"), 37);
  EXPECT_TRUE(std::filesystem::exists(dir / "hexaglide_output/calibration.png"));
  // Calibrating the calibrated robot again: its nominal values are the first run's identified
  // ones, to the last bit, and its residuals before are the first run's after (to the change of
  // the weights, which are taken at the nominal robot: a part in 1e3).
  r = run(dir, "calibrate --json --robot hexaglide_output/calibrated_robot.json " + kParameters +
                   "--measurements sim/measurements.csv -o again");
  ASSERT_EQ(r.status, 0) << r.err;
  const json again = json::parse(r.out);
  // (A rail's slopes are written as the direction (s_x, s_y, 1), which the robot normalises:
  // a_x / a_z of the unit vector may come back one unit in the last place off.)
  for (std::size_t k = 0; k < j["parameters"].size(); ++k) {
    const double identified = j["parameters"][k]["identified"], loaded = again["parameters"][k]["nominal"];
    const std::string name = j["parameters"][k]["name"];
    if (name.find("rail_direction") == std::string::npos)
      EXPECT_EQ(loaded, identified) << name;
    else
      EXPECT_LE(std::abs(loaded - identified), std::abs(identified) * 2.3e-16) << name;
  }
  EXPECT_NEAR(again["residual_rms"]["before"]["position"].get<double>(),
              j["residual_rms"]["after"]["position"].get<double>(), 1e-5);
}

TEST(CalibrateE2e, PlanWritesPosesAndPredictedDeviations) {
  TempDir dir;
  const Outcome r = run(dir, "calibrate --plan 8 --parameters bar_length,legs.2.encoder_offset --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(keys(j), (std::set<std::string>{"poses", "predicted_sd", "files"}));
  EXPECT_EQ(j["poses"], 8);
  ASSERT_EQ(j["predicted_sd"].size(), 7u);
  EXPECT_GT(j["predicted_sd"]["legs.2.encoder_offset"].get<double>(), 0.0);
  const Table poses = table_of(dir / "hexaglide_output/calibration_poses.csv");
  EXPECT_EQ(poses.header, "x,y,z,rx,ry,rz,z1,z2,z3,z4,z5,z6");
  EXPECT_EQ(poses.rows.size(), 8u);
}

/// Bad input: status 2, a message naming what and where, nothing written.
void expect_bad_input(const TempDir& dir, const std::string& args, const std::string& named) {
  const Outcome r = run(dir, "calibrate " + args + " -o out");
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(named), std::string::npos) << args << "\n" << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out")) << args;
}

TEST(CalibrateE2e, BadInputIsRefusedAndWritesNothing) {
  TempDir dir;
  dir.write("poses.csv", poses_csv(12, 5));
  dir.write("true.json", true_robot().dump());
  ASSERT_EQ(run(dir, "calibrate --simulate true.json --poses poses.csv -o sim").status, 0);
  std::string rows = read_file(dir / "sim/measurements.csv");
  // 12 poses: 72 residuals for the default 48 parameters is enough; 7 poses are not.
  std::istringstream in(rows);
  std::string few, line;
  for (int k = 0; k < 8 && std::getline(in, line); ++k) few += line + "\n";
  dir.write("few.csv", few);
  expect_bad_input(dir, "--measurements few.csv", "few.csv: too few rows");
  std::string with_nan = rows;
  with_nan.replace(with_nan.find('\n', with_nan.find('\n', with_nan.find('\n') + 1) + 1) + 1, 1, "nan");
  dir.write("nan.csv", with_nan);
  expect_bad_input(dir, "--measurements nan.csv", "nan.csv:4: column 1 (x)");
  std::string far = rows;
  const std::size_t row5 = far.find('\n', far.find('\n', far.find('\n', far.find('\n') + 1) + 1) + 1) + 1;
  far.replace(row5, far.find(',', row5) - row5, "4000");
  dir.write("far.csv", far);
  expect_bad_input(dir, "--measurements far.csv", "far.csv:5: the measured pose is out of the robot's reach");
  json five = true_robot();
  five["legs"].erase(5);
  dir.write("five.json", five.dump());
  expect_bad_input(dir, "--robot five.json --measurements sim/measurements.csv", "legs");
  json tilted = true_robot();
  tilted["legs"][2]["rail_direction"] = {std::tan(M_PI / 6), 0, 1};
  dir.write("tilted.json", tilted.dump());
  expect_bad_input(dir, "--robot tilted.json --measurements sim/measurements.csv", "rail_direction");
  dir.write("inertia.json", R"({"platform": {"inertia": [1, 1, 1, 2, 0, 0]}})");
  expect_bad_input(dir, "--robot inertia.json --measurements sim/measurements.csv", "inertia");
  expect_bad_input(dir, "--measurements sim/measurements.csv --parameters bar_lenght", "bar_lenght");
  expect_bad_input(dir, "--measurements sim/measurements.csv --noise 0,1e-5", "--noise");
  expect_bad_input(dir, "--plan 5 --simulate true.json", "one of");
  // A pose the true robot cannot reach: no solution (status 1), nothing written.
  dir.write("unreachable.csv", "x,y,z,rx,ry,rz\n0,0,400,0,0,0\n0,0,4000,0,0,0\n");
  const Outcome r = run(dir, "calibrate --simulate true.json --poses unreachable.csv -o out");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("unreachable.csv:3:"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

}  // namespace
}  // namespace hexaglide::app::testing
