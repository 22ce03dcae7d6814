// The pictures of draw (option 1), video (option 3) and fk (option 2), run as a user runs
// them: heights printed, files announced and written at the asked size, unreachable poses
// refused before anything is written, mp4 through ffmpeg. Small pictures keep them quick.
#include <cstdlib>
#include <filesystem>
#include <set>
#include <utility>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSmall = "--width 320 --height 240 -o out";

/// Width and height from a PNG's IHDR chunk (bytes 16-23, big-endian), or (-1, -1).
std::pair<int, int> png_size(const fs::path& file) {
  const std::string bytes = read_file(file);
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || bytes.compare(12, 4, "IHDR") != 0)
    return {-1, -1};
  const auto be32 = [&](std::size_t at) {
    int v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

bool ffmpeg_on_path() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

TEST(DrawE2e, MenuOptionOnePrintsTheHeightsAndWritesBothViews) {
  TempDir dir;
  const Outcome r = run(dir, kSmall, "1\n\n\n\n\n0\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  for (int leg = 1; leg <= 6; ++leg)
    EXPECT_NE(r.out.find("zb" + std::to_string(leg) + " = 1157.6460\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Enter the platform displacement in mm as follows [dispx, dispy, dispz] [[0, 0, 400]]: \n"),
            std::string::npos)
      << "the pose is asked first";
  EXPECT_NE(r.out.find("Wrote out/draw_3d.png\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Wrote out/draw_top.png\n"), std::string::npos) << r.out;
  EXPECT_EQ(png_size(dir / "out/draw_3d.png"), std::make_pair(320, 240));
  EXPECT_EQ(png_size(dir / "out/draw_top.png"), std::make_pair(320, 240));
  EXPECT_EQ(names_in(dir / "out"), (std::set<std::string>{"draw_3d.png", "draw_top.png"})) << "no temporary left";
}

TEST(DrawE2e, UnreachablePoseIsOneWithTheLegsAndNoPicture) {
  TempDir dir;
  const Outcome r = run(dir, "draw --pose 0,0,1500,0,0,0 " + kSmall);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "Pose unreachable: legs 1, 2, 3, 4, 5, 6: slider above its rail\n");
  EXPECT_EQ(r.out.find("Wrote"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "out"));
  // Piped, the menu goes on after it and exits with 1.
  const Outcome menu = run(dir, kSmall, "1\n2000,0,400\n\n\n\n1\n\n\n\n\n0\n");
  EXPECT_EQ(menu.status, 1);
  EXPECT_EQ(count(menu.out, "Wrote out/draw_3d.png"), 1);
}

TEST(DrawE2e, JsonListsTheFilesAndNoImagesWritesNone) {
  TempDir dir;
  const Outcome r = run(dir, std::string("draw --json --pose ") + thesis::kFig5_2PoseText + " " + kSmall);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["files"], json({"out/draw_3d.png", "out/draw_top.png"}));
  ASSERT_EQ(j["actuators"].size(), 6u);
  EXPECT_EQ(j["pose"][3].get<double>(), thesis::fig_5_2_pose()[3]);
  const Outcome none = run(dir, "draw --json --no-images -o none");
  ASSERT_EQ(none.status, 0) << none.err;
  const json k = json::parse(none.out);
  EXPECT_TRUE(k["files"].empty());
  EXPECT_NEAR(k["actuators"][0].get<double>(), 1157.6460, 5e-5);
  EXPECT_FALSE(fs::exists(dir / "none"));
  const Outcome text = run(dir, "draw --no-images -o none");
  EXPECT_EQ(count(text.out, "= 1157.6460\n"), 6);
  EXPECT_EQ(text.out.find("Wrote"), std::string::npos);
}

TEST(DrawE2e, ImageSizesTheRendererCannotMakeAreBadFlags) {
  TempDir dir;
  for (const char* size : {"--width 8", "--height 10000"}) {
    const Outcome r = run(dir, std::string("draw -o out ") + size);
    EXPECT_EQ(r.status, 2) << size;
    EXPECT_NE(r.err.find("not in range 16 to 8192"), std::string::npos) << r.err;
  }
}

