#pragma once
/// The robot scene: what is drawn, in which colours, and where a world point lands in a picture.
#include <array>
#include <string>

#include <Eigen/Core>

#include "hexaglide/model/robot.hpp"
#include "hexaglide/render/image.hpp"

namespace hexaglide::render {

/// The two views of the thesis (section 3.2): Fig. 3.6 and Fig. 3.7.
enum class View {
  perspective,  ///< the whole robot from above and aside (azimuth -37.5 deg, elevation 28 deg)
  plan,         ///< orthographic, from above: x to the right, y up
};

/// What a robot picture contains beyond the robot itself. The defaults are the full picture;
/// the tests switch the annotations off to compare pictures geometrically.
struct SceneOptions {
  /// Title at the top left; empty: "Hexaglide: perspective view" or "Hexaglide: plan view".
  std::string title;
  bool caption = true;      ///< the pose and the six slider heights in a band at the bottom
  bool leg_labels = true;   ///< a numbered badge 1..6 beside each slider, in the leg's colour
  bool leg_colours = true;  ///< each long bar in its leg's colour (else all in palette().bar)
  bool axes = true;         ///< world axes at the origin: x red, y green, z blue, labelled
  bool grid = true;         ///< a floor grid, 100 mm squares
  bool legend = true;       ///< the key of part colours at the top right
};

/// The colours of the parts (before shading).
struct Palette {
  Rgb background{255, 255, 255};
  Rgb platform{52, 110, 190};  ///< the triangular plate
  Rgb slider{245, 150, 20};    ///< the six sliders
  Rgb rail{150, 155, 162};     ///< the six rails
  Rgb frame{72, 78, 88};       ///< the base prism: floor and top outlines, corner posts
  Rgb short_bar{60, 60, 66};   ///< the short bars of the platform
  Rgb joint{30, 30, 34};       ///< the joints B_i (spheres)
  Rgb bar{120, 120, 128};      ///< long bars when SceneOptions::leg_colours is off
  std::array<Rgb, 6> legs{
      {{214, 39, 40}, {44, 160, 44}, {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {23, 166, 182}}};
};

/// The renderer's palette.
const Palette& palette();

/// Where the robot is seen from in one view at one picture size. Depends on the robot's
/// geometry only (not on the pose), so every frame of a video shares one camera.
struct Camera {
  View view = View::perspective;
  int width = 0;  ///< picture size, pixels
  int height = 0;
  /// The 3-D viewport inside the picture (pixels, origin top-left): the band at the bottom is
  /// kept for the caption.
  int viewport_x = 0, viewport_y = 0, viewport_width = 0, viewport_height = 0;
  Eigen::Matrix4d view_matrix = Eigen::Matrix4d::Identity();        ///< world -> eye (mm)
  Eigen::Matrix4d projection_matrix = Eigen::Matrix4d::Identity();  ///< eye -> clip
  Eigen::Vector3d eye_W = Eigen::Vector3d::Zero();                  ///< camera position (perspective), mm
  Eigen::Vector3d view_direction_W = -Eigen::Vector3d::UnitZ();     ///< unit, into the scene

  /// The picture point (pixels: x to the right, y down, from the top-left corner of the
  /// picture; pixel (i, j) covers [i, i+1) x [j, j+1)) where world point p_W (mm) projects.
  Eigen::Vector2d project(const Eigen::Vector3d& p_W) const;
};

/// The camera of `view` for `robot` in a width x height picture.
/// Precondition: width, height > 0.
Camera make_camera(const Robot& robot, View view, int width, int height);

}  // namespace hexaglide::render
