// fd, path and id (options 6-8) as a user runs them: known answers, the files and their
// columns, the JSON keys, the id -> fd round trip, video playing fd's output, and bad input.
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "csv_table.hpp"
#include "hexaglide/model/robot.hpp"
#include "run.hpp"
#include "thesis_values.hpp"

namespace hexaglide::app::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* kHold = "--forces '[-4.905 -4.905 -4.905 -4.905 -4.905 -4.905]'";
const char* kZero = "--forces 0,0,0,0,0,0";

std::set<std::string> keys(const json& j) {
  std::set<std::string> k;
  for (const auto& [key, value] : j.items()) k.insert(key);
  return k;
}

/// A smooth motion at rest at t = 0 at the reference pose, sampled every `dt` for `duration`:
/// about 30 mm and 0.1 rad in every coordinate (1 - cos terms).
std::string smooth_trajectory(double duration, double dt) {
  std::ostringstream s;
  s.precision(17);
  s << "t,x,y,z,rx,ry,rz\n";
  const int n = static_cast<int>(std::lround(duration / dt));
  const double a[6] = {30, -20, 25, 0.06, -0.05, 0.08}, w[6] = {3.3, 5.2, 6.3, 4.2, 6.1, 2.7};
  for (int k = 0; k <= n; ++k) {
    const double t = k * dt;
    s << t;
    for (int c = 0; c < 6; ++c) s << ',' << (c == 2 ? 400.0 : 0.0) + a[c] * (1 - std::cos(w[c] * t));
    s << '\n';
  }
  return s.str();
}

