// A robot file that spells out the symmetric robot leg by leg gives exactly the default's results
// (docs/interface.md "Robot parameters": `legs`): every subcommand run twice, without and with
// such a file, must print the same bytes, exit the same way and write the same files, byte for
// byte. The file is written here from the Robot's resolved legs, every number in its shortest
// text that reads back as the same double, so that it is exactly the defaults; the check that it
// is (every value against the spec's table, and has_symmetric_legs) is made before any run.
// Only the runs' own timings are masked (without_timings); every other byte is compared.
#include <map>
#include <regex>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hexaglide/model/robot.hpp"
#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const std::string kAssets = HEXAGLIDE_ASSETS_DIR;

json point(const Vector3& v) { return json::array({v.x(), v.y(), v.z()}); }

/// `base` (a robot file's JSON) with `legs`: each leg's rail point, a vertical rail direction,
/// bar length, platform joint, a zero encoder offset, and the group keys' masses and frictions
/// (those of `base`, 0 where it gives none), from the symmetric robot's resolved legs; the group
/// keys' masses and frictions then taken out of `base`.
json with_symmetric_legs(json base) {
  const Robot robot;
  const auto group = [&base](const char* object, const char* key) {
    return base.contains(object) ? base[object].value(key, 0.0) : 0.0;
  };
  json legs = json::array();
  for (const Leg& leg : robot.legs()) {
    legs.push_back({{"rail_point", point(leg.rail_point_W)},
                    {"rail_direction", json::array({0, 0, 1})},
                    {"bar_length", leg.bar_length},
                    {"platform_joint", point(leg.joint_P)},
                    {"encoder_offset", 0},
                    {"slider_mass", group("sliders", "mass")},
                    {"bar_mass", group("bars", "mass")},
                    {"viscous_friction", group("rails", "viscous_friction")},
                    {"coulomb_friction", group("rails", "coulomb_friction")}});
  }
  base["legs"] = std::move(legs);
  // The masses and friction live in the legs only, so that every command must read each leg's.
  for (const auto& [object, key] :
       {std::pair{"sliders", "mass"}, {"bars", "mass"}, {"rails", "viscous_friction"}, {"rails", "coulomb_friction"}})
    if (base.contains(object)) base[object].erase(key);
  return base;
}

/// `text` with the run's own timings (the JSON's "seconds", the ball's controller step in CPU
/// time, a study's "(0.74 s on 1 thread)") replaced by a mark: the only bytes two runs of one
/// command may differ in.
std::string without_timings(std::string text) {
  static const std::regex seconds("\"seconds\": [-+.0-9eE]+");
  static const std::regex step("Worst controller step [^\n]*");
  static const std::regex study("\\([0-9.]+ s on ");
  text = std::regex_replace(text, seconds, "\"seconds\": TIME");
  text = std::regex_replace(text, step, "Worst controller step TIME");
  return std::regex_replace(text, study, "(TIME s on ");
}

/// Every file under `dir`, by its path relative to it, with its bytes.
std::map<std::string, std::string> files_under(const fs::path& dir) {
  std::map<std::string, std::string> files;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file()) files[fs::relative(it->path(), dir).string()] = read_file(it->path());
  return files;
}

struct CommandLine {
  const char* robot;  ///< "" the default robot, or an asset robot file's name
  std::string args;
  std::string study = "";  ///< a sweep's SPEC, written to study.json beside each run
};

void PrintTo(const CommandLine& c, std::ostream* os) {
  *os << (*c.robot ? "--robot " : "") << c.robot << " " << c.args;
}

/// One command line of each subcommand (several where they differ in what they compute), with
/// small grids and short times: what matters is that the outputs are compared, not their size.
std::vector<CommandLine> runs() {
  const std::string circle = "'" + kAssets + "/trajectories/circle.csv'";
  const std::string fig5_2 = std::string("--pose ") + thesis::kFig5_2PoseText;
  const std::string forces = " --forces -19.62,-19.62,-19.62,-19.62,-19.62,-19.62";
  return {
      {"", "draw --width 160 --height 120 " + fig5_2},
      {"", "jacobian " + fig5_2},
      {"", "jacobian --json --pose 0,0,900,0.1,-0.2,0.3"},
      {"", "fk --no-images " + thesis_actuators_flag()},
      {"", "fk --json --width 160 --height 120 --method seed " + thesis_actuators_flag()},
      {"", "fk --all --json --no-images " + thesis_actuators_flag()},
      {"", "fk --actuators-file '" + kAssets + "/trajectories/circle_actuators.csv'"},
      {"", "ik --trajectory " + circle},
      {"", "video --frames 3 --width 96 --height 72"},
      {"", "workspace --json --points --step 80"},
      {"", "singularities --step 100 --max-angle 0.2"},
      {"", "certify --json --no-images --max-angle 0.3 --region 100,200,-50,50"},
      {"", "fd --no-images --json --time 0.2" + forces},
      {"", "path --no-images --time 0.2 --point 100,0,0" + forces},
      {"", "id --no-images --json"},
      {"", "ball --no-images --target 100,0 --time 0.5"},
      {"lab.json", "check --json --trajectory " + circle},
      {"lab.json", "check --no-images --retime --trajectory " + circle},
      {"lab.json", "id --no-images --json --trajectory " + circle},
      {"lab.json", "fd --no-images --time 0.1" + forces},
      {"lab.json", "ball --no-images --json --controller off --time 0.5"},
      // The base robot of a study is --robot's; a leg's own key varied on it.
      {"", "sweep study.json --jobs 1 --width 160 --height 120",
       R"({"vary": {"legs.3.bar_length": [995, 1005], "platform.mass": [3, 4]},
           "figures": {"workspace": {"step": 80}, "id": {}}})"},
  };
}

