// `hexaglide accuracy --tolerances FILE [--orientation R3] [--step MM]`.
#include "commands/calibration/accuracy.hpp"
#include "commands/flags.hpp"
#include "commands/workspace/workspace.hpp"
#include "io/report_format.hpp"

namespace hexaglide::app {

Command setup_accuracy(const AddSubcommand& add_subcommand) {
  struct Flags {
    std::string tolerances;
    TextFlag orientation, step;
  };
  auto f = std::make_shared<Flags>();
  const AccuracyOptions defaults;
  CLI::App* sub = add_subcommand(
      "accuracy",
      "The pose error that the tolerances of manufacture buy: its RMS and worst (3 sigma along the worst direction) "
      "over the workspace for a fixed orientation, the parameters that dominate it and a Monte Carlo check of the "
      "linear model; writes accuracy.csv and accuracy.png");
  require(add_text_option(sub, "--tolerances", f->tolerances,
                          "Standard deviations (JSON) by group or by name, e.g. {\"bar_length\": 0.05, "
                          "\"rail_point\": 0.1, \"legs.3.bar_length\": 0.2} (mm; rad for rail_direction)",
                          "FILE"));
  add_text_flag(sub, "--orientation", f->orientation, "rx, ry, rz (rad); default " + flag_value(defaults.orientation),
                "R3");
  add_text_flag(sub, "--step", f->step,
                "Grid step (mm), up to " + typed_number(kMaxWorkspaceStep) + "; default " + typed_number(defaults.step),
                "MM");
  return {sub, [f](Context& ctx) {
            AccuracyOptions o;
            o.tolerances = f->tolerances;
            o.orientation = vector3_flag(f->orientation, o.orientation);
            o.step = number_flag(f->step, o.step);
            return run_accuracy(o, ctx);
          }};
}

}  // namespace hexaglide::app