TEST(FdE2e, ZeroForcesFallFreelyUntilTheFloorAndTheRunSaysWhen) {
  TempDir dir;
  const Outcome r = run(dir, std::string("fd --no-images --json ") + kZero);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(keys(j), (std::set<std::string>{"samples", "final_pose", "left_workspace", "exit_time", "files"}));
  EXPECT_EQ(j["samples"], 286);
  EXPECT_EQ(j["left_workspace"], true);
  EXPECT_DOUBLE_EQ(j["exit_time"].get<double>(), 0.286) << "z = 400 - 4905 t^2 reaches 0 at t = 0.28557 s";
  EXPECT_EQ(j["files"], json::array({"hexaglide_output/fd_trajectory.csv"}));
  const Table t = table_of(dir / "hexaglide_output/fd_trajectory.csv");
  EXPECT_EQ(t.header, "t,x,y,z,rx,ry,rz,vx,vy,vz,wx,wy,wz,z1,z2,z3,z4,z5,z6");
  ASSERT_EQ(t.rows.size(), 286u);
  // The platform falls level with C on the z axis, so each slider stays as far above C as at
  // the reference pose: the bar's rise sqrt(l^2 - d^2) over the joint (d: the joint's
  // horizontal distance from its rail, from the parameters), which docs/model.md gives as
  // 1157.6460 - 400 mm (every slider at 1157.6460 mm with C at 400 mm).
  const Robot robot;
  std::vector<double> rise;
  for (int i = 0; i < kLegs; ++i) {
    const Vector3 b = robot.joints_P()[i];
    const double d = std::hypot(b.x() - robot.rail_feet_W()[i].x(), b.y() - robot.rail_feet_W()[i].y());
    rise.push_back(b.z() + std::sqrt(robot.bar_length(0) * robot.bar_length(0) - d * d));
    EXPECT_NEAR(rise.back(), thesis::kReferenceHeight - 400.0, 5e-5) << "leg " << i;
  }
  for (const auto& row : t.rows) {
    ASSERT_EQ(row.size(), 19u);
    const double time = row[0];
    EXPECT_NEAR(row[3], 400.0 - 0.5 * 9810.0 * time * time, 1e-9);
    EXPECT_NEAR(row[9], -9810.0 * time, 1e-9) << "vz, mm/s";
    for (int i = 0; i < kLegs; ++i)
      EXPECT_NEAR(row[13 + i], row[3] + rise[i], 1e-9) << "the sliders fall with the platform, leg " << i;
  }
  EXPECT_DOUBLE_EQ(t.rows.back()[0], 0.285);
  EXPECT_DOUBLE_EQ(j["final_pose"][2].get<double>(), t.rows.back()[3]);

  const Outcome text = run(dir, std::string("fd --no-images ") + kZero);
  EXPECT_NE(text.out.find("The platform left the workspace at t = 0.286 s: a platform point is at or below the floor"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("the motion up to t = 0.285 s is kept."), std::string::npos) << text.out;
  // A peak that rounds to zero names no time: the fall does not turn the platform.
  EXPECT_NE(text.out.find("Peak speed: 2795.8500 mm/s at t = 0.285 s; peak angular speed: 0.0000 rad/s.\n"),
            std::string::npos)
      << text.out;
}

TEST(FdE2e, HoldingForcesKeepThePlatformAtRestAndSaySo) {
  // -m g / 6 on each slider holds the reference pose: the speeds stay at rounding (about
  // 1e-12), which the report calls rest instead of a peak of 0.0000 at some time.
  TempDir dir;
  const Outcome r = run(dir, std::string("fd --no-images ") + kHold);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("The platform stayed at rest: its speed stayed below 0.0001 mm/s and 0.0001 rad/s.\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("Peak speed"), std::string::npos) << r.out;
  const Outcome path = run(dir, std::string("path --no-images ") + kHold);
  ASSERT_EQ(path.status, 0) << path.err;
  EXPECT_NE(path.out.find("The platform stayed at rest"), std::string::npos) << path.out;
}

TEST(FdE2e, TheHoldingForcesKeepThePlatformAtTheReferencePose) {
  TempDir dir;
  const Outcome r = run(dir, std::string("fd --no-images --json --time 2 ") + kHold);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["samples"], 2001);
  EXPECT_EQ(j["left_workspace"], false);
  EXPECT_TRUE(j["exit_time"].is_null());
  const std::vector<double> ref{0, 0, 400, 0, 0, 0};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(j["final_pose"][k].get<double>(), ref[k], 1e-9);
}

TEST(FdE2e, APushOutOfTheWorkspaceStopsCleanlyAndVideoPlaysWhatWasWritten) {
  TempDir dir;
  // Four times the holding forces: 3 g up until the sliders run off the top of their rails.
  const Outcome r = run(dir, "fd --no-images --dt 0.01 --forces -19.62,-19.62,-19.62,-19.62,-19.62,-19.62");
  ASSERT_EQ(r.status, 0) << r.err;
  // z = 400 + 14715 t^2 puts the sliders (757.65 mm above C) past 1800 mm after t = 0.2089 s.
  EXPECT_NE(r.out.find("The platform left the workspace at t = 0.21 s: legs 1, 2, 3, 4, 5, 6: slider above its rail"),
            std::string::npos)
      << r.out;
  const Table t = table_of(dir / "hexaglide_output/fd_trajectory.csv");
  ASSERT_EQ(t.rows.size(), 21u) << "t = 0 to 0.2 s, every step inside";
  EXPECT_NEAR(t.rows.back()[3], 400.0 + 1.5 * 9810.0 * 0.2 * 0.2, 1e-8);
  // video --trajectory plays it as it is (the extra columns ignored), frame by frame.
  const Outcome video = run(dir, "video --trajectory hexaglide_output/fd_trajectory.csv --width 320 --height 240");
  ASSERT_EQ(video.status, 0) << video.err;
  EXPECT_NE(video.out.find("Video: 21 frames of hexaglide_output/fd_trajectory.csv"), std::string::npos) << video.out;
  EXPECT_TRUE(fs::exists(dir / "hexaglide_output/video/frame_0021.png"));
}

TEST(FdE2e, WritesTheTrajectoryAndTheFramesOnlyWhenAskedButOptionSixAnimates) {
  TempDir dir;
  const Outcome plain = run(dir, std::string("fd --time 0.2 --width 32 --height 24 -o plain ") + kHold);
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_EQ(names_in(dir / "plain"), std::set<std::string>{"fd_trajectory.csv"});
  EXPECT_EQ(plain.out.find("Frames:"), std::string::npos) << plain.out;
  // The menu's option 6 shows the motion, as the thesis' does: 30 frames per second, 7 over 0.2 s.
  const Outcome menu = run(dir, "--width 32 --height 24 -o menu", "6\n\n0.2\n\n0\n");
  ASSERT_EQ(menu.status, 0) << menu.err;
  EXPECT_NE(menu.out.find("Frames: 7 at 30 per second of simulated time"), std::string::npos) << menu.out;
  EXPECT_TRUE(fs::exists(dir / "menu/fd_frames/frame_0007.png"));
}

TEST(FdE2e, FramesComeAtFpsOfSimulatedTimeWithTheLastState) {
  TempDir dir;
  const Outcome r = run(dir, std::string("fd --time 0.5 --fps 10 --width 320 --height 240 ") + kHold);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Frames: 6 at 10 per second of simulated time"), std::string::npos) << r.out;
  for (int k = 1; k <= 6; ++k)
    EXPECT_TRUE(fs::exists(dir / ("hexaglide_output/fd_frames/frame_000" + std::to_string(k) + ".png")));
  EXPECT_FALSE(fs::exists(dir / "hexaglide_output/fd_frames/frame_0007.png"));
  // Stopped early, the last frame shows where the motion ended.
  const Outcome fall = run(dir, std::string("fd --fps 10 --width 320 --height 240 ") + kZero);
  ASSERT_EQ(fall.status, 0) << fall.err;
  EXPECT_NE(fall.out.find("Frames: 4 at 10 per second"), std::string::npos)
      << "0, 0.1, 0.2 s and 0.285 s: " << fall.out;
  EXPECT_FALSE(fs::exists(dir / "hexaglide_output/fd_frames/frame_0005.png")) << "the earlier run's frames are gone";
  EXPECT_EQ(run(dir, std::string("fd --no-images --mp4 ") + kHold).status, 2);
}

TEST(FdE2e, Mp4WhenFfmpegIsThere) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not on PATH";
  TempDir dir;
  const Outcome r = run(dir, std::string("fd --time 0.2 --mp4 --width 320 --height 240 ") + kHold);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(fs::file_size(dir / "hexaglide_output/fd.mp4"), 1000u);
}

