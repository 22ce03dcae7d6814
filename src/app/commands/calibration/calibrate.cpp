#include "commands/calibration/calibrate.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <ostream>
#include <sstream>

#include "commands/calibration/calibration_output.hpp"
#include "commands/calibration/measurement_file.hpp"
#include "hexaglide/calibration/calibration_plan.hpp"
#include "io/parameter_list.hpp"
#include "io/report_format.hpp"
#include "io/robot_file.hpp"
#include "output/pictures.hpp"

namespace hexaglide::app {
namespace {

/// The most poses --plan chooses (each a row of the information; 50 take a few seconds).
constexpr int kMaxPlannedPoses = 10000;

std::string noise_text(const MeasurementNoise& noise) {
  return shortest(noise.position) + " mm, " + shortest(noise.angle) + " rad";
}

std::vector<GeometryParameter> chosen_parameters(const CalibrateOptions& options) {
  return options.parameters.empty() ? default_calibration_parameters() : parse_parameter_list(options.parameters);
}

/// --prior FILE: {group or name: sd}; a name wins over its group. +infinity: no prior.
std::vector<double> read_prior(const std::filesystem::path& file, const std::vector<GeometryParameter>& parameters) {
  std::vector<double> sd(parameters.size(), std::numeric_limits<double>::infinity());
  if (file.empty()) return sd;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("--prior: cannot read '" + file.string() + "'");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file.string() + ": not JSON: " + e.what());
  }
  if (!root.is_object()) throw InputError(file.string() + ": expected an object {\"bar_length\": 0.1, ...}");
  // Groups first, then names: a name wins over its group.
  for (const bool names : {false, true})
    for (const auto& [key, value] : root.items()) {
      if (!value.is_number() || !(value.get<double>() > 0.0) || !std::isfinite(value.get<double>()))
        throw InputError(file.string() + ": " + key + ": a standard deviation is a finite number above 0");
      const std::optional<GeometryGroup> group = group_named(key);
      const std::optional<GeometryParameter> single = parameter_named(key);
      if (!group && !single)
        throw InputError(file.string() + ": " + key +
                         ": not a parameter group or name (e.g. bar_length, legs.3.bar_length)");
      for (std::size_t j = 0; j < parameters.size(); ++j)
        if (names ? (single && parameters[j] == *single) : (group && parameters[j].group == *group))
          sd[j] = value.get<double>();
    }
  return sd;
}

/// "FILE:LINE: " of measurement m.
std::string where(const MeasurementFile& f, int m) {
  return f.file.string() + ":" + std::to_string(f.lines[static_cast<std::size_t>(m)]) + ": ";
}

ExitStatus run_plan(const CalibrateOptions& options, Context& ctx) {
  if (*options.plan < 1 || *options.plan > kMaxPlannedPoses)
    throw InputError("--plan: expected 1 to " + std::to_string(kMaxPlannedPoses) + " poses, got " +
                     std::to_string(*options.plan));
  const auto start = std::chrono::steady_clock::now();
  CalibrationPlanOptions plan_options;
  plan_options.parameters = chosen_parameters(options);
  plan_options.noise = options.noise;
  plan_options.seed = options.seed;
  plan_options.candidates = std::max(2000, 2 * *options.plan);
  const CalibrationPlan plan = plan_calibration(ctx.robot, *options.plan, plan_options);
  if (static_cast<int>(plan.poses.size()) < *options.plan)
    throw InputError("--plan: only " + std::to_string(plan.candidates) + " poses inside the workspace were found for " +
                     std::to_string(*options.plan));
  std::string csv = "x,y,z,rx,ry,rz,z1,z2,z3,z4,z5,z6\n";
  for (std::size_t k = 0; k < plan.poses.size(); ++k) {
    for (int c = 0; c < 6; ++c) csv += shortest(plan.poses[k][c]) + ",";
    for (int i = 0; i < 6; ++i) csv += shortest(plan.readings[k][i]) + (i < 5 ? "," : "\n");
  }
  ctx.output.write_file("calibration_poses.csv", csv);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (ctx.common.json) {
    nlohmann::json sd = nlohmann::json::object();
    for (std::size_t j = 0; j < plan_options.parameters.size(); ++j)
      sd[parameter_name(plan_options.parameters[j])] =
          plan.predicted_sd[j] ? nlohmann::json(*plan.predicted_sd[j]) : nlohmann::json(nullptr);
    ctx.out << nlohmann::json{{"poses", plan.poses.size()}, {"predicted_sd", sd}, {"files", ctx.output.written()}}.dump(
                   2)
            << '\n';
    return ExitStatus::ok;
  }
  ctx.out << "Calibration plan: " << plan.poses.size() << " poses chosen from " << plan.candidates
          << " inside the workspace (D-optimal, greedy) for " << plan_options.parameters.size() << " parameters, in "
          << fixed(seconds, 2) << " s.\n"
          << "Predicted standard deviations for whole-pose measurements with noise " << noise_text(options.noise)
          << " (condition number " << significant(plan.condition_number, 4) << "):\n";
  for (std::size_t j = 0; j < plan_options.parameters.size(); ++j) {
    std::string name = parameter_name(plan_options.parameters[j]);
    name.resize(std::max<std::size_t>(name.size() + 1, 28), ' ');
    ctx.out << "  " << name << (plan.predicted_sd[j] ? significant(*plan.predicted_sd[j], 3) : "not determined")
            << '\n';
  }
  return ExitStatus::ok;
}

