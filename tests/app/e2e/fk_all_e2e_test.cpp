// `hexaglide fk --all`: every assembly mode of the thesis' example heights, proven complete,
// Newton's pose among them; JSON keys; the picture; heights no pose has; bad input.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

using nlohmann::json;

constexpr const char* kThesisHeights = "--actuators 1410,1540.9,1510.3,1019.1,931,1297.9";

TEST(FkAllE2e, TheThesisHeightsModesAreCompleteWithNewtonsAmongThem) {
  TempDir dir;
  const Outcome r = run(dir, std::string("fk --all --json ") + kThesisHeights);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* key : {"solutions", "complete", "undecided_boxes", "boxes", "files"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_EQ(j["undecided_boxes"], 0);
  EXPECT_EQ(j["files"], json::array({"hexaglide_output/fk_all.png"}));
  EXPECT_GT(std::filesystem::file_size(dir / "hexaglide_output/fk_all.png"), 20000u);
  ASSERT_GE(j["solutions"].size(), 2u);
  // Newton's pose (`fk`) is one of them, and every one is a pose of these heights (`ik` agrees).
  const json newton = json::parse(run(dir, std::string("fk --json --no-images ") + kThesisHeights).out);
  bool found = false, reachable_first = true, seen_unreachable = false;
  for (const json& s : j["solutions"]) {
    for (const char* key : {"pose", "reachable", "unreachable_reason", "condition_number"})
      EXPECT_TRUE(s.contains(key)) << key;
    double d = 0;
    for (int k = 0; k < 6; ++k) d += std::abs(s["pose"][k].get<double>() - newton["pose"][k].get<double>());
    found = found || d < 1e-6;
    const bool reachable = s["reachable"].get<bool>();
    if (reachable && seen_unreachable) reachable_first = false;
    seen_unreachable = seen_unreachable || !reachable;
    EXPECT_EQ(s["unreachable_reason"].is_null(), reachable);
    std::string pose;
    for (int k = 0; k < 6; ++k) pose += (k ? "," : "") + s["pose"][k].dump();
    const json draw = json::parse(run(dir, "draw --json --no-images --pose " + pose).out);
    const std::vector<double> expected{1410, 1540.9, 1510.3, 1019.1, 931, 1297.9};
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(draw["actuators"][k].get<double>(), expected[k], 1e-9);
  }
  EXPECT_TRUE(found) << r.out;
  EXPECT_TRUE(reachable_first);
  // The report says it, with a table.
  const Outcome text = run(dir, std::string("fk --all --no-images ") + kThesisHeights);
  ASSERT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("Complete: every other box of the domain is excluded"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("Newton's solution (fk from the reference pose) is mode 1"), std::string::npos);
}

TEST(FkAllE2e, HeightsNoPoseHasAreProvenEmptyWithStatusOne) {
  TempDir dir;
  const Outcome r = run(dir, "fk --all --json --actuators 100,100,100,900,900,900");
  EXPECT_EQ(r.status, 1) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_TRUE(j["solutions"].empty());
  EXPECT_TRUE(j["files"].empty());
  EXPECT_NE(r.err.find("No pose has these heights (proven"), std::string::npos) << r.err;
}

TEST(FkAllE2e, HeightsThatAreNotSixFiniteValuesAreBadInput) {
  TempDir dir;
  for (const char* bad : {"1,2,3,4,5", "1,2,3,4,5,nan", "1,2,3,4,5,inf", "1,2,3,4,5,6,7", "a,b,c,d,e,f"}) {
    const Outcome r = run(dir, std::string("fk --all --actuators ") + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--actuators"), std::string::npos) << bad << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << bad;
  }
  const Outcome far = run(dir, "fk --all --actuators 1e300,1e300,1e300,1e300,1e300,1e300");
  EXPECT_EQ(far.status, 2);
  EXPECT_NE(far.err.find("heights must be within 1e6 mm"), std::string::npos) << far.err;
  const Outcome none = run(dir, "fk --all");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("fk --all needs --actuators"), std::string::npos) << none.err;
  const Outcome both = run(dir, "fk --all --actuators-file x.csv");
  EXPECT_EQ(both.status, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "hexaglide_output"));
}

}  // namespace
}  // namespace hexaglide::app::testing
