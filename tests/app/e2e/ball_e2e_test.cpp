// `hexaglide ball` (docs/interface.md "Subcommands", "Files", "JSON keys"): the figures of
// controlled runs, uncontrolled runs, ball.csv, the pictures, and every kind of bad input.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "json_keys.hpp"
#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

using nlohmann::json;

const std::set<std::string> kControlledKeys{"samples",
                                            "stopped",
                                            "settling_time",
                                            "overshoot",
                                            "rms_error",
                                            "peak_error",
                                            "peak_error_whole_run",
                                            "path_rms_error",
                                            "path_lag",
                                            "recovery_time",
                                            "peak_excursion",
                                            "peak_tilt",
                                            "peak_slider_speed",
                                            "peak_slider_acceleration",
                                            "min_normal_force",
                                            "max_friction_use",
                                            "worst_step_time",
                                            "peak_actuator_force",
                                            "files"};

TEST(BallE2e, AStepOfTheTargetSettlesAndItsJsonHasTheDocumentedKeys) {
  TempDir dir;
  const Outcome r = run(dir, "ball --json --no-images --target 100,0 --time 5");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(keys(j), kControlledKeys);
  EXPECT_EQ(j["samples"], 5001);
  EXPECT_TRUE(j["stopped"].is_null());
  EXPECT_LE(j["settling_time"].get<double>(), 1.5);
  EXPECT_LE(j["overshoot"].get<double>(), 10.0);
  EXPECT_LT(j["rms_error"].get<double>(), 1.0);
  EXPECT_TRUE(j["path_rms_error"].is_null());
  EXPECT_TRUE(j["recovery_time"].is_null());
  EXPECT_LE(j["peak_tilt"].get<double>(), 0.15);
  EXPECT_LE(j["peak_slider_speed"].get<double>(), 400.0);
  EXPECT_LE(j["peak_slider_acceleration"].get<double>(), 5000.0);
  EXPECT_GT(j["min_normal_force"].get<double>(), 2.0);  // m g = 2.58 N, less while the plate tilts
  EXPECT_LT(j["max_friction_use"].get<double>(), 1.0);
  EXPECT_GT(j["worst_step_time"].get<double>(), 0.0);
  EXPECT_EQ(j["files"], json::array({"hexaglide_output/ball.csv"}));
}

// The actuators carry the plate and the ball: on a level platform that does not move, with the
// ball at rest at the centre, (3 + 0.263) kg g / 6 each; with lab.json's sliders and bars
// (6 x 1.55 kg more) and the same ball, (12.3 + 0.263) kg g / 6.
TEST(BallE2e, ThePeakActuatorForceCarriesTheBall) {
  TempDir dir;
  const Outcome still = run(dir, "ball --json --no-images --controller off --time 0.5");
  ASSERT_EQ(still.status, 0) << still.err;
  EXPECT_NEAR(json::parse(still.out)["peak_actuator_force"].get<double>(), 3.263 * 9.81 / 6, 1e-9);
  const std::string lab = std::string("--robot '") + HEXAGLIDE_ASSETS_DIR + "/robots/lab.json' ";
  const Outcome heavy = run(dir, lab + "ball --json --no-images --controller off --time 0.5");
  ASSERT_EQ(heavy.status, 0) << heavy.err;
  EXPECT_NEAR(json::parse(heavy.out)["peak_actuator_force"].get<double>(), (12.3 + 0.263) * 9.81 / 6, 1e-9);
  // A controlled step moves the plate: more than holding it, and said in the report.
  const Outcome step = run(dir, "ball --no-images --target 100,0 --time 2");
  const std::string key = "Peak actuator force ";
  const std::size_t at = step.out.find(key);
  ASSERT_NE(at, std::string::npos) << step.out;
  EXPECT_GT(std::stod(step.out.substr(at + key.size())), 3.263 * 9.81 / 6);
  EXPECT_NE(step.out.find("the ball's push on the plate included.\n"), std::string::npos);
}

