#pragma once
/// The boundary of the workspace as a PLY file (docs/interface.md "Files": workspace.ply).
#include <string>
#include <vector>

#include "hexaglide/render/colour_scale.hpp"
#include "hexaglide/workspace/workspace_boundary.hpp"

namespace hexaglide::app {

/// The text of an ASCII PLY file of `mesh`: per vertex x, y, z (mm, float), `condition` (the
/// condition number of the scaled Phi_q, float; a singular vertex is written as 1e30) and
/// red, green, blue (uchar: `scale`'s colour of that condition number, so that ParaView and
/// MeshLab, which ignore unknown properties, show it); per face the three vertex indices,
/// counter-clockwise seen from outside. `comments` become header comment lines.
std::string workspace_ply(const WorkspaceBoundary& mesh, const render::ColourScale& scale,
                          const std::vector<std::string>& comments);

}  // namespace hexaglide::app