TEST(VideoE2e, FramesMoveAndTheFirstIsTheLast) {
  TempDir dir;
  const Outcome r = run(
      dir, std::string("video --json --frames 5 --to ") + thesis::kFig5_2PoseText + " --width 160 --height 120 -o out");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["frames"], 5);
  ASSERT_EQ(j["files"].size(), 5u);
  EXPECT_EQ(j["files"][0], "out/video/frame_0001.png");
  EXPECT_EQ(j["files"][4], "out/video/frame_0005.png");
  std::string frames[5];
  for (int k = 0; k < 5; ++k) {
    const fs::path f = dir / ("out/video/frame_000" + std::to_string(k + 1) + ".png");
    EXPECT_EQ(png_size(f), std::make_pair(160, 120));
    frames[k] = read_file(f);
  }
  for (int k = 0; k + 1 < 5; ++k) EXPECT_NE(frames[k], frames[k + 1]) << "frame " << k + 1 << " and the next";
  EXPECT_EQ(frames[0], frames[4]) << "both are the reference pose, at rest";
  EXPECT_EQ(frames[1], frames[3]) << "there and back: the same pose at the same distance from the turn";
  EXPECT_EQ(names_in(dir / "out/video").size(), 5u);
}

TEST(VideoE2e, UnreachableFinalPoseIsOneAndWritesNoFrame) {
  TempDir dir;
  const Outcome r = run(dir, "video --frames 5 --to 0,0,1500,0,0,0 --width 160 --height 120 -o out");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "frame 3 of 5: pose [0.0000, 0.0000, 1500.0000, 0.0000, 0.0000, 0.0000] unreachable: "
            "legs 1, 2, 3, 4, 5, 6: slider above its rail; no frames written\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(VideoE2e, TrajectoryGivesOneFramePerRowAndNamesTheLineOfAnUnreachableOne) {
  TempDir dir;
  dir.write("short.csv",
            "# three poses of a short motion\nt,x,y,z,rx,ry,rz,extra\n0,0,0,400,0,0,0,1\n\n"
            "0.1,50,0,420,0.05,0,0,1\n# a comment\n0.2,100,0,440,0.1,0,0,1\n");
  const Outcome r = run(dir, "video --trajectory short.csv --width 160 --height 120 -o out");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(names_in(dir / "out/video"), (std::set<std::string>{"frame_0001.png", "frame_0002.png", "frame_0003.png"}));
  EXPECT_NE(r.out.find("Video: 3 frames of short.csv"), std::string::npos) << r.out;

  dir.write("bad.csv", "t,x,y,z,rx,ry,rz\n0,0,0,400,0,0,0\n# here\n0.1,0,0,1500,0,0,0\n");
  const Outcome bad = run(dir, "video --trajectory bad.csv --width 160 --height 120 -o bad");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("bad.csv:4: pose [0.0000, 0.0000, 1500.0000"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "bad"));

  dir.write("empty.csv", "t,x,y,z,rx,ry,rz\n# nothing\n");
  EXPECT_EQ(run(dir, "video --trajectory empty.csv -o bad").status, 2);
  EXPECT_EQ(run(dir, "video --trajectory missing.csv -o bad").status, 2);
  EXPECT_EQ(run(dir, "video --trajectory short.csv --frames 5 -o bad").status, 2);
}

TEST(VideoE2e, AShorterVideoRemovesTheFramesOfAnEarlierOne) {
  TempDir dir;
  ASSERT_EQ(run(dir, "video --frames 6 --to 0,0,450,0,0,0 --width 160 --height 120 -o out").status, 0);
  dir.write("out/video/notes.txt", "mine");
  const Outcome r = run(dir, "video --frames 3 --to 0,0,450,0,0,0 --width 160 --height 120 -o out");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("note: removed the 6 frames of an earlier video from out/video"), std::string::npos) << r.err;
  EXPECT_EQ(names_in(dir / "out/video"),
            (std::set<std::string>{"frame_0001.png", "frame_0002.png", "frame_0003.png", "notes.txt"}));
}

TEST(VideoE2e, Mp4WithFfmpegIsWholeAndNamed) {
  if (!ffmpeg_on_path()) GTEST_SKIP() << "ffmpeg is not on PATH";
  TempDir dir;
  const Outcome r = run(dir, "video --frames 4 --fps 10 --mp4 --width 162 --height 121 -o out");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Wrote out/video.mp4\n"), std::string::npos) << r.out;
  EXPECT_GT(fs::file_size(dir / "out/video.mp4"), 1000u);
  EXPECT_EQ(read_file(dir / "out/video.mp4").substr(4, 4), "ftyp");
  EXPECT_EQ(names_in(dir / "out"), (std::set<std::string>{"video", "video.mp4"})) << "no log or temporary left";
}

