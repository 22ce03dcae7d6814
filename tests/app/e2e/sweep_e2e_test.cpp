// `hexaglide sweep` as a design study's user runs it (docs/interface.md "Design studies"): the same
// sweep.csv whatever the threads and however sharded, each design's figures those of the single
// commands for that robot file, bad SPECs refused by name, a design that makes no robot given its
// reason, shards merged or a missing one named, a seeded Latin hypercube.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hexaglide/model/robot.hpp"
#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// sweep.csv's lines (the comment of a shard included), and its cells (no field is quoted in
/// these studies but `error`, which is last).
std::vector<std::string> lines_of(const fs::path& file) {
  std::istringstream in(read_file(file));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}
std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream fields(line);
  for (std::string f; std::getline(fields, f, ',');) cells.push_back(f);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

const char* const kGrid = R"({
  "vary": { "bar_length": [950, 1050, 1150],
            "rail_offset": { "from": 320, "to": 400, "step": 40 } },
  "figures": { "workspace": { "orientations": [[0, 0, 0], [0.1, 0, 0]], "step": 60 } }
})";

TEST(SweepE2e, TheSameStudyWhateverTheThreadsAndTheShards) {
  TempDir dir;
  dir.write("study.json", kGrid);
  const Outcome one = run(dir, "sweep study.json --jobs 1 -o one --width 480 --height 360");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_NE(one.out.find("Wrote one/sweep.csv\nWrote one/sweep.png\n"), std::string::npos) << one.out;
  const std::vector<std::string> lines = lines_of(dir / "one/sweep.csv");
  ASSERT_EQ(lines.size(), 10u);
  EXPECT_EQ(lines[0],
            "design,bar_length,rail_offset,workspace_volume_0,workspace_points_0,workspace_volume_1,workspace_points_1,"
            "error");
  // The last key varies fastest.
  const auto design = [&](std::size_t row) {
    const std::vector<std::string> c = cells_of(lines[row]);
    return c[0] + "," + c[1] + "," + c[2];
  };
  EXPECT_EQ(design(1), "0,950,320");
  EXPECT_EQ(design(2), "1,950,360");
  EXPECT_EQ(design(4), "3,1050,320");
  ASSERT_EQ(run(dir, "sweep study.json --jobs 2 -o two --no-images").status, 0);
  EXPECT_EQ(read_file(dir / "two/sweep.csv"), read_file(dir / "one/sweep.csv"));
  for (int k = 1; k <= 4; ++k)
    ASSERT_EQ(run(dir, "sweep study.json --shard " + std::to_string(k) + "/4 -o s" + std::to_string(k) + " --no-images")
                  .status,
              0);
  EXPECT_EQ(lines_of(dir / "s2/sweep.csv")[0], "# shard 2/4 of 9 designs; plot workspace_volume_0, workspace_volume_1");
  const Outcome merged = run(dir, "sweep --merge s4/sweep.csv s2/sweep.csv s1/sweep.csv s3/sweep.csv -o all");
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_EQ(read_file(dir / "all/sweep.csv"), read_file(dir / "one/sweep.csv"));
  EXPECT_TRUE(fs::exists(dir / "all/sweep.png"));
  // A shard left out is named; so is a CSV of another study.
  const Outcome missing = run(dir, "sweep --merge s1/sweep.csv s2/sweep.csv s4/sweep.csv -o part");
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err, "error: sweep --merge: shard 3 of 4 is missing\n");
  EXPECT_FALSE(fs::exists(dir / "part"));
  ASSERT_EQ(run(dir, "sweep study.json --shard 1/2 -o half --no-images").status, 0);
  const Outcome other = run(dir, "sweep --merge s1/sweep.csv half/sweep.csv -o other");
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("is not a shard of the same study"), std::string::npos) << other.err;
}

