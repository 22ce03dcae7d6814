#include "commands/kinematics/draw.hpp"

#include <ostream>
#include <string>
#include <string_view>

#include "hexaglide/render/frame_pipeline.hpp"
#include "hexaglide/workspace/pose_check.hpp"
#include "io/report_format.hpp"
#include "output/pictures.hpp"

namespace hexaglide::app {

ExitStatus run_draw(const DrawOptions& options, Context& ctx) {
  const PoseCheck check = check_pose(ctx.robot, options.pose);
  if (!check.inside()) {
    ctx.err << "Pose unreachable: " << unreachable_reason(check) << '\n';
    return ExitStatus::no_solution;
  }
  const IkResult& ik = check.ik;
  if (!ctx.common.json) {
    ctx.out << "Pose " << describe_pose(options.pose) << "\nSlider heights (mm):\n";
    for (int i = 0; i < kLegs; ++i) ctx.out << "  zb" << i + 1 << " = " << fixed(ik.z[i], 4) << '\n';
  }
  if (!ctx.common.no_images) {
    // The plan view renders while the perspective view is encoded and written.
    render::Renderer& r = renderer(ctx);
    const char* names[2] = {"draw_3d.png", "draw_top.png"};
    render::FramePipeline pipeline(
        r, [&ctx, &names](int frame, const render::Image&, std::vector<unsigned char>&& png) {
          ctx.output.write_file(names[frame], std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
        });
    const std::string pose = short_pose(options.pose);
    render::SceneOptions scene;
    scene.title = "draw: pose " + pose + ", perspective view";
    pipeline.submit(ctx.robot, options.pose, ik, render::View::perspective, scene);
    scene.title = "draw: pose " + pose + ", plan view";
    pipeline.submit(ctx.robot, options.pose, ik, render::View::plan, scene);
    pipeline.finish();
  }
  if (ctx.common.json)
    ctx.out << nlohmann::json{{"pose", to_json(options.pose)},
                              {"actuators", to_json(ik.z)},
                              {"files", ctx.output.written()}}
                   .dump(2)
            << '\n';
  return ExitStatus::ok;
}

}  // namespace hexaglide::app
