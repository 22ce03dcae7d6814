#pragma once
/// Option 3 / `hexaglide video [--to POSE] [--frames N] [--trajectory FILE] [--fps F] [--mp4]`:
/// the frames of a motion (interface.md "option 3"), optionally encoded to video.mp4.
#include <filesystem>
#include <string>

#include "context.hpp"
#include "output/frame_sequence.hpp"
#include "exit_status.hpp"
#include "hexaglide/kinematics/pose.hpp"

namespace hexaglide::app {

/// Most frames a video may have (`--frames`, or the rows of `--trajectory`): 55 minutes at
/// 30 frames/s, and about 10 GB of 1024 x 768 frames.
inline constexpr int kMaxFrames = 100000;

struct VideoOptions {
  Pose to = reference_pose();        ///< `--to`: the final pose of the default motion
  int frames = 60;                   ///< `--frames`, 2 to kMaxFrames (default motion only)
  std::filesystem::path trajectory;  ///< `--trajectory`; empty: the default motion to `to` and back
  double fps = 30.0;                 ///< `--fps`, for video.mp4
  bool mp4 = false;                  ///< `--mp4`: encode video.mp4 with ffmpeg from PATH
};

/// video/frame_0001.png ... and video.mp4.
inline const FrameSequenceNames kVideoFrames{"video", "video.mp4"};

/// Checks every pose of the motion with inverse kinematics first (an unreachable one: status 1
/// naming the frame, the file's line, the legs and the reason; nothing written), then removes
/// the frames (and video.mp4) of an earlier video from the output directory, renders and
/// writes the frames (encoding overlaps rendering), and with `mp4` runs ffmpeg into a temporary
/// file renamed to video.mp4. No ffmpeg on PATH, or ffmpeg failing: status 3, frames kept.
ExitStatus run_video(const VideoOptions& options, Context& ctx);

}  // namespace hexaglide::app
