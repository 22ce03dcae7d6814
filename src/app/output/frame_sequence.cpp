#include "output/frame_sequence.hpp"

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <ostream>
#include <string_view>
#include <system_error>
#include <vector>

#include "exit_status.hpp"
#include "hexaglide/render/frame_pipeline.hpp"
#include "io/report_format.hpp"
#include "output/interrupt_cleanup.hpp"
#include "output/pictures.hpp"
#include "output/progress_line.hpp"
#include "output/subprocess.hpp"

namespace hexaglide::app {
namespace fs = std::filesystem;

namespace {

int digits_for(int n) {
  int d = 1;
  while (n >= 10) {
    n /= 10;
    ++d;
  }
  return std::max(4, d);
}

/// True for "frame_<digits>.png", the names frame_name() gives.
bool is_frame_file(std::string_view name) {
  constexpr std::string_view prefix = "frame_", suffix = ".png";
  if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) || !name.ends_with(suffix))
    return false;
  const std::string_view digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  return digits.find_first_not_of("0123456789") == std::string_view::npos;
}

/// Removes the mp4 of an earlier animation, which the new frames no longer match.
void remove_earlier_mp4(const fs::path& dir, const FrameSequenceNames& names, std::ostream& err) {
  std::error_code ec;
  const fs::path mp4 = dir / names.mp4;
  if (fs::remove(mp4, ec)) err << "note: removed the earlier " << mp4.string() << '\n';
  if (ec) throw OutputError("cannot remove the earlier '" + mp4.string() + "': " + ec.message());
}

/// "DIR/video/frame_0001.png ... frame_0060.png (60 frames)": the frames in one line.
std::string frames_summary(const AtomicFolder& folder, const FrameSequenceNames& names, int n) {
  const auto file = [&](int k) { return fs::path(frame_name(names, k, n)).filename().string(); };
  std::string s = folder.final_path(file(1)).string();
  if (n > 1) s += " ... " + file(n);
  return s + " (" + std::to_string(n) + (n == 1 ? " frame)" : " frames)");
}

/// ffmpeg's arguments: rgb24 frames of width x height on its standard input, at `fps`, encoded
/// with libx264 (the sides padded to even: yuv420p needs them) into the mp4 `out` (absolute: a
/// name starting with '-' or containing ':' is never read as an option or a protocol). The same
/// video, byte for byte, as ffmpeg makes from the PNG files of the same frames.
std::vector<std::string> ffmpeg_arguments(const fs::path& ffmpeg, int width, int height, double fps,
                                          const fs::path& out) {
  return {ffmpeg.string(),
          "-nostdin",
          "-hide_banner",
          "-loglevel",
          "error",
          "-y",
          "-f",
          "rawvideo",
          "-pixel_format",
          "rgb24",
          "-video_size",
          std::to_string(width) + "x" + std::to_string(height),
          "-framerate",
          shortest(fps),
          "-i",
          "pipe:0",
          "-vf",
          "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white",
          "-c:v",
          "libx264",
          "-pix_fmt",
          "yuv420p",
          "-f",
          "mp4",
          out.string()};
}

/// The last `lines` lines of a text file, for an error message.
std::string tail_of(const fs::path& file, int lines) {
  std::ifstream in(file);
  std::vector<std::string> kept;
  for (std::string line; std::getline(in, line);) {
    kept.push_back(line.size() > 300 ? line.substr(0, 300) + "..." : line);
    if (kept.size() > static_cast<std::size_t>(lines)) kept.erase(kept.begin());
  }
  std::string s;
  for (const std::string& l : kept) s += "  ffmpeg: " + l + "\n";
  return s;
}

/// The mp4 being made by ffmpeg as the frames come: its temporary file, ffmpeg's log beside it,
/// and ffmpeg reading the frames.
struct Mp4Encoding {
  Mp4Encoding(Context& ctx, const FrameSequenceNames& names, const fs::path& ffmpeg, int width, int height, double fps)
      : ffmpeg_path(ffmpeg),
        file(ctx.output.open(names.mp4)),
        log(file.temp_path().string() + ".log"),
        watched_log(log),
        ffmpeg(ffmpeg, ffmpeg_arguments(ffmpeg, width, height, fps, fs::absolute(file.temp_path())), log) {}

