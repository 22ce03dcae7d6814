#include "output/frame_sequence.hpp"

#include <cstdlib>
#include <fstream>
#include <ostream>
#include <string_view>
#include <system_error>
#include <vector>

#include "exit_status.hpp"
#include "hexaglide/render/frame_pipeline.hpp"
#include "output/interrupt_cleanup.hpp"
#include "output/pictures.hpp"
#include "output/report_format.hpp"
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

/// ffmpeg's image2 pattern for the frames: the directory with '%' doubled, then frame_%0Dd.png.
std::string frame_pattern(const fs::path& video_dir, int n) {
  std::string dir;
  for (char c : video_dir.string()) (dir += c) += c == '%' ? "%" : "";
  return dir + "/frame_%0" + std::to_string(digits_for(n)) + "d.png";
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

}  // namespace

std::string frame_name(const FrameSequenceNames& names, int k, int n) {
  std::string number = std::to_string(k);
  const int digits = digits_for(n);
  if (static_cast<int>(number.size()) < digits) number.insert(0, static_cast<std::size_t>(digits) - number.size(), '0');
  return names.folder + "/frame_" + number + ".png";
}

void write_frames(Context& ctx, const FrameSequenceNames& names, int n, const std::function<render::Image(int)>& draw) {
  render::Renderer& r = renderer(ctx);  // before anything is written: a renderer failure changes nothing
  // The frames go to a temporary folder that replaces the old one only when all are written:
  // a failure at frame k, or an interruption, leaves the earlier animation as it was.
  AtomicFolder folder = ctx.output.open_folder(names.folder);
  const bool progress = ctx.err_is_terminal;
  render::FramePipeline pipeline(r, [&ctx, &folder, &names, n, progress](int frame, std::vector<unsigned char>&& png) {
    // Runs on the pipeline's thread; the calling thread touches neither `folder` nor the
    // streams until finish().
    folder.write_file(fs::path(frame_name(names, frame + 1, n)).filename().string(),
                      std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    if (progress) ctx.err << "\rframe " << frame + 1 << '/' << n << std::flush;
  });
  try {
    for (int k = 0; k < n; ++k) pipeline.submit(draw(k));
    pipeline.finish();
  } catch (...) {
    // Let the pipeline's thread stop writing before this one goes on; the first error wins.
    try {
      pipeline.finish();
    } catch (...) {
    }
    if (progress) ctx.err << '\n';
    throw;
  }
  if (progress) ctx.err << "\r\033[K" << std::flush;
  remove_earlier_mp4(ctx.output.dir(), names, ctx.err);
  const int replaced = folder.commit(is_frame_file, frames_summary(folder, names, n));
  if (replaced > 0)
    ctx.err << "note: removed the " << replaced << (replaced == 1 ? " frame" : " frames")
            << " of an earlier video from " << (ctx.output.dir() / names.folder).string() << '\n';
}

bool encode_mp4(Context& ctx, const FrameSequenceNames& names, int n, double fps) {
  const std::optional<fs::path> ffmpeg = find_on_path("ffmpeg", std::getenv("PATH"));
  if (!ffmpeg) {
    ctx.err << "ffmpeg not found on PATH: frames written, no " << names.mp4 << "\n";
    return false;
  }
  AtomicFile file = ctx.output.open(names.mp4);
  std::error_code ec;
  const fs::path out = fs::absolute(file.temp_path(), ec);
  const fs::path video_dir = fs::absolute(ctx.output.dir() / names.folder, ec);
  const fs::path log = file.temp_path().string() + ".log";
  const ScopedTempPath watched_log(log);
  // Absolute paths: a name starting with '-' or containing ':' is never read as an option or
  // a protocol. pad: libx264's yuv420p needs even sides.
  const std::vector<std::string> argv{ffmpeg->string(),
                                      "-nostdin",
                                      "-hide_banner",
                                      "-loglevel",
                                      "error",
                                      "-y",
                                      "-framerate",
                                      shortest(fps),
                                      "-start_number",
                                      "1",
                                      "-i",
                                      frame_pattern(video_dir, n),
                                      "-vf",
                                      "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white",
                                      "-c:v",
                                      "libx264",
                                      "-pix_fmt",
                                      "yuv420p",
                                      "-f",
                                      "mp4",
                                      out.string()};
  const ProgramResult r = run_program(*ffmpeg, argv, log);
  if (!r.ok()) {
    ctx.err << "ffmpeg (" << ffmpeg->string() << ") ";
    if (!r.started)
      ctx.err << "could not be started: " << std::generic_category().message(r.error);
    else if (r.exited)
      ctx.err << "failed with exit status " << r.status;
    else
      ctx.err << "was ended by signal " << r.signal;
    ctx.err << ": frames written, no " << names.mp4 << "\n" << tail_of(log, 8);
    fs::remove(log, ec);
    return false;
  }
  fs::remove(log, ec);
  file.commit();
  return true;
}

}  // namespace hexaglide::app