// Issue 30: a shard draws no picture (the merge draws the study's; a cluster node may have no
// OSMesa), and a picture that cannot be made or written never takes back the CSV: status 3,
// the CSV written, announced and listed.
TEST(SweepE2e, AShardDrawsNoPictureAndAFailedPictureKeepsTheCsv) {
  TempDir dir;
  dir.write("study.json", kGrid);
  const std::string no_osmesa = "HEXAGLIDE_OSMESA=/nonexistent/libOSMesa.so.8";
  // A shard without --no-images, on a machine without OSMesa: nothing drawn, nothing missing.
  for (int k = 1; k <= 2; ++k) {
    const std::string out = "s" + std::to_string(k);
    const Outcome shard = run(dir, "sweep study.json --shard " + std::to_string(k) + "/2 -o " + out, "", no_osmesa);
    ASSERT_EQ(shard.status, 0) << shard.err;
    EXPECT_EQ(count(shard.out, "Wrote "), 1) << shard.out;
    EXPECT_NE(shard.out.find("Wrote " + out + "/sweep.csv\n"), std::string::npos) << shard.out;
    EXPECT_FALSE(fs::exists(dir / out / "sweep.png"));
    EXPECT_EQ(shard.err, "");
  }
  // The merge without OSMesa: status 3, its CSV kept and announced, the report printed.
  const Outcome merged = run(dir, "sweep --merge s1/sweep.csv s2/sweep.csv -o merged", "", no_osmesa);
  EXPECT_EQ(merged.status, 3);
  EXPECT_NE(merged.err.find("error: cannot make the pictures: cannot load the off-screen OpenGL library"),
            std::string::npos)
      << merged.err;
  EXPECT_NE(merged.err.find("merged/sweep.csv is written and kept; only sweep.png is missing"), std::string::npos)
      << merged.err;
  EXPECT_NE(merged.out.find("Wrote merged/sweep.csv\n"), std::string::npos) << merged.out;
  EXPECT_NE(merged.out.find("Merged 2 shards: 9 designs."), std::string::npos) << merged.out;
  EXPECT_FALSE(fs::exists(dir / "merged/sweep.png"));
  ASSERT_EQ(run(dir, "sweep study.json -o one --no-images").status, 0);
  EXPECT_EQ(read_file(dir / "merged/sweep.csv"), read_file(dir / "one/sweep.csv"));
  // A study whose sweep.png cannot be written (a folder is in its way): the CSV stays, and
  // with --json the files list it.
  fs::create_directories(dir / "blocked/sweep.png");
  const Outcome blocked = run(dir, "--json sweep study.json -o blocked --width 320 --height 240");
  EXPECT_EQ(blocked.status, 3) << blocked.err;
  EXPECT_NE(blocked.err.find("sweep.png"), std::string::npos) << blocked.err;
  EXPECT_NE(blocked.err.find("blocked/sweep.csv is written and kept"), std::string::npos) << blocked.err;
  EXPECT_EQ(read_file(dir / "blocked/sweep.csv"), read_file(dir / "one/sweep.csv"));
  EXPECT_TRUE(fs::is_directory(dir / "blocked/sweep.png"));
  const json j = json::parse(blocked.out);
  EXPECT_EQ(j["designs"], 9);
  EXPECT_EQ(j["files"], json::array({"blocked/sweep.csv"}));
  // An unsharded study without OSMesa: the same.
  const Outcome alone = run(dir, "sweep study.json -o alone", "", no_osmesa);
  EXPECT_EQ(alone.status, 3);
  EXPECT_EQ(read_file(dir / "alone/sweep.csv"), read_file(dir / "one/sweep.csv"));
  EXPECT_NE(alone.out.find("Wrote alone/sweep.csv\n"), std::string::npos) << alone.out;
}

double number_in(const std::string& cell) { return cell.empty() ? std::nan("") : std::stod(cell); }

