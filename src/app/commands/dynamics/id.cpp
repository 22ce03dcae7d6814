#include "commands/dynamics/id.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "hexaglide/dynamics/actuator_sizing.hpp"
#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "hexaglide/render/renderer.hpp"
#include "input/assets.hpp"
#include "input/timed_rows.hpp"
#include "input/value_checks.hpp"
#include "io/force_table.hpp"
#include "io/report_format.hpp"
#include "output/pictures.hpp"

namespace hexaglide::app {
namespace fs = std::filesystem;

namespace {

void write_forces(Context& ctx, const std::vector<double>& t, const std::vector<ActuatorLoads>& loads) {
  AtomicFile file = ctx.output.open("id_forces.csv");
  BufferedWriter csv(file);
  for (std::size_t c = 0; c < kForceColumns.size(); ++c) {
    csv.put(kForceColumns[c]);
    csv.put(c + 1 < kForceColumns.size() ? ',' : '\n');
  }
  for (std::size_t k = 0; k < t.size(); ++k) {
    csv.put(t[k]);
    for (int i = 0; i < kLegs; ++i) {
      csv.put(',');
      csv.put(loads[k].forces[i]);
    }
    csv.put('\n');
  }
  csv.flush();
  file.commit();
}

/// What each actuator's force is made of at its peak |force| (actuator_force_breakdown), one
/// bar per actuator: for a model with more than the platform's mass (docs/model.md "Dynamics
/// with slider and bar masses, and rail friction").
render::StackedBars peak_breakdown(const Robot& robot, const PoseTrajectory& tr, const std::vector<Vector6>& twist,
                                   const std::vector<Vector6>& acceleration,
                                   const std::array<ActuatorSizing, kLegs>& sizing) {
  render::StackedBars bars;
  bars.title = "Each peak force, by cause";
  bars.x_label = "actuator, at its peak |force|";
  bars.y_label = "share of the force (N)";
  const std::array<std::pair<const char*, render::Rgb>, 5> kinds{{{"platform and payload inertia", {31, 119, 180}},
                                                                  {"slider inertia", {255, 127, 14}},
                                                                  {"bar inertia", {44, 160, 44}},
                                                                  {"rail friction", {214, 39, 40}},
                                                                  {"gravity (every body)", {127, 127, 127}}}};
  for (const auto& [name, colour] : kinds) bars.components.push_back({name, colour, {}});
  for (int i = 0; i < kLegs; ++i) {
    const std::size_t peak = sizing[static_cast<std::size_t>(i)].peak_force_sample;
    const std::optional<ForceBreakdown> b =
        actuator_force_breakdown(robot, tr.q[peak], twist[peak], acceleration[peak]);
    // actuator_loads gave forces at this sample, so its breakdown is defined there too.
    if (!b) throw std::logic_error("no force breakdown where the forces were computed");
    bars.groups.push_back(std::to_string(i + 1));
    bars.group_notes.push_back(rounded(tr.t[peak], 2) + " s");
    const double shares[5] = {b->platform[i], b->sliders[i], b->bars[i], b->friction[i], b->gravity[i]};
    for (std::size_t c = 0; c < kinds.size(); ++c) bars.components[c].values.push_back(shares[c]);
  }
  return bars;
}

void write_plot(Context& ctx, const fs::path& file, const std::vector<double>& t,
                const std::vector<ActuatorLoads>& loads, const std::optional<render::StackedBars>& breakdown) {
  render::Plot plot;
  plot.title = "Inverse dynamics: actuator forces for " + file.filename().string();
  plot.x_label = "t (s)";
  plot.y_label = "actuator force (N, positive pushes the slider down)";
  for (int i = 0; i < kLegs; ++i) {
    render::Series series;
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict, PR 105329) on "f" + std::string.
    const std::string leg = std::to_string(i + 1);
    series.name.append("f").append(leg).append(" (leg ").append(leg).append(")");
    series.x = t;
    series.y.reserve(t.size());
    for (const ActuatorLoads& l : loads) series.y.push_back(l.forces[i]);
    series.colour = render::palette().legs[static_cast<std::size_t>(i)];
    series.markers = t.size() <= 60;
    plot.series.push_back(std::move(series));
  }
  const render::Image image =
      breakdown ? renderer(ctx).draw_plot_beside_bars({std::move(plot), *breakdown}) : renderer(ctx).draw_plot(plot);
  write_png(ctx, "id_forces.png", image);
}

/// Bad input in the trajectory file (it cannot be read, is no trajectory, or its motion has
/// no finite forces) is the --trajectory option's, with the same message: the menu asks for
/// the file again (docs/interface.md "The menu").
template <class F>
auto refused_as_trajectory(F&& compute) {
  try {
    return compute();
  } catch (const InputError& e) {
    throw OptionInputError(OptionError{"trajectory", e.what(), ""}, e.what());
  }
}

}  // namespace

std::string sample_trajectory() { return (assets_directory() / "trajectories" / "circle.csv").string(); }

PoseTrajectory read_id_trajectory(const fs::path& file) {
  return read_pose_trajectory(
      file, {.min_rows = 3, .min_why = "to differentiate the motion", .max_rows = kMaxTrajectorySamples});
}

