// The workspace picture (Renderer::draw_workspace): the 3-D view of the solid in the base
// frame on the left, the colour bar in a strip at its right edge, the three sections stacked on
// the right.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "gl/scene_detail.hpp"
#include "pictures/chart_colours.hpp"
#include "pictures/map_parts_detail.hpp"
#include "pictures/workspace_picture_detail.hpp"

namespace hexaglide::render::detail {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

const Rgb kSectionGrid{232, 234, 238};  // lighter than the plots' kGrid
const Rgb kOutline{40, 42, 48};

/// The box of the boundary's vertices (mm); a unit box about the origin when empty.
void solid_box(const WorkspaceBoundary& b, Vector3d& lo, Vector3d& hi) {
  lo = Vector3d::Constant(1e300);
  hi = -lo;
  for (const Vector3d& v : b.vertices_W) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  if (b.vertices_W.empty()) {
    lo = Vector3d::Constant(-1.0);
    hi = Vector3d::Constant(1.0);
  }
}

/// The (u, v) axes of section k in the world: x-z, y-z, x-y.
constexpr int kU[3] = {0, 1, 0};
constexpr int kV[3] = {2, 2, 1};
const char* const kAxisName[3] = {"x", "y", "z"};

}  // namespace

WorkspaceLayout workspace_layout(const WorkspacePicture& picture, int width, int height) {
  const PictureLayout base = picture_layout(width, height);
  WorkspaceLayout l;
  l.scale = base.scale;
  l.title_height = base.title_height;
  l.caption_height = base.caption_height;
  const double s = l.scale;
  l.view_width = static_cast<int>(std::lround(0.6 * width));
  const double body_top = l.title_height, body_bottom = height - l.caption_height;
  // The colour bar in a strip of its own at the right edge of the 3-D view, its labels to its
  // left: clear of the scene, whose camera is fitted to the rest.
  l.scene_width = static_cast<int>(std::lround(l.view_width - 104 * s));
  l.bar_right = l.view_width - 14 * s;
  l.bar_left = l.bar_right - 16 * s;
  l.bar_top = body_top + 0.18 * (body_bottom - body_top);
  l.bar_bottom = body_bottom - 0.18 * (body_bottom - body_top);
  // Three panels stacked on the right, one scale (mm per pixel) for all, equal in u and v.
  Vector3d lo, hi;
  solid_box(picture.boundary, lo, hi);
  const Vector3d pad = 0.06 * (hi - lo) + Vector3d::Constant(20.0);
  lo -= pad;
  hi += pad;
  const double column_left = l.view_width + 8 * s, column_right = width - 14 * s;
  const double panel_height = (body_bottom - body_top) / 3.0;
  double mm_per_pixel = 0;
  for (int k = 0; k < 3; ++k) {
    SectionPanel& p = l.panels[k];
    p.panel_top = body_top + k * panel_height;
    p.left = column_left + 62 * s;
    p.right = column_right;
    p.top = p.panel_top + 28 * s;
    p.bottom = p.panel_top + panel_height - 38 * s;
    mm_per_pixel = std::max({mm_per_pixel, (hi[kU[k]] - lo[kU[k]]) / std::max(1.0, p.right - p.left),
                             (hi[kV[k]] - lo[kV[k]]) / std::max(1.0, p.bottom - p.top)});
  }
  for (int k = 0; k < 3; ++k) {
    SectionPanel& p = l.panels[k];
    p.mm_per_pixel = mm_per_pixel;
    p.tick = tick_spacing(mm_per_pixel, 42 * s);
    // Centre the data in the box; the box keeps its size (the unused part stays empty).
    p.u0 = 0.5 * (lo[kU[k]] + hi[kU[k]]) - 0.5 * (p.right - p.left) * mm_per_pixel;
    p.v0 = 0.5 * (lo[kV[k]] + hi[kV[k]]) - 0.5 * (p.bottom - p.top) * mm_per_pixel;
  }
  return l;
}

Camera workspace_camera(const Robot& robot, const WorkspaceLayout& layout, int height) {
  // The robot's own perspective camera, made for a picture as wide as the view: its viewport
  // leaves the same title and caption bands.
  return make_camera(robot, View::perspective, layout.scene_width, height);
}

