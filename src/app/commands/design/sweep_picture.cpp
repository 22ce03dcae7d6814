#include "commands/design/sweep_picture.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "commands/design/sweep_spec.hpp"

namespace hexaglide::app {
namespace {

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();
const render::Rgb kDesigns{150, 156, 168};
const render::Rgb kBest{214, 39, 40};
const render::Rgb kMean{31, 119, 180};

double value_of(const std::string& text) {
  double v = kNoValue;
  const auto [at, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  return error == std::errc() && at == text.data() + text.size() ? v : kNoValue;
}

/// The column's values, one per row (NaN where empty).
std::vector<double> column_values(const std::vector<std::string>& columns, const std::vector<SweepCsvRow>& rows,
                                  const std::string& name) {
  const auto at = std::find(columns.begin(), columns.end(), name);
  std::vector<double> v(rows.size(), kNoValue);
  if (at == columns.end()) return v;
  const auto k = static_cast<std::size_t>(at - columns.begin()) - 1;  // cells start after `design`
  for (std::size_t r = 0; r < rows.size(); ++r) v[r] = value_of(rows[r].cells[k]);
  return v;
}

/// Large figures (a volume in mm^3) read better in thousands, millions...: the power of 1000
/// the axis divides by (1 below 10^4), and the label's note with the unit, "(x 10^6 mm^3)".
struct AxisScale {
  double factor = 1.0;
  std::string note;
};
AxisScale axis_scale(const std::vector<double>& values, const std::string& unit) {
  double largest = 0;
  for (double v : values)
    if (std::isfinite(v)) largest = std::max(largest, std::abs(v));
  if (largest < 1e4) return {1.0, unit.empty() ? "" : " (" + unit + ")"};
  const int exponent = 3 * static_cast<int>(std::floor(std::log10(largest) / 3));
  return {std::pow(10.0, -exponent), " (x 10^" + std::to_string(exponent) + (unit.empty() ? "" : " " + unit) + ")"};
}

/// The unit of a column: a figure's, or a varied key's.
std::string unit_of(const std::string& column) {
  const std::optional<FigureColumn> figure = figure_column(column);
  return figure ? figure->unit : parameter_unit(column);
}
std::vector<double> scaled(std::vector<double> values, const AxisScale& s) {
  for (double& v : values) v *= s.factor;
  return values;
}

render::Series dots(const std::string& name, render::Rgb colour) {
  render::Series s;
  s.name = name;
  s.colour = colour;
  s.line = false;
  return s;
}

/// `figure` against parameter `key`: each design a dot, and where designs share the value (a
/// grid), the mean over them joined.
render::Plot effect_panel(const std::string& key, const std::vector<double>& parameter, const std::string& figure,
                          const std::vector<double>& unscaled) {
  render::Plot p;
  const AxisScale scale = axis_scale(unscaled, unit_of(figure));
  const std::vector<double> values = scaled(unscaled, scale);
  // The panels are short: the figure and the key with its unit in the title, the axis' scale
  // and unit alone as the y label.
  const std::string key_unit = unit_of(key);
  p.title = figure + " by " + key + (key_unit.empty() ? "" : " (" + key_unit + ")");
  p.y_label = scale.note.empty() ? "" : scale.note.substr(2, scale.note.size() - 3);
  p.margin = true;
  render::Series all = dots("", kDesigns);
  std::map<double, std::pair<double, int>> by_value;
  for (std::size_t r = 0; r < values.size(); ++r) {
    if (!std::isfinite(values[r]) || !std::isfinite(parameter[r])) continue;
    all.x.push_back(parameter[r]);
    all.y.push_back(values[r]);
    auto& [sum, count] = by_value[parameter[r]];
    sum += values[r];
    ++count;
  }
  const std::size_t designs = all.x.size();
  p.series.push_back(std::move(all));
  if (by_value.size() > 1 && by_value.size() < designs) {
    render::Series mean;  // unnamed: the grey dots are the designs, the blue line their mean
    mean.colour = kMean;
    for (const auto& [x, sum_count] : by_value) {
      mean.x.push_back(x);
      mean.y.push_back(sum_count.first / sum_count.second);
    }
    p.series.push_back(std::move(mean));
  }
  return p;
}

}  // namespace

std::vector<std::size_t> pareto_best(const std::vector<double>& x, const std::vector<double>& y, bool x_larger,
                                     bool y_larger) {
  // In "larger is better" terms for both: sorted by x, best first; a design is best when its y
  // beats every y before it (ties in x: the best y first, the others dominated by it).
  const auto gx = [&](std::size_t i) { return x_larger ? x[i] : -x[i]; };
  const auto gy = [&](std::size_t i) { return y_larger ? y[i] : -y[i]; };
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i])) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return gx(a) != gx(b) ? gx(a) > gx(b) : gy(a) != gy(b) ? gy(a) > gy(b) : a < b;
  });
  std::vector<std::size_t> best;
  double best_y = -std::numeric_limits<double>::infinity();
  for (std::size_t i : order)
    if (gy(i) > best_y) {
      best.push_back(i);
      best_y = gy(i);
    }
  std::sort(best.begin(), best.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  return best;
}

