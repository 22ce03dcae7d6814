// `hexaglide workspace [--orientation R3] [--step MM] [--points]` (option 5).
#include "commands/flags.hpp"
#include "commands/workspace/workspace.hpp"
#include "io/report_format.hpp"

namespace hexaglide::app {

Command setup_workspace(const AddSubcommand& add_subcommand) {
  struct Flags {
    TextFlag orientation, step;
    bool points = false;
  };
  auto f = std::make_shared<Flags>();
  const WorkspaceOptions defaults;
  CLI::App* sub = add_subcommand("workspace",
                                 "Option 5: the workspace for a fixed orientation: points, volume, bounds and worst "
                                 "conditioning; writes workspace.ply (its boundary) and workspace.png");
  add_text_flag(sub, "--orientation", f->orientation, "rx, ry, rz (rad); default " + flag_value(defaults.orientation),
                "R3");
  add_text_flag(sub, "--step", f->step,
                "Grid step (mm), up to " + typed_number(kMaxWorkspaceStep) + "; default " + typed_number(defaults.step),
                "MM");
  add_switch(sub, "--points", f->points,
             "Also write workspace_points.csv (x,y,z,condition of every grid point inside)");
  return {sub, [f](Context& ctx) {
            WorkspaceOptions o;
            o.orientation = vector3_flag(f->orientation, o.orientation);
            o.step = number_flag(f->step, o.step);
            o.points = f->points;
            return run_workspace(o, ctx);
          }};
}

}  // namespace hexaglide::app
