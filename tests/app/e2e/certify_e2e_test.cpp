// `hexaglide certify`: answers, JSON keys, the picture, witnesses that the other
// commands confirm, a planted singular robot, bad input.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <set>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

using nlohmann::json;

std::string pose_flag(const json& pose) {
  std::string s;
  for (int k = 0; k < 6; ++k) s += (k ? "," : "") + pose[k].dump();  // every digit: the witness is close to 0
  return s;
}

TEST(CertifyE2e, CertifiedRegionReportJsonAndPicture) {
  TempDir dir;
  const Outcome text = run(dir, "certify --max-angle 0.3 --region 100,200,-50,50");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("Answer: CERTIFIED: no direct singularity"), std::string::npos) << text.out;
  // The limit as given, not rounded: the text reads back as the very double certified.
  EXPECT_NE(text.out.find("with the rotation angle at most 0.3 rad, C in"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("a rotation angle of at most 0.3 rad (proof"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("Boxes: "), std::string::npos);
  EXPECT_NE(text.out.find(" examined in "), std::string::npos);
  EXPECT_NE(text.out.find("Wrote hexaglide_output/certify.png"), std::string::npos);
  EXPECT_GT(std::filesystem::file_size(dir / "hexaglide_output/certify.png"), 10000u);

  const Outcome r = run(dir, "certify --json --max-angle 0.3 --region '[100 200 -50 50]'");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* key : {"answer", "max_angle", "boxes", "witness_pose", "files"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j.contains("certified_angle"));
  EXPECT_EQ(j["answer"], "certified");
  EXPECT_EQ(j["max_angle"].get<double>(), 0.3);
  EXPECT_GT(j["boxes"].get<int>(), 0);
  EXPECT_TRUE(j["witness_pose"].is_null());
  EXPECT_TRUE(j["singular_segment"].is_null());
  EXPECT_EQ(j["files"], json::array({"hexaglide_output/certify.png"}));
}

TEST(CertifyE2e, SingularWitnessIsInTheWorkspaceWithTheOtherSign) {
  TempDir dir;
  const Outcome r = run(dir, "certify --json --max-angle 0.5 --no-images");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["answer"], "singular");
  ASSERT_EQ(j["witness_pose"].size(), 6u);
  EXPECT_TRUE(j["files"].empty());
  // The proof: a segment whose ends the jacobian command finds in the workspace, of opposite
  // signs, at one height.
  const json& segment = j["singular_segment"];
  ASSERT_TRUE(segment.is_object()) << r.out;
  ASSERT_EQ(segment["from"].size(), 6u);
  ASSERT_EQ(segment["to"].size(), 6u);
  EXPECT_EQ(segment["from"][2], segment["to"][2]);
  EXPECT_LE(segment["angle"].get<double>(), 0.5);
  const Outcome from = run(dir, "jacobian --json --pose " + pose_flag(segment["from"]));
  const Outcome to = run(dir, "jacobian --json --pose " + pose_flag(segment["to"]));
  ASSERT_EQ(from.status, 0) << from.err;
  ASSERT_EQ(to.status, 0) << to.err;
  EXPECT_LT(json::parse(from.out)["det_phi_q"].get<double>() * json::parse(to.out)["det_phi_q"].get<double>(), 0.0);
  // The jacobian command agrees: reachable, det(Phi_q) positive (the reference pose's is negative).
  const Outcome jac = run(dir, "jacobian --json --pose " + pose_flag(j["witness_pose"]));
  ASSERT_EQ(jac.status, 0) << jac.err;
  EXPECT_GT(json::parse(jac.out)["det_phi_q"].get<double>(), 0.0);
  const Outcome reference = run(dir, "jacobian --json");
  EXPECT_LT(json::parse(reference.out)["det_phi_q"].get<double>(), 0.0);
  // The text names the witness and says what it means.
  const Outcome text = run(dir, "certify --max-angle 0.5 --no-images");
  EXPECT_NE(text.out.find("Answer: SINGULAR"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("witness pose [x, y, z, rx, ry, rz] = "), std::string::npos);
  EXPECT_NE(text.out.find("every digit, for --pose: ["), std::string::npos);
  EXPECT_NE(text.out.find("singular segment: every pose on it is inside the workspace"), std::string::npos);
}

TEST(CertifyE2e, PlantedSingularRobotIsSingularAtItsReferencePose) {
  TempDir dir;
  const std::string robot = "--robot '" HEXAGLIDE_TEST_DATA_DIR "/robot_singular_reference.json'";
  const Outcome r = run(dir, "certify --json --no-images --max-angle 0.05 " + robot);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["answer"], "singular");
  EXPECT_EQ(j["witness_pose"], json::array({0, 0, 400, 0, 0, 0}));
  EXPECT_TRUE(j["singular_segment"].is_object());
  const Outcome jac = run(dir, "jacobian --json " + robot);
  ASSERT_EQ(jac.status, 0);
  EXPECT_LT(std::abs(json::parse(jac.out)["det_phi_q"].get<double>()), 1e-6);  // the thesis robot's: -4.7e7
  EXPECT_NE(jac.err.find("close to a direct singularity"), std::string::npos);
}

