#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <Eigen/Geometry>

#include "gl/scene_detail.hpp"
#include "hexaglide/kinematics/pose.hpp"

namespace hexaglide::render {

const Palette& palette() {
  static const Palette p;
  return p;
}

Eigen::Vector2d Camera::project(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector4d clip = projection_matrix * view_matrix * p_W.homogeneous();
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return {viewport_x + 0.5 * (ndc.x() + 1.0) * viewport_width, viewport_y + 0.5 * (1.0 - ndc.y()) * viewport_height};
}

using Eigen::Matrix4d;
using Eigen::Vector3d;

namespace detail {

Matrix4d look_at(const Vector3d& eye, const Vector3d& target, const Vector3d& up) {
  const Vector3d f = (target - eye).normalized();
  const Vector3d s = f.cross(up).normalized();
  const Vector3d u = s.cross(f);
  Matrix4d m = Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Matrix4d perspective(double fovy, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(fovy / 2.0);
  Matrix4d m = Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2.0 * far * near / (near - far);
  m(3, 2) = -1.0;
  return m;
}

}  // namespace detail

namespace {

using detail::look_at;
using detail::perspective;

Matrix4d orthographic(double half_w, double half_h, double near, double far) {
  Matrix4d m = Matrix4d::Identity();
  m(0, 0) = 1.0 / half_w;
  m(1, 1) = 1.0 / half_h;
  m(2, 2) = -2.0 / (far - near);
  m(2, 3) = -(far + near) / (far - near);
  return m;
}

constexpr double kDeg = std::numbers::pi / 180.0;
// MATLAB's default 3-D view (view(3)), as in the thesis' Fig. 3.6, a little higher.
constexpr double kAzimuth = -37.5 * kDeg;
constexpr double kElevation = 28.0 * kDeg;
constexpr double kFovY = 30.0 * kDeg;

}  // namespace

namespace detail {

PictureLayout picture_layout(int width, int height) {
  PictureLayout l;
  l.scale = std::max(0.5, std::min(width / 1024.0, height / 768.0));
  l.title_height = static_cast<int>(std::lround(42 * l.scale));
  l.caption_height = static_cast<int>(std::lround(66 * l.scale));
  return l;
}

double floor_radius(const Robot& robot) { return 1.14 * robot.parameters().base_radius; }

Eigen::Vector3d world_axis_tip(const Robot& robot, int axis) {
  // x and y reach out from under the platform; z stays below the rails' lower end, where the
  // platform seldom is.
  const double rb = robot.parameters().base_radius;
  const double length = axis == 2 ? std::min(0.8 * robot.rail_bottom(), 0.3 * rb) : 0.72 * rb;
  return Eigen::Vector3d::Unit(axis) * length;
}

}  // namespace detail

Camera make_camera(const Robot& robot, View view, int width, int height) {
  const detail::PictureLayout layout = detail::picture_layout(width, height);
  Camera c;
  c.view = view;
  c.width = width;
  c.height = height;
  c.viewport_x = 0;
  c.viewport_y = layout.title_height;
  c.viewport_width = width;
  c.viewport_height = std::max(1, height - layout.title_height - layout.caption_height);
  const double aspect = static_cast<double>(c.viewport_width) / c.viewport_height;
  const double top = robot.rail_top();
  const double rb = robot.parameters().base_radius;
  const double rf = detail::floor_radius(robot);

  if (view == View::plan) {
    // Room for the floor disc and the leg badges outside the rails.
    const double half_h = 1.03 * rf;
    const double half_w = std::max(half_h * aspect, half_h);
    const double hh = half_w / aspect;
    c.eye_W = Vector3d(0, 0, top + 2000.0);
    c.view_direction_W = -Vector3d::UnitZ();
    c.view_matrix = look_at(c.eye_W, Vector3d(0, 0, 0), Vector3d::UnitY());
    c.projection_matrix = orthographic(half_w, hh, 100.0, top + 4000.0);
    return c;
  }

  std::vector<Vector3d> fit;
  for (int k = 0; k < 48; ++k) {
    const double t = 2.0 * std::numbers::pi * k / 48;
    fit.emplace_back(rf * std::cos(t), rf * std::sin(t), 0.0);
  }
  for (const Vector3d& v : robot.base_vertices_W()) fit.emplace_back(v.x(), v.y(), top);

  const Vector3d to_eye(std::cos(kElevation) * std::sin(kAzimuth), -std::cos(kElevation) * std::cos(kAzimuth),
                        std::sin(kElevation));
  Vector3d target(0, 0, 0.45 * top);
  double distance = 3.0 * std::hypot(rb, top);
  const double margin = 0.93;
  for (int iteration = 0; iteration < 12; ++iteration) {
    c.eye_W = target + distance * to_eye;
    c.view_matrix = look_at(c.eye_W, target, Vector3d::UnitZ());
    const double near = std::max(10.0, distance - 2.5 * std::hypot(rf, top));
    const double far = distance + 2.5 * std::hypot(rf, top);
    c.projection_matrix = perspective(kFovY, aspect, near, far);
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const Vector3d& p : fit) {
      const Eigen::Vector4d clip = c.projection_matrix * c.view_matrix * p.homogeneous();
      x0 = std::min(x0, clip.x() / clip.w());
      x1 = std::max(x1, clip.x() / clip.w());
      y0 = std::min(y0, clip.y() / clip.w());
      y1 = std::max(y1, clip.y() / clip.w());
    }
    const Vector3d right = c.view_matrix.block<1, 3>(0, 0).transpose();
    const Vector3d up = c.view_matrix.block<1, 3>(1, 0).transpose();
    const double half_h = distance * std::tan(kFovY / 2.0);
    target += right * (0.5 * (x0 + x1) * half_h * aspect) + up * (0.5 * (y0 + y1) * half_h);
    distance *= std::max((x1 - x0) / (2.0 * margin), (y1 - y0) / (2.0 * margin));
  }
  c.eye_W = target + distance * to_eye;
  c.view_direction_W = -to_eye;
  c.view_matrix = look_at(c.eye_W, target, Vector3d::UnitZ());
  return c;
}

namespace detail {

Lighting lighting_for(const Camera& camera) {
  Lighting l;
  if (camera.view == View::plan) {
    l.key = Vector3d::UnitZ();
    l.ambient = 0.40;
    l.key_strength = 0.45;
    l.fill_strength = 0.0;
    l.specular = 0.06;
    return l;
  }
  const Vector3d right = camera.view_matrix.block<1, 3>(0, 0).transpose();
  const Vector3d to_eye = -camera.view_direction_W;
  l.key = (0.55 * to_eye - 0.45 * right + 0.75 * Vector3d::UnitZ()).normalized();
  l.fill = (0.5 * to_eye + 0.8 * right - 0.1 * Vector3d::UnitZ()).normalized();
  l.ambient = 0.40;
  l.key_strength = 0.55;
  l.fill_strength = 0.32;
  l.specular = 0.22;
  return l;
}

namespace {

/// Sizes of the drawn parts follow the robot's size: mm of drawing per mm of the thesis' robot.
double drawn_unit(const Robot& robot) { return robot.parameters().base_radius / 959.0; }

Rgb leg_colour(int leg, const SceneOptions& options) {
  return options.leg_colours ? palette().legs[leg] : palette().bar;
}

}  // namespace

void build_robot_backdrop(const Robot& robot, const SceneOptions& options, Mesh& mesh) {
  const Palette& pal = palette();
  const double top = robot.rail_top();
  const double unit = drawn_unit(robot);
  const Vector3d z = Vector3d::UnitZ();

  // Floor: a light disc with a 100 mm grid (major lines every 500 mm).
  if (options.grid) {
    const double rf = floor_radius(robot);
    mesh.flat_disc(Vector3d(0, 0, -1.0), rf, z, Rgb{243, 244, 247}, 96);
    const double step = 100.0;
    const int n = static_cast<int>(std::floor(rf / step));
    for (int k = -n; k <= n; ++k) {
      const double c = k * step;
      const double half = std::sqrt(std::max(0.0, rf * rf - c * c));
      const bool major = k % 5 == 0;
      const Rgb colour = major ? Rgb{196, 199, 206} : Rgb{222, 224, 229};
      const double w = (major ? 4.0 : 2.5) * unit;
      mesh.flat_line(Vector3d(c, -half, 0), Vector3d(c, half, 0), w, z, colour);
      mesh.flat_line(Vector3d(-half, c, 0.2), Vector3d(half, c, 0.2), w, z, colour);
    }
  }

  // Base prism: corner posts, floor and top outlines.
  const auto& v = robot.base_vertices_W();
  for (int i = 0; i < kLegs; ++i) {
    const Vector3d a = v[i], b = v[(i + 1) % kLegs];
    const Vector3d at(a.x(), a.y(), top), bt(b.x(), b.y(), top);
    mesh.cylinder(a, at, 15 * unit, pal.frame, 16);
    mesh.cylinder(a, b, 12 * unit, pal.frame, 12);
    mesh.cylinder(at, bt, 12 * unit, pal.frame, 12);
    mesh.sphere(a, 15 * unit, pal.frame, 12, 6);
    mesh.sphere(at, 15 * unit, pal.frame, 12, 6);
  }
  // The rails, drawn before every moving part: one before the sliders and bars of other legs,
  // which it never touches, gives the samples it gave drawn between them.
  // Each rail as built: from its foot P_i along its own direction a_i for h_g (docs/model.md
  // "The machine as built").
  for (const Leg& leg : robot.legs()) {
    mesh.cylinder(leg.rail_point_W, leg.rail_point_W + robot.parameters().rail_length * leg.rail_direction_W, 13 * unit,
                  pal.rail, 16);
  }
}

void build_robot_moving_parts(const Robot& robot, const Pose& q, const IkResult& ik, const SceneOptions& options,
                              Mesh& mesh) {
  const Palette& pal = palette();
  const double unit = drawn_unit(robot);
  const Vector3d z = Vector3d::UnitZ();
  const auto& v = robot.base_vertices_W();
  for (int i = 0; i < kLegs; ++i) {
    const Vector3d& g = robot.rail_feet_W()[i];
    // Slider: a box on the rail, its long side along the hexagon side; on a tilted rail its
    // height along the rail and its sides square to it.
    const Vector3d& a = robot.leg(i).rail_direction_W;
    Vector3d along = (g - v[i]).normalized();
    if (a != z) along = (along - along.dot(a) * a).normalized();
    Vector3d out = along.cross(a);
    if (out.dot(Vector3d(g.x(), g.y(), 0)) < 0) out = -out;
    const Vector3d s = slider_point_W(robot, ik, i);
    mesh.box(s, along, out, a, Vector3d(50, 40, 66) * unit, pal.slider);
    // Long bar from the slider to the platform joint B_i.
    mesh.cylinder(s, ik.p_WB[i], 14 * unit, leg_colour(i, options), 18);
  }

  // Platform plate, short bars and joints, from the platform frame.
  const Vector3d c = ik.p_WC;
  const Eigen::Matrix3d rot = platform_rotation(q);
  const auto to_world = [&](const Vector3d& p_P) -> Vector3d { return c + rot * p_P; };
  std::vector<Vector3d> plate;
  for (const Vector3d& k : robot.corners_P()) plate.push_back(to_world(k));
  const Vector3d normal = rot * z;
  mesh.slab(plate, normal, 18 * unit, pal.platform);
  for (int i = 0; i < kLegs; ++i) {
    mesh.cylinder(to_world(robot.short_bar_roots_P()[i]), ik.p_WB[i], 11 * unit, pal.short_bar, 12);
    mesh.sphere(ik.p_WB[i], 20 * unit, pal.joint, 16, 9);
  }

  if (options.axes) {
    const Rgb colours[3] = {{220, 30, 30}, {20, 160, 40}, {30, 70, 220}};
    const Vector3d o(0, 0, 2.0 * unit);
    for (int a = 0; a < 3; ++a) {
      const Vector3d tip = o + world_axis_tip(robot, a);
      const Vector3d d = (tip - o).normalized();
      const Vector3d shaft_end = tip - d * 60 * unit;
      mesh.cylinder(o, shaft_end, 7 * unit, colours[a], 12);
      mesh.cone(shaft_end, tip, 20 * unit, colours[a], 16);
    }
    mesh.sphere(o, 12 * unit, Rgb{60, 60, 60}, 12, 6);
  }
}

void build_robot_mesh(const Robot& robot, const Pose& q, const IkResult& ik, const SceneOptions& options, Mesh& mesh) {
  build_robot_backdrop(robot, options, mesh);
  build_robot_moving_parts(robot, q, ik, options, mesh);
}

}  // namespace detail
}  // namespace hexaglide::render
