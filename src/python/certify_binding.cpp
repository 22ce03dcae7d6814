// certify and fk_all (docs/python.md "Proofs"): the interval certifier and every assembly mode.
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "hexaglide/certify/assembly_modes.hpp"
#include "hexaglide/certify/certify.hpp"
#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "io/report_format.hpp"

namespace hexaglide::python {
namespace {

py::tuple range_tuple(const Range& r) { return py::make_tuple(r.lower, r.upper); }

CertifyResult certify(const Robot& robot, double max_angle, double min_bar_angle, double time_limit,
                      std::int64_t max_boxes, int threads) {
  CertifyOptions o;
  o.max_angle = max_angle;
  o.min_bar_angle = min_bar_angle;
  o.time_limit = time_limit;
  o.max_boxes = max_boxes;
  o.threads = threads;
  o.record_tiles = false;
  if (const std::optional<std::string> error = find_certify_option_error(o)) throw py::value_error(*error);
  if (const std::optional<std::string> error = find_certify_robot_error(robot)) throw py::value_error(*error);
  py::gil_scoped_release release;
  return certify_no_direct_singularity(robot, o);
}

/// What fk_all returns: the modes and the one Newton's method reaches, as `fk --all` marks it.
struct PythonAssemblyModes {
  AssemblyModes modes;
  std::optional<std::size_t> newton;
};

PythonAssemblyModes fk_all(const Robot& robot, const py::object& heights, double time_limit, std::int64_t max_boxes) {
  const std::vector<double> v = vector_argument(heights, 6, "heights", "height");
  const SliderHeights z(Eigen::Map<const Vector6>(v.data()));
  AssemblyModeOptions o;
  o.time_limit = time_limit;
  o.max_boxes = max_boxes;
  if (const std::optional<std::string> error = find_assembly_mode_error(z, o)) throw py::value_error(*error);
  py::gil_scoped_release release;
  PythonAssemblyModes result{all_assembly_modes(robot, z, o), std::nullopt};
  const FkResult newton = forward_kinematics(robot, z, FkOptions{});
  if (newton.converged()) result.newton = solution_at(result.modes, newton.pose);
  return result;
}

}  // namespace

void bind_certify(py::module_& m) {
  py::enum_<CertifyAnswer>(m, "CertifyAnswer", "What certify proved.")
      .value("certified", CertifyAnswer::certified)
      .value("singular", CertifyAnswer::singular)
      .value("unknown", CertifyAnswer::unknown);
  py::class_<CertifyResult>(m, "Certificate", R"(What certify proved (docs/model.md "Certified singularity-free tilt").

answer: CertifyAnswer.certified (no direct singularity at any workspace pose with a rotation
angle up to max_angle: a proof, in outward-rounded interval arithmetic), .singular (a singular
pose lies on singular_segment, proven), or .unknown (the budget ran out; see note);
singular_segment: None or a dict with the ends `from` and `to` (poses), their det(Phi_q)
enclosures and the angle; boxes: boxes examined; seconds.)")
      .def_readonly("answer", &CertifyResult::answer,
                    "A CertifyAnswer: certified, singular (a singular pose found) or unknown.")
      .def_readonly("max_angle", &CertifyResult::max_angle, "The rotation angle proven or searched up to (rad).")
      .def_readonly("note", &CertifyResult::note, "Why the answer is unknown, as the program words it ('' otherwise).")
      .def_readonly("seconds", &CertifyResult::seconds, "Wall-clock time of the proof (s).")
      .def_readonly("out_of_budget", &CertifyResult::out_of_budget,
                    "True when the time or box budget ran out (the answer is then unknown).")
      .def_property_readonly(
          "boxes", [](const CertifyResult& r) { return r.stats.boxes; }, "Boxes of poses examined (a count).")
      .def_property_readonly(
          "certified", [](const CertifyResult& r) { return r.answer == CertifyAnswer::certified; },
          "True when no direct singularity lies within max_angle (the proof holds).")
      .def_property_readonly(
          "singular_segment",
          [](const CertifyResult& r) -> py::object {
            if (!r.singular_segment) return py::none();
            const CertifySegment& s = *r.singular_segment;
            py::dict d;
            d["from"] = six_array(s.from);
            d["to"] = six_array(s.to);
            d["angle"] = s.angle;
            d["det_from"] = range_tuple(s.det_from);
            d["det_to"] = range_tuple(s.det_to);
            return d;
          },
          "Where a singular pose was proven: {'from', 'to' (poses, mm and rad), 'angle' (rad), 'det_from', 'det_to' "
          "(enclosures of det Phi_q, mm^3)}, or None.");
  const CertifyOptions d;
  m.def("certify", &certify, py::arg("robot"), py::arg("max_angle") = d.max_angle, py::arg("min_bar_angle") = 0.0,
        py::arg("time_limit") = d.time_limit, py::arg("max_boxes") = d.max_boxes, py::arg("threads") = 0,
        R"(Proves that no direct singularity lies in the workspace up to a rotation angle of
max_angle (rad) about any axis, or finds one (`hexaglide certify`). min_bar_angle (rad) also
leaves out poses with a bar flatter than that. Stops at time_limit s or max_boxes boxes
(answer unknown). threads: 0 every core. A Certificate; without the GIL.)");

  py::class_<AssemblyMode>(m, "AssemblyMode", "One pose with the given slider heights.")
      .def_property_readonly(
          "pose", [](const AssemblyMode& a) { return six_array(a.pose); },
          "The pose (x, y, z, rx, ry, rz): mm and rad (roll-pitch-yaw).")
      .def_readonly(
          "rotation", &AssemblyMode::R_WP,
          "R_WP, the platform's rotation (3, 3), unitless: exact also where the angles are not (ry = +-pi/2).")
      .def_readonly("residual", &AssemblyMode::residual, "|z(q) - z| at the pose (mm).")
      .def_readonly("condition_number", &AssemblyMode::condition_number,
                    "The scaled Phi_q's condition number there, unitless (infinite at a direct singularity).")
      .def_property_readonly(
          "reachable", [](const AssemblyMode& a) { return a.check.inside(); },
          "True when the pose is in the workspace (docs/model.md).")
      .def_property_readonly(
          "unreachable_reason",
          [](const AssemblyMode& a) -> py::object {
            if (a.check.inside()) return py::none();
            return py::str(io::unreachable_reason(a.check));
          },
          "The program's wording of why it is not in the workspace, or None.");
  py::class_<PythonAssemblyModes>(m, "AssemblyModes", R"(Every pose with the given heights (fk_all).

solutions: a list of AssemblyMode; newton: the index of the one Newton's method reaches (what
fk gives); complete: True when the search proved there is no other (False with a note when
boxes stayed undecided or the budget ran out); boxes, seconds.)")
      .def_property_readonly(
          "solutions", [](const PythonAssemblyModes& a) { return a.modes.solutions; },
          "Every mode found: a list of AssemblyMode.")
      .def_property_readonly(
          "complete", [](const PythonAssemblyModes& a) { return a.modes.complete; },
          "True when the search proved no other pose has these heights.")
      .def_property_readonly(
          "boxes", [](const PythonAssemblyModes& a) { return a.modes.boxes; }, "Boxes examined (a count).")
      .def_property_readonly(
          "undecided_boxes", [](const PythonAssemblyModes& a) { return a.modes.undecided_boxes; },
          "Boxes too small to split and neither excluded nor proven (a count).")
      .def_property_readonly(
          "seconds", [](const PythonAssemblyModes& a) { return a.modes.seconds; }, "Wall-clock time of the search (s).")
      .def_property_readonly(
          "note", [](const PythonAssemblyModes& a) { return a.modes.note; },
          "Why it is not complete, as the program words it ('' when complete).")
      .def_readonly("newton", &PythonAssemblyModes::newton,
                    "The index in solutions of the mode Newton's method reaches from the reference pose (what fk "
                    "gives; \"Newton's\" in `hexaglide fk --all`), or None when it reaches none.");
  const AssemblyModeOptions a;
  m.def("fk_all", &fk_all, py::arg("robot"), py::arg("heights"), py::arg("time_limit") = a.time_limit,
        py::arg("max_boxes") = a.max_boxes,
        R"(Every assembly mode: all the poses (any orientation, upside down included) whose slider
heights are `heights` (mm), found and proven complete by interval search (`hexaglide fk --all`).
An AssemblyModes; about a second for the thesis' heights; without the GIL.

>>> [m.pose for m in hexaglide.fk_all(hexaglide.Robot(), hexaglide.thesis_heights()).solutions])");
}

}  // namespace hexaglide::python