TEST(CertifyE2e, FindLimitBracketsTheLimitOfARegion) {
  TempDir dir;
  const Outcome r = run(dir, "certify --json --find-limit --tolerance 0.15 --region -480,-460,30,50");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* key : {"answer", "max_angle", "boxes", "witness_pose", "singular_segment", "certified_angle",
                          "witness_angle", "files"})
    EXPECT_TRUE(j.contains(key)) << key;
  // The bracket's upper end is the proven segment's angle.
  EXPECT_EQ(j["witness_angle"], j["singular_segment"]["angle"]);
  const double certified = j["certified_angle"].get<double>(), witness = j["witness_angle"].get<double>();
  EXPECT_LT(certified, witness);
  EXPECT_LE(witness - certified, 0.15);
  EXPECT_EQ(j["answer"], "certified");
  EXPECT_EQ(j["max_angle"].get<double>(), certified);
  EXPECT_EQ(j["witness_pose"].size(), 6u);
  EXPECT_EQ(j["files"], json::array({"hexaglide_output/certify.png"}));
}

/// The first number after `label` in `text` (NaN when there is none), and what follows it.
double number_after(const std::string& text, const std::string& label, std::size_t* end = nullptr) {
  const std::size_t at = text.find(label);
  if (at == std::string::npos) return std::nan("");
  char* stop = nullptr;
  const double v = std::strtod(text.c_str() + at + label.size(), &stop);
  if (end) *end = static_cast<std::size_t>(stop - text.c_str());
  return v;
}

