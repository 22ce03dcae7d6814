// Writes the pictures a developer must look at to /tmp/hexaglide_render (or argv[1]):
// both views of three poses, and a log-scale plot with two curves.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/render/renderer.hpp"

namespace hr = hexaglide::render;

namespace {

void write(const std::filesystem::path& path, const hr::Image& image) {
  const std::vector<unsigned char> png = hr::encode_png(image);
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  std::printf("Wrote %s\n", path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path dir = argc > 1 ? argv[1] : "/tmp/hexaglide_render";
  std::filesystem::create_directories(dir);
  const int width = argc > 3 ? std::stoi(argv[2]) : 1024;
  const int height = argc > 3 ? std::stoi(argv[3]) : 768;
  hr::Renderer renderer(width, height);
  const hexaglide::Robot robot;

  struct Case {
    const char* name;
    hexaglide::Pose q;
  };
  const double pi = std::numbers::pi;
  Case cases[] = {{"reference", hexaglide::Pose(0, 0, 400, 0, 0, 0)},
                  {"jacobian", hexaglide::Pose(200, 100, 400, pi / 6, 0, 0)},
                  {"tilted", hexaglide::Pose(0, 0, 500, 0.4, -0.35, 0.3)}};
  for (const Case& c : cases) {
    const hexaglide::IkResult ik = hexaglide::inverse_kinematics(robot, c.q);
    if (!ik.reachable()) {
      std::printf("%s: not reachable\n", c.name);
      return 1;
    }
    write(dir / (std::string(c.name) + "_3d.png"), renderer.draw_robot(robot, c.q, ik, hr::View::perspective));
    write(dir / (std::string(c.name) + "_top.png"), renderer.draw_robot(robot, c.q, ik, hr::View::plan));
  }

  hr::Plot plot;
  plot.title = "Forward kinematics: residual against iteration";
  plot.x_label = "iteration";
  plot.y_label = "error (mm)";
  plot.log_y = true;
  hr::Series newton{"Newton", {0, 1, 2, 3, 4, 5}, {652.05, 320.8, 34.1, 0.945, 6.6e-4, 3.0e-10}, {}, true};
  hr::Series seed{"thesis' method (step / 1.5)", {}, {}, {}, true};
  for (int k = 0; k <= 19; ++k) {
    seed.x.push_back(k);
    seed.y.push_back(652.05 / std::pow(3.0, k));
  }
  plot.series = {newton, seed};
  write(dir / "fk_error.png", renderer.draw_plot(plot));
  return 0;
}
