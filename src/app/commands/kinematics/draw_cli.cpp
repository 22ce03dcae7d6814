// `hexaglide draw [--pose POSE]` (option 1).
#include "commands/flags.hpp"
#include "commands/kinematics/draw.hpp"

namespace hexaglide::app {

Command setup_draw(const AddSubcommand& add_subcommand) {
  auto pose = std::make_shared<TextFlag>();
  CLI::App* sub = add_subcommand("draw",
                                 "Option 1: the slider heights at a pose, and draw_3d.png (perspective view) and "
                                 "draw_top.png (plan view) of the robot there");
  add_text_flag(sub, "--pose", *pose,
                "x,y,z,rx,ry,rz (mm, rad); default the reference pose " + flag_value(DrawOptions{}.pose), "POSE");
  return {sub, [pose](Context& ctx) {
            DrawOptions o;
            o.pose = pose_flag(*pose, o.pose);
            return run_draw(o, ctx);
          }};
}

}  // namespace hexaglide::app