TEST(IdE2e, RoundTripThroughFdReproducesASmoothTrajectory) {
  // 2 s at 1 ms: id's forces replayed by fd --forces-file from rest at the reference pose.
  TempDir dir;
  dir.write("traj.csv", smooth_trajectory(2.0, 1e-3));
  const Outcome id = run(dir, "id --no-images --json --trajectory traj.csv");
  ASSERT_EQ(id.status, 0) << id.err;
  const json j = json::parse(id.out);
  EXPECT_EQ(keys(j), (std::set<std::string>{"samples", "max_abs_force", "rms_force", "max_abs_slider_speed",
                                            "max_abs_power", "files"}));
  EXPECT_EQ(j["samples"], 2001);
  for (const char* key : {"max_abs_force", "rms_force", "max_abs_slider_speed", "max_abs_power"}) {
    ASSERT_EQ(j[key].size(), 6u) << key;
    for (const auto& v : j[key]) EXPECT_GT(v.get<double>(), 0.0) << key;
  }
  for (int i = 0; i < 6; ++i) EXPECT_LE(j["rms_force"][i].get<double>(), j["max_abs_force"][i].get<double>());
  EXPECT_EQ(table_of(dir / "hexaglide_output/id_forces.csv").header, "t,f1,f2,f3,f4,f5,f6");

  const Outcome fd = run(dir, "fd --no-images --forces-file hexaglide_output/id_forces.csv");
  ASSERT_EQ(fd.status, 0) << fd.err;
  EXPECT_NE(fd.out.find("t = 0 to 2 s in steps of 0.001 s"), std::string::npos) << "the whole file: " << fd.out;
  const Table want = table_of(dir / "traj.csv"), got = table_of(dir / "hexaglide_output/fd_trajectory.csv");
  ASSERT_EQ(got.rows.size(), want.rows.size());
  double position = 0, angle = 0;
  for (std::size_t k = 0; k < want.rows.size(); ++k) {
    ASSERT_NEAR(got.rows[k][0], want.rows[k][0], 1e-12);
    position = std::max(position, std::hypot(got.rows[k][1] - want.rows[k][1], got.rows[k][2] - want.rows[k][2],
                                             got.rows[k][3] - want.rows[k][3]));
    for (int c = 4; c < 7; ++c) angle = std::max(angle, std::abs(got.rows[k][c] - want.rows[k][c]));
  }
  EXPECT_LT(position, 0.5) << "mm";
  EXPECT_LT(angle, 1e-3) << "rad";
}

