#pragma once
/// The pictures of draw, fk and video (docs/interface.md "Files"): the process' renderer, made once,
/// and the helpers the commands share.
#include <string>

#include "context.hpp"
#include "hexaglide/kinematics/inverse_kinematics.hpp"
#include "hexaglide/render/renderer.hpp"

namespace hexaglide::app {

/// The renderer at the size of `--width` x `--height`, created on first use and kept in `ctx`.
/// Throws OutputError (status 3: the pictures cannot be made) when the off-screen context
/// cannot be created; the size itself is checked by the CLI (16 to kMaxImageSide).
render::Renderer& renderer(Context& ctx);

/// Smallest and largest image side the CLI accepts (pixels): the renderer's own limits.
inline constexpr int kMinImageSide = 16;
inline constexpr int kMaxImageSide = render::Renderer::kMaxSize;

/// A pose as a short title fragment, "(200, 100, 400 mm; 0.5236, 0, 0 rad)": mm without decimals
/// where they are whole, angles to 4 decimals, trailing zeros dropped.
std::string short_pose(const Pose& q);
/// Six slider heights the same way, to 2 decimals: "(1410, 1540.9, 1510.3, 1019.1, 931, 1297.9 mm)".
std::string short_heights(const Vector6& z);

/// Writes `name` (a PNG) of the robot at pose q (ik == inverse_kinematics(robot, q), reachable)
/// seen in `view`, titled `title`.
void write_robot_picture(Context& ctx, const std::string& name, const Pose& q, const IkResult& ik, render::View view,
                         const std::string& title);

/// Writes `image` as the PNG `name` in the output directory.
void write_png(Context& ctx, const std::string& name, const render::Image& image);

}  // namespace hexaglide::app