Lighting solid_lighting(const Camera& camera) {
  Lighting l = lighting_for(camera);
  l.ambient = 0.80;
  l.key_strength = 0.20;
  l.fill_strength = 0.0;
  l.specular = 0.0;
  return l;
}

void build_workspace_solid(const WorkspacePicture& picture, Mesh& mesh) {
  const WorkspaceBoundary& b = picture.boundary;
  // Smooth shading: each corner takes the area-weighted normal of the triangles about its
  // vertex, unless that turns more than 50 degrees from its own triangle's (the creases where
  // the walls meet the top and bottom stay sharp).
  std::vector<Vector3d> vertex_normal(b.vertices_W.size(), Vector3d::Zero());
  std::vector<Vector3d> face_normal(b.triangles.size(), Vector3d::Zero());
  for (std::size_t f = 0; f < b.triangles.size(); ++f) {
    const auto& t = b.triangles[f];
    const Vector3d cross = (b.vertices_W[t[1]] - b.vertices_W[t[0]]).cross(b.vertices_W[t[2]] - b.vertices_W[t[0]]);
    if (!(cross.norm() > 0.0)) continue;  // a sliver of zero area: nothing to see
    face_normal[f] = cross.normalized();
    for (int k = 0; k < 3; ++k) vertex_normal[t[k]] += cross;
  }
  const double crease = std::cos(50.0 * 3.14159265358979 / 180.0);
  for (std::size_t f = 0; f < b.triangles.size(); ++f) {
    if (face_normal[f].isZero()) continue;
    const auto& t = b.triangles[f];
    Vector3d p[3], normals[3];
    Rgb colours[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = b.vertices_W[t[k]];
      const Vector3d smooth = vertex_normal[t[k]].normalized();
      normals[k] = smooth.dot(face_normal[f]) > crease ? smooth : face_normal[f];
      colours[k] = picture.scale.colour(b.condition[t[k]]);
    }
    mesh.triangle(p, normals, colours);
  }
}

void build_section_panels(const WorkspacePicture& picture, const WorkspaceLayout& layout, Mesh& mesh) {
  const double s = layout.scale;
  const Vector3d n = Vector3d::UnitZ(), zero = Vector3d::Zero();
  const auto at = [](const Vector2d& p) { return Vector3d(p.x(), p.y(), 0.0); };
  // Where the other two sections cut each panel (dashed): the planes' coordinates.
  const double plane_of[3] = {picture.sections[1].at, picture.sections[0].at, picture.sections[2].at};  // x, y, z
  for (int k = 0; k < 3; ++k) {
    const SectionPanel& p = layout.panels[k];
    const WorkspaceSection& section = picture.sections[k];
    // Grid lines at the ticks.
    for (double u = std::ceil(p.u0 / p.tick) * p.tick; u <= p.u1(); u += p.tick) {
      const double x = p.to_pixel(u, 0).x();
      mesh.flat_line(Vector3d(x, p.top, 0), Vector3d(x, p.bottom, 0), 1.0 * s, n, kSectionGrid);
      mesh.flat_line(Vector3d(x, p.bottom, 0), Vector3d(x, p.bottom + 5 * s, 0), 1.3 * s, n, kAxis);
    }
    for (double v = std::ceil(p.v0 / p.tick) * p.tick; v <= p.v1(); v += p.tick) {
      const double y = p.to_pixel(0, v).y();
      mesh.flat_line(Vector3d(p.left, y, 0), Vector3d(p.right, y, 0), 1.0 * s, n, kSectionGrid);
      mesh.flat_line(Vector3d(p.left - 5 * s, y, 0), Vector3d(p.left, y, 0), 1.3 * s, n, kAxis);
    }
    // The region, each corner in its colour, then its outline.
    for (const auto& t : section.triangles) {
      const Vector3d q[3] = {at(p.to_pixel(section.vertices[t[0]].x(), section.vertices[t[0]].y())),
                             at(p.to_pixel(section.vertices[t[1]].x(), section.vertices[t[1]].y())),
                             at(p.to_pixel(section.vertices[t[2]].x(), section.vertices[t[2]].y()))};
      const Vector3d normals[3] = {zero, zero, zero};
      const Rgb colours[3] = {picture.scale.colour(section.condition[t[0]]),
                              picture.scale.colour(section.condition[t[1]]),
                              picture.scale.colour(section.condition[t[2]])};
      mesh.triangle(q, normals, colours);
    }
    for (const auto& e : section.outline)
      mesh.flat_line(at(p.to_pixel(section.vertices[e[0]].x(), section.vertices[e[0]].y())),
                     at(p.to_pixel(section.vertices[e[1]].x(), section.vertices[e[1]].y())), 1.4 * s, n, kOutline);
    // The other sections' planes, dashed.
    const auto dashed = [&](Vector2d a, Vector2d b) {
      const double length = (b - a).norm(), dash = 7 * s;
      for (double t = 0; t < length; t += 2 * dash)
        mesh.flat_line(at(a + (b - a) * (t / length)), at(a + (b - a) * (std::min(length, t + dash) / length)), 1.2 * s,
                       n, kMuted);
    };
    const double u_plane = plane_of[kU[k]], v_plane = plane_of[kV[k]];
    dashed(p.to_pixel(u_plane, p.v0), p.to_pixel(u_plane, p.v1()));
    dashed(p.to_pixel(p.u0, v_plane), p.to_pixel(p.u1(), v_plane));
    build_panel_box(p, s, mesh);
  }
}

