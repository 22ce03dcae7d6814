// `hexaglide identify` as a lab user runs it (docs/interface.md "identify"): plan an excitation,
// simulate the log of a robot whose masses and friction differ from the robot file's, identify
// them, load the identified robot back; a motion too slow to tell some apart; bad input. The
// oracle for the identified values is the true robot file the test writes.
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "csv_table.hpp"
#include "json_keys.hpp"
#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

using nlohmann::json;

const std::string kLab = std::string("--robot '") + HEXAGLIDE_ASSETS_DIR + "/robots/lab.json' ";

/// lab.json's limits with every leg's masses and friction and the platform's mass, centre of
/// mass and inertia its own, away from lab.json's (1.2 kg, 0.35 kg, 20 N s/m, 2 N; 3 kg, C, the
/// thin plate).
json true_robot() {
  json robot = json::parse(read_file(std::filesystem::path(HEXAGLIDE_ASSETS_DIR) / "robots/lab.json"));
  json legs = json::array();
  for (int i = 0; i < 6; ++i)
    legs.push_back({{"slider_mass", 1.0 + 0.12 * i},
                    {"bar_mass", 0.3 + 0.03 * i},
                    {"viscous_friction", 15.0 + 3.0 * i},
                    {"coulomb_friction", 1.5 + 0.4 * i}});
  robot["legs"] = legs;
  robot["platform"] = {
      {"mass", 3.6}, {"centre_of_mass", {4.0, -3.0, 8.0}}, {"inertia", {0.07, 0.065, 0.13, 0.002, -0.001, 0.0015}}};
  return robot;
}

