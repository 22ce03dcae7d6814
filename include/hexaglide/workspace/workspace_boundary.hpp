#pragma once
/// The shape of the workspace for a fixed orientation, for files and pictures: its boundary as
/// a closed triangle mesh, and plane sections through it (docs/model.md "Workspace for a fixed
/// orientation"). Both are cut from the exact column intervals of column_interval.hpp on a grid of
/// their own, whose cell is chosen for the picture or the file, not the workspace's step.
#include <array>
#include <vector>

#include "hexaglide/workspace/workspace.hpp"

namespace hexaglide {

/// The boundary of the reachable volume of the platform centre: a closed triangle mesh
/// (every edge shared by exactly two triangles, in opposite directions), its triangles
/// counter-clockwise seen from outside. The top and bottom surfaces are the columns' upper and
/// lower ends over the footprint; walls stand where the footprint ends at a condition on
/// (x, y) alone (a bar's reach, the base hexagon); where the two ends meet, they meet.
struct WorkspaceBoundary {
  std::vector<Vector3> vertices_W;  ///< mm
  /// Condition number of the scaled Phi_q at each vertex (as PhiQConditioning::condition).
  std::vector<double> condition;
  std::vector<std::array<int, 3>> triangles;

  bool empty() const { return triangles.empty(); }
  /// The volume it encloses (mm^3), by the divergence theorem.
  double enclosed_volume() const;
};

/// The grid cell of the boundary's footprint for the thesis' robot: a hundredth of the base's
/// width (19.2 mm), about ten thousand triangles, whatever the workspace's step.
double default_boundary_cell(const Robot& robot);

/// The boundary at orientation `rpy` (rad), its footprint cut on a square grid of `cell` mm
/// (the boundary is found on each cell edge to 1e-11 of a cell; it is linear between). Empty
/// when no position is reachable. Throws std::invalid_argument for a cell that is not positive
/// and finite, gives more than a million cells, or a non-finite orientation.
WorkspaceBoundary workspace_boundary(const Robot& robot, const Vector3& rpy, double cell);

/// Which axis-parallel plane a section lies in.
enum class SectionPlane { xz, yz, xy };

/// A plane section of the workspace: the region of the plane inside, triangulated, in plane
/// coordinates (u, v) = (x, z) for xz, (y, z) for yz, (x, y) for xy (mm).
struct WorkspaceSection {
  SectionPlane plane = SectionPlane::xz;
  double at = 0.0;  ///< the plane: y = at (xz), x = at (yz) or z = at (xy), mm
  std::vector<Vector2> vertices;
  std::vector<double> condition;              ///< condition number of the scaled Phi_q at each vertex
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise in (u, v)
  std::vector<std::array<int, 2>> outline;    ///< the region's boundary, region on the left

  bool empty() const { return triangles.empty(); }
  /// Area of the region (mm^2).
  double area() const;
};

/// The section of the workspace at orientation `rpy` by `plane` at `at` (mm), cut on a grid of
/// `cell` mm over the base prism's bounding box. Throws as workspace_boundary.
WorkspaceSection workspace_section(const Robot& robot, const Vector3& rpy, SectionPlane plane, double at, double cell);

}  // namespace hexaglide