TEST(BallE2e, TheCsvHasThePinnedColumnsOneRowPerMillisecond) {
  TempDir dir;
  const Outcome r = run(dir, "ball --no-images --start 20,-10 --target 20,-10 --time 0.5");
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream csv(read_file(dir / "hexaglide_output/ball.csv"));
  std::string header, first, line;
  std::getline(csv, header);
  EXPECT_EQ(header, "t,xp,yp,xw,yw,zw,xe,ye,x,y,z,rx,ry,rz,z1,z2,z3,z4,z5,z6,normal_force,friction_use");
  std::getline(csv, first);
  int rows = 1;
  while (std::getline(csv, line)) {
    // Times are written as fd writes them, the decimal of the tick (9 / 1000, not 9 * 0.001).
    if (++rows == 10) {
      EXPECT_EQ(line.rfind("0.009,", 0), 0u) << line;
    }
  }
  EXPECT_EQ(rows, 501);
  // t = 0: the ball at its start, 20 mm above the level plate at z = 400; no frame seen yet.
  EXPECT_EQ(first.rfind("0,20,-10,20,-10,420,nan,nan,0,0,400,0,0,0,1157.645972356", 0), 0u) << first;
  EXPECT_NE(r.out.find("Holding the target: RMS error"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Worst controller step"), std::string::npos);
}

TEST(BallE2e, TracksACircleAndReportsThePathFigures) {
  TempDir dir;
  const Outcome r = run(dir, "ball --json --no-images --path circle --path-radius 100 --path-period 4 --time 8");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_LE(j["path_rms_error"].get<double>(), 5.0);
  EXPECT_LT(std::abs(j["path_lag"].get<double>()), 0.02);
  EXPECT_TRUE(j["settling_time"].is_null());
  EXPECT_TRUE(j["rms_error"].is_null());
  // The hand-over from the ball at the centre to the circle 100 mm away: never much further.
  EXPECT_GE(j["peak_error_whole_run"].get<double>(), 100.0);
  EXPECT_LE(j["peak_error_whole_run"].get<double>(), 110.0);
}

TEST(BallE2e, TheReportSaysTheLargestDistanceOfTheWholeRun) {
  TempDir dir;
  const Outcome r = run(dir, "ball --no-images --path figure8 --time 3");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string key = "Largest distance from the target over the whole run: ";
  const std::size_t at = r.out.find(key);
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_LE(std::stod(r.out.substr(at + key.size())), 50.0) << r.out;
}

TEST(BallE2e, AKickIsRecoveredFrom) {
  TempDir dir;
  const Outcome r = run(dir, "ball --json --no-images --kick 200,100 --kick-time 2 --time 6");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_LT(j["recovery_time"].get<double>(), 3.0);
  EXPECT_GT(j["peak_excursion"].get<double>(), 20.0);
}

TEST(BallE2e, FollowsAPathFromAFileAsWellAsTheSameCircleGivenByName) {
  TempDir dir;
  // The circle of radius 80 mm in 5 s, sampled every 0.1 s for two rounds.
  std::ostringstream path;
  path << "# a circle\nt,x,y\n";
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.1 * k, w = 2 * 3.141592653589793 / 5;
    path << t << ',' << 80 * std::cos(w * t) << ',' << 80 * std::sin(w * t) << '\n';
  }
  dir.write("circle.csv", path.str());
  const Outcome file = run(dir, "ball --json --no-images --path circle.csv --time 10");
  const Outcome named = run(dir, "ball --json --no-images --path circle --path-radius 80 --path-period 5 --time 10");
  ASSERT_EQ(file.status, 0) << file.err;
  ASSERT_EQ(named.status, 0) << named.err;
  const double from_file = json::parse(file.out)["path_rms_error"].get<double>();
  const double by_name = json::parse(named.out)["path_rms_error"].get<double>();
  EXPECT_LT(from_file, 2.0);
  EXPECT_NEAR(from_file, by_name, 0.5);
}

TEST(BallE2e, UncontrolledTheBallRollsOffAStillPlateAndTheRunSaysWhen) {
  TempDir dir;
  // From the centre at 200 mm/s towards the edge at x = -h1/2 = -137.74 mm: off after 0.689 s.
  const Outcome r = run(dir, "ball --json --no-images --controller off --start-velocity -200,0 --time 3");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(keys(j), (std::set<std::string>{"samples", "stopped", "min_normal_force", "max_friction_use",
                                            "peak_actuator_force", "files"}));
  EXPECT_EQ(j["stopped"]["reason"], "left the plate");
  EXPECT_NEAR(j["stopped"]["t"].get<double>(), 0.689, 1.5e-3);
  const Outcome text = run(dir, "ball --no-images --controller off --start-velocity -200,0 --time 3");
  EXPECT_NE(text.out.find("stopped at t = 0.689 s: left the plate."), std::string::npos) << text.out;
}

TEST(BallE2e, UncontrolledOnATiltingTrajectory) {
  TempDir dir;
  // The plate tilts about x to 0.05 rad in 1 s: the ball rolls towards -y (y_ddot = -b rx).
  std::string csv = "t,x,y,z,rx,ry,rz\n";
  for (int k = 0; k <= 10; ++k) csv += std::to_string(k * 0.1) + ",0,0,400," + std::to_string(0.005 * k) + ",0,0\n";
  dir.write("tilt.csv", csv);
  const Outcome r = run(dir, "ball --no-images --controller off --trajectory tilt.csv --time 1.5");
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream rows(read_file(dir / "hexaglide_output/ball.csv"));
  std::string line, last;
  while (std::getline(rows, line)) last = line;
  std::istringstream fields(last);
  std::string t, xp, yp;
  std::getline(fields, t, ',');
  std::getline(fields, xp, ',');
  std::getline(fields, yp, ',');
  EXPECT_LT(std::stod(yp), -20.0) << last;
  EXPECT_NEAR(std::stod(xp), 0.0, 1e-6);
  // A pose of the trajectory outside the workspace: status 1, its line, nothing written.
  dir.write("low.csv", "t,x,y,z,rx,ry,rz\n0,0,0,400,0,0,0\n1,0,0,10,0.3,0,0\n");
  const Outcome low = run(dir, "ball --controller off --trajectory low.csv -o low");
  EXPECT_EQ(low.status, 1);
  EXPECT_NE(low.err.find("low.csv:3: pose"), std::string::npos) << low.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "low"));
}

