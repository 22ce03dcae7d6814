#include "commands/identification/identify.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ostream>
#include <stdexcept>

#include "commands/dynamics/id.hpp"
#include "commands/identification/identification_output.hpp"
#include "commands/identification/log_file.hpp"
#include "hexaglide/identification/identification.hpp"
#include "hexaglide/identification/log_simulation.hpp"
#include "input/timed_rows.hpp"
#include "io/parameter_list.hpp"
#include "io/report_format.hpp"
#include "io/robot_file.hpp"
#include "output/pictures.hpp"
#include "output/progress_line.hpp"

namespace hexaglide::app {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The log's motion (filter, forward kinematics, derivatives) or the status its fault is
/// (docs/interface.md "Exit status"): readings without a pose are no solution (status 1, said
/// on ctx.err, returned), every other fault bad input.
std::optional<LoggedMotion> motion_of(const Robot& robot, const LogFile& log, double cutoff, Context& ctx) {
  LogMotionResult r = logged_motion(robot, log.t, log.z, cutoff);
  switch (r.status) {
    case LogMotionStatus::done: return std::move(r.motion);
    case LogMotionStatus::no_pose:
      ctx.err << log.where(r.sample) << r.message << "; nothing written\n";
      return std::nullopt;
    case LogMotionStatus::bad_cutoff:
      throw InputError("--cutoff " + shortest(cutoff) + " Hz for " + log.file.string() + ": " + r.message);
    default: throw InputError(log.where(r.sample) + r.message);
  }
}

std::string unit_of(const BaseParameter& b) { return std::string(dynamic_parameter_unit(b.terms.front().first)); }

/// Text padded with spaces to `width` (at least one space after it).
std::string padded(std::string text, std::size_t width) {
  text.resize(std::max(text.size() + 1, width), ' ');
  return text;
}

/// Per leg, the RMS of measured minus predicted forces (N).
Vector6 leg_rms(const std::vector<Vector6>& measured, const std::vector<Vector6>& predicted) {
  Vector6 sum = Vector6::Zero();
  for (std::size_t k = 0; k < measured.size(); ++k) sum += (measured[k] - predicted[k]).cwiseAbs2();
  return (sum / static_cast<double>(measured.size())).cwiseSqrt();
}

/// The report's account of what the motion determines: the log, the base parameters with
/// their standard deviations and units, and the parameters it cannot determine separately.
void print_parameters(std::ostream& out, const LogFile& log, double cutoff, const IdentificationResult& result,
                      const std::vector<int>& parameters, double seconds) {
  const double duration = log.t.back() - log.t.front();
  out << "Identification from " << log.t.size() << " samples of " << log.file.string() << " ("
      << significant(duration, 4) << " s at " << rate_text(duration / static_cast<double>(log.t.size() - 1))
      << "), the readings filtered at " << shortest(cutoff) << " Hz: " << parameters.size() << " parameters, "
      << result.base.size() << " base parameters, " << fixed(seconds, 3) << " s.\n"
      << "Condition number of the stacked base regressor (columns scaled): " << significant(result.condition_number, 4)
      << ".\n";
  std::size_t width = 30;
  for (const BaseParameter& b : result.base) width = std::max(width, b.name.size() + 2);
  out << padded("base parameter", width) << padded("identified", 16) << padded("sd", 12) << "unit\n";
  for (const BaseParameter& b : result.base)
    out << padded(b.name, width) << padded(significant(b.identified, 6), 16) << padded(significant(b.sd, 3), 12)
        << unit_of(b) << '\n';
  const auto names = [&out](const std::vector<int>& indices) {
    for (std::size_t k = 0; k < indices.size(); ++k) out << (k == 0 ? "" : ", ") << dynamic_parameter_name(indices[k]);
  };
  if (result.not_separable.empty() && result.not_determined.empty())
    out << "This motion determines every parameter identified separately.\n";
  if (!result.not_separable.empty()) {
    out << "This motion cannot determine separately: ";
    names(result.not_separable);
    out << "; they are held at the robot file's values and folded into the combinations above.\n";
  }
  if (!result.not_determined.empty()) {
    out << "This motion excites too little to determine: ";
    names(result.not_determined);
    out << "; they are held at the robot file's values (docs/identification.md).\n";
  }
  if (static_cast<int>(parameters.size()) < kDynamicParameters)
    out << "The other " << kDynamicParameters - static_cast<int>(parameters.size())
        << " parameters (not in --parameters) are held at the robot file's values.\n";
}

ExitStatus run_plan(const IdentifyOptions& options, Context& ctx) {
  const auto start = std::chrono::steady_clock::now();
  ExcitationOptions eo;
  eo.duration = *options.plan;
  eo.harmonics = options.harmonics;
  eo.seed = options.seed;
  eo.max_evaluations = options.evaluations;
  const ExcitationPlan plan = [&] {
    ProgressLine line(ctx);  // erased before the report
    return plan_excitation(ctx.robot, eo, line.sink());
  }();
  if (!plan.found) {
    ctx.err << "identify --plan " << shortest(eo.duration) << ": " << plan.message << "; nothing written\n";
    return ExitStatus::no_solution;
  }
  AtomicFile file = ctx.output.open("excitation.csv");
  BufferedWriter csv(file);
  for (std::size_t c = 0; c < kPoseColumns.size(); ++c) {
    csv.put(kPoseColumns[c]);
    csv.put(c + 1 < kPoseColumns.size() ? ',' : '\n');
  }
  for (std::size_t k = 0; k < plan.t.size(); ++k) {
    csv.put(plan.t[k]);
    for (int c = 0; c < 6; ++c) {
      csv.put(',');
      csv.put(plan.q[k][c]);
    }
    csv.put('\n');
  }
  csv.flush();
  file.commit();
  const double seconds = seconds_since(start);
  if (ctx.common.json) {
    ctx.out << nlohmann::json{{"condition_number", finite_or_null(plan.condition_number)},
                              {"feasible", plan.feasible},
                              {"files", ctx.output.written()}}
                   .dump(2)
            << '\n';
    return ExitStatus::ok;
  }
  const int periods = static_cast<int>(std::lround(eo.duration / plan.period));
  ctx.out << "Excitation plan: " << shortest(eo.duration) << " s (" << periods
          << (periods == 1 ? " period" : " periods") << " of " << significant(plan.period, 4) << " s, " << eo.harmonics
          << " harmonics, up to " << significant(eo.harmonics / plan.period, 3) << " Hz) at "
          << rate_text(1.0 / eo.rate) << ", " << plan.t.size() << " poses, at rest at the reference pose at both ends; "
          << plan.evaluations << " candidates judged in " << fixed(seconds, 2) << " s.\n"
          << "Condition number of the stacked base regressor (all " << kDynamicParameters
          << " parameters, columns scaled): " << significant(plan.condition_number, 4) << ".\n"
          << "The check of the robot's limits (as `hexaglide check --trajectory` does): "
          << (plan.feasible ? "feasible" : "NOT feasible") << ".\n";
  return ExitStatus::ok;
}

ExitStatus run_simulate(const IdentifyOptions& options, Context& ctx) {
  const Robot truth = load_robot(options.simulate);
  const PoseTrajectory tr = read_id_trajectory(options.trajectory);
  // A pose the true robot cannot reach, or at a direct singularity where no force holds the
  // platform: no solution, as id says it (docs/interface.md "Exit status").
  if (auto unreachable = find_unreachable_pose(truth, tr, {.reject_singular = true, .min_bar_angle = 0.0})) {
    ctx.err << *unreachable << '\n';
    return ExitStatus::no_solution;
  }
  LogSimulationOptions so;
  so.force_noise = options.noise;
  so.seed = options.seed;
  const LogSimulation sim = simulate_log(truth, tr.t, tr.q, so);
  if (!sim.done) {
    ctx.err << options.trajectory.string() << ":" << tr.lines[static_cast<std::size_t>(sim.sample)]
            << ": no forces on the true robot: " << sim.message << "; nothing written\n";
    return ExitStatus::no_solution;
  }
  AtomicFile file = ctx.output.open("log.csv");
  write_log(file, sim.rows);
  if (ctx.common.json) {
    ctx.out << nlohmann::json{{"samples", sim.rows.size()}, {"files", ctx.output.written()}}.dump(2) << '\n';
  } else {
    ctx.out << "Simulated a log of " << sim.rows.size() << " samples of " << options.trajectory.string() << " on "
            << options.simulate.string() << ": readings to " << shortest(so.resolution) << " mm, forces with noise "
            << shortest(options.noise) << " N (seed " << options.seed << ").\n";
  }
  return ExitStatus::ok;
}

ExitStatus run_fit(const IdentifyOptions& options, Context& ctx) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<int> parameters =
      options.parameters.empty() ? all_dynamic_parameters() : parse_dynamic_parameter_list(options.parameters);
  const LogFile log = read_log(options.log);
  std::optional<LogFile> validation;
  if (!options.validate.empty()) validation = read_log(options.validate);
  const std::optional<LoggedMotion> motion = motion_of(ctx.robot, log, options.cutoff, ctx);
  if (!motion) return ExitStatus::no_solution;
  std::optional<LoggedMotion> validation_motion;
  if (validation) {
    validation_motion = motion_of(ctx.robot, *validation, options.cutoff, ctx);
    if (!validation_motion) return ExitStatus::no_solution;
  }
  IdentificationOptions io;
  io.parameters = parameters;
  const IdentificationResult result = identify_dynamics(ctx.robot, *motion, log.forces, io);
  switch (result.status) {
    case IdentificationStatus::solved: break;
    case IdentificationStatus::singular_pose:
      ctx.err << log.where(result.sample) << result.message << "; nothing written\n";
      return ExitStatus::no_solution;
    case IdentificationStatus::no_robot:
      // What the motion determines is said all the same: a motion that excites too little
      // gives such values.
      if (!ctx.common.json) print_parameters(ctx.out, log, options.cutoff, result, parameters, seconds_since(start));
      ctx.err << options.log.string() << ": " << result.message
              << "; nothing written (a motion that excites the parameters too little gives such values: log an "
                 "excitation planned by identify --plan, or identify fewer with --parameters)\n";
      return ExitStatus::no_solution;
    default: throw InputError(log.where(result.sample) + result.message);
  }
  const Robot identified(result.identified_robot);
  // The identified robot predicts the forces by inverse dynamics where the regressor was
  // defined (the same poses, the same model: the core's regressor is tested against it).
  const auto predict = [&](const LoggedMotion& m, const LogFile& file) {
    int sample = -1;
    std::optional<std::vector<Vector6>> f = predicted_forces(identified, m, &sample);
    if (!f) throw std::logic_error(file.where(sample) + "no forces where the regressor was defined");
    return std::move(*f);
  };
  const std::vector<Vector6> predicted = predict(*motion, log);
  std::optional<double> validation_rms;
  if (validation) validation_rms = force_rms(validation->forces, predict(*validation_motion, *validation));
  // The picture first: a renderer that cannot be made (status 3) leaves no other file written.
  std::optional<render::Image> picture;
  if (!ctx.common.no_images)
    picture = renderer(ctx).draw_plot_with_panels(identification_figure(ctx.robot, result, log, predicted));
  ctx.output.write_file("identified_robot.json", identified_robot_json(ctx.common.robot_file, result.identified_robot));
  ctx.output.write_file("identification.csv", identification_csv(result));
  if (picture) write_png(ctx, "identification.png", *picture);
  const double seconds = seconds_since(start);

