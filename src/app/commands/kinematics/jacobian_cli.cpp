// `hexaglide jacobian [--pose POSE]` (option 4).
#include "commands/flags.hpp"
#include "commands/kinematics/jacobian.hpp"

namespace hexaglide::app {

Command setup_jacobian(const AddSubcommand& add_subcommand) {
  auto pose = std::make_shared<TextFlag>();
  CLI::App* sub = add_subcommand("jacobian", "Option 4: the Jacobian matrix Jac at a pose");
  add_text_flag(sub, "--pose", *pose,
                "x,y,z,rx,ry,rz (mm, rad); default the reference pose " + flag_value(JacobianOptions{}.pose), "POSE");
  return {sub, [pose](Context& ctx) {
            JacobianOptions o;
            o.pose = pose_flag(*pose, o.pose);
            return run_jacobian(o, ctx);
          }};
}

}  // namespace hexaglide::app