// assets/robots/lab.json: sliders, bars and friction add to the forces, and its drive gives the
// motor figures, the speed exactly 60 lambda_dot / lead (a gear ratio of 1).
TEST(IdE2e, TheLabRobotSizesItsMotors) {
  TempDir dir;
  const std::string lab = std::string("--robot '") + HEXAGLIDE_ASSETS_DIR + "/robots/lab.json' ";
  const Outcome r = run(dir, lab + "id --no-images --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(keys(j),
            (std::set<std::string>{"samples", "max_abs_force", "rms_force", "max_abs_slider_speed", "max_abs_power",
                                   "max_abs_motor_torque", "rms_motor_torque", "max_abs_motor_speed", "files"}));
  const Table f = table_of(dir / "hexaglide_output/id_forces.csv");
  for (int i = 1; i <= 6; ++i) EXPECT_NEAR(f.rows.front()[i], -(3.0 + 6 * 1.55) * 9.81 / 6, 0.05) << "at rest";
  const json thesis = json::parse(run(dir, "id --no-images --json").out);
  EXPECT_FALSE(thesis.contains("max_abs_motor_torque")) << "no drive, no motor figures";
  for (int i = 0; i < 6; ++i) {
    const double speed = j["max_abs_slider_speed"][i].get<double>();
    EXPECT_EQ(speed, thesis["max_abs_slider_speed"][i].get<double>()) << "the same motion";
    EXPECT_NEAR(j["max_abs_motor_speed"][i].get<double>(), 60.0 * speed / 10.0, 1e-9 * speed);
    // The weight of the sliders and bars (6 x 1.55 kg) on top of the plate's 3 kg: 20.1 N each.
    EXPECT_GT(j["rms_force"][i].get<double>(), 17.0);
    EXPECT_GT(j["max_abs_force"][i].get<double>(), thesis["max_abs_force"][i].get<double>() + 12.0);
    // The peak force through a 10 mm lead at 90%: F L eta / (2 pi) back-driven, F L / (2 pi eta)
    // driving, give or take the rotor's inertia (1.3e-5 kg m^2 at the circle's accelerations).
    const double through_lead = j["max_abs_force"][i].get<double>() * 0.01 / (2 * std::numbers::pi);
    EXPECT_GE(j["max_abs_motor_torque"][i].get<double>(), 0.95 * through_lead * 0.9);
    EXPECT_LE(j["max_abs_motor_torque"][i].get<double>(), 1.05 * through_lead / 0.9);
    EXPECT_LE(j["rms_motor_torque"][i].get<double>(), j["max_abs_motor_torque"][i].get<double>());
  }
  const Outcome text = run(dir, lab + "id --no-images");
  EXPECT_NE(text.out.find("Motors (lead 10 mm, efficiency 0.9, gear ratio 1, rotor 1.3e-05 kg m^2):\n"
                          "motor  peak |torque| (N m)  RMS torque (N m)  peak speed (rpm)\n"),
            std::string::npos)
      << text.out;
}

