#pragma once
/// sweep.png: two figures of a study against each other, the Pareto-best designs marked, and
/// each varied parameter's effect (docs/interface.md "Design studies").
#include <string>
#include <vector>

#include "commands/design/sweep_csv.hpp"
#include "hexaglide/render/plot.hpp"

namespace hexaglide::app {

/// The designs Pareto-best in (x, y), each figure better larger or smaller as `x_larger` and
/// `y_larger` say: no other design is as good in both and better in one. Indices into `x`
/// (NaN: a design without that figure, never best), in increasing x.
std::vector<std::size_t> pareto_best(const std::vector<double>& x, const std::vector<double>& y, bool x_larger,
                                     bool y_larger);

/// The figure of the study whose sweep.csv has `columns` and `rows` (cells after `design`):
/// `plot_x` against `plot_y` (or against the design's index without a second figure), the
/// Pareto-best joined, then per varied parameter panels of the two figures against it.
render::PlotWithPanels sweep_figure(const std::vector<std::string>& columns, const std::vector<SweepCsvRow>& rows,
                                    const std::string& plot_x, const std::string& plot_y);

}  // namespace hexaglide::app