TEST(BallE2e, WritesTheFigureAndTheCsvAndTheFramesOnlyWhenAsked) {
  TempDir dir;
  const Outcome plain = run(dir, "ball --target 50,50 --time 0.2 --width 320 --height 240 -o plain");
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_EQ(names_in(dir / "plain"), (std::set<std::string>{"ball.csv", "ball.png"}));
  EXPECT_EQ(count(plain.out, "Wrote "), 2) << plain.out;
  // --mp4 alone asks for the frames too, at the default 30 per second (7 over 0.2 s); with no
  // ffmpeg on PATH they stay, and the status says the mp4 is missing.
  const Outcome mp4 = run(dir, "ball --target 50,50 --time 0.2 --width 32 --height 24 --mp4 -o mp4", "",
                          "PATH=" + (dir / "no-ffmpeg").string());
  EXPECT_EQ(mp4.status, 3) << mp4.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "mp4/ball_frames/frame_0007.png")) << mp4.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "mp4/ball_frames/frame_0008.png")) << mp4.out;
}

TEST(BallE2e, WritesTheFigureAndTheFrames) {
  TempDir dir;
  const Outcome r = run(dir, "ball --target 50,50 --time 0.2 --fps 10 --width 320 --height 240");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"ball.csv", "ball.png", "ball_frames/frame_0001.png", "ball_frames/frame_0003.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / "hexaglide_output" / name)) << name;
  EXPECT_FALSE(std::filesystem::exists(dir / "hexaglide_output/ball_frames/frame_0004.png"));
  // ball.csv, ball.png, and the frames announced in one line.
  EXPECT_EQ(count(r.out, "Wrote "), 3);
  EXPECT_NE(r.out.find("Wrote hexaglide_output/ball_frames/frame_0001.png ... frame_0003.png (3 frames)\n"),
            std::string::npos)
      << r.out;
}

/// Runs `args` (bad input) in a fresh directory: status 2, `message` on stderr, nothing written.
void expect_bad_input(const std::string& args, const std::string& message, const std::string& file = "",
                      const std::string& content = "") {
  TempDir dir;
  if (!file.empty()) dir.write(file, content);
  const Outcome r = run(dir, "ball " + args + (args.find("--time") == std::string::npos ? " --time 0.5" : ""));
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "hexaglide_output")) << args;
}

// The plate's corners in the message are computed points: to 0.1 mm, as the reports give
// lengths, not the 17 digits that read back exactly. The thesis' face: corners at the
// circumradius, 0, 120 and 240 degrees.
TEST(BallE2e, TheCornersOfThePlateAreGivenToATenthOfAMillimetre) {
  const double r = thesis::kCircumradius, half = r * std::sqrt(3.0) / 2;
  char corners[128];
  std::snprintf(corners, sizeof corners, "corners at (%.1f, 0.0), (%.1f, %.1f), (%.1f, %.1f))", r, -r / 2, half, -r / 2,
                -half);
  expect_bad_input("--target 300,0", std::string("--target (300, 0) mm is off the plate: the contact point must lie "
                                                 "on the triangular face (platform coordinates, ") +
                                         corners);
}