/// The rotation angle of the roll-pitch-yaw pose q (rad): that of R = Rx Ry Rz.
double rotation_angle(const json& q) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(q[3].get<double>(), Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(q[4].get<double>(), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(q[5].get<double>(), Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  return Eigen::AngleAxisd(R).angle();
}

// Issue 30: the printed bounds lie on their side of the proven values (a certified angle
// rounded down, a singular one up, in rad and in degrees), and the witness pose's own angle is
// told apart from the segment's.
TEST(CertifyE2e, PrintedBoundsAreOnTheirSideOfTheJsonsValues) {
  TempDir dir;
  const std::string args = "certify --find-limit --tolerance 0.15 --region -480,-460,30,50 --threads 1 --no-images";
  const Outcome r = run(dir, args + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  const double certified = j["certified_angle"].get<double>(), singular = j["witness_angle"].get<double>();
  const Outcome text = run(dir, args);
  ASSERT_EQ(text.status, 0) << text.err;
  std::size_t at = 0;
  const double printed_certified = number_after(text.out, "Certified angle: ", &at);
  const double printed_certified_deg = number_after(text.out.substr(at), " rad (");
  const double printed_singular = number_after(text.out, "Singular angle:  ", &at);
  const double printed_singular_deg = number_after(text.out.substr(at), " rad (");
  EXPECT_LE(printed_certified, certified) << text.out;
  EXPECT_GT(printed_certified, certified - 1e-4) << text.out;
  EXPECT_GE(printed_singular, singular) << text.out;
  EXPECT_LT(printed_singular, singular + 1e-4) << text.out;
  const double degree = std::numbers::pi / 180.0;
  EXPECT_LE(printed_certified_deg, certified / degree) << text.out;
  EXPECT_GE(printed_singular_deg, singular / degree) << text.out;
  EXPECT_LE(number_after(text.out, "Interval: ["), certified) << text.out;
  EXPECT_GE(number_after(text.out.substr(text.out.find("Interval: [")), ", "), singular) << text.out;
  EXPECT_GE(number_after(text.out, "largest rotation angle on it at most "), singular) << text.out;
  // Each certified step's limit is a lower bound, each singular step's an upper one.
  for (std::size_t line = text.out.find("  step "); line != std::string::npos;
       line = text.out.find("  step ", line + 1)) {
    const std::string step = text.out.substr(line, text.out.find('\n', line) - line);
    const double limit = number_after(step, ": limit ");
    ASSERT_FALSE(std::isnan(limit)) << step;
    // The steps' limits are not in the JSON: the certified angle is the largest certified one,
    // and a singular step's limit bounds its segment's angle.
    if (step.find(": certified") != std::string::npos) {
      EXPECT_LE(limit, certified) << step;
    }
    if (step.find(": singular") != std::string::npos) {
      EXPECT_GE(limit, number_after(step, "(a singular segment at angles up to ")) << step;
    }
  }
  // The witness pose's own angle: its own key, and said to be its own.
  ASSERT_TRUE(j.contains("witness_pose_angle"));
  EXPECT_NEAR(j["witness_pose_angle"].get<double>(), rotation_angle(j["witness_pose"]), 1e-12);
  EXPECT_NE(text.out.find("the witness pose's own rotation angle "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("(the segment's angle, JSON witness_angle; the witness pose's own is JSON "
                          "witness_pose_angle)"),
            std::string::npos)
      << text.out;
}

TEST(CertifyE2e, ABudgetTooSmallIsUnknown) {
  TempDir dir;
  const Outcome r = run(dir, "certify --no-images --max-angle 0.3 --max-boxes 3");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Answer: UNKNOWN: the budget ran out"), std::string::npos) << r.out;
}

TEST(CertifyE2e, BadInputIsTwoNamesTheFlagAndWritesNothing) {
  TempDir dir;
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"--max-angle 0", "--max-angle: must be in (0, pi) rad, got 0"},
      {"--max-angle -1", "--max-angle: must be in (0, pi) rad"},
      {"--max-angle pi", "--max-angle: must be in (0, pi) rad, got pi"},
      {"--max-angle 4", "--max-angle: must be in (0, pi) rad, got 4"},
      {"--max-angle nan", "--max-angle"},
      {"--region 10,-10,0,5", "--region: the region's x range is inverted"},
      {"--region 0,5,3,3", "--region: the region's y range is empty"},
      {"--region 1,2,3", "--region: expected 4 values, got 3"},
      {"--max-boxes 0", "--max-boxes: must be from 1"},
      {"--time-limit 0", "--time-limit: must be positive"},
      {"--min-bar-angle 2", "--min-bar-angle: must be in [0, pi/2) rad"},
      {"--find-limit --tolerance 0", "--tolerance: must be in (0, pi) rad"},
      {"--find-limit --max-angle 0.3", "excludes"},
      {"--tolerance 0.1", "requires"},
  };
  for (const auto& c : cases) {
    const Outcome r = run(dir, std::string("certify ") + c.args);
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "hexaglide_output/certify.png")) << c.args;
  }
}

TEST(CertifyE2e, ARobotWithATiltedRailIsTwoNamesTheRailAndWritesNothing) {
  TempDir dir;
  // Rail 3 tilted by 5 mrad, the others vertical (their own rail points and bars).
  dir.write("tilted.json", R"({"legs": [{"bar_length": 1000.05}, {"rail_point": [523.4, 656.8, 300.2]},
                                        {"rail_direction": [0.005, 0, 1]}, {}, {}, {}]})");
  const Outcome r = run(dir, "certify --max-angle 0.1 --region 0,10,0,10 --robot tilted.json");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("certify needs vertical rails: rail 3 is tilted by 0.0049999"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "hexaglide_output/certify.png"));
  // The same legs with rail 3 vertical are certified, with their own geometry.
  dir.write("vertical.json", R"({"legs": [{"bar_length": 1000.05}, {"rail_point": [523.4, 656.8, 300.2]},
                                          {"encoder_offset": 2}, {}, {}, {}]})");
  const Outcome v = run(dir, "certify --json --no-images --max-angle 0.1 --region 0,10,0,10 --robot vertical.json");
  ASSERT_EQ(v.status, 0) << v.err;
  EXPECT_EQ(json::parse(v.out)["answer"], "certified");
}

}  // namespace
}  // namespace hexaglide::app::testing