TEST(SymmetricLegsE2e, TheFileIsExactlyTheSymmetricRobot) {
  const json file = with_symmetric_legs(json::object());
  // The spec's table (docs/model.md "Base and rails", "Platform"), to its four decimals.
  for (int i = 0; i < kLegs; ++i) {
    const json& leg = file["legs"][static_cast<std::size_t>(i)];
    EXPECT_NEAR(leg["rail_point"][0].get<double>(), thesis::kRailFeet[i][0], 5e-5) << i;
    EXPECT_NEAR(leg["rail_point"][1].get<double>(), thesis::kRailFeet[i][1], 5e-5) << i;
    EXPECT_EQ(leg["rail_point"][2].get<double>(), 300.0);
    EXPECT_EQ(leg["bar_length"].get<double>(), 1000.0);
    EXPECT_NEAR(std::hypot(leg["platform_joint"][0].get<double>(), leg["platform_joint"][1].get<double>()),
                thesis::kJointRadius, 5e-5);
    EXPECT_EQ(leg["platform_joint"][2].get<double>(), 0.0);
  }
  // Read back through the text, every value is the default's to the last bit.
  const json read = json::parse(file.dump());
  RobotParameters p;
  for (std::size_t i = 0; i < kLegs; ++i) {
    const json& leg = read["legs"][i];
    LegOverrides& o = p.leg_overrides[i];
    const auto vector = [](const json& v) {
      return Vector3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
    };
    o.rail_point = vector(leg["rail_point"]);
    o.rail_direction = vector(leg["rail_direction"]);
    o.bar_length = leg["bar_length"].get<double>();
    o.platform_joint = vector(leg["platform_joint"]);
    o.encoder_offset = leg["encoder_offset"].get<double>();
  }
  EXPECT_TRUE(Robot(p).has_symmetric_legs());
}

class SymmetricLegsRunE2e : public ::testing::TestWithParam<CommandLine> {};

TEST_P(SymmetricLegsRunE2e, GivesTheSameBytesAsTheDefault) {
#ifdef HEXAGLIDE_TESTS_SANITIZED
  // The sanitizers would add nothing here, at 40 s of the sanitizer pass: the spelled-out robot
  // resolves to the default's legs, so both runs take the code the other e2e tests run there
  // for every one of these subcommands (on the default robot and lab.json), and the legs key
  // is read there key by key (RobotFile in app_tests). What this test asserts is byte identity,
  // which the Release pass checks on the program as shipped.
  GTEST_SKIP() << "the Release pass compares the bytes";
#endif
  const CommandLine& r = GetParam();
  TempDir nominal, spelled;
  json base = json::object();
  std::string robot_flag;
  if (*r.robot) {
    base = json::parse(read_file(kAssets + "/robots/" + r.robot));
    robot_flag = "--robot '" + kAssets + "/robots/" + r.robot + "' ";
  }
  spelled.write("legs.json", with_symmetric_legs(base).dump(2));
  for (const TempDir* dir : {&nominal, &spelled})
    if (!r.study.empty()) dir->write("study.json", r.study);
  const Outcome a = run(nominal, robot_flag + r.args);
  const Outcome b = run(spelled, "--robot legs.json " + r.args);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(b.status, a.status);
  EXPECT_EQ(without_timings(b.out), without_timings(a.out));
  EXPECT_EQ(b.err, a.err);
  const auto files = files_under(nominal / "hexaglide_output");
  const auto spelled_files = files_under(spelled / "hexaglide_output");
  EXPECT_EQ(spelled_files.size(), files.size());
  for (const auto& [name, bytes] : files) {
    const auto other = spelled_files.find(name);
    EXPECT_TRUE(other != spelled_files.end() && other->second == bytes) << name << " differs";
  }
}

// One ctest test per command line, named by its subcommand and its place in the list.
INSTANTIATE_TEST_SUITE_P(EveryCommand, SymmetricLegsRunE2e, ::testing::ValuesIn(runs()),
                         [](const ::testing::TestParamInfo<CommandLine>& info) {
                           const std::string& args = info.param.args;
                           std::string name = args.substr(0, args.find(' '));
                           return std::to_string(info.index) + "_" + name + (*info.param.robot ? "_lab" : "");
                         });

}  // namespace
}  // namespace hexaglide::app::testing