TEST(IdE2e, BadMassesFrictionsAndDrivesAreTwoNamingTheKey) {
  TempDir dir;
  for (const auto& [body, key] : {std::pair{R"({"sliders": {"mass": -1}})", "sliders.mass"},
                                  {R"({"rails": {"coulomb_friction": -2}})", "rails.coulomb_friction"},
                                  {R"({"drives": {"screw_lead": 0}})", "drives.screw_lead"},
                                  {R"({"drives": {"efficiency": 1.5}})", "drives.efficiency"},
                                  {R"({"payload": {"mass": 1, "position": [500, 0, 0]}})", "payload.position"}}) {
    dir.write("robot.json", body);
    const Outcome r = run(dir, "--robot robot.json id --no-images");
    EXPECT_EQ(r.status, 2) << body;
    EXPECT_NE(r.err.find(std::string("robot.json: ") + key + ": "), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "hexaglide_output/id_forces.csv")) << body;
  }
}

TEST(IdE2e, SampleTrajectoriesStartAndEndAtRestAndTheTiltIsSymmetric) {
  TempDir dir;
  for (const char* name : {"circle", "tilt", "combined"}) {
    const Table t = table_of(std::string(HEXAGLIDE_ASSETS_DIR) + "/trajectories/" + name + ".csv");
    ASSERT_GE(t.rows.size(), 400u) << name;
    for (const std::size_t k : {std::size_t{0}, t.rows.size() - 1})
      for (int c = 1; c < 7; ++c) {
        EXPECT_NEAR(t.rows[k][c], c == 3 ? 400.0 : 0.0, 1e-9) << name << ": at the reference pose";
        const std::size_t next = k == 0 ? 1 : k - 1;
        EXPECT_NEAR(t.rows[next][c], t.rows[k][c], 1e-4) << name << ": at rest";
      }
    const Outcome r = run(dir, std::string("id --no-images --json --trajectory '") + HEXAGLIDE_ASSETS_DIR +
                                   "/trajectories/" + name + ".csv'");
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
    const json j = json::parse(r.out);
    // At rest at both ends the actuators hold the reference pose: -m g / 6 = -4.905 N.
    const Table f = table_of(dir / "hexaglide_output/id_forces.csv");
    for (int i = 1; i <= 6; ++i) {
      EXPECT_NEAR(f.rows.front()[i], -4.905, 1e-3) << name;
      EXPECT_NEAR(f.rows.back()[i], -4.905, 1e-3) << name;
    }
    if (std::string(name) == "tilt") {
      // Tilting about x mirrors legs 1-2, 3-6 and 4-5 in the x-z plane.
      for (const auto& [a, b] : {std::pair{0, 1}, {2, 5}, {3, 4}})
        EXPECT_NEAR(j["max_abs_force"][a].get<double>(), j["max_abs_force"][b].get<double>(), 1e-9);
    }
  }
}

TEST(IdE2e, ThePictureAndTheReport) {
  TempDir dir;
  const Outcome r = run(dir, "id --width 640 --height 480");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Inverse dynamics of 401 poses of "), std::string::npos) << "the sample circle: " << r.out;
  EXPECT_NE(r.out.find("actuator  peak |force| (N)  at t (s)  RMS force (N)  peak slider speed (mm/s)  peak power (W)"),
            std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "hexaglide_output/id_forces.png"));
}

