// `hexaglide calibrate --measurements FILE | --plan N | --simulate TRUE_ROBOT --poses FILE`.
#include <memory>

#include "commands/calibration/calibrate.hpp"
#include "commands/flags.hpp"
#include "input/values.hpp"

namespace hexaglide::app {

Command setup_calibrate(const AddSubcommand& add_subcommand) {
  struct Flags {
    std::string measurements, validate, prior, simulate, poses, parameters;
    TextFlag plan, noise, seed;
  };
  auto flags = std::make_shared<Flags>();
  CLI::App* sub = add_subcommand(
      "calibrate",
      "The robot as built from measured static poses (slider readings with the platform's pose or a target's "
      "position): writes calibrated_robot.json (the robot file with `legs` filled in), calibration.csv and "
      "calibration.png. --plan N: the poses worth measuring (calibration_poses.csv); --simulate TRUE_ROBOT "
      "--poses FILE: what an instrument would measure on that robot (measurements.csv)");
  add_text_option(sub, "--measurements", flags->measurements,
                  "Measurements CSV: z1..z6 and x,y,z,rx,ry,rz (whole poses) or target,px,py,pz (targets)", "FILE");
  add_text_option(sub, "--parameters", flags->parameters,
                  "Parameters to identify: groups (rail_point, rail_direction, bar_length, platform_joint, "
                  "encoder_offset) and names (legs.3.bar_length), comma-separated; default: every group but the "
                  "joints' z' (48)",
                  "LIST");
  add_text_flag(sub, "--noise", flags->noise,
                "The instrument's standard deviations: of each measured coordinate and angle (default "
                "0.01,5e-5)",
                "MM,RAD");
  add_text_option(sub, "--prior", flags->prior,
                  "JSON of prior standard deviations by group or name, {\"bar_length\": 0.1, ...} (mm, rad)", "FILE");
  add_text_option(sub, "--validate", flags->validate, "Measurements CSV to check the calibrated robot on", "FILE");
  add_text_flag(sub, "--plan", flags->plan, "Choose N poses worth measuring: writes calibration_poses.csv", "N");
  add_text_option(sub, "--simulate", flags->simulate,
                  "A true robot file: write the measurements an instrument would make on it (measurements.csv)",
                  "TRUE_ROBOT");
  add_text_option(sub, "--poses", flags->poses, "With --simulate: the poses (CSV starting x,y,z,rx,ry,rz)", "FILE");
  add_text_flag(sub, "--seed", flags->seed, "With --simulate, --plan: the random seed (default 1)", "SEED");
  return {sub, [flags](Context& ctx) {
            CalibrateOptions o;
            o.measurements = flags->measurements;
            o.validate = flags->validate;
            o.prior = flags->prior;
            o.simulate = flags->simulate;
            o.poses = flags->poses;
            o.parameters = flags->parameters;
            if (flags->plan.given()) o.plan = int_flag(flags->plan, 0);
            const Vector2 noise = vector2_flag(flags->noise, Vector2(o.noise.position, o.noise.angle));
            o.noise = {noise.x(), noise.y()};
            o.seed = seed_flag(flags->seed, o.seed);
            if (const auto error = find_calibrate_error(o)) throw InputError(*error);
            return run_calibrate(o, ctx);
          }};
}

}  // namespace hexaglide::app