  /// Commits the mp4 when ffmpeg succeeded, else says why on `err`; true when it succeeded.
  bool finish(std::ostream& err, const FrameSequenceNames& names, const char* kept) {
    const ProgramResult r = ffmpeg.finish();
    std::error_code ec;
    if (r.ok()) {
      fs::remove(log, ec);
      file.commit();
      return true;
    }
    err << "ffmpeg (" << ffmpeg_path.string() << ") ";
    if (!r.started)
      err << "could not be started: " << std::generic_category().message(r.error);
    else if (r.exited)
      err << "failed with exit status " << r.status;
    else
      err << "was ended by signal " << r.signal;
    err << ": " << kept << "no " << names.mp4 << "\n" << tail_of(log, 8);
    fs::remove(log, ec);
    return false;
  }

  /// Removes the log when the encoding is abandoned (an exception at a frame), after ffmpeg,
  /// declared below it, was stopped and reaped; the temporary mp4 goes with `file`.
  struct LogRemover {
    const fs::path& log;
    ~LogRemover() {
      std::error_code ec;
      fs::remove(log, ec);
    }
  };

  fs::path ffmpeg_path;
  AtomicFile file;
  fs::path log;
  ScopedTempPath watched_log;
  LogRemover log_remover{log};
  PipedProgram ffmpeg;
};

}  // namespace

std::string frame_name(const FrameSequenceNames& names, int k, int n) {
  std::string number = std::to_string(k);
  const int digits = digits_for(n);
  if (static_cast<int>(number.size()) < digits) number.insert(0, static_cast<std::size_t>(digits) - number.size(), '0');
  return names.folder + "/frame_" + number + ".png";
}

bool write_frames(Context& ctx, const FrameSequenceNames& names, int n, const std::function<render::Image(int)>& draw,
                  const FrameOutputs& outputs) {
  render::Renderer& r = renderer(ctx);  // before anything is written: a renderer failure changes nothing
  std::optional<fs::path> ffmpeg;
  if (outputs.mp4) {
    ffmpeg = find_on_path("ffmpeg", std::getenv("PATH"));
    if (!ffmpeg && !outputs.png)
      throw OutputError("ffmpeg not found on PATH: no " + names.mp4 + ", and with --no-png no frames either");
  }
  const char* kept = outputs.png ? "frames written, " : "";
  // The frames go to a temporary folder that replaces the old one only when all are written:
  // a failure at frame k, or an interruption, leaves the earlier animation as it was.
  std::optional<AtomicFolder> folder;
  if (outputs.png) folder.emplace(ctx.output.open_folder(names.folder));
  std::optional<Mp4Encoding> mp4;
  if (ffmpeg) mp4.emplace(ctx, names, *ffmpeg, r.width(), r.height(), outputs.fps);
  // Whether ffmpeg still reads: once it stops, the frames go on (as PNGs) without it.
  std::atomic<bool> feeding = mp4.has_value() && mp4->ffmpeg.started();
  // Drawn from the pipeline's thread as each frame is written; declared before the pipeline,
  // so that it is erased only once that thread has stopped.
  ProgressLine progress(ctx);
  const std::string progress_what = names.folder + ": frames";
  render::FramePipeline pipeline(
      r,
      [&](int frame, const render::Image& image, std::vector<unsigned char>&& png) {
        // Runs on the pipeline's thread; the calling thread touches neither `folder`, `mp4`
        // nor the streams until finish().
        if (folder)
          folder->write_file(fs::path(frame_name(names, frame + 1, n)).filename().string(),
                             std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
        if (feeding && !mp4->ffmpeg.write(image.pixels.data(), image.pixels.size())) feeding = false;
        progress.update({progress_what, frame + 1, n});
      },
      2, outputs.png ? render::FramePipeline::Encoding::png : render::FramePipeline::Encoding::none);
  try {
    for (int k = 0; k < n && (folder || feeding); ++k) pipeline.submit(draw(k));
    pipeline.finish();
  } catch (...) {
    // Let the pipeline's thread stop writing before this one goes on; the first error wins.
    try {
      pipeline.finish();
    } catch (...) {
    }
    throw;
  }
  progress.clear();
  if (folder) {
    remove_earlier_mp4(ctx.output.dir(), names, ctx.err);
    const int replaced = folder->commit(is_frame_file, frames_summary(*folder, names, n));
    if (replaced > 0)
      ctx.err << "note: removed the " << replaced << (replaced == 1 ? " frame" : " frames")
              << " of an earlier video from " << (ctx.output.dir() / names.folder).string() << '\n';
  }
  if (!outputs.mp4) return true;
  if (!mp4) {
    ctx.err << "ffmpeg not found on PATH: frames written, no " << names.mp4 << "\n";
    return false;
  }
  return mp4->finish(ctx.err, names, kept);
}

}  // namespace hexaglide::app
