// The video pipeline's speed end to end: N frames (default 120) of a moving robot at W x H
// (default 1024 x 768, 4x MSAA) rendered, encoded to PNG on the second thread and written to
// files in a directory (argv[1], created), as the app's `video` does. Prints frames/s, and the
// time of one still picture pair (both views, encoded), as the app's `draw` does.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/render/frame_pipeline.hpp"

namespace hr = hexaglide::render;
using Clock = std::chrono::steady_clock;

namespace {

void write_file(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::filesystem::rename(temporary, path);
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: render_bench DIR [FRAMES [WIDTH HEIGHT]]\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  const int frames = argc > 2 ? std::stoi(argv[2]) : 120;
  const int width = argc > 4 ? std::stoi(argv[3]) : 1024;
  const int height = argc > 4 ? std::stoi(argv[4]) : 768;
  std::filesystem::create_directories(dir);
  const hexaglide::Robot robot;

  // One still: both views, encoded and written (the app's `draw` after start-up).
  const Clock::time_point t_start = Clock::now();
  hr::Renderer renderer(width, height);
  const double t_context = seconds_since(t_start);
  const hexaglide::Pose q0 = hexaglide::reference_pose();
  const hexaglide::IkResult ik0 = hexaglide::inverse_kinematics(robot, q0);
  const Clock::time_point t_draw = Clock::now();
  write_file(dir / "draw_3d.png", hr::encode_png(renderer.draw_robot(robot, q0, ik0, hr::View::perspective)));
  write_file(dir / "draw_top.png", hr::encode_png(renderer.draw_robot(robot, q0, ik0, hr::View::plan)));
  const double t_still = seconds_since(t_draw);

  // The video: reference pose -> a tilted pose -> back, zero velocity at the ends and the turn.
  hexaglide::Pose q1;
  q1 << 120, -80, 520, 0.25, -0.2, 0.3;
  std::size_t bytes = 0;
  const Clock::time_point t_video = Clock::now();
  {
    hr::FramePipeline pipeline(renderer, [&](int frame, const hr::Image&, std::vector<unsigned char>&& png) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", frame + 1);
      write_file(dir / name, png);
      bytes += png.size();
    });
    for (int k = 0; k < frames; ++k) {
      const double phase = frames > 1 ? static_cast<double>(k) / (frames - 1) : 0.0;
      const double s = 0.5 - 0.5 * std::cos(2.0 * M_PI * phase);  // 0 -> 1 -> 0, smooth
      const hexaglide::Pose q(q0 + s * (q1 - q0));
      pipeline.submit(robot, q, hexaglide::inverse_kinematics(robot, q), hr::View::perspective);
    }
    pipeline.finish();
  }
  const double t_frames = seconds_since(t_video);

  // Where the time goes: the two stages alone, on one thread.
  const int probes = 10;
  double t_render = 0, t_encode = 0;
  for (int k = 0; k < probes; ++k) {
    Clock::time_point t = Clock::now();
    const hr::Image image =
        renderer.draw_robot(robot, q1, hexaglide::inverse_kinematics(robot, q1), hr::View::perspective);
    t_render += seconds_since(t);
    t = Clock::now();
    const std::vector<unsigned char> png = hr::encode_png(image);
    t_encode += seconds_since(t);
  }

  std::printf("context and buffers: %.3f s\n", t_context);
  std::printf("stages alone: draw_robot %.1f ms, encode_png %.1f ms\n", 1e3 * t_render / probes,
              1e3 * t_encode / probes);
  std::printf("one draw (both views, %dx%d, encoded and written): %.3f s\n", width, height, t_still);
  std::printf("video: %d frames %dx%d in %.3f s: %.1f frames/s (%.0f kB per frame)\n", frames, width, height, t_frames,
              frames / t_frames, bytes / 1024.0 / std::max(frames, 1));
  return 0;
}