/// theta of a robot file that spells out its dynamics (true_robot): name -> value, in the units
/// of identification.csv (kg, kg mm, kg m^2, N s/m, N).
std::map<std::string, double> theta_of(const json& robot) {
  std::map<std::string, double> theta;
  const double m = robot["platform"]["mass"];
  theta["platform.mass"] = m;
  const char* axes[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    theta[std::string("platform.first_moment.") + axes[k]] = m * robot["platform"]["centre_of_mass"][k].get<double>();
  const char* entries[] = {"xx", "yy", "zz", "xy", "xz", "yz"};
  for (int k = 0; k < 6; ++k) theta[std::string("platform.inertia.") + entries[k]] = robot["platform"]["inertia"][k];
  for (int i = 0; i < 6; ++i)
    for (const char* key : {"slider_mass", "bar_mass", "viscous_friction", "coulomb_friction"})
      theta["legs." + std::to_string(i + 1) + "." + key] = robot["legs"][i][key];
  return theta;
}

/// The value of a base parameter's name ("legs.3.slider_mass + 0.5 legs.3.bar_mass - 2
/// platform.mass", docs/interface.md "identify") for theta: the terms read from the name.
double combination_value(const std::string& name, const std::map<std::string, double>& theta) {
  std::istringstream words(name);
  std::string word;
  double sign = 1.0, weight = 1.0, value = 0.0;
  while (words >> word) {
    if (word == "+" || word == "-") {
      sign = word == "-" ? -1.0 : 1.0;
      continue;
    }
    if (!theta.count(word)) {
      weight = std::stod(word);
      continue;
    }
    value += sign * weight * theta.at(word);
    sign = 1.0;
    weight = 1.0;
  }
  return value;
}

/// A slow motion: up and down and a little sideways, never turning, 2 s at 500 Hz.
std::string slow_trajectory() {
  std::ostringstream s;
  s.precision(17);
  s << "t,x,y,z,rx,ry,rz\n";
  for (int k = 0; k <= 1000; ++k) {
    const double t = k * 0.002, w = 2 * M_PI / 2.0;
    s << t << ',' << 30 * (1 - std::cos(w * t)) << ",0," << 400 + 60 * (1 - std::cos(w * t)) << ",0,0,0\n";
  }
  return s.str();
}

/// `hexaglide identify --simulate` of the slow motion on the true robot (true.json), as sim/log.csv.
void simulate_slow(const TempDir& dir) {
  dir.write("true.json", true_robot().dump());
  dir.write("slow.csv", slow_trajectory());
  const Outcome r = run(dir, "identify --simulate true.json --trajectory slow.csv --noise 0.1 -o sim");
  ASSERT_EQ(r.status, 0) << r.err;
}

TEST(IdentifyE2e, PlanSimulateIdentifyAndLoadTheRobotBack) {
  TempDir dir;
  dir.write("true.json", true_robot().dump());
  Outcome r = run(dir, kLab + "identify --plan 4 --evaluations 30 --json -o plan");
  ASSERT_EQ(r.status, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(keys(j), (std::set<std::string>{"condition_number", "feasible", "files"}));
  EXPECT_TRUE(j["feasible"].get<bool>());
  EXPECT_GT(j["condition_number"].get<double>(), 1.0);
  const Table plan = table_of(dir / "plan/excitation.csv");
  EXPECT_EQ(plan.header, "t,x,y,z,rx,ry,rz");
  EXPECT_EQ(plan.rows.size(), 4001u);
  // check, on the same limits, finds the plan feasible (its own finer sampling between rows).
  r = run(dir, kLab + "check --trajectory plan/excitation.csv --json --no-images -o check");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(json::parse(r.out)["feasible"].get<bool>()) << r.out;

  r = run(dir, "identify --simulate true.json --trajectory plan/excitation.csv --noise 0.2 --seed 3 --json -o sim");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(keys(json::parse(r.out)), (std::set<std::string>{"samples", "files"}));
  EXPECT_EQ(json::parse(r.out)["samples"], 4001);
  const Table log = table_of(dir / "sim/log.csv");
  EXPECT_EQ(log.header, "t,z1,z2,z3,z4,z5,z6,f1,f2,f3,f4,f5,f6");
  ASSERT_EQ(
      run(dir, "identify --simulate true.json --trajectory plan/excitation.csv --noise 0.2 --seed 4 -o val").status, 0);

  r = run(dir, kLab + "identify --log sim/log.csv --validate val/log.csv --json --no-images");
  ASSERT_EQ(r.status, 0) << r.err;
  j = json::parse(r.out);
  EXPECT_EQ(keys(j), (std::set<std::string>{"samples", "parameters", "not_separable", "not_determined", "force_rms",
                                            "condition_number", "seconds", "files"}));
  EXPECT_EQ(j["samples"], 4001);
  // The forces' noise is 0.2 N: the model explains them to it, on the log and on another.
  EXPECT_NEAR(j["force_rms"]["residual"].get<double>(), 0.2, 0.02);
  EXPECT_NEAR(j["force_rms"]["validation"].get<double>(), 0.2, 0.03);
  const std::map<std::string, double> truth = theta_of(true_robot());
  int legs_checked = 0;
  for (const json& p : j["parameters"]) {
    const std::string name = p["name"];
    const double identified = p["identified"], sd = p["sd"];
    EXPECT_LE(std::abs(identified - combination_value(name, truth)), 4 * sd) << name;
    if (name.rfind("legs.", 0) == 0) ++legs_checked;
  }
  // Every leg's four parameters lead a base parameter of their own.
  EXPECT_EQ(legs_checked, 24);
  const std::string csv = read_file(dir / "hexaglide_output/identification.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "parameter,identified,sd");
  EXPECT_EQ(count(csv, "\n"), 1 + static_cast<int>(j["parameters"].size() + j["not_separable"].size()));

  // identified_robot.json holds the identified values to the last bit; `id` takes it, and its
  // forces are the true robot's to better than the log's noise.
  const json robot = json::parse(read_file(dir / "hexaglide_output/identified_robot.json"));
  EXPECT_EQ(robot["actuators"]["max_force"], 140);  // lab.json's keys kept
  for (const json& p : j["parameters"]) {
    const std::string name = p["name"];
    if (name.rfind("legs.", 0) != 0 || name.find(' ') != std::string::npos) continue;
    EXPECT_EQ(robot["legs"][name[5] - '1'][name.substr(7)].get<double>(), p["identified"].get<double>()) << name;
  }
  r = run(dir,
          "id --robot hexaglide_output/identified_robot.json --trajectory plan/excitation.csv --no-images -o "
          "id_identified");
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(run(dir, "id --robot true.json --trajectory plan/excitation.csv --no-images -o id_true").status, 0);
  const Table identified_forces = table_of(dir / "id_identified/id_forces.csv");
  const Table true_forces = table_of(dir / "id_true/id_forces.csv");
  ASSERT_EQ(identified_forces.rows.size(), true_forces.rows.size());
  double sum = 0;
  for (std::size_t k = 0; k < true_forces.rows.size(); ++k)
    for (int i = 1; i <= 6; ++i) sum += std::pow(identified_forces.rows[k][i] - true_forces.rows[k][i], 2);
  EXPECT_LT(std::sqrt(sum / (6.0 * true_forces.rows.size())), 0.1);
}

TEST(IdentifyE2e, AMotionThatExcitesTooLittleSaysWhatItCannotDetermine) {
  // The platform held still: each leg's force is one number, so that of the platform's mass and
  // the six sliders' only six combinations are determined; the catalogue's order names them
  // after the platform and the first five sliders, and legs.6.slider_mass cannot be told apart.
  TempDir dir;
  dir.write("true.json", true_robot().dump());
  std::ostringstream still;
  still << "t,x,y,z,rx,ry,rz\n";
  for (int k = 0; k <= 500; ++k) still << k * 0.002 << ",40,-30,450,0.05,0,0\n";
  dir.write("still.csv", still.str());
  ASSERT_EQ(run(dir, "identify --simulate true.json --trajectory still.csv --noise 0.1 -o sim").status, 0);
  // The robot file holds the true values of the parameters not identified: the combinations'
  // true values are the true robot's.
  const std::string args = "--robot true.json identify --log sim/log.csv --parameters platform.mass,slider_mass ";
  Outcome r = run(dir, args + "--no-images");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\nThis motion cannot determine separately: legs.6.slider_mass; they are held at the robot "
                       "file's values and folded into the combinations above.\n"),
            std::string::npos)
      << r.out;
  // Not printed as a result.
  EXPECT_EQ(r.out.find("\nlegs.6.slider_mass "), std::string::npos) << r.out;
  r = run(dir, args + "--json -o again");  // with the picture
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["not_separable"], json::array({"legs.6.slider_mass"}));
  ASSERT_EQ(j["parameters"].size(), 6u);
  const std::map<std::string, double> truth = theta_of(true_robot());
  for (const json& p : j["parameters"]) {
    const std::string name = p["name"];
    EXPECT_NE(name.find("legs.6.slider_mass"), std::string::npos) << name;  // folded in
    EXPECT_LE(std::abs(p["identified"].get<double>() - combination_value(name, truth)), 4 * p["sd"].get<double>())
        << name;
  }
  const std::string csv = read_file(dir / "again/identification.csv");
  EXPECT_NE(csv.find("\nlegs.6.slider_mass,,\n"), std::string::npos) << csv;
  EXPECT_EQ(j["files"],
            json::array({"again/identified_robot.json", "again/identification.csv", "again/identification.png"}));
  EXPECT_TRUE(std::filesystem::exists(dir / "again/identification.png"));
  // Every parameter from the same still log: what does not move (the inertia, the friction)
  // is named as not determined, never printed as a number with a standard deviation larger
  // than itself.
  r = run(dir, "--robot true.json identify --log sim/log.csv --no-images --json -o all");
  ASSERT_EQ(r.status, 0) << r.err;
  const json every = json::parse(r.out);
  std::set<std::string> undetermined;
  for (const json& name : every["not_determined"]) undetermined.insert(name.get<std::string>());
  for (const char* name :
       {"platform.inertia.xx", "platform.inertia.yz", "legs.1.viscous_friction", "legs.6.coulomb_friction"})
    EXPECT_TRUE(undetermined.count(name)) << name << "\n" << r.out;
  for (const json& p : every["parameters"]) {
    const std::string name = p["name"];
    EXPECT_EQ(name.find("inertia"), std::string::npos) << name;
    EXPECT_EQ(name.find("friction"), std::string::npos) << name;
    EXPECT_LE(std::abs(p["identified"].get<double>() - combination_value(name, truth)), 4 * p["sd"].get<double>())
        << name;
  }
}

