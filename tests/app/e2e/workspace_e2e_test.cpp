// Option 5 / `workspace` and `singularities` as users run them: the report, the JSON keys of
// docs/interface.md, the files (the PLY read back and checked closed, the points CSV), bad input.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hexaglide/workspace/pose_check.hpp"
#include "hexaglide/workspace/workspace.hpp"
#include "json_keys.hpp"
#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

using nlohmann::json;

/// An ASCII PLY file read back independently of the writer: vertices, their named properties
/// and the faces.
struct Ply {
  std::vector<std::string> properties;
  std::vector<std::vector<double>> vertices;
  std::vector<std::vector<int>> faces;
};

Ply read_ply(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "ply");
  Ply ply;
  std::size_t vertices = 0, faces = 0;
  std::string element;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "element") {
      words >> element;
      (element == "vertex" ? vertices : faces) = [&] {
        std::size_t n;
        words >> n;
        return n;
      }();
    } else if (word == "property" && element == "vertex") {
      std::string type, name;
      words >> type >> name;
      ply.properties.push_back(name);
    } else if (word == "format") {
      words >> word;
      EXPECT_EQ(word, "ascii");
    }
  }
  for (std::size_t k = 0; k < vertices && std::getline(in, line); ++k) {
    std::istringstream values(line);
    std::vector<double> v(ply.properties.size());
    for (double& x : v) values >> x;
    ply.vertices.push_back(v);
  }
  for (std::size_t k = 0; k < faces && std::getline(in, line); ++k) {
    std::istringstream values(line);
    int n = 0;
    values >> n;
    std::vector<int> f(static_cast<std::size_t>(n));
    for (int& i : f) values >> i;
    ply.faces.push_back(f);
  }
  EXPECT_EQ(ply.vertices.size(), vertices);
  EXPECT_EQ(ply.faces.size(), faces);
  return ply;
}

