#include "commands/kinematics/video.hpp"

#include <array>
#include <ostream>
#include <vector>

#include "commands/kinematics/motion.hpp"
#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/workspace/pose_check.hpp"
#include "input/csv.hpp"
#include "output/pictures.hpp"
#include "output/report_format.hpp"

namespace hexaglide::app {
namespace fs = std::filesystem;

namespace {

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

}  // namespace

std::optional<OptionError> find_video_option_error(const VideoOptions& options) {
  if (auto e = check_count("frames", options.frames, kMinFrames, kMaxFrames)) return e;
  return check_positive("fps", options.fps, kMaxFramesPerSecond);
}

ExitStatus run_video(const VideoOptions& options, Context& ctx) {
  throw_if_invalid(find_video_option_error(options));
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
    render::SceneOptions scene;
    scene.title = motion.title;
    render::Renderer& r = renderer(ctx);
    write_frames(ctx, kVideoFrames, n, [&](int k) {
      const Pose& q = motion.poses[static_cast<std::size_t>(k)];
      return r.draw_robot(ctx.robot, q, inverse_kinematics(ctx.robot, q), render::View::perspective, scene);
    });
  }

  const bool mp4_ok = !options.mp4 || encode_mp4(ctx, kVideoFrames, n, options.fps);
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
