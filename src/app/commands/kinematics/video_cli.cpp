// `hexaglide video [--to POSE] [--frames N] [--trajectory FILE] [--fps F] [--mp4]` (option 3).
#include <string>

#include "commands/flags.hpp"
#include "commands/kinematics/video.hpp"
#include "io/report_format.hpp"

namespace hexaglide::app {

Command setup_video(const AddSubcommand& add_subcommand) {
  struct Flags {
    TextFlag to, frames, fps;
    std::string trajectory;
    bool mp4 = false, no_png = false;
  };
  auto f = std::make_shared<Flags>();
  const VideoOptions defaults;
  CLI::App* sub = add_subcommand("video",
                                 "Option 3: frames video/frame_0001.png ... of the robot moving from the reference "
                                 "pose to --to and back (or along --trajectory); the frames of an earlier video in "
                                 "the output directory are removed first");
  add_text_flag(sub, "--to", f->to, "The final pose, x,y,z,rx,ry,rz (mm, rad); default " + flag_value(defaults.to),
                "POSE");
  add_text_flag(sub, "--frames", f->frames,
                "Number of frames, " + std::to_string(kMinFrames) + " to " + std::to_string(kMaxFrames) + "; default " +
                    std::to_string(defaults.frames),
                "N");
  CLI::Option* trajectory =
      add_text_option(sub, "--trajectory", f->trajectory,
                      "A pose trajectory CSV (t,x,y,z,rx,ry,rz first) to animate instead: one frame per row", "FILE");
  excludes(trajectory, f->to.option);
  excludes(trajectory, f->frames.option);
  add_text_flag(sub, "--fps", f->fps, "Frames per second of video.mp4; default " + typed_number(defaults.fps), "F");
  add_mp4_switches(sub, f->mp4, f->no_png, "video.mp4");
  return {sub, [f](Context& ctx) {
            VideoOptions o;
            o.to = pose_flag(f->to, o.to);
            o.frames = int_flag(f->frames, o.frames);
            o.fps = number_flag(f->fps, o.fps);
            o.trajectory = f->trajectory;
            o.mp4 = f->mp4;
            o.no_png = f->no_png;
            return run_video(o, ctx);
          }};
}

}  // namespace hexaglide::app