  if (ctx.common.json) {
    nlohmann::json base = nlohmann::json::array();
    for (const BaseParameter& b : result.base)
      base.push_back({{"name", b.name}, {"identified", b.identified}, {"sd", b.sd}});
    nlohmann::json not_separable = nlohmann::json::array(), not_determined = nlohmann::json::array();
    for (const int j : result.not_separable) not_separable.push_back(dynamic_parameter_name(j));
    for (const int j : result.not_determined) not_determined.push_back(dynamic_parameter_name(j));
    const nlohmann::json validation_json = validation_rms ? nlohmann::json(*validation_rms) : nlohmann::json(nullptr);
    ctx.out << nlohmann::json{{"samples", result.samples},
                              {"parameters", base},
                              {"not_separable", not_separable},
                              {"not_determined", not_determined},
                              {"force_rms", {{"residual", result.residual_rms}, {"validation", validation_json}}},
                              {"condition_number", finite_or_null(result.condition_number)},
                              {"seconds", seconds},
                              {"files", ctx.output.written()}}
                   .dump(2)
            << '\n';
    return ExitStatus::ok;
  }
  std::ostream& out = ctx.out;
  print_parameters(out, log, options.cutoff, result, parameters, seconds);
  const Vector6 rms = leg_rms(log.forces, predicted);
  out << "Force residual RMS " << significant(result.residual_rms, 4)
      << " N; per leg, the residual against the noise estimated from it (N):\n"
      << "leg  residual RMS  noise sd\n";
  for (int i = 0; i < kLegs; ++i)
    out << padded("  " + std::to_string(i + 1), 5) << padded(significant(rms[i], 4), 14)
        << significant(result.force_sd[i], 4) << '\n';
  if (validation_rms)
    out << "Validation force RMS (" << options.validate.string() << ", " << validation->t.size()
        << " samples): " << significant(*validation_rms, 4) << " N.\n";
  return ExitStatus::ok;
}

}  // namespace