TEST(SweepE2e, ADesignsFiguresAreThoseOfTheSingleCommandsForItsRobotFile) {
  TempDir dir;
  dir.write("base.json", R"({"rail_offset": 380})");
  dir.write("study.json", R"({
    "robot": "base.json",
    "vary": { "bar_length": [1100] },
    "plot": ["workspace_volume_1", "certified_angle"],
    "figures": { "workspace": { "orientations": [[0, 0, 0], [0.2, 0.1, 0]], "step": 40 },
                 "singularities": { "max_angle": 0.3, "step": 100 },
                 "certify": { "tolerance": 0.3 },
                 "id": {},
                 "ball": { "target": [50, 0], "time": 3 } }
  })");
  const Outcome r = run(dir, "sweep study.json -o out --no-images");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> lines = lines_of(dir / "out/sweep.csv");
  ASSERT_EQ(lines.size(), 2u);
  const std::vector<std::string> names = cells_of(lines[0]);
  const std::vector<std::string> design = cells_of(lines[1]);
  ASSERT_EQ(design.size(), names.size()) << lines[1];
  const auto cell = [&](const std::string& name) {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) return design[k];
    ADD_FAILURE() << "no column " << name;
    return std::string();
  };
  EXPECT_EQ(cell("bar_length"), "1100");
  EXPECT_EQ(cell("error"), "");
  dir.write("design.json", R"({"rail_offset": 380, "bar_length": 1100})");
  const auto json_of = [&](const std::string& args) {
    const Outcome o = run(dir, "--robot design.json --json --no-images " + args + " -o single");
    EXPECT_EQ(o.status, 0) << args << ": " << o.err;
    return json::parse(o.out);
  };
  const json level = json_of("workspace --step 40"), tilted = json_of("workspace --step 40 --orientation 0.2,0.1,0");
  EXPECT_EQ(number_in(cell("workspace_volume_0")), level["volume"].get<double>());
  EXPECT_EQ(cell("workspace_points_0"), std::to_string(level["points"].get<long long>()));
  EXPECT_EQ(number_in(cell("workspace_volume_1")), tilted["volume"].get<double>());
  EXPECT_EQ(cell("workspace_points_1"), std::to_string(tilted["points"].get<long long>()));
  const json scan = json_of("singularities --max-angle 0.3 --step 100");
  if (scan["first_singular_angle"].is_null())
    EXPECT_EQ(cell("first_singular_angle"), "");
  else
    EXPECT_EQ(number_in(cell("first_singular_angle")), scan["first_singular_angle"].get<double>());
  // One thread per certification, as the study runs them (more threads may bisect along
  // another proven path, to another angle within the tolerance).
  EXPECT_EQ(number_in(cell("certified_angle")),
            json_of("certify --find-limit --tolerance 0.3 --threads 1")["certified_angle"].get<double>());
  const json id = json_of("id");
  const auto largest = [&](const char* key) {
    double m = 0;
    for (const json& v : id[key]) m = std::max(m, v.get<double>());
    return m;
  };
  EXPECT_EQ(number_in(cell("id_max_abs_force")), largest("max_abs_force"));
  EXPECT_EQ(number_in(cell("id_rms_force")), largest("rms_force"));
  EXPECT_EQ(number_in(cell("id_max_abs_slider_speed")), largest("max_abs_slider_speed"));
  const json ball = json_of("ball --target 50,0 --time 3");
  EXPECT_EQ(number_in(cell("ball_settling_time")), ball["settling_time"].get<double>());
  EXPECT_EQ(number_in(cell("ball_rms_error")), ball["rms_error"].get<double>());
  EXPECT_EQ(cell("ball_path_rms_error"), "");
  EXPECT_EQ(number_in(cell("ball_peak_tilt")), ball["peak_tilt"].get<double>());
  EXPECT_EQ(number_in(cell("ball_peak_slider_speed")), ball["peak_slider_speed"].get<double>());
}

TEST(SweepE2e, ADesignThatMakesNoRobotGetsItsReason) {
  TempDir dir;
  dir.write("study.json", R"({"vary": {"bar_length": [-5, 1000]}, "figures": {"workspace": {"step": 60}}})");
  const Outcome r = run(dir, "--json sweep study.json -o out --no-images");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["designs"], 2);
  EXPECT_EQ(j["failed"], 1);
  const std::vector<std::string> lines = lines_of(dir / "out/sweep.csv");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[1], "0,-5,,,no robot: bar_length: must be positive");
  EXPECT_EQ(cells_of(lines[2]).back(), "");
  EXPECT_GT(number_in(cells_of(lines[2])[2]), 1e8);
}

