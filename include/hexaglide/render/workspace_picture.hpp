#pragma once
/// What the workspace picture shows (Renderer::draw_workspace): the reachable volume as a
/// shaded solid inside the base frame, coloured by condition number, the platform at one
/// reachable pose, and three sections through the middle of the volume.
#include <array>
#include <string>

#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/render/colour_scale.hpp"
#include "hexaglide/workspace/workspace_boundary.hpp"

namespace hexaglide::render {

struct WorkspacePicture {
  std::string title;
  /// The boundary of the volume (world frame, mm) with a condition number at each vertex.
  WorkspaceBoundary boundary;
  /// The sections x-z, y-z and x-y (in this order), each through the middle of the volume.
  std::array<WorkspaceSection, 3> sections;
  /// Colours of the condition numbers (solid and sections alike), and what they are.
  ColourScale scale;
  std::string scale_label = "condition number of the scaled \u03a6q";
  /// Some values lie above scale.high (and share its colour): the bar's top says "at least".
  bool scale_clamped = false;
  /// A value to mark on the colour bar (e.g. the warning threshold), when inside the scale.
  double scale_mark = 0.0;
  /// The robot is drawn at this reachable pose (ik == inverse_kinematics(robot, pose)).
  Pose pose;
  IkResult ik;
  /// Two lines of text at the bottom (orientation, step, points, volume, worst conditioning).
  std::array<std::string, 2> caption;
};

}  // namespace hexaglide::render