std::optional<std::string> find_identify_error(const IdentifyOptions& options) {
  const int modes = (options.log.empty() ? 0 : 1) + (options.plan ? 1 : 0) + (options.simulate.empty() ? 0 : 1);
  if (modes != 1) return "identify: give one of --log FILE, --plan T, --simulate TRUE_ROBOT";
  if (!options.simulate.empty() && options.trajectory.empty()) return "identify --simulate: give --trajectory FILE";
  if (options.simulate.empty() && !options.trajectory.empty()) return "identify: --trajectory goes with --simulate";
  if (options.log.empty() && (!options.validate.empty() || !options.parameters.empty()))
    return "identify: --validate and --parameters go with --log";
  if (options.plan && !(*options.plan > 0.0 && *options.plan <= kMaxExcitationDuration))
    return "--plan: expected a duration above 0 and at most " + shortest(kMaxExcitationDuration) + " s, got " +
           shortest(*options.plan);
  if (options.harmonics < 2 || options.harmonics > kMaxExcitationHarmonics)
    return "--harmonics: expected 2 to " + std::to_string(kMaxExcitationHarmonics) + ", got " +
           std::to_string(options.harmonics);
  if (options.evaluations < 1 || options.evaluations > kMaxExcitationEvaluations)
    return "--evaluations: expected 1 to " + std::to_string(kMaxExcitationEvaluations) + ", got " +
           std::to_string(options.evaluations);
  if (!(options.noise >= 0.0 && std::isfinite(options.noise)))
    return "--noise: the forces' standard deviation must be finite and at least 0 (N), got " + shortest(options.noise);
  if (!(options.cutoff > 0.0 && std::isfinite(options.cutoff)))
    return "--cutoff: expected a frequency above 0 (Hz), got " + shortest(options.cutoff);
  return std::nullopt;
}

ExitStatus run_identify(const IdentifyOptions& options, Context& ctx) {
  if (options.plan) return run_plan(options, ctx);
  if (!options.simulate.empty()) return run_simulate(options, ctx);
  return run_fit(options, ctx);
}

}  // namespace hexaglide::app
