#include "commands/identification/identification_output.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hexaglide/dynamics/platform_dynamics.hpp"
#include "hexaglide/model/units.hpp"
#include "hexaglide/render/scene.hpp"
#include "io/report_format.hpp"
#include "output/robot_file_output.hpp"

namespace hexaglide::app {
namespace {

/// The half-width (%) past which identification.png clips an interval: the determined ones
/// are within 50% of their scale (docs/model.md "Identification").
constexpr double kClippedPercent = 100.0;
/// The most samples of each force drawn.
constexpr std::size_t kPictureSamples = 1500;

}  // namespace

std::string identified_robot_json(const std::filesystem::path& robot_file, const RobotParameters& identified) {
  const Robot robot(identified);
  return robot_file_with(robot_file, [&](nlohmann::json& root) {
    nlohmann::json& platform = root["platform"];
    platform["mass"] = identified.platform.mass;
    platform["centre_of_mass"] = json_vector(identified.platform.centre_of_mass.value_or(Vector3::Zero()));
    // with_dynamic_parameters sets the inertia (kg m^2): the robot's own is platform_inertia_P's (kg mm^2).
    const Matrix3 I = identified.platform.inertia.value_or(platform_inertia_P(robot) / (kMmPerM * kMmPerM));
    platform["inertia"] = nlohmann::json::array({I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)});
    for (int i = 0; i < kLegs; ++i) {
      const LegParameters& leg = robot.leg(i).dynamics;
      nlohmann::json& j = root["legs"][static_cast<std::size_t>(i)];
      j["slider_mass"] = leg.slider_mass;
      j["bar_mass"] = leg.bar_mass;
      j["viscous_friction"] = leg.viscous_friction;
      j["coulomb_friction"] = leg.coulomb_friction;
    }
  });
}

std::string identification_csv(const IdentificationResult& result) {
  std::string out = "parameter,identified,sd\n";
  for (const BaseParameter& b : result.base) out += b.name + "," + shortest(b.identified) + "," + shortest(b.sd) + "\n";
  for (const std::vector<int>* held : {&result.not_separable, &result.not_determined})
    for (const int j : *held) out += dynamic_parameter_name(j) + ",,\n";
  return out;
}

render::PlotWithPanels identification_figure(const Robot& robot, const IdentificationResult& result, const LogFile& log,
                                             const std::vector<Vector6>& predicted) {
  render::PlotWithPanels figure;
  render::Plot& main = figure.main;
  // The key in the title: a legend box would hide the forces, which fill the plot.
  main.title = "forces of " + log.file.filename().string() + ", legs";
  main.key_in_title = true;
  main.x_label = "t (s)";
  main.y_label = "actuator force (N, positive pushes the slider down)";
  // Every stride-th sample: the box is a few hundred pixels wide.
  const std::size_t n = log.t.size(), stride = (n + kPictureSamples - 1) / kPictureSamples;
  const auto series_of = [&](const std::vector<Vector6>& forces, int leg) {
    render::Series s;
    for (std::size_t k = 0; k < n; k += stride) {
      s.x.push_back(log.t[k]);
      s.y.push_back(forces[k][leg]);
    }
    return s;
  };
  for (int i = 0; i < kLegs; ++i) {
    render::Series measured = series_of(log.forces, i);
    measured.name = std::to_string(i + 1);
    measured.colour = render::palette().legs[static_cast<std::size_t>(i)];
    measured.line = false;
    main.series.push_back(std::move(measured));
  }
  for (int i = 0; i < kLegs; ++i) {
    render::Series model = series_of(predicted, i);
    if (i == 0) model.name = "and predicted";
    model.colour = render::Rgb{0, 0, 0};
    model.markers = false;
    main.series.push_back(std::move(model));
  }

  render::Plot panel;
  // Relative to each parameter's scale, not its value: a value near zero (a centred plate's
  // first moment, its products of inertia) would have an interval wider than itself.
  panel.title = "95% intervals / scale (black: platform)";
  panel.x_label = "base parameter (row of identification.csv)";
  panel.y_label = "1.96 sd / the parameter's scale (%, at most " + rounded(kClippedPercent, 0) + ")";
  for (std::size_t k = 0; k < result.base.size(); ++k) {
    const BaseParameter& b = result.base[k];
    double half = 100.0 * 1.96 * b.sd / dynamic_parameter_scale(robot, b.terms.front().first);
    if (!(half < kClippedPercent)) half = kClippedPercent;
    const int leg = dynamic_parameter(b.terms.front().first).leg;
    render::Series interval;
    interval.markers = false;
    interval.width = 2.0;
    interval.colour = leg >= 0 ? render::palette().legs[static_cast<std::size_t>(leg)] : render::Rgb{0, 0, 0};
    const double x = static_cast<double>(k + 1);
    interval.x = {x, x};
    interval.y = {-half, half};
    panel.series.push_back(std::move(interval));
  }
  figure.panels.push_back(std::move(panel));
  return figure;
}

}  // namespace hexaglide::app
