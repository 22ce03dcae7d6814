// `hexaglide identify --log FILE | --plan T | --simulate TRUE_ROBOT --trajectory FILE`.
#include <memory>

#include "commands/flags.hpp"
#include "commands/identification/identify.hpp"
#include "input/values.hpp"
#include "io/report_format.hpp"

namespace hexaglide::app {

Command setup_identify(const AddSubcommand& add_subcommand) {
  struct Flags {
    std::string log, validate, simulate, trajectory, parameters;
    TextFlag cutoff, plan, harmonics, evaluations, noise, seed;
  };
  auto flags = std::make_shared<Flags>();
  CLI::App* sub = add_subcommand(
      "identify",
      "The masses and friction of the robot from a logged motion (t, slider readings z1..z6 and forces f1..f6): "
      "writes identified_robot.json (the robot file with its dynamics filled in), identification.csv and "
      "identification.png. --plan T: an excitation trajectory of T seconds worth logging (excitation.csv); "
      "--simulate TRUE_ROBOT --trajectory FILE: the log that robot would give along a pose trajectory (log.csv)");
  CLI::Option* log = add_text_option(sub, "--log", flags->log,
                                     "Log CSV t,z1,...,z6,f1,...,f6 (s, mm, N; forces as id gives them), t evenly "
                                     "spaced to 1%",
                                     "FILE");
  needs(add_text_option(sub, "--parameters", flags->parameters,
                        "Parameters to identify: groups (platform, platform.mass, platform.first_moment, "
                        "platform.inertia, slider_mass, bar_mass, viscous_friction, coulomb_friction, friction, "
                        "legs.3) and names (legs.3.slider_mass, platform.inertia.xy), comma-separated; default: "
                        "all 34",
                        "LIST"),
        log);
  add_text_flag(sub, "--cutoff", flags->cutoff,
                "With --log: the cut-off of the readings' zero-phase low-pass filter, above 0 and below half the "
                "log's rate (Hz; default " +
                    typed_number(kDefaultReadingCutoff) + ")",
                "HZ");
  needs(flags->cutoff.option, log);
  needs(add_text_option(sub, "--validate", flags->validate, "A log to check the identified robot's forces on", "FILE"),
        log);
  add_text_flag(sub, "--plan", flags->plan,
                "Plan an excitation trajectory of T seconds (above 0, at most " + typed_number(kMaxExcitationDuration) +
                    ") within the robot's limits: writes excitation.csv",
                "T");
  add_text_flag(sub, "--harmonics", flags->harmonics,
                "With --plan: the harmonics of each coordinate's Fourier series, 2 to " +
                    std::to_string(kMaxExcitationHarmonics) + " (default " +
                    std::to_string(kDefaultExcitationHarmonics) + ")",
                "K");
  needs(flags->harmonics.option, flags->plan.option);
  add_text_flag(sub, "--evaluations", flags->evaluations,
                "With --plan: the most candidate series the search judges, 1 to " +
                    std::to_string(kMaxExcitationEvaluations) + " (about 10 ms each; default " +
                    std::to_string(ExcitationOptions{}.max_evaluations) + "): fewer plan faster and worse",
                "N");
  needs(flags->evaluations.option, flags->plan.option);
  CLI::Option* simulate = add_text_option(
      sub, "--simulate", flags->simulate,
      "A true robot file: write the log it would give along --trajectory (log.csv; readings to the encoders' "
      "1 um)",
      "TRUE_ROBOT");
  needs(add_text_option(sub, "--trajectory", flags->trajectory,
                        "With --simulate: the pose trajectory (CSV starting t,x,y,z,rx,ry,rz)", "FILE"),
        simulate);
  add_text_flag(sub, "--noise", flags->noise, "With --simulate: the forces' standard deviation (N, default 0)", "N");
  needs(flags->noise.option, simulate);
  add_text_flag(sub, "--seed", flags->seed, "With --simulate, --plan: the random seed (default 1)", "S");
  return {sub, [flags](Context& ctx) {
            IdentifyOptions o;
            o.log = flags->log;
            o.validate = flags->validate;
            o.parameters = flags->parameters;
            o.cutoff = number_flag(flags->cutoff, o.cutoff);
            if (flags->plan.given()) o.plan = number_flag(flags->plan, 0.0);
            o.harmonics = int_flag(flags->harmonics, o.harmonics);
            o.evaluations = int_flag(flags->evaluations, o.evaluations);
            o.simulate = flags->simulate;
            o.trajectory = flags->trajectory;
            o.noise = number_flag(flags->noise, o.noise);
            o.seed = seed_flag(flags->seed, o.seed);
            if (const auto error = find_identify_error(o)) throw InputError(*error);
            return run_identify(o, ctx);
          }};
}

}  // namespace hexaglide::app