/// The volume a closed triangle mesh encloses (divergence theorem), mm^3.
double enclosed_volume(const Ply& ply) {
  double six_v = 0;
  for (const auto& f : ply.faces) {
    const auto& a = ply.vertices[f[0]];
    const auto& b = ply.vertices[f[1]];
    const auto& c = ply.vertices[f[2]];
    six_v +=
        a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return six_v / 6;
}

/// The level workspace counted point by point, as the thesis' Workspace.m does: check_pose at
/// every point (i, j, k) * step of the grid's box (not the program's closed-form columns), and
/// the box of the points inside.
struct PointByPoint {
  long inside = 0;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
};

PointByPoint level_workspace_point_by_point(const Robot& robot, double step) {
  const WorkspaceGrid g = workspace_grid(robot, step);
  PointByPoint p;
  for (int k = g.k_min; k <= g.k_max; ++k)
    for (int j = g.j_min; j <= g.j_max; ++j)
      for (int i = g.i_min; i <= g.i_max; ++i) {
        const double at[3] = {i * step, j * step, k * step};
        if (!check_pose(robot, Pose(at[0], at[1], at[2], 0, 0, 0)).inside()) continue;
        for (int c = 0; c < 3; ++c) {
          p.lo[c] = p.inside == 0 ? at[c] : std::min(p.lo[c], at[c]);
          p.hi[c] = p.inside == 0 ? at[c] : std::max(p.hi[c], at[c]);
        }
        ++p.inside;
      }
  return p;
}

TEST(WorkspaceE2e, ReportsTheLevelWorkspaceAndWritesItsFiles) {
  TempDir dir;
  const Outcome r = run(dir, "workspace --no-images");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("orientation (rx, ry, rz) = [0.0000, 0.0000, 0.0000] rad"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("grid step = 10 mm"), std::string::npos);
  // The count and the box, checked point by point here. The figures written out are
  // regression goldens (what the program printed when this test was written), kept to show
  // the report in the test; the point-by-point check is what makes them right.
  const Robot robot;
  const PointByPoint p = level_workspace_point_by_point(robot, 10.0);
  EXPECT_NE(r.out.find("points inside = " + std::to_string(p.inside) + " "), std::string::npos) << r.out;
  char bounds[160];
  std::snprintf(bounds, sizeof bounds, "bounds (mm): x %.1f to %.1f, y %.1f to %.1f, z %.1f to %.1f", p.lo[0], p.hi[0],
                p.lo[1], p.hi[1], p.lo[2], p.hi[2]);
  EXPECT_NE(r.out.find(bounds), std::string::npos) << bounds << "\n" << r.out;
  EXPECT_EQ(p.inside, 408992) << "regression golden";
  EXPECT_NE(r.out.find("bounds (mm): x -470.0 to 340.0, y -400.0 to 400.0, z 10.0 to 1040.0"), std::string::npos)
      << "regression golden";
  // The z bounds from the geometry: the level platform's points are at C's height, which the
  // floor keeps above 0 (strictly: the first level is one step up); at the middle of the base
  // every slider stands sqrt(l^2 - d^2) = 1157.6460 - 400 mm above C (docs/model.md), so the
  // rails' top (rail_bottom + rail_length) caps C at 1800 - 757.6460 mm, 1040 on the grid.
  EXPECT_EQ(p.lo[2], 10.0);
  EXPECT_EQ(p.hi[2], 10.0 * std::floor((robot.rail_top() - (1157.6460 - 400.0)) / 10.0));
  EXPECT_NE(r.out.find("litres"), std::string::npos);
  EXPECT_NE(r.out.find("largest condition number = 4.3"), std::string::npos);
  EXPECT_NE(r.out.find("Wrote hexaglide_output/workspace.ply"), std::string::npos);
  EXPECT_EQ(r.out.find("workspace.png"), std::string::npos);  // --no-images
  EXPECT_FALSE(std::filesystem::exists(dir / "hexaglide_output/workspace_points.csv"));
}

TEST(WorkspaceE2e, JsonHasTheDocumentedKeysAndThePlyEnclosesTheVolume) {
  TempDir dir;
  const Outcome r = run(dir, "workspace --orientation '[pi/6 pi/6 0]' --step 10 --json --points");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(keys(j), (std::set<std::string>{"orientation", "step", "points", "volume", "bounds", "worst_condition",
                                            "min_abs_det_phi_q", "files"}));
  EXPECT_EQ(keys(j["bounds"]), (std::set<std::string>{"min", "max"}));
  EXPECT_EQ(keys(j["worst_condition"]), (std::set<std::string>{"value", "position"}));
  EXPECT_NEAR(j["orientation"][0].get<double>(), M_PI / 6, 1e-15);
  EXPECT_EQ(j["step"].get<double>(), 10.0);
  const std::int64_t points = j["points"].get<std::int64_t>();
  EXPECT_GT(points, 100000);
  // Fig. 6.2's orientation comes close to a direct singularity inside its workspace.
  EXPECT_GT(j["worst_condition"]["value"].get<double>(), 1000.0);
  EXPECT_LT(j["min_abs_det_phi_q"].get<double>(), 1e-3);
  EXPECT_EQ(j["files"], json({"hexaglide_output/workspace.ply", "hexaglide_output/workspace_points.csv",
                              "hexaglide_output/workspace.png"}));

  // The PLY: a closed, consistently oriented mesh (every directed edge once, its reverse once)
  // with x, y, z, condition and a colour per vertex, enclosing the reported volume within 2%.
  const Ply ply = read_ply(dir / "hexaglide_output/workspace.ply");
  EXPECT_EQ(ply.properties, (std::vector<std::string>{"x", "y", "z", "condition", "red", "green", "blue"}));
  std::map<std::pair<int, int>, int> edges;
  for (const auto& f : ply.faces) {
    ASSERT_EQ(f.size(), 3u);
    for (int k = 0; k < 3; ++k) ++edges[{f[k], f[(k + 1) % 3]}];
  }
  int bad = 0;
  for (const auto& [e, n] : edges) bad += (n != 1 || edges.count({e.second, e.first}) != 1) ? 1 : 0;
  EXPECT_EQ(bad, 0);
  EXPECT_NEAR(enclosed_volume(ply) / j["volume"].get<double>(), 1.0, 0.02);
  EXPECT_LT(ply.vertices.size(), 20000u);
  for (const auto& v : ply.vertices) EXPECT_GE(v[3], 1.0);

  // The points: one row per grid point inside, all multiples of the step, in the bounds.
  std::ifstream csv(dir / "hexaglide_output/workspace_points.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "x,y,z,condition");
  std::int64_t rows = 0;
  double worst = 0;
  while (std::getline(csv, line)) {
    double x, y, z, c;
    char comma;
    std::istringstream(line) >> x >> comma >> y >> comma >> z >> comma >> c;
    ASSERT_EQ(std::fmod(z, 10.0), 0.0) << line;
    ASSERT_GE(z, j["bounds"]["min"][2].get<double>());
    ASSERT_LE(z, j["bounds"]["max"][2].get<double>());
    worst = std::max(worst, c);
    ++rows;
  }
  EXPECT_EQ(rows, points);
  EXPECT_NEAR(worst, j["worst_condition"]["value"].get<double>(), 1e-3 * worst);
}

TEST(WorkspaceE2e, MenuOptionFiveAsksItsPromptsAndRuns) {
  TempDir dir;
  const Outcome r = run(dir, "--no-images", "5\n0.1\n\n\n20\n0\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Enter the platform x rotation in radians [0]: 0.1\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Enter the grid step in mm [10]: 20\n"), std::string::npos);
  EXPECT_NE(r.out.find("orientation (rx, ry, rz) = [0.1000, 0.0000, 0.0000] rad"), std::string::npos);
  EXPECT_NE(r.out.find("grid step = 20 mm"), std::string::npos);
  EXPECT_EQ(count(r.out, "INDEX\n"), 2);
}

TEST(WorkspaceE2e, BadStepsAndOrientationsAreTwoBeforeAnyWork) {
  TempDir dir;
  struct Case {
    std::string args, message;
  };
  for (const Case& c :
       {Case{"--step 0", "--step"}, Case{"--step -5", "--step"}, Case{"--step nan", "--step"},
        Case{"--step 1e400", "--step"}, Case{"--step abc", "--step"},
        Case{"--step 0.001", "use a step of at least 0.57 mm"}, Case{"--orientation 1,2", "expected 3 values, got 2"},
        Case{"--orientation '[0 0 0 0]'", "expected 3 values, got 4"},
        Case{"--orientation 0,nan,0", "--orientation"}}) {
    const Outcome r = run(dir, "workspace " + c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "hexaglide_output")) << c.args;
  }
  // At the prompt, too.
  const Outcome menu = run(dir, "", "5\n\n\n\n0.001\n");
  EXPECT_EQ(menu.status, 2);
  EXPECT_NE(menu.err.find("use a step of at least"), std::string::npos) << menu.err;
}