render::PlotWithPanels sweep_figure(const std::vector<std::string>& columns, const std::vector<SweepCsvRow>& rows,
                                    const std::string& plot_x, const std::string& plot_y) {
  render::PlotWithPanels figure;
  const std::vector<double> xs = column_values(columns, rows, plot_x);
  std::vector<double> ys;
  std::string y_name = plot_y;
  if (plot_y.empty()) {
    // One figure: against the design's index.
    for (const SweepCsvRow& r : rows) ys.push_back(static_cast<double>(r.design));
    y_name = "design";
  } else {
    ys = column_values(columns, rows, plot_y);
  }
  const auto x_column = figure_column(plot_x), y_column = figure_column(plot_y);
  const bool x_larger = x_column ? x_column->larger_is_better : true;
  const bool y_larger = y_column ? y_column->larger_is_better : true;
  const std::vector<std::size_t> best = pareto_best(xs, ys, x_larger, y_larger);

  render::Plot& main = figure.main;
  const AxisScale x_scale = axis_scale(xs, unit_of(plot_x)),
                  y_scale = axis_scale(ys, plot_y.empty() ? "" : unit_of(plot_y));
  main.margin = true;
  main.x_label = plot_x + x_scale.note;
  main.y_label = y_name + y_scale.note;
  render::Series all = dots("designs", kDesigns);
  for (std::size_t r = 0; r < rows.size(); ++r)
    if (std::isfinite(xs[r]) && std::isfinite(ys[r])) {
      all.x.push_back(xs[r] * x_scale.factor);
      all.y.push_back(ys[r] * y_scale.factor);
    }
  main.title = std::to_string(all.x.size()) + " designs, the Pareto-best joined";
  render::Series front;
  front.name = "Pareto-best (" + std::to_string(best.size()) + ")";
  front.colour = kBest;
  for (std::size_t i : best) {
    front.x.push_back(xs[i] * x_scale.factor);
    front.y.push_back(ys[i] * y_scale.factor);
  }
  main.series = {std::move(all), std::move(front)};
  // The legend where it hides the fewest designs (a design at 0 included).
  main.legend = render::Plot::Corner::clearest;

  // The varied parameters: the columns between `design` and the first figure.
  std::vector<std::string> keys;
  for (std::size_t k = 1; k + 1 < columns.size() && !figure_column(columns[k]); ++k) keys.push_back(columns[k]);
  std::vector<std::pair<std::string, const std::vector<double>*>> shown{{plot_x, &xs}};
  if (!plot_y.empty()) shown.emplace_back(plot_y, &ys);
  const std::size_t per_key = keys.size() <= 2 ? shown.size() : 1;
  for (const std::string& key : keys) {
    const std::vector<double> parameter = column_values(columns, rows, key);
    for (std::size_t f = shown.size() - per_key; f < shown.size(); ++f)
      if (figure.panels.size() < 6)
        figure.panels.push_back(effect_panel(key, parameter, shown[f].first, *shown[f].second));
  }
  return figure;
}

}  // namespace hexaglide::app