TEST(IdE2e, BadTrajectoriesAreTwoNamingTheLineAndWriteNothing) {
  TempDir dir;
  struct Case {
    std::string text, message;
  };
  for (const Case& c : {
           Case{"t,x,y,z,rx,ry,rz\n0,0,0,400,0,0,0\n0.1,0,0,4OO,0,0,0\n0.2,0,0,400,0,0,0\n",
                "bad.csv:3: column 4 (z): '4OO' is not a finite number"},
           Case{"t,x,y,z,rx,ry,rz\n0,0,0,400,0,0,0\n0.1,0,0,400,0,0,0\n0.1,0,0,400,0,0,0\n",
                "bad.csv:4: t = 0.1 s does not come after the previous row's t = 0.1 s: the times must increase "
                "strictly"},
           Case{"t,x,y,z,rx,ry,rz\n0,0,0,400,0,0,0\n0.2,0,0,400,0,0,0\n0.1,0,0,400,0,0,0\n",
                "bad.csv:4: t = 0.1 s does not come after the previous row's t = 0.2 s"},
           Case{"t,x,y,z,rx,ry,rz\n0,0,0,400,0,0,0\n", "bad.csv: 1 row: at least 3 are needed to differentiate"},
           Case{"t,x,y,z,rx,ry\n0,0,0,400,0,0\n",
                "bad.csv:1: the header must start with t,x,y,z,rx,ry,rz (column 7 is missing)"},
           Case{"t,x,y,z,rx,ry,rz\n0,0,0,400,0,0,0\n0.1,0,0,400,0,0\n",
                "bad.csv:3: expected 7 columns as in the header, got 6"},
           Case{"", "bad.csv: no header line"},
       }) {
    dir.write("bad.csv", c.text);
    const Outcome r = run(dir, "id --trajectory bad.csv -o out");
    EXPECT_EQ(r.status, 2) << c.text;
    EXPECT_NE(r.err.find("error: " + c.message), std::string::npos) << r.err;
    EXPECT_TRUE(!fs::exists(dir / "out") || entries(dir / "out") == 0) << "nothing written";
  }
  EXPECT_EQ(run(dir, "id --trajectory missing.csv").status, 2);
  fs::create_directory(dir / "folder");
  const Outcome folder = run(dir, "id --trajectory folder");
  EXPECT_EQ(folder.status, 2);
  EXPECT_NE(folder.err.find("it is a directory"), std::string::npos) << folder.err;
}

// An unreachable pose of the trajectory is "no solution", as in every command that reads one
// (docs/interface.md "Exit status"), named by its line; id also refuses a singular pose, where no
// forces hold the platform.
TEST(IdE2e, AnUnreachablePoseIsOneWithItsLine) {
  TempDir dir;
  dir.write("far.csv", "t,x,y,z,rx,ry,rz\n0,0,0,400,0,0,0\n0.1,0,0,1500,0,0,0\n0.2,0,0,400,0,0,0\n");
  const Outcome r = run(dir, "id --trajectory far.csv -o out");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "far.csv:3: pose [0.0000, 0.0000, 1500.0000, 0.0000, 0.0000, 0.0000] unreachable: legs 1, 2, 3, 4, 5, 6: "
            "slider above its rail; nothing written\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(FdE2e, BadForcesAndStepsAreTwoAndWriteNothing) {
  TempDir dir;
  dir.write("late.csv", "t,f1,f2,f3,f4,f5,f6\n0.5,0,0,0,0,0,0\n1,0,0,0,0,0,0\n");
  dir.write("short.csv", "t,f1,f2,f3,f4,f5,f6\n0,0,0,0,0,0,0\n0.5,0,0,0,0,0,0\n");
  dir.write("text.csv", "t,f1,f2,f3,f4,f5,f6\n0,0,0,0,0,0,0\n0.5,0,0,zero,0,0,0\n");
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {
           Case{"--forces '[sin(t 0 0 0 0 0]'", "--forces: missing ')'"},
           Case{"--forces '[foo 0 0 0 0 0]'", "--forces: unknown name 'foo' at column 2"},
           Case{"--forces '[0 0 0 0 0]'", "--forces: expected 6 values, got 5"},
           // Holds the platform until t = 0.3 s, where 0 * log(0) is NaN.
           Case{"--forces '[-4.905+0*log(0.3-t) -4.905 -4.905 -4.905 -4.905 -4.905]'",
                "--forces: force 1 is not finite at t = 0.3: '-4.905+0*log(0.3-t)' (the run stopped there; nothing "
                "written)"},
           Case{std::string(kHold) + " --dt 0", "--dt: "},
           Case{std::string(kHold) + " --dt -0.001", "--dt: "},
           Case{std::string(kHold) + " --dt 2", "--dt: "},
           Case{std::string(kHold) + " --time 0", "--time: "},
           Case{std::string(kHold) + " --time 1001",
                "--time 1001 s at --dt 0.001 s is 1001000 steps, more than the 1000000 a run may take"},
           Case{"--forces-file late.csv", "late.csv: the forces start at t = 0.5 s, after the simulation's start"},
           Case{"--forces-file short.csv --time 1",
                "short.csv: the forces end at t = 0.5 s, before the simulation's end"},
           Case{"--forces-file short.csv --dt 0.6", "--dt: 0.6 s is longer than the simulation time 0.5 s"},
           Case{"--forces-file text.csv", "text.csv:3: column 4 (f3): 'zero' is not a finite number"},
           Case{"--forces-file missing.csv", "cannot read 'missing.csv'"},
           Case{"", "--forces F6 or --forces-file FILE is required"},
       }) {
    for (const char* command : {"fd", "path"}) {
      const Outcome r = run(dir, std::string(command) + " --no-images -o out " + c.args);
      EXPECT_EQ(r.status, 2) << command << " " << c.args;
      EXPECT_NE(r.err.find(c.message), std::string::npos) << command << " " << c.args << " -> " << r.err;
      EXPECT_TRUE(!fs::exists(dir / "out") || entries(dir / "out") == 0) << "nothing written: " << c.args;
    }
  }
}