TEST(BallE2e, BadInputIsNamedAndWritesNothing) {
  expect_bad_input("--target 300,0", "--target (300, 0) mm is off the plate");
  expect_bad_input("--start 0,-250", "--start (0, -250) mm is off the plate");
  expect_bad_input("--target nan,0", "--target: value at column 1 is not finite");
  expect_bad_input("--target 1,2,3", "--target: expected 2 values, got 3");
  expect_bad_input("--path circle --path-radius 150", "--path circle of radius 150 mm leaves the plate");
  expect_bad_input("--path-radius -5 --path circle", "--path-radius: must be positive");
  expect_bad_input("--time 0", "--time: must be positive");
  expect_bad_input("--time 1e9", "--time: must be at most 600");
  expect_bad_input("--kick 100,0", "--kick requires --kick-time");
  expect_bad_input("--kick 100,0 --kick-time 9", "--kick-time 9 s is after the end of the run");
  expect_bad_input("--controller pid", "--controller: pid not in {lqi,off}");
  expect_bad_input("--trajectory t.csv", "--trajectory moves the platform without the controller", "t.csv",
                   "t,x,y,z,rx,ry,rz\n0,0,0,400,0,0,0\n");
  expect_bad_input("--controller off --target 10,0", "--target and --path are for the controller");
  expect_bad_input("--mp4 --no-images", "--mp4 needs the frames");
  expect_bad_input("--latency -1", "--latency: must not be negative");
  // Every row is on the face, the spline through them is not (x = -150.875 at t = 2).
  expect_bad_input("--path p.csv",
                   "p.csv: the path through the rows at t = 1 and 3 s leaves the plate between them (at", "p.csv",
                   "t,x,y\n0,-100,0\n1,-137,0\n3,-137,0\n4,-100,0\n");
  expect_bad_input("--camera-fps 1e-6 --latency 0", "--camera-fps: 1e-06 frames/s is one frame every 1e+06 s");
  expect_bad_input("--camera-fps 1e-300 --latency 0 --time 2", "longer than the 2 s run");
  expect_bad_input("--noise inf", "--noise: value at column 1 is not finite");
  expect_bad_input("--level-error 0.5,0", "--level-error: each angle must be within 0.1 rad");
}

TEST(BallE2e, TheControllersLimitsAreFlagsAndAreKept) {
  TempDir dir;
  const Outcome r = run(dir,
                        "ball --json --no-images --kick 200,100 --kick-time 1 --time 4 --max-tilt 0.1 "
                        "--max-slider-speed 250 --max-slider-acceleration 3000");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_LE(j["peak_tilt"].get<double>(), 0.1);
  EXPECT_GT(j["peak_tilt"].get<double>(), 0.09);  // the kick needs all of it
  EXPECT_LE(j["peak_slider_speed"].get<double>(), 250.0);
  EXPECT_LE(j["peak_slider_acceleration"].get<double>(), 3000.0);
  // A tilt the robot cannot do at the reference pose (on rails 1000 mm long, the sliders at
  // 1157.6 mm of 1300 when level): status 1, said why, nothing written.
  dir.write("short.json", R"({"rail_length": 1000})");
  const Outcome too_much = run(dir, "ball --robot short.json --max-tilt 1 -o steep");
  EXPECT_EQ(too_much.status, 1);
  EXPECT_NE(too_much.err.find("The controller cannot tilt the platform by up to 1 rad"), std::string::npos)
      << too_much.err;
  EXPECT_NE(too_much.err.find("slider above its rail"), std::string::npos) << too_much.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "steep"));
}

TEST(BallE2e, BadBallParametersAreNamed) {
  expect_bad_input("--robot big.json", "big.json: ball.radius: the ball is larger than the plate", "big.json",
                   R"({"ball": {"radius": 150}})");
  expect_bad_input("--robot light.json", "light.json: ball.mass: must be positive", "light.json",
                   R"({"ball": {"mass": 0}})");
  expect_bad_input("--robot small.json", "small.json: ball.radius: must be positive", "small.json",
                   R"({"ball": {"radius": -20}})");
}

TEST(BallE2e, PathFilesWithTheUsualDefectsAreNamed) {
  expect_bad_input("--path p.csv", "p.csv:2: column 2 (x): ", "p.csv", "t,x,y\n0,abc,0\n");
  expect_bad_input("--path p.csv", "p.csv:1: the header must start with t,x,y", "p.csv", "t,y,x\n0,0,0\n");
  expect_bad_input("--path p.csv", "p.csv:3: expected 3 columns as in the header, got 2", "p.csv",
                   "t,x,y\n0,0,0\n1,5\n");
  expect_bad_input("--path p.csv",
                   "p.csv:3: t = 0 s does not come after the previous row's t = 0 s: the times must increase strictly",
                   "p.csv", "t,x,y\n0,0,0\n0,10,0\n");
  expect_bad_input("--path p.csv", "p.csv:3: the point (0, 200) mm is off the plate", "p.csv",
                   "t,x,y\n0,0,0\n1,0,200\n");
  expect_bad_input("--path p.csv", "p.csv: no rows", "p.csv", "t,x,y\n# nothing\n");
  expect_bad_input("--path p.csv", "p.csv", "p.csv", "");
  expect_bad_input("--path missing.csv", "missing.csv");
  TempDir dir;
  std::filesystem::create_directory(dir / "folder");
  const Outcome r = run(dir, "ball --path folder");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("folder"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace hexaglide::app::testing