IdLoads id_loads(const Robot& robot, const PoseTrajectory& tr, const fs::path& file) {
  IdLoads r;
  // Every pose in the workspace first, and none at a direct singularity, where no actuator
  // forces hold the platform.
  if (auto unreachable = find_unreachable_pose(robot, tr, {.reject_singular = true, .min_bar_angle = 0.0})) {
    r.failure = std::move(*unreachable);
    r.unreachable = true;
    return r;
  }
  const std::size_t n = tr.t.size();
  r.twist.resize(n);
  r.acceleration.resize(n);
  std::vector<Matrix3> rotations(n);
  differentiate_trajectory(tr.t, tr.q, rotations, TrajectoryMotion{r.twist, r.acceleration});
  r.loads.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    InverseDynamicsFault fault = InverseDynamicsFault::none;
    const std::optional<ActuatorLoads> l = actuator_loads(robot, tr.q[k], r.twist[k], r.acceleration[k], &fault);
    if (!l) {
      r.failure = file.string() + ":" + std::to_string(tr.lines[k]) + ": no forces: " + std::string(describe(fault));
      r.loads.clear();
      return r;
    }
    if (!l->forces.allFinite() || !l->slider_velocity.allFinite())
      throw InputError(file.string() + ":" + std::to_string(tr.lines[k]) +
                       ": the forces are not finite there (times too close together for the motion?)");
    r.loads.push_back(*l);
  }
  return r;
}

ExitStatus run_id(const IdOptions& options, Context& ctx) {
  const fs::path file = options.trajectory.empty() ? fs::path(sample_trajectory()) : options.trajectory;
  const PoseTrajectory tr = refused_as_trajectory([&] { return read_id_trajectory(file); });
  const std::size_t n = tr.t.size();
  // An unreachable pose is "no solution" (status 1), as in every command that reads a
  // trajectory (docs/interface.md "Exit status"), and nothing is written.
  const IdLoads motion = refused_as_trajectory([&] { return id_loads(ctx.robot, tr, file); });
  if (!motion.failure.empty()) {
    ctx.err << motion.failure << (motion.unreachable ? "" : "; nothing written") << '\n';
    return ExitStatus::no_solution;
  }
  const std::vector<Vector6>& twist = motion.twist;
  const std::vector<Vector6>& acceleration = motion.acceleration;
  const std::vector<ActuatorLoads>& loads = motion.loads;

  write_forces(ctx, tr.t, loads);
  const std::array<ActuatorSizing, kLegs> s = actuator_sizing(ctx.robot, tr.t, loads);
  if (!ctx.common.no_images) {
    std::optional<render::StackedBars> breakdown;
    if (ctx.robot.has_leg_or_payload_mass() || ctx.robot.has_rail_friction())
      breakdown = peak_breakdown(ctx.robot, tr, twist, acceleration, s);
    write_plot(ctx, file, tr.t, loads, breakdown);
  }

  if (ctx.common.json) {
    nlohmann::json j{{"samples", n}};
    const auto column = [&s](auto member) {
      nlohmann::json a = nlohmann::json::array();
      for (const ActuatorSizing& x : s) a.push_back(x.*member);
      return a;
    };
    j["max_abs_force"] = column(&ActuatorSizing::peak_force);
    j["rms_force"] = column(&ActuatorSizing::rms_force);
    j["max_abs_slider_speed"] = column(&ActuatorSizing::peak_speed);
    j["max_abs_power"] = column(&ActuatorSizing::peak_power);
    if (ctx.robot.parameters().drives.screw_lead) {
      j["max_abs_motor_torque"] = column(&ActuatorSizing::peak_torque);
      j["rms_motor_torque"] = column(&ActuatorSizing::rms_torque);
      j["max_abs_motor_speed"] = column(&ActuatorSizing::peak_rpm);
    }
    j["files"] = ctx.output.written();
    ctx.out << j.dump(2) << '\n';
    return ExitStatus::ok;
  }
  ctx.out << "Inverse dynamics of " << n << " poses of " << file.string() << ", t = " << shortest(tr.t.front())
          << " to " << shortest(tr.t.back()) << " s.\n"
          << "actuator  peak |force| (N)  at t (s)  RMS force (N)  peak slider speed (mm/s)  peak power (W)\n";
  const auto cell = [](const std::string& text, std::size_t width) {
    return std::string(text.size() < width ? width - text.size() : 0, ' ') + text;
  };
  for (int i = 0; i < kLegs; ++i) {
    ctx.out << cell(std::to_string(i + 1), 8) << cell(fixed(s[i].peak_force, 4), 18)
            << cell(rounded(s[i].peak_force_time, 4), 10) << cell(fixed(s[i].rms_force, 4), 15)
            << cell(fixed(s[i].peak_speed, 3), 26) << cell(fixed(s[i].peak_power, 4), 16) << '\n';
  }
  const DriveParameters& drive = ctx.robot.parameters().drives;
  if (drive.screw_lead) {
    ctx.out << "Motors (lead " << shortest(*drive.screw_lead) << " mm, efficiency " << shortest(drive.efficiency)
            << ", gear ratio " << shortest(drive.gear_ratio) << ", rotor " << shortest(drive.rotor_inertia)
            << " kg m^2):\n"
            << "motor  peak |torque| (N m)  RMS torque (N m)  peak speed (rpm)\n";
    for (int i = 0; i < kLegs; ++i)
      ctx.out << cell(std::to_string(i + 1), 5) << cell(fixed(s[i].peak_torque, 4), 21)
              << cell(fixed(s[i].rms_torque, 4), 18) << cell(fixed(s[i].peak_rpm, 1), 18) << '\n';
  }
  return ExitStatus::ok;
}

}  // namespace hexaglide::app