/// Status `status`, a message naming what is wrong, nothing written.
void expect_refused(const TempDir& dir, const std::string& args, int status, const std::string& named) {
  const Outcome r = run(dir, kLab + "identify " + args + " -o out");
  EXPECT_EQ(r.status, status) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(named), std::string::npos) << args << "\n" << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out")) << args;
}

/// The log's lines, the header first.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// Field `c` (0-based) of a CSV line, and the line with it replaced by `text`.
std::string field(const std::string& line, int c) {
  std::size_t begin = 0;
  for (int k = 0; k < c; ++k) begin = line.find(',', begin) + 1;
  return line.substr(begin, line.find(',', begin) - begin);
}
void set_field(std::string& line, int c, const std::string& text) {
  std::size_t begin = 0;
  for (int k = 0; k < c; ++k) begin = line.find(',', begin) + 1;
  const std::size_t end = line.find(',', begin);
  line.replace(begin, (end == std::string::npos ? line.size() : end) - begin, text);
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

TEST(IdentifyE2e, BadInputIsRefusedAndWritesNothing) {
  TempDir dir;
  simulate_slow(dir);
  std::vector<std::string> lines = lines_of(read_file(dir / "sim/log.csv"));
  // A comment after the header: sample k is on line k + 3.
  lines.insert(lines.begin() + 1, "# logged at 500 Hz");
  dir.write("commented.csv", joined(lines));
  std::vector<std::string> uneven = lines;
  set_field(uneven[52], 0, "0.1005");  // sample 50, 0.1 s: a step 25% longer than the others
  dir.write("uneven.csv", joined(uneven));
  expect_refused(dir, "--log uneven.csv", 2, "uneven.csv:53: the time step");
  dir.write("few.csv", joined({lines.begin(), lines.begin() + 7}));
  expect_refused(dir, "--log few.csv", 2, "at least 8");
  std::vector<std::string> with_nan = lines;
  set_field(with_nan[10], 1, "nan");
  dir.write("nan.csv", joined(with_nan));
  expect_refused(dir, "--log nan.csv", 2, "nan.csv:11: column 2 (z1)");
  dir.write("columns.csv", "t,z1,z2,z3,z4,z5,z6\n0,1,2,3,4,5,6\n");
  expect_refused(dir, "--log columns.csv", 2, "column 8 is missing");
  expect_refused(dir, "--log commented.csv --parameters slider_mass,legs.7", 2, "'legs.7'");
  expect_refused(dir, "--log commented.csv --cutoff 0", 2, "--cutoff");
  expect_refused(dir, "--log commented.csv --cutoff 250", 2, "half the log's rate (250 Hz)");
  expect_refused(dir, "--plan 0", 2, "--plan");
  expect_refused(dir, "--plan 4 --harmonics 1", 2, "--harmonics");
  expect_refused(dir, "--simulate true.json --trajectory slow.csv --noise -1", 2, "--noise");
  expect_refused(dir, "--plan 4 --log commented.csv", 2, "one of");
  // Readings that put a slider off its rail: no solution (status 1), file and line named.
  std::vector<std::string> off = lines;
  set_field(off[21], 1, "4000");
  dir.write("off.csv", joined(off));
  expect_refused(dir, "--log off.csv", 1, "off.csv:22: the reading z1 = 4000 mm");
  // Forces pulling the wrong way: the identified masses are negative, no robot (status 1); the
  // report says what was found all the same.
  std::vector<std::string> negated = lines;
  for (std::size_t k = 2; k < negated.size(); ++k)
    for (int c = 7; c < 13; ++c) set_field(negated[k], c, std::to_string(-std::stod(field(negated[k], c))));
  dir.write("negated.csv", joined(negated));
  Outcome r = run(dir, "--robot true.json identify --log negated.csv --parameters slider_mass -o out");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("negated.csv: the identified values make no robot: legs.1.slider_mass is -"), std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("\nlegs.1.slider_mass "), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  // A pose the true robot cannot reach: no solution, nothing written.
  dir.write("unreachable.csv", "t,x,y,z,rx,ry,rz\n0,0,0,400,0,0,0\n0.01,0,0,4000,0,0,0\n0.02,0,0,400,0,0,0\n");
  expect_refused(dir, "--simulate true.json --trajectory unreachable.csv", 1, "unreachable.csv:3:");
  // An output folder that cannot be made: status 3, nothing written.
  dir.write("out", "a file where the folder should be");
  r = run(dir, "--robot true.json identify --log commented.csv --parameters slider_mass --no-images -o out/sub");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("out/sub"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace hexaglide::app::testing