TEST(FdE2e, AnInitialPoseOutsideIsOneAndSimulatesNothing) {
  TempDir dir;
  const Outcome r = run(dir, std::string("fd --no-images -o out --initial-pose 0,0,10,0.3,0,0 ") + kHold);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(
      r.err.find("Initial pose [0.0000, 0.0000, 10.0000, 0.3000, 0.0000, 0.0000] unreachable: a platform point is "
                 "at or below the floor"),
      std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  // Elsewhere it starts at rest there.
  const Outcome ok =
      run(dir, std::string("fd --no-images --json --time 0.01 --initial-pose 50,0,450,0.1,0,0 ") + kHold);
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_NEAR(json::parse(ok.out)["final_pose"][0].get<double>(), 50.0, 1.0);
}

TEST(PathE2e, ThePathOfAPointInFreeFallAndItsPicture) {
  TempDir dir;
  const Outcome r = run(dir, std::string("path --json --point 100,0,0 --width 640 --height 480 ") + kZero);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(keys(j), (std::set<std::string>{"samples", "final_pose", "left_workspace", "exit_time", "point", "files"}));
  EXPECT_EQ(j["point"], json::array({100.0, 0.0, 0.0}));
  EXPECT_EQ(j["samples"], 286);
  EXPECT_EQ(j["files"], json::array({"hexaglide_output/path.csv", "hexaglide_output/path.png"}));
  const Table t = table_of(dir / "hexaglide_output/path.csv");
  EXPECT_EQ(t.header, "t,px,py,pz");
  ASSERT_EQ(t.rows.size(), 286u);
  for (const auto& row : t.rows) {
    EXPECT_NEAR(row[1], 100.0, 1e-9);
    EXPECT_NEAR(row[2], 0.0, 1e-9);
    EXPECT_NEAR(row[3], 400.0 - 0.5 * 9810.0 * row[0] * row[0], 1e-9);
  }
  EXPECT_GT(fs::file_size(dir / "hexaglide_output/path.png"), 10000u);
}

TEST(DynamicsMenuE2e, OptionsSixToEightRunFromTheirPrompts) {
  TempDir dir;
  const Outcome r = run(dir, "--no-images", "6\n\n0.1\n\n7\n\n0.1\n\n[100 0 0]\n8\n\n0\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(count(r.out, "The platform stayed in the workspace.\n"), 2) << r.out;
  EXPECT_NE(r.out.find("Point [100.0000, 0.0000, 0.0000] (platform frame, mm)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Enter the trajectory file [" HEXAGLIDE_PROGRAM_ASSETS_DIR "/trajectories/circle.csv]: \n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("Inverse dynamics of 401 poses of " HEXAGLIDE_PROGRAM_ASSETS_DIR "/trajectories/circle.csv"),
            std::string::npos)
      << r.out;
  for (const char* f : {"fd_trajectory.csv", "path.csv", "id_forces.csv"})
    EXPECT_TRUE(fs::exists(dir / "hexaglide_output" / f)) << f;
}

}  // namespace
}  // namespace hexaglide::app::testing
