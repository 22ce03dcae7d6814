#include "commands/kinematics/video.hpp"

#include <array>
#include <ostream>
#include <vector>

#include "commands/kinematics/motion.hpp"
#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/workspace/pose_check.hpp"
#include "input/timed_rows.hpp"
#include "io/report_format.hpp"
#include "output/pictures.hpp"

namespace hexaglide::app {
namespace fs = std::filesystem;

namespace {

/// The poses to animate, one per frame.
struct Motion {
  std::vector<Pose> poses;
  std::string title;  ///< the frames' title
};

Motion default_motion(const VideoOptions& options) {
  Motion m;
  m.poses.reserve(static_cast<std::size_t>(options.frames));
  for (int k = 0; k < options.frames; ++k)
    m.poses.push_back(there_and_back(reference_pose(), options.to, frame_phase(k, options.frames)));
  m.title = "video: reference pose to " + short_pose(options.to) + " and back";
  return m;
}

Motion trajectory_motion(const PoseTrajectory& trajectory) {
  Motion m;
  m.poses = trajectory.q;
  m.title = "video: " + trajectory.file.filename().string();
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
  if (!from_file && options.to == reference_pose())
    ctx.err << "note: the final pose is the reference pose, so every frame is the same picture\n";
  // Every pose is checked before anything is rendered or removed.
  Motion motion;
  if (from_file) {
    const PoseTrajectory trajectory = read_pose_trajectory(
        options.trajectory,
        {.max_rows = static_cast<std::size_t>(kMaxFrames),
         .max_why = ": a video has at most that many frames (cut the file or take every k-th row)"});
    if (const auto unreachable = find_unreachable_pose(ctx.robot, trajectory)) {
      ctx.err << *unreachable << '\n';
      return ExitStatus::no_solution;
    }
    motion = trajectory_motion(trajectory);
  } else {
    motion = default_motion(options);
    for (std::size_t k = 0; k < motion.poses.size(); ++k) {
      const PoseCheck check = check_pose(ctx.robot, motion.poses[k]);
      if (check.inside()) continue;
      ctx.err << "frame " << k + 1 << " of " << motion.poses.size() << ": pose " << format_vector(motion.poses[k], 4)
              << " unreachable: " << unreachable_reason(check) << "; no frames written\n";
      return ExitStatus::no_solution;
    }
  }
  const int n = static_cast<int>(motion.poses.size());

  bool mp4_ok = true;
  if (!ctx.common.no_images) {
    render::SceneOptions scene;
    scene.title = motion.title;
    render::Renderer& r = renderer(ctx);
    mp4_ok = write_frames(ctx, kVideoFrames, n,
                          [&](int k) {
                            const Pose& q = motion.poses[static_cast<std::size_t>(k)];
                            return r.draw_robot(ctx.robot, q, inverse_kinematics(ctx.robot, q),
                                                render::View::perspective, scene);
                          },
                          {.png = !options.no_png, .mp4 = options.mp4, .fps = options.fps});
  }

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
    else if (options.no_png)
      ctx.out << " (--no-png: video.mp4 only)";
    else
      ctx.out << " in " << (ctx.output.dir() / "video").string();
    ctx.out << ".\n";
    if (options.mp4 && mp4_ok)
      ctx.out << "video.mp4: " << n << " frames at " << shortest(options.fps) << " frames/s.\n";
  }
  return mp4_ok ? ExitStatus::ok : ExitStatus::write_failed;
}

}  // namespace hexaglide::app