ExitStatus run_simulate(const CalibrateOptions& options, Context& ctx) {
  const Robot truth = load_robot(options.simulate);
  const PoseFile poses = read_poses(options.poses);
  const SimulatedMeasurements sim = simulate_measurements(truth, poses.poses, options.noise, options.seed);
  if (sim.unreachable >= 0) {
    ctx.err << options.poses.string() << ":" << poses.lines[static_cast<std::size_t>(sim.unreachable)]
            << ": the true robot cannot reach the pose "
            << describe_pose(poses.poses[static_cast<std::size_t>(sim.unreachable)]) << '\n';
    return ExitStatus::no_solution;
  }
  std::string csv = "x,y,z,rx,ry,rz,z1,z2,z3,z4,z5,z6\n";
  for (const CalibrationMeasurement& m : sim.measurements) {
    for (int c = 0; c < 6; ++c) csv += shortest((*m.pose)[c]) + ",";
    for (int i = 0; i < 6; ++i) csv += shortest(m.z[i]) + (i < 5 ? "," : "\n");
  }
  ctx.output.write_file("measurements.csv", csv);
  if (ctx.common.json) {
    ctx.out << nlohmann::json{{"measurements", sim.measurements.size()}, {"files", ctx.output.written()}}.dump(2)
            << '\n';
  } else {
    ctx.out << "Simulated " << sim.measurements.size() << " measurements on " << options.simulate.string()
            << " with noise " << noise_text(options.noise) << " (seed " << options.seed << ").\n";
  }
  return ExitStatus::ok;
}

nlohmann::json rms_json(const ResidualRms& rms, bool whole) {
  if (whole) return {{"position", rms.position}, {"angle", rms.angle}};
  return rms.position;
}

std::string rms_text(const ResidualRms& rms, bool whole) {
  return significant(rms.position, 3) + " mm" + (whole ? ", " + significant(rms.angle, 3) + " rad" : "");
}