TEST(WorkspaceE2e, AnOrientationWithNothingReachableIsOne) {
  TempDir dir;
  const Outcome r = run(dir, "workspace --orientation 3,0,0 --json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("No position is in the workspace"), std::string::npos) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["points"].get<int>(), 0);
  EXPECT_TRUE(j["worst_condition"].is_null());
  EXPECT_TRUE(j["files"].empty());
}

TEST(SingularitiesE2e, TheThesisClaimDoesNotHoldAtPiOverSix) {
  TempDir dir;
  const Outcome r = run(dir, "singularities --step 60 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(keys(j), (std::set<std::string>{"max_angle", "worst_condition", "min_abs_det_phi_q", "claim_holds",
                                            "first_singular_angle", "samples"}));
  EXPECT_EQ(keys(j["worst_condition"]), (std::set<std::string>{"value", "pose"}));
  EXPECT_EQ(keys(j["min_abs_det_phi_q"]), (std::set<std::string>{"value", "pose"}));
  EXPECT_NEAR(j["max_angle"].get<double>(), M_PI / 6, 1e-15);
  EXPECT_FALSE(j["claim_holds"].get<bool>());
  ASSERT_TRUE(j["first_singular_angle"].is_number());
  EXPECT_GT(j["first_singular_angle"].get<double>(), 0.3);
  EXPECT_LT(j["first_singular_angle"].get<double>(), M_PI / 6);
  EXPECT_GT(j["samples"].get<std::int64_t>(), 10000);
  EXPECT_EQ(j["worst_condition"]["pose"].size(), 6u);

  // The report gives the singular pose so that it can be typed back: jacobian then warns.
  const Outcome text = run(dir, "singularities --step 60");
  ASSERT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("The thesis' claim (no singularity within 0.5236 rad): does not hold"), std::string::npos)
      << text.out;
  const std::size_t at = text.out.find("--pose ");
  ASSERT_NE(at, std::string::npos);
  const std::string pose = text.out.substr(at + 7, text.out.find('\n', at) - at - 7);
  const Outcome check = run(dir, "jacobian --pose " + pose);
  EXPECT_EQ(check.status, 0) << check.err;
  EXPECT_NE(check.err.find("close to a direct singularity"), std::string::npos) << check.err;
}

