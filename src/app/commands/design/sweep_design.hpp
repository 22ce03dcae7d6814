#pragma once
/// One design of a study: its robot and its figures (docs/interface.md "Design studies").
#include <cstddef>
#include <string>
#include <vector>

#include "commands/design/sweep_spec.hpp"

namespace hexaglide::app {

/// A design's row of sweep.csv after its parameters: one cell per figure column (the shortest
/// text that reads back as the value; empty where there is none), and why a figure or the whole
/// design could not be computed (empty when all were).
struct DesignRow {
  std::vector<std::string> cells;
  std::string error;
  double figure_seconds = 0.0;  ///< the time its figures took (the robot made, before writing)
};

/// Design `index` of `spec`: its robot (a design that makes none: every cell empty and the
/// reason), then each figure as the single command computes it for that robot file (workspace,
/// singularities, certify --find-limit, id, ball). Thread-safe; no I/O.
DesignRow compute_design(const SweepSpec& spec, std::size_t index);

}  // namespace hexaglide::app
