#include "commands/identification/identification_output.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hexaglide/dynamics/platform_dynamics.hpp"
#include "hexaglide/model/units.hpp"
#include "hexaglide/render/scene.hpp"
#include "output/report_format.hpp"
#include "output/robot_file_output.hpp"

namespace hexaglide::app {
namespace {

/// The half-width (%) past which identification.png clips a relative interval: a value near
/// zero (a centred platform's first moment) has an interval wider than itself.
constexpr double kClippedPercent = 100.0;
/// The most samples of each force drawn.
constexpr std::size_t kPictureSamples = 1500;

/// The corner of the plot's box with the fewest points near it (the legend's place): each
/// corner's quarter of the data ranges counted.
render::Plot::Corner emptiest_corner(const render::Plot& plot) {
  const double inf = std::numeric_limits<double>::infinity();
  double x0 = inf, x1 = -inf, y0 = inf, y1 = -inf;
  for (const render::Series& s : plot.series)
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      x0 = std::min(x0, s.x[k]), x1 = std::max(x1, s.x[k]);
      y0 = std::min(y0, s.y[k]), y1 = std::max(y1, s.y[k]);
    }
  // A range of zero (constant forces: a still platform without noise) is taken as 1.
  const double width = x1 > x0 ? x1 - x0 : 1.0, height = y1 > y0 ? y1 - y0 : 1.0;
  using Corner = render::Plot::Corner;
  const Corner corners[4] = {Corner::top_right, Corner::top_left, Corner::bottom_left, Corner::bottom_right};
  int count[4] = {0, 0, 0, 0};
  for (const render::Series& s : plot.series)
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      const double u = (s.x[k] - x0) / width, v = (s.y[k] - y0) / height;
      const bool right = u > 0.5, top = v > 0.5;
      if (std::abs(u - 0.5) < 0.25 || std::abs(v - 0.5) < 0.25) continue;
      ++count[top ? (right ? 0 : 1) : (right ? 3 : 2)];
    }
  return corners[std::min_element(count, count + 4) - count];
}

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

render::PlotWithPanels identification_figure(const IdentificationResult& result, const LogFile& log,
                                             const std::vector<Vector6>& predicted) {
  render::PlotWithPanels figure;
  render::Plot& main = figure.main;
  main.title = "forces of " + log.file.filename().string() + ": measured, predicted (black)";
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
    measured.name = "leg " + std::to_string(i + 1);
    measured.colour = render::palette().legs[static_cast<std::size_t>(i)];
    measured.line = false;
    main.series.push_back(std::move(measured));
  }
  for (int i = 0; i < kLegs; ++i) {
    render::Series model = series_of(predicted, i);
    if (i == 0) model.name = "predicted";
    model.colour = render::Rgb{0, 0, 0};
    model.markers = false;
    main.series.push_back(std::move(model));
  }
  main.legend = emptiest_corner(main);

  render::Plot panel;
  panel.title = "95% intervals / value (black: platform)";
  panel.x_label = "base parameter (row of identification.csv)";
  panel.y_label = "1.96 sd / |value| (%, at most " + rounded(kClippedPercent, 0) + ")";
  for (std::size_t k = 0; k < result.base.size(); ++k) {
    const BaseParameter& b = result.base[k];
    double half = 100.0 * 1.96 * b.sd / std::abs(b.identified);
    if (!(half < kClippedPercent)) half = kClippedPercent;  // a value near 0, or 0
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