TEST(VideoE2e, Mp4WithoutFfmpegSaysSoAndKeepsTheFrames) {
  TempDir dir;
  const Outcome r =
      run(dir, "video --json --frames 3 --to 0,0,450,0,0,0 --mp4 --width 160 --height 120 -o out", "", "PATH=");
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(r.err, "ffmpeg not found on PATH: frames written, no video.mp4\n");
  EXPECT_EQ(json::parse(r.out)["files"].size(), 3u);
  EXPECT_FALSE(fs::exists(dir / "out/video.mp4"));
  EXPECT_EQ(run(dir, "video --no-images --mp4 -o out").status, 2);
}

// The frames reach ffmpeg through a pipe as they are rendered: the mp4 is byte for byte the one
// ffmpeg makes from the PNG files of the same run, and with --no-png it is the same file and no
// frame is written (the folder of an earlier video is left as it was).
TEST(VideoE2e, TheMp4FedThroughAPipeIsTheMp4OfThePngs) {
  if (!ffmpeg_on_path()) GTEST_SKIP() << "ffmpeg is not on PATH";
  TempDir dir;
  const std::string motion = "video --frames 6 --fps 10 --to 100,50,500,0.3,0,0 --mp4 --width 162 --height 121 ";
  ASSERT_EQ(run(dir, motion + "-o out").status, 0);
  ASSERT_EQ(
      std::system(("cd '" + dir.path().string() +
                   "' && ffmpeg -nostdin -hide_banner -loglevel error -y -framerate 10 -i out/video/frame_%04d.png "
                   "-vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white' -c:v libx264 -pix_fmt yuv420p -f mp4 "
                   "from_pngs.mp4")
                      .c_str()),
      0);
  const std::string mp4 = read_file(dir / "out/video.mp4");
  EXPECT_GT(mp4.size(), 1000u);
  EXPECT_EQ(mp4, read_file(dir / "from_pngs.mp4"));

  fs::create_directories(dir / "only/video");
  dir.write("only/video/notes.txt", "mine");
  const Outcome r = run(dir, motion + "--no-png -o only");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find("frame_"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Wrote only/video.mp4\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(--no-png: video.mp4 only)"), std::string::npos) << r.out;
  EXPECT_EQ(read_file(dir / "only/video.mp4"), mp4);
  EXPECT_EQ(names_in(dir / "only"), (std::set<std::string>{"video", "video.mp4"}));
  EXPECT_EQ(names_in(dir / "only/video"), std::set<std::string>{"notes.txt"});
}

TEST(VideoE2e, NoPngNeedsTheMp4AndAnFfmpeg) {
  TempDir dir;
  const Outcome alone = run(dir, "video --frames 4 --to 0,0,450,0,0,0 --no-png --width 160 --height 120 -o out");
  EXPECT_EQ(alone.status, 2);
  EXPECT_NE(alone.err.find("--no-png requires --mp4"), std::string::npos) << alone.err;
  const Outcome none =
      run(dir, "video --frames 4 --to 0,0,450,0,0,0 --mp4 --no-png --width 160 --height 120 -o out", "", "PATH=");
  EXPECT_EQ(none.status, 3);
  EXPECT_EQ(none.err, "error: ffmpeg not found on PATH: no video.mp4, and with --no-png no frames either\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

/// An `ffmpeg` first on PATH that reads nothing and fails at once, as one with a broken codec.
fs::path failing_ffmpeg(const TempDir& dir) {
  fs::create_directories(dir / "bin");
  const fs::path script = dir.write("bin/ffmpeg", "#!/bin/sh\necho 'Unknown encoder libx264' >&2\nexit 1\n");
  fs::permissions(script, fs::perms::owner_all);
  return dir / "bin";
}

// An ffmpeg that stops reading the frames: the run neither dies of SIGPIPE nor waits; the
// frames are all written, ffmpeg's reason is shown, status 3, and no mp4, log or temporary is
// left; with --no-png nothing at all.
TEST(VideoE2e, AnFfmpegThatStopsReadingLeavesTheFramesAndSaysWhy) {
  TempDir dir;
  const std::string path = "PATH=" + failing_ffmpeg(dir).string() + ":/usr/bin:/bin";
  const Outcome r =
      run(dir, "video --frames 8 --to 100,50,500,0.3,0,0 --mp4 --width 320 --height 240 -o out", "", path);
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.err.find("failed with exit status 1: frames written, no video.mp4\n  ffmpeg: Unknown encoder libx264\n"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(names_in(dir / "out"), std::set<std::string>{"video"});
  EXPECT_EQ(names_in(dir / "out/video").size(), 8u);
  const Outcome only =
      run(dir, "video --frames 8 --to 100,50,500,0.3,0,0 --mp4 --no-png --width 320 --height 240 -o only", "", path);
  EXPECT_EQ(only.status, 3);
  EXPECT_NE(only.err.find("failed with exit status 1: no video.mp4\n"), std::string::npos) << only.err;
  EXPECT_EQ(names_in(dir / "only"), std::set<std::string>{});
}

TEST(VideoE2e, AMotionThatDoesNotMoveIsNoted) {
  TempDir dir;
  const Outcome r = run(dir, "video --to 0,0,400,0,0,0 --frames 2 --width 160 --height 120 -o out");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "note: the final pose is the reference pose, so every frame is the same picture\n");
  EXPECT_EQ(read_file(dir / "out/video/frame_0001.png"), read_file(dir / "out/video/frame_0002.png"));
}

TEST(VideoE2e, MenuOptionThreeAsksThePoseThenTheFrames) {
  TempDir dir;
  const Outcome r = run(dir, "--width 160 --height 120 -o out", "3\n[0 0 450]\n\n\n\n4\n0\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Enter the platform z rotation in radians [0.2]: \nEnter the number of frames [60]: 4\n"),
            std::string::npos)
      << r.out;
  // The frames in one line (the JSON `files` lists each, see above).
  EXPECT_EQ(count(r.out, "Wrote "), 1) << r.out;
  EXPECT_NE(r.out.find("Wrote out/video/frame_0001.png ... frame_0004.png (4 frames)\n"), std::string::npos) << r.out;
  const Outcome bad = run(dir, "-o out", "3\n\n\n\n\n1\n");
  // Every default: a motion that moves (the first frame, the reference pose, is not the turn).
  const Outcome defaults = run(dir, "--width 160 --height 120 -o moves", "3\n\n\n\n\n3\n0\n");
  ASSERT_EQ(defaults.status, 0) << defaults.err;
  EXPECT_NE(defaults.out.find("[[100, 50, 450]]"), std::string::npos) << defaults.out;
  EXPECT_EQ(defaults.err.find("every frame is the same picture"), std::string::npos) << defaults.err;
  EXPECT_NE(read_file(dir / "moves/video/frame_0001.png"), read_file(dir / "moves/video/frame_0002.png"));
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("must be from 2 to 100000, got 1"), std::string::npos) << bad.err;
}

const std::string kThesisActuators = thesis_actuators_flag();

TEST(FkPicturesE2e, ErrorPlotAndTheRobotAtTheSolution) {
  TempDir dir;
  const Outcome r = run(dir, "fk --json --compare " + kThesisActuators + " " + kSmall);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["files"], json({"out/fk_error.png", "out/fk_3d.png"}));
  EXPECT_EQ(j["iterations"], 5) << "the report stays Newton's with --compare";
  EXPECT_EQ(png_size(dir / "out/fk_error.png"), std::make_pair(320, 240));
  EXPECT_EQ(png_size(dir / "out/fk_3d.png"), std::make_pair(320, 240));
  // Comparing draws a second curve: a different plot.
  const Outcome single = run(dir, "fk " + kThesisActuators + " --width 320 --height 240 -o single");
  ASSERT_EQ(single.status, 0) << single.err;
  EXPECT_NE(single.out.find("Wrote single/fk_error.png\n"), std::string::npos);
  EXPECT_NE(read_file(dir / "single/fk_error.png"), read_file(dir / "out/fk_error.png"));
}

TEST(FkPicturesE2e, NotConvergedStillPlotsTheErrorButDrawsNoRobot) {
  TempDir dir;
  const Outcome r = run(dir, "fk --max-iterations 2 " + kThesisActuators + " " + kSmall);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(fs::exists(dir / "out/fk_error.png"));
  EXPECT_FALSE(fs::exists(dir / "out/fk_3d.png"));
  EXPECT_NE(
      r.err.find("note: fk_3d.png not written: forward kinematics did not converge, so there is no pose to draw\n"),
      std::string::npos)
      << r.err;
  const Outcome none = run(dir, "fk --no-images " + kThesisActuators + " -o none");
  EXPECT_EQ(none.status, 0);
  EXPECT_FALSE(fs::exists(dir / "none"));
  EXPECT_EQ(none.out.find("Wrote"), std::string::npos);
}

TEST(FkPicturesE2e, MenuOptionTwoWritesBothPictures) {
  TempDir dir;
  const Outcome r = run(dir, kSmall, "2\n\n0\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Wrote out/fk_error.png\nWrote out/fk_3d.png\n"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace hexaglide::app::testing
