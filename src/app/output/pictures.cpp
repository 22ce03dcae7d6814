#include "output/pictures.hpp"

#include <string_view>

#include "exit_status.hpp"
#include "hexaglide/render/image.hpp"
#include "io/report_format.hpp"

namespace hexaglide::app {

render::Renderer& renderer(Context& ctx) {
  // A RenderError (no off-screen context) reaches the one guard in exit_status.cpp.
  if (!ctx.renderer_slot) ctx.renderer_slot = std::make_shared<render::Renderer>(ctx.common.width, ctx.common.height);
  return *ctx.renderer_slot;
}

std::string short_pose(const Pose& q) {
  std::string s = "(";
  for (int k = 0; k < 6; ++k) {
    s += rounded(q[k], k < 3 ? 2 : 4);
    s += k == 2 ? " mm; " : k < 5 ? ", " : " rad)";
  }
  return s;
}

std::string short_heights(const Vector6& z) {
  std::string s = "(";
  for (int k = 0; k < 6; ++k) (s += rounded(z[k], 2)) += k < 5 ? ", " : " mm)";
  return s;
}

void write_robot_picture(Context& ctx, const std::string& name, const Pose& q, const IkResult& ik, render::View view,
                         const std::string& title) {
  render::SceneOptions options;
  options.title = title;
  render::Renderer& r = renderer(ctx);
  write_png(ctx, name, r.draw_robot(ctx.robot, q, ik, view, options));
}

void write_png(Context& ctx, const std::string& name, const render::Image& image) {
  const std::vector<unsigned char> png = render::encode_png(image);
  ctx.output.write_file(name, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace hexaglide::app
