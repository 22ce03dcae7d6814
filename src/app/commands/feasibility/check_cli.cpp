// `hexaglide check --trajectory FILE [--retime]`.
#include <CLI/CLI.hpp>

#include "commands/feasibility/check.hpp"
#include "commands/flags.hpp"

namespace hexaglide::app {

Command setup_check(const AddSubcommand& add_subcommand) {
  auto options = std::make_shared<CheckOptions>();
  auto trajectory = std::make_shared<std::string>();
  CLI::App* sub =
      add_subcommand("check",
                     "A pose trajectory against the robot's limits (workspace, conditioning, slider "
                     "speed, acceleration and force, joint angles, collisions) at every row and every "
                     "1 ms between: writes check.csv and check.png. A verdict, feasible or not, is status 0");
  require(add_text_option(sub, "--trajectory", *trajectory, "Pose trajectory CSV (t,x,y,z,rx,ry,rz first)", "FILE"));
  sub->add_flag("--retime", options->retime,
                "Also the fastest motion along the same path within the speed, acceleration and force limits, "
                "from rest to rest: writes retimed.csv and check_retime.png");
  return {sub, [options, trajectory](Context& ctx) {
            CheckOptions o = *options;
            o.trajectory = *trajectory;
            return run_check(o, ctx);
          }};
}

}  // namespace hexaglide::app