TEST(SingularitiesE2e, BelowTheFirstSingularAngleTheClaimHolds) {
  TempDir dir;
  const Outcome r = run(dir, "singularities --step 60 --max-angle 0.2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("The thesis' claim (no singularity within 0.2000 rad): holds on every pose sampled"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("First singular angle found: 0.3"), std::string::npos) << r.out;
}

TEST(SingularitiesE2e, FindsThePlantedSingularRobot) {
  // tests/app/data/robot_singular.json: joints at the rails' azimuths, singular at the
  // reference pose (every bar in a vertical plane through the base's axis).
  TempDir dir;
  const std::string robot = std::string("--robot '") + HEXAGLIDE_TEST_DATA_DIR + "/robot_singular.json'";
  const Outcome jac = run(dir, "jacobian " + robot);
  EXPECT_EQ(jac.status, 0) << jac.err;
  EXPECT_NE(jac.err.find("close to a direct singularity"), std::string::npos) << jac.err;
  const Outcome r = run(dir, "singularities --step 60 --json " + robot);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_FALSE(j["claim_holds"].get<bool>());
  EXPECT_EQ(j["first_singular_angle"].get<double>(), 0.0);
  EXPECT_TRUE(j["worst_condition"]["value"].is_null() || j["worst_condition"]["value"].get<double>() > 1e10);
  EXPECT_LT(j["min_abs_det_phi_q"]["value"].get<double>(), 1e-10);
}

TEST(SingularitiesE2e, BadMaxAnglesAndStepsAreTwo) {
  TempDir dir;
  for (const std::string args : {"--max-angle 0", "--max-angle -0.5", "--max-angle 3.2", "--max-angle 'pi+0.01'",
                                 "--max-angle nan", "--max-angle x", "--step 0", "--step 0.0001"}) {
    const Outcome r = run(dir, "singularities " + args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_FALSE(r.err.empty()) << args;
  }
  EXPECT_NE(run(dir, "singularities --max-angle 4").err.find("--max-angle"), std::string::npos);
}

/// A robot file whose rail 2 leans 0.15 rad outwards (docs/interface.md "Robot parameters": legs),
/// and the same robot in C++.
constexpr const char* kTiltedRobot =
    R"({"legs": [{}, {"rail_direction": [0.09313, 0.11684, 0.98877]}, {}, {}, {}, {}]})";
Robot tilted_robot() {
  RobotParameters p;
  p.leg_overrides[1].rail_direction = Vector3(0.09313, 0.11684, 0.98877);
  return Robot(p);
}

TEST(WorkspaceE2e, ATiltedRailsWorkspaceIsItsOwn) {
  TempDir dir;
  dir.write("tilted.json", kTiltedRobot);
  const Outcome r = run(dir, "--robot tilted.json workspace --step 40 --json --no-images --points");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  // The count against check_pose at every grid point of the tilted robot, and not the symmetric
  // robot's count.
  const PointByPoint p = level_workspace_point_by_point(tilted_robot(), 40.0);
  EXPECT_EQ(j["points"].get<std::int64_t>(), p.inside);
  EXPECT_NE(p.inside, level_workspace_point_by_point(Robot(), 40.0).inside);
  EXPECT_EQ(j["bounds"]["min"][2].get<double>(), p.lo[2]);
  EXPECT_EQ(j["bounds"]["max"][0].get<double>(), p.hi[0]);
  // Each point's condition number is that pose's own (Phi_q changes along a column).
  std::ifstream csv(dir / "hexaglide_output/workspace_points.csv");
  std::string line;
  std::getline(csv, line);
  std::set<double> conditions;
  while (std::getline(csv, line)) {
    double x, y, z, condition;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &x, &y, &z, &condition), 4) << line;
    if (x == 0.0 && y == 0.0) conditions.insert(condition);
  }
  EXPECT_GT(conditions.size(), 5u);
}

TEST(SingularitiesE2e, ATiltedRailIsTwoNamingTheLeg) {
  TempDir dir;
  dir.write("tilted.json", kTiltedRobot);
  const Outcome r = run(dir, "--robot tilted.json singularities --step 60");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("leg 2's rail is tilted"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
}  // namespace hexaglide::app::testing
