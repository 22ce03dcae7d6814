#include "commands/workspace/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "hexaglide/kinematics/jacobian.hpp"
#include "hexaglide/render/renderer.hpp"
#include "hexaglide/workspace/workspace.hpp"
#include "hexaglide/workspace/workspace_boundary.hpp"
#include "io/report_format.hpp"
#include "output/output_files.hpp"
#include "output/pictures.hpp"
#include "output/ply_file.hpp"
#include "output/progress_line.hpp"

namespace hexaglide::app {

namespace {

/// Above this the colour scale saturates: the pose is singular for every practical purpose
/// (a slider error of 1 um moves the platform by 10 mm or more), and a scale reaching 1e16
/// would squeeze every other value into one colour.
constexpr double kScaleCeiling = 1e4;

/// What compute_workspace and the cuts throw when they cannot treat the robot (a column that
/// is not one interval, std::domain_error) is the robot's fault: bad input (docs/interface.md,
/// status 2), with their message.
template <class F>
auto refused_as_input(F&& compute) {
  try {
    return compute();
  } catch (const std::domain_error& e) {
    throw InputError(std::string("workspace: ") + e.what());
  }
}

std::string litres(double mm3) { return fixed(mm3 / 1e6, 3); }

std::string position_text(const Vector3& p) {
  // Appended piece by piece: GCC 12 warns falsely on "(" + std::string (PR 105329).
  std::string s(1, '(');
  for (int k = 0; k < 3; ++k) (s += fixed(p[k], 1)) += k < 2 ? ", " : ") mm";
  return s;
}

nlohmann::json to_json(const Vector3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

/// workspace_points.csv: x,y,z,condition of every grid point inside, streamed.
void write_points(Context& ctx, const Workspace& w) {
  AtomicFile file = ctx.output.open("workspace_points.csv");
  BufferedWriter out(file);
  out.put("x,y,z,condition\n");
  const double step = w.grid.step;
  for (const WorkspaceColumn& c : w.columns) {
    for (int k = c.k_first; k <= c.k_last; ++k) {
      out.put(c.i * step);
      out.put(',');
      out.put(c.j * step);
      out.put(',');
      out.put(k * step);
      out.put(',');
      out.put(grid_point_conditioning(ctx.robot, w, c, k).condition);
      out.put('\n');
    }
  }
  out.flush();
  file.commit();
}

/// A reachable pose to draw the platform at: the highest point inside (nearest the middle of
/// the bounds among the highest), so that the platform sits on top of the solid, in view.
Pose platform_pose(const Workspace& w) {
  const Vector3 middle = 0.5 * (w.bounds_min + w.bounds_max);
  const WorkspaceColumn* best = nullptr;
  double best_d = 0.0;
  for (const WorkspaceColumn& c : w.columns) {
    if (c.points() == 0) continue;
    const double d = std::hypot(c.i * w.grid.step - middle.x(), c.j * w.grid.step - middle.y());
    if (best == nullptr || c.k_last > best->k_last || (c.k_last == best->k_last && d < best_d)) {
      best = &c;
      best_d = d;
    }
  }
  return Pose(Vector3(best->i * w.grid.step, best->j * w.grid.step, best->k_last * w.grid.step), w.orientation);
}

void write_picture(Context& ctx, const Workspace& w, const WorkspaceBoundary& boundary,
                   const render::ColourScale& scale) {
  render::WorkspacePicture picture;
  picture.boundary = boundary;
  picture.scale = scale;
  picture.scale_mark = ctx.robot.parameters().limits.max_condition_number;
  picture.scale_clamped = !(w.max_condition.value <= scale.high);
  const Vector3 middle = 0.5 * (w.bounds_min + w.bounds_max);
  // Sections on a finer grid than the mesh: three hundred cells across the base.
  const double cell = 2.0 * ctx.robot.parameters().base_radius / 300.0;
  picture.sections = refused_as_input([&] {
    return std::array{workspace_section(ctx.robot, w.orientation, SectionPlane::xz, middle.y(), cell),
                      workspace_section(ctx.robot, w.orientation, SectionPlane::yz, middle.x(), cell),
                      workspace_section(ctx.robot, w.orientation, SectionPlane::xy, middle.z(), cell)};
  });
  picture.pose = platform_pose(w);
  picture.ik = inverse_kinematics(ctx.robot, picture.pose);
  picture.title = "workspace: orientation (" + fixed(w.orientation[0], 4) + ", " + fixed(w.orientation[1], 4) + ", " +
                  fixed(w.orientation[2], 4) + ") rad, coloured by the condition number of the scaled \u03a6q";
  picture.caption[0] = std::to_string(w.points) + " grid points inside (step " + shortest(w.grid.step) +
                       " mm), volume " + litres(w.volume) + " litres; bounds x " + fixed(w.bounds_min.x(), 0) + " to " +
                       fixed(w.bounds_max.x(), 0) + ", y " + fixed(w.bounds_min.y(), 0) + " to " +
                       fixed(w.bounds_max.y(), 0) + ", z " + fixed(w.bounds_min.z(), 0) + " to " +
                       fixed(w.bounds_max.z(), 0) + " mm";
  picture.caption[1] = "worst condition number " + fixed(w.max_condition.value, 1) + " at " +
                       position_text(w.max_condition.position) + "; the platform drawn at " +
                       position_text(picture.pose.position()) + "; dashed: where the other sections cut";
  render::Renderer& r = renderer(ctx);
  write_png(ctx, "workspace.png", r.draw_workspace(ctx.robot, picture));
}

}  // namespace

std::optional<OptionError> find_workspace_option_error(const WorkspaceOptions& options) {
  return check_positive("step", options.step, kMaxWorkspaceStep);
}

// docs/interface.md: "Bad input: a step ... so small that the grid would not fit in memory",
// checked before any work from the number of columns alone.
void check_grid_step(const Robot& robot, double step) {
  const double columns = workspace_column_count(robot, step);
  if (!(columns <= kMaxWorkspaceColumns)) {
    // Columns grow as 1 / step^2.
    const double smallest = step * std::sqrt(columns / kMaxWorkspaceColumns);
    char text[256];
    std::snprintf(text, sizeof text,
                  "grid step %s mm: the grid would have %.3g columns, more than the %.0f that fit in memory; "
                  "use a step of at least %.2f mm",
                  shortest(step).c_str(), columns, kMaxWorkspaceColumns, std::ceil(smallest * 100.0) / 100.0);
    // The step's: the menu asks for it again (docs/interface.md "The menu").
    throw OptionInputError(OptionError{"step", text, ""}, text);
  }
}

ExitStatus run_workspace(const WorkspaceOptions& options, Context& ctx) {
  throw_if_invalid(find_workspace_option_error(options));
  check_grid_step(ctx.robot, options.step);
  const Workspace w = refused_as_input([&] {
    ProgressLine line(ctx);  // erased before anything is reported
    return compute_workspace(ctx.robot, options.orientation, options.step, line.sink());
  });
  if (w.empty()) {
    ctx.err << "No position is in the workspace at orientation " << format_vector(options.orientation, 4)
            << " rad: no grid point of step " << shortest(options.step) << " mm passes the pose check\n";
    if (ctx.common.json)
      ctx.out << nlohmann::json{{"orientation", to_json(options.orientation)},
                                {"step", options.step},
                                {"points", 0},
                                {"volume", w.volume},
                                {"bounds", nullptr},
                                {"worst_condition", nullptr},
                                {"min_abs_det_phi_q", nullptr},
                                {"files", ctx.output.written()}}
                     .dump(2)
              << '\n';
    return ExitStatus::no_solution;
  }
  if (options.points && static_cast<double>(w.points) > kMaxWorkspacePointRows)
    throw InputError("--points: workspace_points.csv would have " + std::to_string(w.points) + " rows (about " +
                     fixed(w.points * 40.0 / 1e9, 0) + " GB), more than " + fixed(kMaxWorkspacePointRows, 0) +
                     "; use a coarser step");

  // The boundary on its own grid: never finer than the step, never coarser than a hundredth
  // of the base (so the file stays small at any step).
  const WorkspaceBoundary boundary = refused_as_input([&] {
    return workspace_boundary(ctx.robot, options.orientation, std::max(options.step, default_boundary_cell(ctx.robot)));
  });
  std::vector<double> figures = boundary.condition;
  figures.push_back(w.max_condition.value);
  render::ColourScale scale = render::ColourScale::spanning(figures);
  scale.high = std::min(scale.high, std::max(kScaleCeiling, 1.5 * scale.low));
  const std::string scale_note = "red, green, blue: condition on a log scale from " + shortest(scale.low) +
                                 " (blue) to " + shortest(scale.high) + " (red)";
  ctx.output.write_file(
      "workspace.ply",
      workspace_ply(boundary, scale,
                    {"hexaglide workspace: boundary of the reachable positions of the platform centre C (mm)",
                     "orientation rx ry rz = " + shortest(options.orientation[0]) + " " +
                         shortest(options.orientation[1]) + " " + shortest(options.orientation[2]) + " rad",
                     "condition: 2-norm condition number of Phi_q with its rotational columns divided by s_2 = " +
                         shortest(ctx.robot.joint_radius()) + " mm",
                     scale_note}));
  if (options.points) write_points(ctx, w);
  if (!ctx.common.no_images) write_picture(ctx, w, boundary, scale);

  if (ctx.common.json) {
    ctx.out << nlohmann::json{{"orientation", to_json(options.orientation)},
                              {"step", options.step},
                              {"points", w.points},
                              {"volume", w.volume},
                              {"bounds", {{"min", to_json(w.bounds_min)}, {"max", to_json(w.bounds_max)}}},
                              {"worst_condition",
                               {{"value", finite_or_null(w.max_condition.value)},
                                {"position", to_json(w.max_condition.position)}}},
                              {"min_abs_det_phi_q", w.min_abs_det.value},
                              {"files", ctx.output.written()}}
                   .dump(2)
            << '\n';
    return ExitStatus::ok;
  }
  std::int64_t near_singular = 0;
  const double limit = ctx.robot.parameters().limits.max_condition_number;
  for (const WorkspaceColumn& c : w.columns) {
    if (ctx.robot.has_vertical_rails()) {
      if (c.conditioning.condition > limit) near_singular += c.points();
      continue;
    }
    for (int k = c.k_first; k <= c.k_last; ++k)
      near_singular += grid_point_conditioning(ctx.robot, w, c, k).condition > limit;
  }
  ctx.out << "Workspace for a fixed orientation\n"
          << "  orientation (rx, ry, rz) = " << format_vector(options.orientation, 4) << " rad\n"
          << "  grid step = " << shortest(options.step) << " mm\n"
          << "  points inside = " << w.points << " (grid points, x, y and z multiples of the step)\n"
          << "  volume = " << fixed(w.volume, 0) << " mm^3 = " << litres(w.volume) << " litres\n"
          << "  bounds (mm): x " << fixed(w.bounds_min.x(), 1) << " to " << fixed(w.bounds_max.x(), 1) << ", y "
          << fixed(w.bounds_min.y(), 1) << " to " << fixed(w.bounds_max.y(), 1) << ", z " << fixed(w.bounds_min.z(), 1)
          << " to " << fixed(w.bounds_max.z(), 1) << "\n"
          << "Worst conditioning (Phi_q with its rotational columns divided by s_2 = "
          << fixed(ctx.robot.joint_radius(), 4) << " mm: unit-free; "
          << (ctx.robot.has_vertical_rails() ? "constant along each vertical line"
                                             : "a tilted rail: over every grid point inside")
          << "):\n"
          << "  largest condition number = "
          << (std::isfinite(w.max_condition.value) ? fixed(w.max_condition.value, 4)
                                                   : std::string("infinite (singular)"))
          << " at " << position_text(w.max_condition.position) << "\n"
          << "  smallest |det| = " << format_error(w.min_abs_det.value) << " at "
          << position_text(w.min_abs_det.position) << "\n";
  if (near_singular > 0)
    ctx.out << "  " << near_singular << " of the points (" << fixed(100.0 * near_singular / w.points, 1)
            << "%) are close to a direct singularity (condition number above " << shortest(limit) << ")\n";
  return ExitStatus::ok;
}

}  // namespace hexaglide::app
