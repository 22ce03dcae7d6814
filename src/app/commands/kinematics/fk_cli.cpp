// `hexaglide fk --actuators Z6` (option 2) and `hexaglide fk --actuators-file FILE`.
#include <string>

#include "commands/flags.hpp"
#include "commands/kinematics/batch_fk.hpp"
#include "commands/kinematics/fk.hpp"
#include "commands/kinematics/fk_all.hpp"
#include "io/report_format.hpp"

namespace hexaglide::app {
namespace {

/// The solver's flags, shared by `fk --actuators` and `fk --actuators-file`.
struct SolverFlags {
  std::string method = "newton";
  TextFlag tolerance, max_iterations, initial_pose;
};

FkOptions solver_options(const SolverFlags& f) {
  FkOptions o;
  o.method = f.method == "seed" ? FkMethod::seed : FkMethod::newton;
  o.tolerance = number_flag(f.tolerance, o.tolerance);
  o.max_iterations = int_flag(f.max_iterations, o.max_iterations);
  o.initial_pose = pose_flag(f.initial_pose, o.initial_pose);
  return o;
}

}  // namespace

Command setup_fk(const AddSubcommand& add_subcommand) {
  struct Flags {
    TextFlag actuators;
    std::string actuators_file;
    SolverFlags solver;
    bool compare = false;
    bool all = false;
  };
  auto f = std::make_shared<Flags>();
  const FkOptions defaults;
  CLI::App* sub = add_subcommand("fk",
                                 "Option 2: the platform pose from the six actuator positions (--actuators): writes "
                                 "fk_error.png (error against iteration; also when it does not converge) and "
                                 "fk_3d.png (the robot at the solution, when it converged); or poses for a log "
                                 "of them (--actuators-file, no pictures)");
  add_text_flag(sub, "--actuators", f->actuators, "The six slider heights zb1..zb6 (mm)", "Z6");
  CLI::Option* file =
      add_text_option(sub, "--actuators-file", f->actuators_file, "CSV t,z1,...,z6: writes fk_poses.csv", "FILE");
  excludes(file, f->actuators.option);
  add_choice(sub, "--method", f->solver.method, "newton (analytic derivative) or seed (the thesis' damped iteration)",
             {"newton", "seed"});
  add_text_flag(sub, "--tolerance", f->solver.tolerance,
                "Stop when the residual norm is at most this (mm); default " + typed_number(defaults.tolerance), "MM");
  add_text_flag(sub, "--max-iterations", f->solver.max_iterations,
                "Steps allowed at the most; default " + std::to_string(defaults.max_iterations), "N");
  add_text_flag(sub, "--initial-pose", f->solver.initial_pose, "Where the iteration starts; default the reference pose",
                "POSE");
  CLI::Option* compare =
      add_switch(sub, "--compare", f->compare,
                 "Also run the other method and draw both error curves in fk_error.png (the report is --method's)");
  excludes(compare, file);
  CLI::Option* all = add_switch(sub, "--all", f->all,
                                "Every pose with these heights (every assembly mode, upside-down ones included), "
                                "proven complete by interval branch and prune: writes fk_all.png");
  excludes(all, file);
  excludes(all, compare);
  return {sub, [f](Context& ctx) {
            if (f->all) {
              if (!f->actuators.given()) throw InputError("fk --all needs --actuators Z6");
              FkAllOptions o;
              o.actuators = parsed(f->actuators, [](std::string_view t) { return parse_heights(t); });
              return run_fk_all(o, ctx);
            }
            if (!f->actuators_file.empty()) {
              FkBatchOptions o;
              o.actuators_file = f->actuators_file;
              o.solver = solver_options(f->solver);
              return run_fk_batch(o, ctx);
            }
            if (!f->actuators.given()) throw InputError("fk needs --actuators Z6 or --actuators-file FILE");
            FkCommandOptions o;
            o.actuators = parsed(f->actuators, [](std::string_view t) { return parse_heights(t); });
            o.solver = solver_options(f->solver);
            o.compare = f->compare;
            return run_fk(o, ctx);
          }};
}

}  // namespace hexaglide::app
