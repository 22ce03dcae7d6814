#include "commands/video.hpp"

#include <unistd.h>

#include <array>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <ostream>
#include <string_view>
#include <system_error>
#include <vector>

#include "input/csv.hpp"
#include "hexaglide/inverse_kinematics.hpp"
#include "hexaglide/motion.hpp"
#include "hexaglide/pose_check.hpp"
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

/// The poses to animate, one per frame, and for a trajectory the file line of each.
struct Motion {
  std::vector<Pose> poses;
  std::vector<std::size_t> lines;  ///< empty for the default motion
  std::string title;               ///< the frames' title
};

Motion default_motion(const VideoOptions& options) {
  Motion m;
  m.poses.reserve(static_cast<std::size_t>(options.frames));
  for (int k = 0; k < options.frames; ++k)
    m.poses.push_back(there_and_back(reference_pose(), options.to, frame_phase(k, options.frames)));
  m.title = "video: reference pose to " + short_pose(options.to) + " and back";
  return m;
}

Motion trajectory_motion(const fs::path& file) {
  Motion m;
  CsvReader in(file, kPoseColumns);
  std::array<double, 7> row{};
  while (in.next(row)) {
    if (m.poses.size() == static_cast<std::size_t>(kMaxFrames))
      throw InputError(in.where() + "more than " + std::to_string(kMaxFrames) +
                       " poses: a video has at most that many frames (cut the file or take every k-th row)");
    m.poses.emplace_back(Eigen::Map<const Vector6>(row.data() + 1));
    m.lines.push_back(in.line_number());
  }
  if (m.poses.empty()) throw InputError(file.string() + ": no poses (only the header, comments or blank lines)");
  m.title = "video: " + file.filename().string();
  return m;
}

/// True for "frame_<digits>.png", the names frame_name() gives.
bool is_frame_file(std::string_view name) {
  constexpr std::string_view prefix = "frame_", suffix = ".png";
  if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) || !name.ends_with(suffix)) return false;
  const std::string_view digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  return digits.find_first_not_of("0123456789") == std::string_view::npos;
}

