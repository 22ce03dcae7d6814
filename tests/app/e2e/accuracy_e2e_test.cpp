// `accuracy` as users run it (docs/interface.md, docs/accuracy.md): the JSON keys, accuracy.csv
// read back against the JSON figures and the workspace's grid, the report with its Monte Carlo
// line, and bad tolerances files: status 2 naming the file and the key, nothing written.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "csv_table.hpp"
#include "hexaglide/workspace/workspace.hpp"
#include "json_keys.hpp"
#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

using nlohmann::json;

constexpr const char* kExample =
    R"({"bar_length": 0.05, "rail_point": 0.1, "platform_joint": 0.05, "rail_direction": 0.0005,
        "encoder_offset": 0.01, "legs.3.bar_length": 0.2})";

TEST(AccuracyE2e, JsonHasTheDocumentedKeysAndTheCsvHoldsEveryGridPoint) {
  TempDir dir;
  dir.write("tol.json", kExample);
  const Outcome r = run(dir, "accuracy --tolerances tol.json --orientation 0.1,0,0 --step 40 --json -o out");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(keys(j),
            (std::set<std::string>{"angle_rms", "angle_worst", "dominant", "files", "position_rms", "position_worst"}));
  EXPECT_EQ(keys(j["position_worst"]), (std::set<std::string>{"pose", "value"}));
  EXPECT_EQ(j["position_worst"]["pose"].size(), 6u);
  EXPECT_EQ(j["angle_worst"]["pose"].size(), 6u);
  EXPECT_EQ(j["files"], json({"out/accuracy.csv", "out/accuracy.png"}));
  ASSERT_EQ(j["dominant"].size(), 5u);
  double share = 1.0;
  for (const json& d : j["dominant"]) {
    EXPECT_EQ(keys(d), (std::set<std::string>{"name", "rms", "share"}));
    EXPECT_LE(d["share"].get<double>(), share);  // the largest first
    share = d["share"].get<double>();
  }
  const Table t = table_of(dir / "out/accuracy.csv");
  EXPECT_EQ(t.header, "x,y,z,position_rms,position_worst,angle_rms,angle_worst");
  // Every grid point of the workspace at that orientation and step (the one grid), once.
  const Workspace w = compute_workspace(Robot(), Vector3(0.1, 0, 0), 40.0);
  EXPECT_EQ(static_cast<std::int64_t>(t.rows.size()), w.points);
  double sum = 0.0, worst = 0.0;
  for (const std::vector<double>& row : t.rows) {
    ASSERT_EQ(row.size(), 7u);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(std::fmod(row[k], 40.0), 0.0) << "a grid point";
    sum += row[3] * row[3];
    worst = std::max(worst, row[4]);
    // The worst direction's 3 sigma lies between sqrt(3) and 3 times the RMS.
    EXPECT_LE(row[4], 3.0 * row[3] * (1 + 1e-12));
    EXPECT_GE(row[4], std::sqrt(3.0) * row[3] * (1 - 1e-12));
    EXPECT_LE(row[6], 3.0 * row[5] * (1 + 1e-12));
  }
  EXPECT_NEAR(j["position_rms"].get<double>(), std::sqrt(sum / t.rows.size()), 1e-12);
  EXPECT_EQ(j["position_worst"]["value"].get<double>(), worst);
  // Tenths of a millimetre: the tolerances' own scale (a bar 0.05 mm long moves C by about that).
  EXPECT_GT(j["position_rms"].get<double>(), 0.05);
  EXPECT_LT(j["position_rms"].get<double>(), 1.0);
}

TEST(AccuracyE2e, OneParameterAloneDominatesAndTheReportChecksTheLinearModel) {
  TempDir dir;
  dir.write("tol.json", R"({"legs.3.bar_length": 0.2})");
  const Outcome j = run(dir, "accuracy --tolerances tol.json --step 50 --json --no-images -o out");
  ASSERT_EQ(j.status, 0) << j.err;
  const json d = json::parse(j.out)["dominant"];
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0]["name"], "legs.3.bar_length");
  EXPECT_NEAR(d[0]["share"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(json::parse(j.out)["files"], json({"out/accuracy.csv"}));

  const Outcome r = run(dir, "accuracy --tolerances tol.json --step 50 --no-images -o out");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Wrote out/accuracy.csv\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("legs.3.bar_length: 100.0%"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("checked by Monte Carlo"), std::string::npos) << r.out;
  EXPECT_GE(count(r.out, "(linear "), 4) << r.out;  // position and angle at two poses at least
}

TEST(AccuracyE2e, BadTolerancesFilesAndRobotsAreTwoAndWriteNothing) {
  TempDir dir;
  struct Case {
    std::string file, json, message;
  };
  for (const Case& c : {Case{"a.json", "{\"bar_lenght\": 0.1}", "a.json: bar_lenght: not a parameter group"},
                        Case{"b.json", "{\"legs.3.bar_length\": -0.2}", "b.json: legs.3.bar_length: a standard"},
                        Case{"c.json", "{\"rail_point\": \"0.1\"}", "c.json: rail_point: expected a standard"},
                        Case{"d.json", "{\"bar_length\": 1e999}", "d.json: not valid JSON"},
                        Case{"e.json", "bar_length = 0.1", "e.json: not valid JSON"},
                        Case{"f.json", "{\"bar_length\": 0}", "f.json: every standard deviation is zero"}}) {
    dir.write(c.file, c.json);
    const Outcome r = run(dir, "accuracy --tolerances " + c.file + " --step 50");
    EXPECT_EQ(r.status, 2) << c.json;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.json << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "hexaglide_output")) << c.json;
  }
  dir.write("tol.json", kExample);
  const Outcome missing = run(dir, "accuracy --tolerances nowhere.json");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("cannot read tolerances file 'nowhere.json'"), std::string::npos) << missing.err;
  EXPECT_EQ(run(dir, "accuracy").status, 2);  // --tolerances is required
  EXPECT_EQ(run(dir, "accuracy --tolerances tol.json --step 0").status, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "hexaglide_output"));
}

// A machine as built, rail 1 tilted 0.1 rad (a calibrated robot): mapped as built, and its map
// is not the symmetric robot's.
TEST(AccuracyE2e, ARobotWithATiltedRailIsMappedAsBuilt) {
  TempDir dir;
  dir.write("tol.json", kExample);
  dir.write("tilted.json", R"({"legs": [{"rail_direction": [0.1, 0, 1]}, {}, {}, {}, {}, {}]})");
  const Outcome tilted = run(dir, "accuracy --tolerances tol.json --robot tilted.json --step 50 --no-images --json");
  const Outcome nominal = run(dir, "accuracy --tolerances tol.json --step 50 --no-images --json");
  ASSERT_EQ(tilted.status, 0) << tilted.err;
  ASSERT_EQ(nominal.status, 0) << nominal.err;
  const auto rms = [](const Outcome& o) { return nlohmann::json::parse(o.out).at("position_rms").get<double>(); };
  EXPECT_GT(rms(tilted), 0.0);
  EXPECT_NE(rms(tilted), rms(nominal));
}

TEST(AccuracyE2e, AnOrientationWithNothingReachableIsOne) {
  TempDir dir;
  dir.write("tol.json", kExample);
  const Outcome r = run(dir, "accuracy --tolerances tol.json --orientation 3,0,0 --step 50 --json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("No position is in the workspace"), std::string::npos) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["position_rms"].is_null());
  EXPECT_TRUE(j["files"].empty());
}

}  // namespace
}  // namespace hexaglide::app::testing
