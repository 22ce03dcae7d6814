#include "output/ply_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hexaglide::app {

std::string workspace_ply(const WorkspaceBoundary& mesh, const render::ColourScale& scale,
                          const std::vector<std::string>& comments) {
  std::string s = "ply\nformat ascii 1.0\n";
  for (const std::string& c : comments) s += "comment " + c + "\n";
  s += "element vertex " + std::to_string(mesh.vertices_W.size()) + "\n";
  s += "property float x\nproperty float y\nproperty float z\nproperty float condition\n";
  s += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  s += "element face " + std::to_string(mesh.triangles.size()) + "\n";
  s += "property list uchar int vertex_indices\nend_header\n";
  s.reserve(s.size() + mesh.vertices_W.size() * 56 + mesh.triangles.size() * 24);
  char line[128];
  for (std::size_t k = 0; k < mesh.vertices_W.size(); ++k) {
    const Vector3& v = mesh.vertices_W[k];
    // A float has no infinity in every reader: a singular vertex gets a huge finite value.
    const double condition = std::isfinite(mesh.condition[k]) ? std::min(mesh.condition[k], 1e30) : 1e30;
    const render::Rgb c = scale.colour(mesh.condition[k]);
    const int n = std::snprintf(line, sizeof line, "%.4f %.4f %.4f %.7g %d %d %d\n", v.x(), v.y(), v.z(), condition,
                                c.r, c.g, c.b);
    s.append(line, static_cast<std::size_t>(n));
  }
  for (const auto& t : mesh.triangles) {
    const int n = std::snprintf(line, sizeof line, "3 %d %d %d\n", t[0], t[1], t[2]);
    s.append(line, static_cast<std::size_t>(n));
  }
  return s;
}

}  // namespace hexaglide::app
