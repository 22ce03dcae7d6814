// calibrate and accuracy (docs/python.md "The machine as built"): the program's calibration
// from whole-pose measurements and its map of the pose error that tolerances buy.
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "hexaglide/calibration/accuracy.hpp"
#include "hexaglide/calibration/calibration.hpp"
#include "io/parameter_list.hpp"
#include "io/report_format.hpp"
#include "io/tolerances_file.hpp"

namespace hexaglide::python {
namespace {

/// What calibrate returns: the core's result and the identified robot.
struct Calibration {
  CalibrationResult result;
  Robot robot;
};

Calibration calibrate(const Robot& robot, const py::object& readings, const py::object& poses, const py::object& noise,
                      const py::object& parameters) {
  const Rows z = rows_argument(readings, 6, "readings", "reading");
  const Rows q = rows_argument(poses, 6, "poses", "coordinate");
  if (z.count != q.count)
    throw py::value_error("readings and poses: " + std::to_string(z.count) + " and " + std::to_string(q.count) +
                          " rows: one pose per row of readings");
  const std::vector<double> sd = vector_argument(noise, 2, "noise", "standard deviation");
  std::vector<CalibrationMeasurement> measurements(z.count);
  for (std::size_t k = 0; k < z.count; ++k) {
    measurements[k].z = SliderHeights(Eigen::Map<const Vector6>(z.row(k)));
    measurements[k].pose = Pose(Eigen::Map<const Vector6>(q.row(k)));
  }
  CalibrationOptions options;
  options.noise = {sd[0], sd[1]};
  if (!parameters.is_none()) {
    std::string list;
    for (const py::handle name : parameters) list += (list.empty() ? "" : ",") + name.cast<std::string>();
    options.parameters = io::parse_parameter_list(list);
  }
  CalibrationResult result;
  {
    py::gil_scoped_release release;
    result = hexaglide::calibrate(robot, measurements, options);
  }
  if (!result.solved())
    throw py::value_error(result.measurement >= 0
                              ? "measurement " + std::to_string(result.measurement + 1) + ": " + result.message
                              : result.message);
  Robot identified(result.identified_robot);
  return {std::move(result), std::move(identified)};
}

py::list parameter_rows(const CalibrationResult& r) {
  py::list out;
  for (const ParameterEstimate& e : r.parameters) {
    py::dict row;
    row["name"] = parameter_name(e.parameter);
    row["nominal"] = e.nominal;
    row["identified"] = e.identified;
    row["sd"] = e.sd ? py::cast(*e.sd) : py::none();
    out.append(row);
  }
  return out;
}

py::list unidentifiable_rows(const CalibrationResult& r) {
  py::list out;
  for (const UnidentifiableCombination& c : r.unidentifiable) {
    py::dict row;
    row["combination"] = c.weights;
    row["singular_value"] = c.singular_value;
    out.append(row);
  }
  return out;
}

AccuracyMap accuracy(const Robot& robot, const py::dict& tolerances, const py::object& orientation, double step) {
  const std::string text = py::module_::import("json").attr("dumps")(tolerances).cast<std::string>();
  const Tolerances t = io::parse_tolerances(text, "tolerances dict");
  const std::vector<double> rpy = vector_argument(orientation, 3, "orientation", "angle");
  py::gil_scoped_release release;
  return map_accuracy(robot, t, Vector3(rpy[0], rpy[1], rpy[2]), step);
}

}  // namespace

void bind_calibration(py::module_& m) {
  py::class_<Calibration>(m, "Calibration", "What calibrate found (docs/calibration.md).")
      .def_property_readonly(
          "robot", [](const Calibration& c) { return c.robot; },
          "The identified robot: the nominal one with every identified value in its legs.")
      .def_property_readonly(
          "parameters", [](const Calibration& c) { return parameter_rows(c.result); },
          "Each parameter: {'name' (e.g. legs.3.bar_length), 'nominal', 'identified' (mm; a slope for "
          "rail_direction), 'sd' (None when left at nominal)}.")
      .def_property_readonly(
          "unidentifiable", [](const Calibration& c) { return unidentifiable_rows(c.result); },
          "The combinations the measurements cannot determine, a list of dicts: {'combination': [(name, weight)], "
          "'singular_value' (relative to the largest)}; left at nominal.")
      .def_property_readonly(
          "residual_rms_before",
          [](const Calibration& c) { return py::make_tuple(c.result.rms_before.position, c.result.rms_before.angle); },
          "RMS residual of the nominal robot, (position mm, angle rad).")
      .def_property_readonly(
          "residual_rms_after",
          [](const Calibration& c) { return py::make_tuple(c.result.rms_after.position, c.result.rms_after.angle); },
          "RMS residual of the identified robot, (position mm, angle rad).")
      .def_property_readonly(
          "chi_square_per_dof", [](const Calibration& c) { return c.result.chi_square_per_dof; },
          "Chi-square per degree of freedom, unitless: about 1 when the model and the stated noise explain the "
          "residuals.")
      .def_property_readonly(
          "model_explains", [](const Calibration& c) { return c.result.model_explains; },
          "True when the chi-square per degree of freedom is at most 4: the residuals within twice the noise.")
      .def_property_readonly(
          "condition_number", [](const Calibration& c) { return c.result.condition_number; },
          "Of the column-scaled identification Jacobian on the identifiable subspace, unitless.")
      .def("__repr__", [](const Calibration& c) {
        return "hexaglide.Calibration(parameters=" + std::to_string(c.result.parameters.size()) +
               ", unidentifiable=" + std::to_string(c.result.unidentifiable.size()) +
               ", residual_rms_after=" + io::shortest(c.result.rms_after.position) +
               " mm, chi_square_per_dof=" + io::shortest(c.result.chi_square_per_dof) +
               ", model_explains=" + (c.result.model_explains ? "True" : "False") + ")";
      });

  m.def("calibrate", &calibrate, py::arg("robot"), py::arg("readings"), py::arg("poses"),
        py::arg("noise") = py::make_tuple(0.01, 5e-5), py::arg("parameters") = py::none(),
        R"(The machine as built from whole-pose measurements (docs/calibration.md), as
`hexaglide calibrate --measurements` does: weighted nonlinear least squares (Ceres), with each
parameter's standard deviation and the combinations the measurements cannot determine.

robot: the nominal robot. readings: (N, 6) slider readings, mm. poses: (N, 6) measured poses
(x, y, z mm, rx, ry, rz rad). noise: (position mm, angle rad), the instrument's standard
deviations. parameters: a list of group names (rail_point, rail_direction, bar_length,
platform_joint, encoder_offset) and parameter names (legs.3.bar_length); None: the 48 default.
Raises ValueError for measurements that cannot be calibrated (too few, an unreachable pose).)");

  py::class_<AccuracyMap>(m, "Accuracy", "The pose error tolerances buy over a workspace (docs/accuracy.md).")
      .def_readonly("position_rms", &AccuracyMap::position_rms, "RMS over the map of |dC|, mm.")
      .def_property_readonly(
          "position_worst", [](const AccuracyMap& a) { return a.position_worst.value; },
          "The largest 3-sigma position error (along its worst direction), mm.")
      .def_property_readonly(
          "position_worst_pose", [](const AccuracyMap& a) { return six_array(a.position_worst.pose); },
          "Where it is: (x, y, z, rx, ry, rz), mm and rad.")
      .def_readonly("angle_rms", &AccuracyMap::angle_rms, "RMS over the map of the rotation angle, rad.")
      .def_property_readonly(
          "angle_worst", [](const AccuracyMap& a) { return a.angle_worst.value; },
          "The largest 3-sigma rotation angle, rad.")
      .def_property_readonly(
          "points", [](const AccuracyMap& a) { return a.points.size(); }, "Grid points mapped (a count).")
      .def("__repr__", [](const AccuracyMap& a) {
        return "hexaglide.Accuracy(points=" + std::to_string(a.points.size()) +
               ", position_rms=" + io::shortest(a.position_rms) + " mm, angle_rms=" + io::shortest(a.angle_rms) +
               " rad)";
      });

  m.def("accuracy", &accuracy, py::arg("robot"), py::arg("tolerances"),
        py::arg("orientation") = py::make_tuple(0.0, 0.0, 0.0), py::arg("step") = 10.0,
        R"(The platform's pose error from the parameters' standard deviations over a
constant-orientation workspace, as `hexaglide accuracy` does (docs/accuracy.md).

tolerances: a dict as the --tolerances file, e.g. {'bar_length': 0.05, 'rail_direction': 5e-4,
'legs.3.bar_length': 0.2} (mm, rad). orientation: (rx, ry, rz) rad. step: the grid, mm.)");
}

}  // namespace hexaglide::python