/// Removes what an earlier video left in the output directory (video/frame_<digits>.png and
/// video.mp4), so that the folder never mixes two videos. Says on `err` what it removed.
void remove_earlier_video(const fs::path& dir, std::ostream& err) {
  int removed = 0;
  std::error_code ec;
  const fs::path video_dir = dir / "video";
  if (fs::is_directory(video_dir, ec)) {
    std::vector<fs::path> doomed;
    for (fs::directory_iterator it(video_dir, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_regular_file(ec) && is_frame_file(it->path().filename().string()))
        doomed.push_back(it->path());
    if (ec) throw OutputError("cannot list '" + video_dir.string() + "': " + ec.message());
    for (const fs::path& p : doomed) {
      if (!fs::remove(p, ec) && ec)
        throw OutputError("cannot remove the earlier frame '" + p.string() + "': " + ec.message());
      ++removed;
    }
  }
  const fs::path mp4 = dir / "video.mp4";
  const bool removed_mp4 = fs::remove(mp4, ec);
  if (!removed_mp4 && ec) throw OutputError("cannot remove the earlier '" + mp4.string() + "': " + ec.message());
  if (removed > 0)
    err << "note: removed the " << removed << (removed == 1 ? " frame" : " frames") << " of an earlier video from "
        << video_dir.string() << '\n';
  if (removed_mp4) err << "note: removed the earlier " << mp4.string() << '\n';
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

/// Encodes the frames into video.mp4 (written to a temporary name, renamed when ffmpeg
/// succeeded). Returns false, with the reason on `ctx.err`, when it could not.
bool encode_mp4(const VideoOptions& options, int frames, Context& ctx) {
  const std::optional<fs::path> ffmpeg = find_on_path("ffmpeg", std::getenv("PATH"));
  if (!ffmpeg) {
    ctx.err << "ffmpeg not found on PATH: frames written, no video.mp4\n";
    return false;
  }
  AtomicFile file = ctx.output.open("video.mp4");
  std::error_code ec;
  const fs::path out = fs::absolute(file.temp_path(), ec);
  const fs::path video_dir = fs::absolute(ctx.output.dir() / "video", ec);
  const fs::path log = file.temp_path().string() + ".log";
  const ScopedTempPath watched_log(log);
  // Absolute paths: a name starting with '-' or containing ':' is never read as an option or
  // a protocol. pad: libx264's yuv420p needs even sides.
  const std::vector<std::string> argv{ffmpeg->string(), "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
                                      "-framerate", shortest(options.fps), "-start_number", "1", "-i",
                                      frame_pattern(video_dir, frames), "-vf",
                                      "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white", "-c:v", "libx264", "-pix_fmt",
                                      "yuv420p", "-f", "mp4", out.string()};
  const ProgramResult r = run_program(*ffmpeg, argv, log);
  if (!r.ok()) {
    ctx.err << "ffmpeg (" << ffmpeg->string() << ") ";
    if (!r.started)
      ctx.err << "could not be started: " << std::generic_category().message(r.error);
    else if (r.exited)
      ctx.err << "failed with exit status " << r.status;
    else
      ctx.err << "was ended by signal " << r.signal;
    ctx.err << ": frames written, no video.mp4\n" << tail_of(log, 8);
    fs::remove(log, ec);
    return false;
  }
  fs::remove(log, ec);
  file.commit();
  return true;
}

}  // namespace

std::string frame_name(int k, int n) {
  std::string number = std::to_string(k);
  const int digits = digits_for(n);
  if (static_cast<int>(number.size()) < digits) number.insert(0, static_cast<std::size_t>(digits) - number.size(), '0');
  return "video/frame_" + number + ".png";
}

ExitStatus run_video(const VideoOptions& options, Context& ctx) {
  if (options.mp4 && ctx.common.no_images) throw InputError("--mp4 needs the frames: it cannot go with --no-images");
  const bool from_file = !options.trajectory.empty();
  const Motion motion = from_file ? trajectory_motion(options.trajectory) : default_motion(options);
  const int n = static_cast<int>(motion.poses.size());
  if (!from_file && options.to == reference_pose())
    ctx.err << "note: the final pose is the reference pose, so every frame is the same picture\n";

  // Every pose is checked before anything is rendered or removed.
  for (int k = 0; k < n; ++k) {
    const PoseCheck check = check_pose(ctx.robot, motion.poses[k]);
    if (check.inside()) continue;
    if (from_file) ctx.err << options.trajectory.string() << ":" << motion.lines[k] << ": ";
    ctx.err << "frame " << k + 1 << " of " << n << ": pose " << format_vector(motion.poses[k], 4)
            << " unreachable: " << unreachable_reason(check) << "; no frames written\n";
    return ExitStatus::no_solution;
  }

  if (!ctx.common.no_images) {
    render::Renderer& r = renderer(ctx);  // before removing anything: a renderer failure keeps the old video
    remove_earlier_video(ctx.output.dir(), ctx.err);
    const bool progress = ctx.err_is_terminal;
    render::FramePipeline pipeline(r, [&ctx, n, progress](int frame, std::vector<unsigned char>&& png) {
      // Runs on the pipeline's thread; the calling thread touches neither ctx.output nor the
      // streams until finish().
      if (progress) ctx.err << "\r\033[K" << std::flush;
      ctx.output.write_file(frame_name(frame + 1, n),
                            std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
      if (progress) {
        ctx.out << std::flush;
        ctx.err << "\rframe " << frame + 1 << '/' << n << std::flush;
      }
    });
    render::SceneOptions scene;
    scene.title = motion.title;
    try {
      for (const Pose& q : motion.poses)
        pipeline.submit(ctx.robot, q, inverse_kinematics(ctx.robot, q), render::View::perspective, scene);
      pipeline.finish();
    } catch (...) {
      // Let the pipeline's thread stop writing before this one writes; the first error wins.
      try {
        pipeline.finish();
      } catch (...) {
      }
      if (progress) ctx.err << '\n';
      throw;
    }
    if (progress) ctx.err << '\n';
  }

  const bool mp4_ok = !options.mp4 || encode_mp4(options, n, ctx);
  if (ctx.common.json) {
    ctx.out << nlohmann::json{{"frames", n}, {"files", ctx.output.written()}}.dump(2) << '\n';
  } else {
    ctx.out << "Video: " << n << " frames";
    if (from_file)
      ctx.out << " of " << options.trajectory.string();
    else
      ctx.out << ", reference pose to " << format_vector(options.to, 4) << " and back";
    if (ctx.common.no_images)
      ctx.out << " (all reachable; --no-images: none written)";
    else
      ctx.out << " in " << (ctx.output.dir() / "video").string();
    ctx.out << ".\n";
    if (options.mp4 && mp4_ok)
      ctx.out << "video.mp4: " << n << " frames at " << shortest(options.fps) << " frames/s.\n";
  }
  return mp4_ok ? ExitStatus::ok : ExitStatus::write_failed;
}

}  // namespace hexaglide::app
