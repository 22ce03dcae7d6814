// `hexaglide fk --all`: every assembly mode of the thesis' example heights, proven complete,
// Newton's pose among them; JSON keys; the picture; heights no pose has; bad input; a pose
// with the pitch at pi/2 among its heights' three modes; a zero whose bar is horizontal to
// within rounding makes the answer not complete, and it says why.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/singular_poses.hpp"
#include "long_rotation.hpp"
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
  for (const char* key : {"solutions", "complete", "note", "undecided_boxes", "boxes", "files"})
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

// The heights of the reachable pose (-23.8288417, -1.54708918, 500, -0.0194159985, pi/2, 0):
// three modes, proven complete, the generating pose among them (compared by rotation matrix:
// its roll and yaw alone are not defined at ry = pi/2, only their sum).
TEST(FkAllE2e, APoseWithThePitchAtHalfPiIsAmongItsHeightsThreeModes) {
  TempDir dir;
  const Outcome r = run(dir,
                        "fk --all --json --no-images --actuators 856.370572112266,841.2559572784212,1335.9402312068883,"
                        "1264.9164170971535,1272.2063819748091,1345.866982534507");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_TRUE(j["note"].is_null());
  ASSERT_EQ(j["solutions"].size(), 3u) << r.out;
  const Eigen::Vector3d c(-23.8288417, -1.54708918, 500);
  const Eigen::Matrix3d R = long_rpy_rotation(-0.0194159985L, std::numbers::pi_v<long double> / 2, 0).cast<double>();
  int found = 0;
  for (const json& s : j["solutions"]) {
    const std::vector<double> q = s["pose"].get<std::vector<double>>();
    const Eigen::Matrix3d Rq = long_rpy_rotation(q[3], q[4], q[5]).cast<double>();
    if ((Eigen::Vector3d(q[0], q[1], q[2]) - c).norm() < 1e-5 && (Rq - R).norm() < 1e-7) ++found;
  }
  EXPECT_EQ(found, 1) << r.out;
}

// Heights where bar 4 is exactly horizontal (its radicand exactly 0) at the level pose: the
// zero's box cannot tell the slider above its joint from below it, so the answer is not
// complete, and the report and the JSON say why.
TEST(FkAllE2e, AZeroWithABarHorizontalToWithinRoundingIsNotComplete) {
  const Robot robot;
  const std::optional<Pose> q = hexaglide::testing::horizontal_bar_pose(robot);
  ASSERT_TRUE(q);
  const SliderHeights z = inverse_kinematics(robot, *q).z;
  std::string heights;
  for (int i = 0; i < kLegs; ++i) {
    char v[32];
    std::snprintf(v, sizeof v, "%s%.17g", i ? "," : "", z[i]);
    heights += v;
  }
  TempDir dir;
  const Outcome r = run(dir, "fk --all --json --no-images --actuators " + heights);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_FALSE(j["complete"].get<bool>()) << r.out;
  ASSERT_TRUE(j["note"].is_string()) << r.out;
  EXPECT_NE(j["note"].get<std::string>().find("horizontal to within rounding"), std::string::npos) << r.out;
  const Outcome text = run(dir, "fk --all --no-images --actuators " + heights);
  EXPECT_NE(text.out.find("NOT complete: "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("other poses may have these heights"), std::string::npos) << text.out;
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
