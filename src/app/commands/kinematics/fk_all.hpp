#pragma once
/// `hexaglide fk --all --actuators Z6`: every assembly mode of six slider heights, proven
/// complete (all_assembly_modes), beside the one Newton reaches from the reference pose.
#include "context.hpp"
#include "exit_status.hpp"
#include "hexaglide/certify/assembly_modes.hpp"

namespace hexaglide::app {

struct FkAllOptions {
  SliderHeights actuators;     ///< `--actuators`
  AssemblyModeOptions search;  ///< the budget (defaults)
};

/// Prints the table of solutions (reachable first, then by distance from the Newton pose), or
/// the JSON object of docs/interface.md, and writes fk_all.png (every reachable mode side by
/// side, the others listed) unless --no-images. Status 0; 1 when the search proves that no
/// pose has these heights.
ExitStatus run_fk_all(const FkAllOptions& options, Context& ctx);

}  // namespace hexaglide::app