ExitStatus run_fit(const CalibrateOptions& options, Context& ctx) {
  const auto start = std::chrono::steady_clock::now();
  const MeasurementFile file = read_measurements(options.measurements);
  std::optional<MeasurementFile> validation;
  if (!options.validate.empty()) validation = read_measurements(options.validate);
  CalibrationOptions calibration;
  calibration.parameters = chosen_parameters(options);
  calibration.noise = options.noise;
  if (!options.prior.empty()) calibration.prior_sd = read_prior(options.prior, calibration.parameters);
  const CalibrationResult result = calibrate(ctx.robot, file.measurements, calibration);
  switch (result.status) {
    case CalibrationStatus::solved: break;
    case CalibrationStatus::no_forward_kinematics:
      ctx.err << where(file, result.measurement) << result.message << '\n';
      return ExitStatus::no_solution;
    case CalibrationStatus::too_few_measurements:
      throw InputError(options.measurements.string() + ": too few rows for " +
                       std::to_string(calibration.parameters.size()) + " parameters: " + result.message);
    default:
      throw InputError(
          (result.measurement >= 0 ? where(file, result.measurement) : options.measurements.string() + ": ") +
          result.message);
  }
  std::optional<ResidualRms> validation_rms;
  if (validation) {
    validation_rms = calibration_residual_rms(Robot(result.identified_robot), validation->measurements, result.targets);
    if (!validation_rms)
      throw InputError(options.validate.string() +
                       ": a pose the calibrated robot cannot reach, or readings without a pose");
  }
  ctx.output.write_file("calibrated_robot.json", calibrated_robot_json(ctx.common.robot_file, result.identified_robot));
  ctx.output.write_file("calibration.csv", calibration_csv(result));
  if (!ctx.common.no_images)
    write_png(ctx, "calibration.png", renderer(ctx).draw_plot_with_panels(calibration_figure(result)));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const bool whole = result.whole_poses;

  if (ctx.common.json) {
    nlohmann::json parameters = nlohmann::json::array();
    for (const ParameterEstimate& e : result.parameters)
      parameters.push_back({{"name", parameter_name(e.parameter)},
                            {"nominal", e.nominal},
                            {"identified", e.identified},
                            {"sd", e.sd ? nlohmann::json(*e.sd) : nlohmann::json(nullptr)}});
    nlohmann::json unidentifiable = nlohmann::json::array();
    for (const UnidentifiableCombination& u : result.unidentifiable) {
      nlohmann::json combination = nlohmann::json::object();
      for (const auto& [name, weight] : u.weights) combination[name] = weight;
      unidentifiable.push_back({{"combination", combination}, {"singular_value", u.singular_value}});
    }
    nlohmann::json correlated = nlohmann::json::array();
    for (const ParameterCorrelation& c : result.correlated)
      correlated.push_back({{"a", parameter_name(result.parameters[static_cast<std::size_t>(c.a)].parameter)},
                            {"b", parameter_name(result.parameters[static_cast<std::size_t>(c.b)].parameter)},
                            {"correlation", c.correlation}});
    ctx.out << nlohmann::json{{"measurements", file.measurements.size()},
                              {"parameters", parameters},
                              {"unidentifiable", unidentifiable},
                              {"residual_rms",
                               {{"before", rms_json(result.rms_before, whole)},
                                {"after", rms_json(result.rms_after, whole)}}},
                              {"validation_rms",
                               validation_rms ? rms_json(*validation_rms, whole) : nlohmann::json(nullptr)},
                              {"chi_square_per_dof", result.chi_square_per_dof},
                              {"condition_number", finite_or_null(result.condition_number)},
                              {"correlated", correlated},
                              {"model_explains", result.model_explains},
                              {"seconds", seconds},
                              {"files", ctx.output.written()}}
                   .dump(2)
            << '\n';
    return ExitStatus::ok;
  }
  std::ostream& out = ctx.out;
  out << "Calibration from " << file.measurements.size() << (whole ? " whole-pose" : " target") << " measurements ("
      << options.measurements.string() << "), " << result.parameters.size() << " parameters, noise "
      << noise_text(options.noise) << ": " << result.iterations << " iterations, " << fixed(seconds, 3) << " s.\n"
      << "Residual RMS: before " << rms_text(result.rms_before, whole) << "; after "
      << rms_text(result.rms_after, whole) << ".\n"
      << "Chi-square per degree of freedom " << significant(result.chi_square_per_dof, 4) << " ("
      << result.degrees_of_freedom << " degrees of freedom): "
      << (result.model_explains ? "the model explains the measurements"
                                : "the model does NOT explain the measurements (residuals above twice the noise: "
                                  "a parameter missing, or the noise larger than given)")
      << ".\nCondition number of the identification Jacobian (columns scaled): "
      << significant(result.condition_number, 4) << ".\n";
  if (validation_rms)
    out << "Validation RMS (" << options.validate.string() << "): " << rms_text(*validation_rms, whole) << ".\n";
  out << "parameter                     nominal         identified      sd\n";
  for (const ParameterEstimate& e : result.parameters) {
    std::string name = parameter_name(e.parameter);
    name.resize(std::max<std::size_t>(name.size() + 1, 30), ' ');
    std::string nominal = significant(e.nominal, 9), identified = significant(e.identified, 9);
    nominal.resize(std::max<std::size_t>(nominal.size() + 1, 16), ' ');
    identified.resize(std::max<std::size_t>(identified.size() + 1, 16), ' ');
    out << name << nominal << identified << (e.sd ? significant(*e.sd, 3) : "left at nominal") << '\n';
  }
  for (const auto& [id, t] : result.targets)
    out << "target " << id << " in the platform frame: " << format_vector(t, 4) << " mm\n";
  if (!result.unidentifiable.empty()) {
    out << result.unidentifiable.size() << " combinations the measurements cannot determine (left at nominal):\n";
    for (const UnidentifiableCombination& u : result.unidentifiable) {
      out << "  singular value " << significant(u.singular_value, 3) << ":";
      for (const auto& [name, weight] : u.weights)
        out << ' ' << (weight >= 0 ? "+" : "") << fixed(weight, 3) << ' ' << name;
      out << '\n';
    }
  }
  for (const ParameterCorrelation& c : result.correlated)
    out << "correlated: " << parameter_name(result.parameters[static_cast<std::size_t>(c.a)].parameter) << " and "
        << parameter_name(result.parameters[static_cast<std::size_t>(c.b)].parameter) << ": " << fixed(c.correlation, 3)
        << '\n';
  return ExitStatus::ok;
}

}  // namespace

std::optional<std::string> find_calibrate_error(const CalibrateOptions& options) {
  const int modes =
      (options.measurements.empty() ? 0 : 1) + (options.plan ? 1 : 0) + (options.simulate.empty() ? 0 : 1);
  if (modes != 1) return "calibrate: give one of --measurements FILE, --plan N, --simulate TRUE_ROBOT";
  if (!options.simulate.empty() && options.poses.empty()) return "calibrate --simulate: give --poses FILE";
  if (options.simulate.empty() && !options.poses.empty()) return "calibrate: --poses goes with --simulate";
  if (options.measurements.empty() && (!options.validate.empty() || !options.prior.empty()))
    return "calibrate: --validate and --prior go with --measurements";
  if (!(options.noise.position > 0.0 && std::isfinite(options.noise.position) && options.noise.angle > 0.0 &&
        std::isfinite(options.noise.angle)))
    return "--noise: both standard deviations must be finite and above 0 (mm, rad)";
  return std::nullopt;
}

ExitStatus run_calibrate(const CalibrateOptions& options, Context& ctx) {
  if (options.plan) return run_plan(options, ctx);
  if (!options.simulate.empty()) return run_simulate(options, ctx);
  return run_fit(options, ctx);
}

}  // namespace hexaglide::app
