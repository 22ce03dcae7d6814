#pragma once
/// Option 3 / `hexaglide video [--to POSE] [--frames N] [--trajectory FILE] [--fps F] [--mp4]`:
/// the frames of a motion (docs/interface.md "video (option 3)"), optionally encoded to video.mp4.
#include <filesystem>
#include <optional>
#include <string>

#include "commands/command.hpp"
#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/kinematics/pose.hpp"
#include "input/value_checks.hpp"
#include "output/frame_sequence.hpp"

namespace hexaglide::app {

/// Fewest frames of the default motion: its start and its turn.
inline constexpr int kMinFrames = 2;

struct VideoOptions {
  /// `--to`: the final pose of the default motion. By default one that moves every coordinate a
  /// user sees (100 mm over, 50 up, a tilt and a turn), reachable on the thesis' robot and
  /// assets/robots/lab.json, so that option 3 with every default shows the robot moving.
  Pose to{100.0, 50.0, 450.0, 0.1, 0.0, 0.2};
  int frames = 60;                   ///< `--frames`, kMinFrames to kMaxFrames (default motion only)
  std::filesystem::path trajectory;  ///< `--trajectory`; empty: the default motion to `to` and back
  double fps = 30.0;                 ///< `--fps`, for video.mp4, at most kMaxFramesPerSecond
  bool mp4 = false;                  ///< `--mp4`: encode video.mp4 with ffmpeg from PATH
  bool no_png = false;               ///< `--no-png` (with `mp4`): video.mp4 only, no frames
};

/// What is wrong with `options` (the number of frames, the frame rate), or nothing.
std::optional<OptionError> find_video_option_error(const VideoOptions& options);

/// video/frame_0001.png ... and video.mp4.
inline const FrameSequenceNames kVideoFrames{"video", "video.mp4"};

/// Checks every pose of the motion with inverse kinematics first (an unreachable one: status 1
/// naming the frame, the file's line, the legs and the reason; nothing written), then removes
/// the frames (and video.mp4) of an earlier video from the output directory, renders and
/// writes the frames (encoding overlaps rendering), and with `mp4` runs ffmpeg into a temporary
/// file renamed to video.mp4. No ffmpeg on PATH, or ffmpeg failing: status 3, frames kept.
/// Bad options: OptionInputError.
ExitStatus run_video(const VideoOptions& options, Context& ctx);

/// `hexaglide video`'s flags (commands/kinematics/video_cli.cpp).
Command setup_video(const AddSubcommand& add_subcommand);

}  // namespace hexaglide::app