TEST(SweepE2e, BadSpecsAndShardsAreRefusedByName) {
  TempDir dir;
  const auto refused = [&](const std::string& spec, const std::string& args, const std::string& message) {
    dir.write("bad.json", spec);
    const Outcome r = run(dir, "sweep bad.json " + args + " -o out --no-images");
    EXPECT_EQ(r.status, 2) << spec;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
  };
  const std::string figures = R"("figures": {"workspace": {"step": 60}})";
  refused(R"({"vary": {"bar_length": [1000]}, "figure": {}})", "",
          "bad.json: unknown key 'figure' (known keys: figures, plot, robot, sample, vary)");
  refused(R"({"vary": {"bar_lenght": [1000]}, )" + figures + "}", "",
          "bad.json: vary: 'bar_lenght' is not a robot-file key");
  refused(R"({"vary": {"platform.radius": [200]}, )" + figures + "}", "",
          "bad.json: vary: 'platform.radius' is not a robot-file key");
  refused(R"({"vary": {"rail_offset": {"from": 400, "to": 300, "step": 20}}, )" + figures + "}", "",
          "bad.json: vary.rail_offset: the range from 400 to 300 is empty (from > to)");
  refused(R"({"vary": {"rail_offset": []}, )" + figures + "}", "",
          "bad.json: vary.rail_offset: the list of values is empty");
  refused(R"({"vary": {"rail_offset": [300]}, "figures": {"workspace": {"step": -1}}})", "",
          "bad.json: figures.workspace.step: must be in (0, 1000], got -1");
  refused(R"({"vary": {"rail_offset": [300]}, )" + figures + "}", "--shard 5/4",
          "--shard: must be K/N with 1 <= K <= N, got 5/4");
  refused(R"({"vary": {"rail_offset": [300]}, )" + figures + "}", "--shard 0/4", "--shard: must be K/N");
  refused(R"({"vary": {"rail_offset": [300]}, )" + figures + "}", "--shard 2", "--shard: expected K/N");
  // The root is named as the robot file names it, and a file the spec names under its key.
  refused("[1]", "", "error: bad.json: the top level: expected an object, got array\n");
  refused(R"({"vary": {"rail_offset": [300]}, "figures": {"id": {"trajectory": "nowhere.csv"}}})", "",
          "error: bad.json: figures.id.trajectory: cannot read '");
}