void annotate_workspace(Image& image, TextPainter& text, const Robot& robot, const Camera& camera,
                        const WorkspacePicture& picture, const WorkspaceLayout& layout) {
  const double s = layout.scale;
  const auto px = [s](double v) { return static_cast<int>(std::lround(v * s)); };

  // The world axes' names beyond their arrows, as in the robot pictures; not z, whose arrow
  // stands inside the solid (the workspace is above the base's centre).
  const Rgb axis_colours[2] = {{200, 20, 20}, {10, 140, 30}};
  const Vector2d origin = camera.project(Vector3d::Zero());
  for (int a = 0; a < 2; ++a) {
    Vector2d p = camera.project(world_axis_tip(robot, a));
    p += (p - origin).normalized() * 13 * s;
    const TextStyle style{px(18), Weight::bold, axis_colours[a], 2};
    text.draw(image, p.x(), p.y() + text.cap_height(style.size, style.weight) / 2.0, kAxisName[a], style,
              Align::centre);
  }

  // Title.
  TextStyle title{px(21), Weight::bold, kInk};
  while (title.size > px(13) && text.width(picture.title, title) > image.width - 32 * s) --title.size;
  text.draw(image, 16 * s, layout.title_height * 0.70, picture.title, title);

  // Colour bar: low at the bottom, high at the top, labelled to its left.
  draw_colour_bar(image, text, s,
                  {layout.bar_left, layout.bar_top, layout.bar_right, layout.bar_bottom, picture.scale,
                   picture.scale_label, picture.scale_clamped, picture.scale_mark});

  // Panels: title, tick labels, axis names.
  const TextStyle panel_title{px(14), Weight::bold, kInk};
  const char* const plane_name[3] = {"y", "x", "z"};
  const char* const section_name[3] = {"x\u2013z section", "y\u2013z section", "x\u2013y section"};
  for (int k = 0; k < 3; ++k) {
    const SectionPanel& p = layout.panels[k];
    const WorkspaceSection& section = picture.sections[k];
    text.draw(image, 0.5 * (p.left + p.right), p.panel_top + 19 * s,
              std::string(section_name[k]) + " at " + plane_name[k] + " = " + format_fixed(section.at, 0) + " mm" +
                  (section.empty() ? " (empty)" : ""),
              panel_title, Align::centre);
    annotate_panel_axes(image, text, p, s, std::string(kAxisName[kU[k]]) + " (mm)",
                        std::string(kAxisName[kV[k]]) + " (mm)");
  }

  draw_caption_band(image, text, s, layout.caption_height, picture.caption);
}

}  // namespace hexaglide::render::detail
