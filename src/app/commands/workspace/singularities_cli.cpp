// `hexaglide singularities [--max-angle RAD] [--step MM]`.
#include "commands/flags.hpp"
#include "commands/workspace/singularities.hpp"
#include "commands/workspace/workspace.hpp"
#include "io/report_format.hpp"

namespace hexaglide::app {

Command setup_singularities(const AddSubcommand& add_subcommand) {
  struct Flags {
    TextFlag max_angle, step;
  };
  auto f = std::make_shared<Flags>();
  const SingularityScanOptions defaults;
  CLI::App* sub = add_subcommand(
      "singularities",
      "The pose nearest to a direct singularity over the workspace and every orientation with a rotation up to "
      "--max-angle about any axis (sampled, then refined): checks the thesis' claim that none is met within pi/6");
  add_text_flag(sub, "--max-angle", f->max_angle,
                "The largest rotation angle, in (0, " + typed_angle(kMaxScanAngle) + "]; default " +
                    typed_angle(defaults.max_angle),
                "RAD");
  add_text_flag(sub, "--step", f->step,
                "Grid step of the positions (mm), up to " + typed_number(kMaxWorkspaceStep) + "; default " +
                    typed_number(defaults.step),
                "MM");
  return {sub, [f](Context& ctx) {
            SingularitiesOptions o;
            o.scan.max_angle = number_flag(f->max_angle, o.scan.max_angle);
            o.scan.step = number_flag(f->step, o.scan.step);
            return run_singularities(o, ctx);
          }};
}

}  // namespace hexaglide::app
