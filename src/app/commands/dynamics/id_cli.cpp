// `hexaglide id [--trajectory FILE]` (option 8).
#include "commands/dynamics/id.hpp"
#include "commands/flags.hpp"

namespace hexaglide::app {

Command setup_id(const AddSubcommand& add_subcommand) {
  auto trajectory = std::make_shared<std::string>();
  CLI::App* sub = add_subcommand("id",
                                 "Option 8: inverse dynamics: the actuator forces for a pose trajectory: writes "
                                 "id_forces.csv and id_forces.png");
  add_text_option(sub, "--trajectory", *trajectory,
                  "Pose trajectory CSV (t,x,y,z,rx,ry,rz first); default the sample " + sample_trajectory(), "FILE");
  return {sub, [trajectory](Context& ctx) { return run_id(IdOptions{*trajectory}, ctx); }};
}

}  // namespace hexaglide::app
