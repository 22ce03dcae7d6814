// One validity check per options struct (input/value_checks.hpp and each command's
// find_..._error): the bounds and their messages, the defaults valid, a library caller held
// to the same bounds as the command line and the menu.
#include <filesystem>
#include <limits>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "commands/ball/ball.hpp"
#include "commands/dynamics/fd.hpp"
#include "commands/dynamics/path.hpp"
#include "commands/kinematics/batch_fk.hpp"
#include "commands/kinematics/fk.hpp"
#include "commands/kinematics/video.hpp"
#include "commands/workspace/certify.hpp"
#include "commands/workspace/singularities.hpp"
#include "commands/workspace/workspace.hpp"
#include "input/value_checks.hpp"
#include "input/values.hpp"
#include "temp_dir.hpp"

namespace hexaglide::app {
namespace {

constexpr double kPi = std::numbers::pi;

std::string message_of(const std::optional<OptionError>& e) { return e ? describe(*e) : std::string(); }

TEST(OptionChecks, PositiveAndNonNegativeBoundsAndTheirMessages) {
  EXPECT_FALSE(check_positive("step", 1000.0, 1000.0));
  EXPECT_FALSE(check_positive("step", 1e-300, 1000.0));
  EXPECT_EQ(message_of(check_positive("step", 0.0, 1000.0)), "--step: must be positive, got 0");
  EXPECT_EQ(message_of(check_positive("step", -1.0, 1000.0)), "--step: must be positive, got -1");
  EXPECT_EQ(message_of(check_positive("step", 2000.0, 1000.0)), "--step: must be at most 1000, got 2000");
  EXPECT_EQ(message_of(check_positive("time", 2e6, 1e6)), "--time: must be at most 1e+06, got 2e+06");
  EXPECT_TRUE(check_positive("step", std::nan(""), 1000.0));
  EXPECT_FALSE(check_nonnegative("noise", 0.0, 100.0));
  EXPECT_EQ(message_of(check_nonnegative("noise", -0.5, 100.0)), "--noise: must not be negative, got -0.5");
  EXPECT_EQ(message_of(check_nonnegative("noise", 101.0, 100.0)), "--noise: must be at most 100, got 101");
  EXPECT_TRUE(check_nonnegative("noise", std::nan(""), 100.0));
}

TEST(OptionChecks, CountsAndWholeNumbers) {
  EXPECT_FALSE(check_count("frames", 2, 2, 100000));
  EXPECT_FALSE(check_count("frames", 100000, 2, 100000));
  EXPECT_EQ(message_of(check_count("frames", 1, 2, 100000)), "--frames: must be from 2 to 100000, got 1");
  EXPECT_EQ(parse_whole("1e3"), 1000);
  EXPECT_EQ(parse_whole("-7"), -7);
  EXPECT_EQ(parse_whole("1e300"), std::numeric_limits<long long>::max());
  EXPECT_EQ(parse_int("1e12"), std::numeric_limits<int>::max());
  EXPECT_EQ(parse_int("-1e12"), std::numeric_limits<int>::min());
  try {
    parse_whole("2.5");
    FAIL() << "2.5 is not a whole number";
  } catch (const ValueError& e) {
    EXPECT_STREQ(e.what(), "must be a whole number, got 2.5");
  }
}

TEST(OptionChecks, AnAngleRefusedIsQuotedAsTyped) {
  const std::optional<OptionError> e = check_interval("max-angle", kPi, 0.0, true, kPi, true, "(0, pi) rad");
  ASSERT_TRUE(e);
  EXPECT_EQ(describe(*e), "--max-angle: must be in (0, pi) rad, got 3.14159");
  EXPECT_EQ(describe(*e, "pi"), "--max-angle: must be in (0, pi) rad, got pi");
  EXPECT_EQ(describe_value(*e, "pi"), "must be in (0, pi) rad, got pi");
  // The closed end is inside, the open one is not.
  EXPECT_FALSE(check_interval("min-bar-angle", 0.0, 0.0, false, kPi / 2, true, "[0, pi/2) rad"));
  EXPECT_TRUE(check_interval("min-bar-angle", kPi / 2, 0.0, false, kPi / 2, true, "[0, pi/2) rad"));
  // A plain number keeps the number read, as the check writes it.
  EXPECT_EQ(describe(*check_positive("step", 1e4, 1000.0), "1e4"), "--step: must be at most 1000, got 10000");
}

TEST(OptionChecks, EveryCommandsDefaultsAreValid) {
  EXPECT_FALSE(find_fk_option_error(FkCommandOptions{}));
  EXPECT_FALSE(find_fk_batch_option_error(FkBatchOptions{}));
  EXPECT_FALSE(find_video_option_error(VideoOptions{}));
  EXPECT_FALSE(find_workspace_option_error(WorkspaceOptions{}));
  EXPECT_FALSE(find_singularities_option_error(SingularitiesOptions{}));
  FdOptions fd;
  fd.forces = "0,0,0,0,0,0";  // the one thing fd has no default for
  EXPECT_FALSE(find_fd_option_error(fd));
  PathOptions path;
  path.fd = fd;
  EXPECT_FALSE(find_path_option_error(path));
  EXPECT_FALSE(find_certify_command_error(CertifyCommandOptions{}));
  EXPECT_FALSE(find_ball_option_error(BallOptions{}));
}

TEST(OptionChecks, EachBoundIsTheCommandsNamedConstant) {
  WorkspaceOptions w;
  w.step = kMaxWorkspaceStep;
  EXPECT_FALSE(find_workspace_option_error(w));
  w.step = std::nextafter(kMaxWorkspaceStep, 2 * kMaxWorkspaceStep);
  EXPECT_EQ(find_workspace_option_error(w)->option, "step");
  SingularitiesOptions s;
  s.scan.step = w.step;
  EXPECT_EQ(find_singularities_option_error(s)->option, "step");
  s = {};
  s.scan.max_angle = kMaxScanAngle;
  EXPECT_FALSE(find_singularities_option_error(s));
  VideoOptions v;
  v.frames = kMinFrames - 1;
  EXPECT_EQ(find_video_option_error(v)->option, "frames");
  v.frames = kMaxFrames;
  v.fps = kMaxFramesPerSecond * 2;
  EXPECT_EQ(find_video_option_error(v)->option, "fps");
  FkCommandOptions fk;
  fk.solver.max_iterations = kMaxFkIterations + 1;
  EXPECT_EQ(message_of(find_fk_option_error(fk)), "--max-iterations: must be from 1 to 100000, got 100001");
  fk.solver = {};
  fk.solver.tolerance = 0.0;
  EXPECT_EQ(find_fk_option_error(fk)->option, "tolerance");
  FdOptions fd;
  fd.forces = "0,0,0,0,0,0";
  fd.time = 2.0;
  fd.dt = 3.0;
  EXPECT_EQ(message_of(find_fd_option_error(fd)), "--dt: must be at most 2, got 3");
  fd.time = kMaxSimulationTime * 2;
  EXPECT_EQ(find_fd_option_error(fd)->option, "time");
  CertifyCommandOptions c;
  c.limit.certify.threads = kMaxCertifyThreads + 1;
  EXPECT_EQ(find_certify_command_error(c)->option, "threads");
  c = {};
  c.limit.certify.max_boxes = kMaxCertifyBoxes + 1;
  EXPECT_EQ(find_certify_command_error(c)->option, "max-boxes");
  BallOptions b;
  b.camera.latency_frames = 700;
  EXPECT_EQ(message_of(find_ball_option_error(b)), "--latency: 700 frames at 60 frames/s is more than 10 s");
  b = {};
  b.camera.frame_rate = 1e-6;
  b.camera.latency_frames = 0.0;
  EXPECT_EQ(message_of(find_ball_option_error(b)),
            "--camera-fps: 1e-06 frames/s is one frame every 1e+06 s, longer than the 10 s run");
  b.camera.frame_rate = 1e-300;
  EXPECT_EQ(message_of(find_ball_option_error(b)),
            "--camera-fps: 1e-300 frames/s is one frame every 1e+300 s, longer than the 10 s run");
  b.camera.frame_rate = 0.1;  // one frame in the run: allowed
  EXPECT_FALSE(find_ball_option_error(b));
  b = {};
  b.level_error = Vector2(0.0, -0.5);
  EXPECT_EQ(message_of(find_ball_option_error(b)), "--level-error: each angle must be within 0.1 rad, got 0.5");
}

TEST(OptionChecks, ForcesAreRequiredAndParsed) {
  FdOptions fd;
  EXPECT_EQ(message_of(find_fd_option_error(fd)), "--forces F6 or --forces-file FILE is required");
  fd.forces = "[1 2 foo]";
  const std::optional<OptionError> e = find_fd_option_error(fd);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->option, "forces");
  EXPECT_NE(describe(*e).find("--forces: unknown name 'foo'"), std::string::npos) << describe(*e);
  fd.forces.clear();
  fd.forces_file = "forces.csv";  // read later, by set_up_simulation
  EXPECT_FALSE(find_fd_option_error(fd));
}

// A library caller that skips the command line meets the same check: run_x refuses bad
// options with OptionInputError before any work.
TEST(OptionChecks, ARunFunctionRefusesWhatItsCheckRefuses) {
  const testing::TempDir dir;
  std::ostringstream out, err;
  CommonOptions common;
  common.output_dir = dir.path();
  common.no_images = true;
  Context ctx(Robot(), common, out, err);
  WorkspaceOptions w;
  w.step = 2000.0;
  try {
    run_workspace(w, ctx);
    FAIL() << "a step of 2000 mm was accepted";
  } catch (const OptionInputError& e) {
    EXPECT_STREQ(e.what(), "--step: must be at most 1000, got 2000");
    EXPECT_EQ(e.error.option, "step");
  }
  VideoOptions v;
  v.frames = 1;
  EXPECT_THROW(run_video(v, ctx), OptionInputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace hexaglide::app
