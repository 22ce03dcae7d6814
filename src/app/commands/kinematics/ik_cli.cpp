// `hexaglide ik --trajectory FILE`.
#include "commands/flags.hpp"
#include "commands/kinematics/batch_ik.hpp"

namespace hexaglide::app {

Command setup_ik(const AddSubcommand& add_subcommand) {
  auto trajectory = std::make_shared<std::string>();
  CLI::App* sub = add_subcommand("ik", "Slider heights for a pose trajectory: writes ik_actuators.csv");
  require(add_text_option(sub, "--trajectory", *trajectory, "CSV starting with t,x,y,z,rx,ry,rz (s, mm, rad)", "FILE"));
  return {sub, [trajectory](Context& ctx) { return run_ik_batch(IkBatchOptions{*trajectory}, ctx); }};
}

}  // namespace hexaglide::app
