// workspace and singularity_scan (docs/python.md "Workspace and singularities").
#include <cmath>
#include <optional>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "hexaglide/workspace/singularity_scan.hpp"
#include "hexaglide/workspace/workspace.hpp"
#include "io/report_format.hpp"

namespace hexaglide::python {
namespace {

/// What workspace returns: the core's figures and the grid points inside as arrays.
struct WorkspaceResult {
  Workspace workspace;
  py::array_t<double> points;     ///< (M, 3), mm
  py::array_t<double> condition;  ///< (M,), the scaled Phi_q's condition number there
};

/// Most grid points workspace returns as arrays (32 bytes each: 640 MB); a finer grid's
/// figures are still computed, without the points, when keep_points is False.
constexpr std::int64_t kMaxWorkspacePoints = 20'000'000;

WorkspaceResult workspace(const Robot& robot, const py::object& orientation, double step, bool keep_points) {
  const std::vector<double> rpy = vector_argument(orientation, 3, "orientation", "angle");
  WorkspaceResult r;
  {
    py::gil_scoped_release release;
    r.workspace = compute_workspace(robot, Vector3(rpy[0], rpy[1], rpy[2]), step);
  }
  const Workspace& w = r.workspace;
  if (!keep_points) {
    r.points = py::array_t<double>(std::vector<py::ssize_t>{0, 3});
    r.condition = py::array_t<double>(0);
    return r;
  }
  if (w.points > kMaxWorkspacePoints)
    throw py::value_error("step " + io::shortest(step) + " mm: " + std::to_string(w.points) +
                          " points inside, more than the " + std::to_string(kMaxWorkspacePoints) +
                          " returned as arrays; a larger step, or keep_points=False for the figures alone");
  r.points = py::array_t<double>({static_cast<py::ssize_t>(w.points), py::ssize_t{3}});
  r.condition = py::array_t<double>(static_cast<py::ssize_t>(w.points));
  double* p = r.points.mutable_data();
  double* c = r.condition.mutable_data();
  for (const WorkspaceColumn& column : w.columns) {
    for (int k = column.k_first; k <= column.k_last; ++k) {
      *p++ = column.i * w.grid.step;
      *p++ = column.j * w.grid.step;
      *p++ = k * w.grid.step;
      *c++ = grid_point_conditioning(robot, w, column, k).condition;
    }
  }
  return r;
}

SingularityScan singularity_scan(const Robot& robot, double max_angle, double step, int axes, double angle_spacing,
                                 double search_limit, int refine) {
  SingularityScanOptions o;
  o.max_angle = max_angle;
  o.step = step;
  o.axes = axes;
  o.angle_spacing = angle_spacing;
  o.search_limit = search_limit;
  o.refine = refine;
  if (const std::optional<std::string> error = find_scan_option_error(robot, o)) throw py::value_error(*error);
  py::gil_scoped_release release;
  return scan_singularities(robot, o);
}

}  // namespace

void bind_workspace(py::module_& m) {
  py::class_<WorkspaceResult>(m, "Workspace", R"(The workspace for one orientation on a grid.

volume: mm^3 (the exact interval lengths of every column times step^2); count: grid points
inside; bounds_min, bounds_max: the box of those points (mm); points: (M, 3) the points (mm);
condition: (M,) the scaled Phi_q's condition number at each; max_condition,
max_condition_position: the worst of it and where.)")
      .def_property_readonly(
          "volume", [](const WorkspaceResult& r) { return r.workspace.volume; },
          "The workspace's volume (mm^3): the exact interval lengths of every column times step^2.")
      .def_property_readonly(
          "count", [](const WorkspaceResult& r) { return r.workspace.points; }, "Grid points inside (a count).")
      .def_property_readonly(
          "step", [](const WorkspaceResult& r) { return r.workspace.grid.step; }, "The grid step (mm).")
      .def_property_readonly(
          "orientation", [](const WorkspaceResult& r) { return r.workspace.orientation; },
          "The fixed orientation (rx, ry, rz) (rad).")
      .def_property_readonly(
          "bounds_min", [](const WorkspaceResult& r) { return r.workspace.bounds_min; },
          "The box of the points inside: its lower corner (mm).")
      .def_property_readonly(
          "bounds_max", [](const WorkspaceResult& r) { return r.workspace.bounds_max; }, "Its upper corner (mm).")
      .def_property_readonly(
          "points", [](const WorkspaceResult& r) { return read_only(r.points); },
          "(M, 3): the grid points inside (mm); empty with keep_points=False.")
      .def_property_readonly(
          "condition", [](const WorkspaceResult& r) { return read_only(r.condition); },
          "(M,): the scaled Phi_q's condition number at each point, unitless.")
      .def_property_readonly(
          "max_condition", [](const WorkspaceResult& r) { return r.workspace.max_condition.value; },
          "The largest of it, unitless.")
      .def_property_readonly(
          "max_condition_position", [](const WorkspaceResult& r) { return r.workspace.max_condition.position; },
          "Where it is (mm).");
  m.def("workspace", &workspace, py::arg("robot"), py::arg("orientation") = py::make_tuple(0.0, 0.0, 0.0),
        py::arg("step") = 10.0, py::arg("keep_points") = true,
        R"(The workspace for a fixed orientation (thesis chapter 6, option 5), column by column in
closed form: the grid points (step mm apart) where the platform centre can be with the
orientation (rx, ry, rz) in rad. A Workspace; with keep_points=False its points and condition
arrays are empty (for grids of more than 20 million points inside, which are refused
otherwise). ValueError for a step that is not positive or gives too fine a grid.

>>> w = hexaglide.workspace(hexaglide.Robot(), (0, 0, 0), 10); w.volume, w.points.shape)");

  py::class_<SingularityScan>(m, "SingularityScan", R"(What singularity_scan found (docs/model.md "Singularities").

claim_holds: no singular pose with a rotation angle up to max_angle; first_singular_angle
(rad, or None) and first_singular_pose: the smallest one found, searching up to
searched_angle; worst_condition, worst_condition_pose, min_abs_det, min_abs_det_pose: over the
region; samples: poses evaluated.)")
      .def_readonly("claim_holds", &SingularityScan::claim_holds,
                    "True when no singular pose was found with a rotation angle up to max_angle.")
      .def_readonly("first_singular_angle", &SingularityScan::first_singular_angle,
                    "The smallest rotation angle of a singular pose found (rad), or None.")
      .def_property_readonly(
          "first_singular_pose",
          [](const SingularityScan& s) {
            return s.first_singular_angle ? py::object(six_array(s.first_singular_pose)) : py::object(py::none());
          },
          "That pose (mm, rad), or None.")
      .def_readonly("searched_angle", &SingularityScan::searched_angle, "The angle searched up to (rad).")
      .def_property_readonly(
          "worst_condition", [](const SingularityScan& s) { return s.worst_condition.value; },
          "The largest scaled condition number over the region, unitless.")
      .def_property_readonly(
          "worst_condition_pose", [](const SingularityScan& s) { return six_array(s.worst_condition.pose); },
          "Where it is (mm, rad).")
      .def_property_readonly(
          "min_abs_det", [](const SingularityScan& s) { return s.min_abs_det.value; },
          "The smallest |det| of the scaled Phi_q over the region, unitless.")
      .def_property_readonly(
          "min_abs_det_pose", [](const SingularityScan& s) { return six_array(s.min_abs_det.pose); },
          "Where it is (mm, rad).")
      .def_readonly("samples", &SingularityScan::samples, "Poses evaluated (a count).")
      .def_readonly("orientations", &SingularityScan::orientations, "Orientations sampled (a count).");
  const SingularityScanOptions d;
  m.def("singularity_scan", &singularity_scan, py::arg("robot"), py::arg("max_angle") = d.max_angle,
        py::arg("step") = d.step, py::arg("axes") = d.axes, py::arg("angle_spacing") = d.angle_spacing,
        py::arg("search_limit") = d.search_limit, py::arg("refine") = d.refine,
        R"(The sampled search for direct singularities (thesis section 7.2, `hexaglide singularities`):
every workspace column at `step` mm, rotations about `axes` axes at angles `angle_spacing` rad
apart up to max_angle (rad), and on to search_limit for the first singular angle; the `refine`
worst samples refined. A SingularityScan. Seconds of one core at the defaults; without the GIL.)");
}

}  // namespace hexaglide::python
