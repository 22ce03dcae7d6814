#pragma once
/// `hexaglide singularities [--max-angle RAD] [--step MM]`: the singularity scan over the
/// workspace and every orientation with a rotation up to the angle (thesis section 7.2's claim,
/// checked; include/hexaglide/workspace/singularity_scan.hpp).
#include <numbers>

#include "context.hpp"
#include "exit_status.hpp"

namespace hexaglide::app {

struct SingularitiesOptions {
  double max_angle = std::numbers::pi / 6.0;  ///< rad, in (0, pi]
  double step = 20.0;                         ///< mm: the positions, the workspace's columns at this step
};

/// Runs scan_singularities and prints the worst condition number and smallest |det| of the
/// scaled Phi_q found with their poses, whether the thesis' claim holds at max_angle, and the
/// first singular angle found (or the JSON object of interface.md). A max angle outside
/// (0, pi] or a step that makes no grid is bad input (status 2); nothing reachable at the
/// level orientation is status 1. A singular pose found is a result (status 0).
ExitStatus run_singularities(const SingularitiesOptions& options, Context& ctx);

}  // namespace hexaglide::app
