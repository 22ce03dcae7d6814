#include "commands/calibration/calibration_output.hpp"

#include <cmath>

#include "io/report_format.hpp"
#include "output/robot_file_output.hpp"

namespace hexaglide::app {
namespace {

std::string csv_number(double v) { return shortest(v); }

}  // namespace

std::string calibrated_robot_json(const std::filesystem::path& robot_file, const RobotParameters& identified) {
  const Robot robot(identified);
  return robot_file_with(robot_file, [&](nlohmann::json& root) {
    for (int i = 0; i < kLegs; ++i) {
      const Leg& leg = robot.leg(i);
      const LegOverrides& o = identified.leg_overrides[static_cast<std::size_t>(i)];
      nlohmann::json& j = root["legs"][static_cast<std::size_t>(i)];
      // The values as given where given (a rail direction's slopes over a unit z, unnormalised:
      // the robot normalises it the same way again), the resolved ones elsewhere.
      j["rail_point"] = json_vector(o.rail_point.value_or(leg.rail_point_W));
      j["rail_direction"] = json_vector(o.rail_direction.value_or(leg.rail_direction_W));
      j["bar_length"] = o.bar_length.value_or(leg.bar_length);
      j["platform_joint"] = json_vector(o.platform_joint.value_or(leg.joint_P));
      j["encoder_offset"] = o.encoder_offset.value_or(leg.encoder_offset);
    }
  });
}

std::string calibration_csv(const CalibrationResult& result) {
  std::string out = "parameter,nominal,identified,sd\n";
  for (const ParameterEstimate& e : result.parameters) {
    out += parameter_name(e.parameter) + "," + csv_number(e.nominal) + "," + csv_number(e.identified) + ",";
    if (e.sd) out += csv_number(*e.sd);
    out += "\n";
  }
  return out;
}

render::PlotWithPanels calibration_figure(const CalibrationResult& result) {
  render::PlotWithPanels figure;
  render::Plot& main = figure.main;
  const std::size_t count = result.residual_before.size();
  main.title = "residual per measurement (" + std::to_string(count) + (result.whole_poses ? " poses)" : " targets)");
  main.x_label = "measurement (row of the file)";
  main.y_label = result.whole_poses ? "pose residual, position part (mm)" : "target residual (mm)";
  main.log_y = true;
  render::Series before, after;
  before.name = "nominal robot (RMS " + significant(result.rms_before.position, 3) + " mm)";
  after.name = "calibrated (RMS " + significant(result.rms_after.position, 3) + " mm)";
  for (std::size_t m = 0; m < count; ++m) {
    before.x.push_back(static_cast<double>(m + 1));
    before.y.push_back(result.residual_before[m]);
    after.x.push_back(static_cast<double>(m + 1));
    after.y.push_back(result.residual_after[m]);
  }
  before.line = after.line = false;
  main.series = {before, after};
  main.legend = render::Plot::Corner::bottom_left;

  // Each parameter's change with its 95% interval (1.96 sd), as a short vertical line; the
  // rails' slopes apart, in mrad.
  const auto panel = [&](bool slopes) {
    render::Plot p;
    // No legend (it would hide points): the title says what the dots and bars are.
    p.title = slopes ? "rail slopes: change, 95% interval" : "lengths: change, 95% interval";
    p.x_label = "parameter (row of calibration.csv)";
    p.y_label = slopes ? "identified - nominal (mrad)" : "identified - nominal (mm)";
    render::Series change, fixed;
    change.line = false;
    fixed.line = false;
    fixed.colour = render::Rgb{150, 150, 150};
    const double unit = slopes ? 1e3 : 1.0;
    for (std::size_t j = 0; j < result.parameters.size(); ++j) {
      const ParameterEstimate& e = result.parameters[j];
      if ((e.parameter.group == GeometryGroup::rail_direction) != slopes) continue;
      const double x = static_cast<double>(j + 1);
      const double d = (e.identified - e.nominal) * unit;
      if (!e.sd) {
        fixed.x.push_back(x);
        fixed.y.push_back(d);
        continue;
      }
      change.x.push_back(x);
      change.y.push_back(d);
      render::Series interval;
      interval.markers = false;
      interval.colour = render::plot_colours()[0];
      interval.x = {x, x};
      interval.y = {d - 1.96 * *e.sd * unit, d + 1.96 * *e.sd * unit};
      p.series.push_back(interval);
    }
    if (!change.x.empty()) p.series.push_back(change);
    if (!fixed.x.empty()) p.series.push_back(fixed);
    return p;
  };
  figure.panels.push_back(panel(false));
  bool any_fixed = false;
  for (const ParameterEstimate& e : result.parameters) any_fixed = any_fixed || !e.sd;
  if (any_fixed) figure.panels.back().title += " (grey: left at nominal)";
  bool any_slope = false;
  for (const ParameterEstimate& e : result.parameters)
    any_slope = any_slope || e.parameter.group == GeometryGroup::rail_direction;
  if (any_slope) figure.panels.push_back(panel(true));
  return figure;
}

}  // namespace hexaglide::app