// "N threads" counts the threads that ran: no more than the designs, and one is "1 thread".
TEST(SweepE2e, TheReportCountsTheThreadsThatRan) {
  TempDir dir;
  dir.write("one.json", R"({"vary": {"rail_offset": [300]}, "figures": {"workspace": {"step": 200}}})");
  const Outcome r = run(dir, "sweep one.json --jobs 4 -o out --no-images");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(" s on 1 thread)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("threads"), std::string::npos) << r.out;
  // The report first, the file it wrote last (docs/interface.md "Files").
  EXPECT_EQ(r.out.substr(0, r.out.find('\n') + 1).rfind("Sweep of one.json (", 0), 0u) << r.out;
  EXPECT_TRUE(r.out.ends_with("\nWrote out/sweep.csv\n")) << r.out;
}

// docs/interface.md "Design studies": a leg's own value is varied by its dotted key, a point's
// component by calibrate's name for it; each design's workspace is the single command's for the
// robot file that gives that leg that value.
TEST(SweepE2e, ALegsOwnValuesAreVariedByTheirKeys) {
  TempDir dir;
  const Robot nominal;
  const Vector3 foot = nominal.leg(1).rail_point_W;  // the symmetric foot: its y and z are kept
  // Leg 2's rail at its foot (every digit) and 30 mm further out.
  dir.write(
      "study.json",
      nlohmann::ordered_json{
          {"vary", {{"legs.3.bar_length", {990, 1000, 1010.5}}, {"legs.2.rail_point.x", {foot.x(), foot.x() + 30}}}},
          {"figures", {{"workspace", {{"step", 60}}}}}}
          .dump());
  const Outcome r = run(dir, "sweep study.json -o out --no-images");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> lines = lines_of(dir / "out/sweep.csv");
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_EQ(lines[0], "design,legs.3.bar_length,legs.2.rail_point.x,workspace_volume_0,workspace_points_0,error");
  const auto volume = [&](const std::string& robot_file) {
    dir.write("design.json", robot_file);
    const Outcome o = run(dir, "--robot design.json --json workspace --no-images --step 60 -o single");
    EXPECT_EQ(o.status, 0) << o.err;
    return json::parse(o.out)["volume"].get<double>();
  };
  const double symmetric = volume("{}");
  std::set<double> volumes;
  for (std::size_t row = 1; row < lines.size(); ++row) {
    const std::vector<std::string> c = cells_of(lines[row]);
    ASSERT_EQ(c.size(), 6u) << lines[row];
    EXPECT_EQ(c[5], "") << lines[row];
    json legs =
        json::array({json::object(), json::object(), json::object(), json::object(), json::object(), json::object()});
    legs[2]["bar_length"] = std::stod(c[1]);
    legs[1]["rail_point"] = {std::stod(c[2]), foot.y(), foot.z()};
    const double expected = volume(json{{"legs", legs}}.dump());
    EXPECT_EQ(number_in(c[3]), expected) << lines[row];
    volumes.insert(expected);
    // Leg 3's bar at its symmetric length and leg 2's rail where it stands: the default robot.
    if (c[1] == "1000" && std::stod(c[2]) == foot.x()) {
      EXPECT_EQ(expected, symmetric) << lines[row];
    }
  }
  // Every design a different workspace: a bar or a rail of its own changes it.
  EXPECT_EQ(volumes.size(), 6u);
  EXPECT_EQ(volumes.count(symmetric), 1u);
}

TEST(SweepE2e, ALegKeyNoRobotFileHasIsNamed) {
  TempDir dir;
  for (const auto& [key, why] :
       {std::pair{"legs.7.bar_length",
                  "'legs.7.bar_length' is not a robot-file key (legs.7: a leg is named by its "
                  "number, 1 to 6)"},
        {"legs.0.bar_length", "'legs.0.bar_length' is not a robot-file key (legs.0: a leg is named by its number"},
        {"legs.3.nope",
         "'legs.3.nope' is not a robot-file key (unknown key 'legs.3.nope' (known keys of legs.3: "
         "bar_length, bar_mass, coulomb_friction, encoder_offset, platform_joint, rail_direction, "
         "rail_point, slider_mass, viscous_friction))"},
        {"legs.3", "'legs.3' is not a robot-file key (legs.3 holds a leg's keys, not a value)"},
        {"legs.2.rail_point",
         "'legs.2.rail_point' is not a robot-file key (legs.2.rail_point is not a value: vary a "
         "component, legs.2.rail_point.x or .y (across the rail))"},
        {"legs.2.bar_length.x",
         "'legs.2.bar_length.x' is not a robot-file key (legs.2.bar_length holds a value, not "
         "keys)"}}) {
    dir.write("bad.json", std::string(R"({"vary": {")") + key + R"(": [1000]}, "figures": {"workspace": {}}})");
    const Outcome r = run(dir, "sweep bad.json -o out --no-images");
    EXPECT_EQ(r.status, 2) << key;
    EXPECT_EQ(r.err.rfind(std::string("error: bad.json: vary: ") + why, 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
}

TEST(SweepE2e, ALatinHypercubeIsStratifiedAndTheSameForItsSeed) {
  TempDir dir;
  const auto study = [](int seed) {
    return R"({"vary": {"bar_length": {"from": 900, "to": 1100}, "rail_offset": {"from": 300, "to": 400}},
               "sample": {"latin_hypercube": 8, "seed": )" +
           std::to_string(seed) + R"(}, "figures": {"workspace": {"step": 80}}})";
  };
  dir.write("a.json", study(7));
  dir.write("b.json", study(8));
  ASSERT_EQ(run(dir, "sweep a.json -o a --no-images").status, 0);
  ASSERT_EQ(run(dir, "sweep a.json -o a2 --jobs 1 --no-images").status, 0);
  ASSERT_EQ(run(dir, "sweep b.json -o b --no-images").status, 0);
  EXPECT_EQ(read_file(dir / "a/sweep.csv"), read_file(dir / "a2/sweep.csv"));
  EXPECT_NE(read_file(dir / "a/sweep.csv"), read_file(dir / "b/sweep.csv"));
  const std::vector<std::string> lines = lines_of(dir / "a/sweep.csv");
  ASSERT_EQ(lines.size(), 9u);
  // One design in each eighth of each range.
  std::set<int> bar_strata, rail_strata;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::vector<std::string> c = cells_of(lines[k]);
    const double bar = std::stod(c[1]), rail = std::stod(c[2]);
    ASSERT_TRUE(bar >= 900 && bar <= 1100 && rail >= 300 && rail <= 400) << lines[k];
    bar_strata.insert(static_cast<int>((bar - 900) / 200 * 8));
    rail_strata.insert(static_cast<int>((rail - 300) / 100 * 8));
  }
  EXPECT_EQ(bar_strata.size(), 8u);
  EXPECT_EQ(rail_strata.size(), 8u);
}

}  // namespace
}  // namespace hexaglide::app::testing
