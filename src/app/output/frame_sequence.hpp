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

/// Renders and writes `n` frames: `draw(k)` (k = 0 .. n-1, called in order on this thread)
/// makes frame k's picture, which is encoded to PNG and written on a second thread while the
/// next one is drawn. The frames go to a hidden temporary folder that takes the place of
/// FOLDER only once all are written (output_files.hpp: AtomicFolder): a failure at any frame,
/// or an interruption, leaves the frames of an earlier animation as they were. Then the
/// earlier frames (frame_<digits>.png) and mp4 are gone (said on ctx.err), other files the
/// user put in FOLDER stay, and the frames are announced in one line,
/// `Wrote DIR/FOLDER/frame_0001.png ... frame_0060.png (60 frames)` (the JSON `files` lists
/// each). A progress line goes to ctx.err when it is a terminal. Throws OutputError (or the
/// renderer's error) on failure.
void write_frames(Context& ctx, const FrameSequenceNames& names, int n, const std::function<render::Image(int)>& draw);

/// Encodes the `n` frames written by write_frames into names.mp4 at `fps` frames per second
/// with ffmpeg from PATH (written to a temporary name, renamed when ffmpeg succeeded; an
/// interruption stops and reaps ffmpeg and removes the temporary). Returns false, with the
/// reason on ctx.err, when it could not (no ffmpeg, ffmpeg failing: status 3, the frames stay).
bool encode_mp4(Context& ctx, const FrameSequenceNames& names, int n, double fps);

}  // namespace hexaglide::app
