#pragma once
/// The frames of one animation (docs/interface.md "Files": `video/frame_0001.png` ... and
/// `video.mp4`; the same for `fd_frames/` and `fd.mp4`, `ball_frames/` and `ball.mp4`): their
/// names, rendering them on one thread while another encodes and writes, and the mp4.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>

#include "context.hpp"
#include "hexaglide/render/image.hpp"

namespace hexaglide::app {

/// Most frames an animation may have (`video --frames`, the rows of `video --trajectory`, the
/// frames of `fd` and `ball`): 55 minutes at 30 frames/s, and about 10 GB of 1024 x 768 frames.
inline constexpr int kMaxFrames = 100000;
/// Most frames per second an animation (and its mp4) may have (`--fps`).
inline constexpr double kMaxFramesPerSecond = 1000.0;

/// Where the frames of one kind of animation go, inside the output directory.
struct FrameSequenceNames {
  std::string folder;  ///< "video": frames are folder/frame_0001.png ...
  std::string mp4;     ///< "video.mp4", beside the folder
};

/// The name of frame `k` (1-based) of `n`: "FOLDER/frame_0001.png", with more digits when n > 9999.
std::string frame_name(const FrameSequenceNames& names, int k, int n);

/// What an animation writes: its frames as PNG files (unless `--no-png`), and with `mp4` the
/// video encoded by ffmpeg from the frames as they are rendered (`--mp4`, at `fps`).
struct FrameOutputs {
  bool png = true;
  bool mp4 = false;
  double fps = 30.0;
};

/// Renders and writes `n` frames: `draw(k)` (k = 0 .. n-1, called in order on this thread)
/// makes frame k's picture, which is encoded to PNG and written on a second thread while the
/// next one is drawn. The frames go to a hidden temporary folder that takes the place of
/// FOLDER only once all are written (output_files.hpp: AtomicFolder): a failure at any frame,
/// or an interruption, leaves the frames of an earlier animation as they were. Then the
/// earlier frames (frame_<digits>.png) and mp4 are gone (said on ctx.err), other files the
/// user put in FOLDER stay, and the frames are announced in one line,
/// `Wrote DIR/FOLDER/frame_0001.png ... frame_0060.png (60 frames)` (the JSON `files` lists
/// each). A progress line (progress_line.hpp) goes to ctx.err when it is a terminal.
///
/// With outputs.mp4, ffmpeg from PATH reads the frames' pixels through a pipe as they are
/// rendered (no PNG is read back) into a temporary file renamed to names.mp4 once it has
/// succeeded, after the frames (an interruption stops and reaps ffmpeg and removes the
/// temporary). Without outputs.png only the mp4 is made, and FOLDER is left as it is.
/// Returns false, with the reason on ctx.err, when the mp4 was asked and could not be made (no
/// ffmpeg, ffmpeg failing: the frames are written all the same): the run's status 3.
/// Throws OutputError (or the renderer's error) on failure, and before anything is rendered when
/// only the mp4 is asked and there is no ffmpeg on PATH.
bool write_frames(Context& ctx, const FrameSequenceNames& names, int n, const std::function<render::Image(int)>& draw,
                  const FrameOutputs& outputs = {});

}  // namespace hexaglide::app
