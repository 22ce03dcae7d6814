// ik, fk, jacobian, check_pose (docs/python.md "Kinematics"): the core's kinematics on rows of
// poses and heights.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "hexaglide/kinematics/forward_kinematics.hpp"
#include "hexaglide/kinematics/jacobian.hpp"
#include "io/report_format.hpp"

namespace hexaglide::python {
namespace {

/// What fk returns: arrays of N rows, or one row's values for a single set of heights.
struct FkSolutions {
  py::object poses, iterations, errors, status, converged, reachable, history;
};

py::object ik(const Robot& robot, const py::object& poses, bool check) {
  const Rows q = rows_argument(poses, 6, "poses", "coordinate");
  py::array_t<double> z = new_rows(q.count, 6, q.single);
  py::array_t<bool> inside(static_cast<py::ssize_t>(q.count));
  double* out = z.mutable_data();
  bool* ok = inside.mutable_data();
  for_each_row(q.count, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const PoseCheck c = check_pose(robot, Pose(Eigen::Map<const Vector6>(q.row(k))));
      Eigen::Map<Vector6>(out + 6 * k) = c.ik.z;
      ok[k] = c.inside();
    }
  });
  if (check) {
    const bool* first = std::find(ok, ok + q.count, false);
    if (first != ok + q.count) {
      const std::size_t k = static_cast<std::size_t>(first - ok);
      raise_unreachable(q.single ? std::nullopt : std::optional(k), q.row(k),
                        check_pose(robot, Pose(Eigen::Map<const Vector6>(q.row(k)))), "poses");
    }
    return z;
  }
  if (q.single) return py::make_tuple(z, py::bool_(ok[0]));
  return py::make_tuple(z, inside);
}

FkSolutions fk(const Robot& robot, const py::object& heights, const py::object& initial, const std::string& method,
               double tolerance, int max_iterations) {
  const Rows z = rows_argument(heights, 6, "heights", "height");
  FkOptions options;
  if (method == "newton") {
    options.method = FkMethod::newton;
  } else if (method == "seed") {
    options.method = FkMethod::seed;
  } else {
    throw py::value_error("method: '" + method + "' is not a method (newton, seed)");
  }
  if (!(std::isfinite(tolerance) && tolerance >= 0.0))
    throw py::value_error("tolerance: " + io::shortest(tolerance) + " mm is not a finite number >= 0");
  // The residual history is reserved for every step: a bound keeps a typo from asking gigabytes.
  if (max_iterations < 0 || max_iterations > 100'000)
    throw py::value_error("max_iterations: " + std::to_string(max_iterations) + " is not from 0 to 100000");
  options.tolerance = tolerance;
  options.max_iterations = max_iterations;
  if (!initial.is_none()) {
    const std::vector<double> q0 = vector_argument(initial, 6, "initial", "coordinate");
    options.initial_pose = Pose(Eigen::Map<const Vector6>(q0.data()));
  }
  // The batch command's rule: a start whose bars do not reach their rails is refused before any
  // solve (fk_cli's check_initial_pose).
  if (const PoseCheck c = check_pose(robot, options.initial_pose); !c.ik.intersects())
    raise_unreachable(std::nullopt, options.initial_pose.data(), c, "initial");

  py::array_t<double> poses = new_rows(z.count, 6, z.single);
  py::array_t<int> iterations(static_cast<py::ssize_t>(z.count));
  py::array_t<double> errors(static_cast<py::ssize_t>(z.count));
  py::array_t<std::int8_t> status(static_cast<py::ssize_t>(z.count));
  py::array_t<bool> reachable(static_cast<py::ssize_t>(z.count));
  double* q_out = poses.mutable_data();
  int* it_out = iterations.mutable_data();
  double* e_out = errors.mutable_data();
  std::int8_t* s_out = status.mutable_data();
  bool* r_out = reachable.mutable_data();
  FkResult result;
  result.errors.reserve(static_cast<std::size_t>(max_iterations) + 1);
  {
    py::gil_scoped_release release;
    // Each row starts where the last converged one ended, as `fk --actuators-file` does.
    for (std::size_t k = 0; k < z.count; ++k) {
      solve_forward_kinematics(robot, SliderHeights(Eigen::Map<const Vector6>(z.row(k))), options, result);
      if (result.converged()) options.initial_pose = result.pose;
      Eigen::Map<Vector6>(q_out + 6 * k) = result.pose;
      it_out[k] = result.iterations;
      e_out[k] = result.errors.empty() ? std::nan("") : result.errors.back();
      s_out[k] = static_cast<std::int8_t>(result.status);
      r_out[k] = result.converged() && check_pose(robot, result.pose, result.ik).inside();
    }
  }
  FkSolutions s;
  if (z.single) {
    s.poses = poses;
    s.iterations = py::int_(it_out[0]);
    s.errors = py::float_(e_out[0]);
    s.status = py::cast(result.status);
    s.converged = py::bool_(result.converged());
    s.reachable = py::bool_(r_out[0]);
    s.history = py::array_t<double>(static_cast<py::ssize_t>(result.errors.size()), result.errors.data());
    return s;
  }
  s.poses = poses;
  s.iterations = iterations;
  s.errors = errors;
  s.status = status;
  s.converged = py::module_::import("numpy").attr("equal")(status, static_cast<int>(FkStatus::converged));
  s.reachable = reachable;
  s.history = py::none();
  return s;
}

/// `hexaglide jacobian`'s rule (io::jacobian_at_pose): a pose outside the workspace, or one
/// where a bar is horizontal, raises Unreachable with the command's reason.
JacobianAnalysis jacobian(const Robot& robot, const py::object& pose) {
  const std::vector<double> v = vector_argument(pose, 6, "pose", "coordinate");
  io::PoseJacobian j = io::jacobian_at_pose(robot, Pose(Eigen::Map<const Vector6>(v.data())));
  if (!j.analysis) raise_unreachable(std::nullopt, v.data(), j.check, "pose", j.unreachable);
  return *j.analysis;
}

PoseCheck check(const Robot& robot, const py::object& pose, bool reject_singular, double min_bar_angle) {
  const std::vector<double> v = vector_argument(pose, 6, "pose", "coordinate");
  if (!(std::isfinite(min_bar_angle) && min_bar_angle >= 0.0 && min_bar_angle < std::numbers::pi / 2))
    throw py::value_error("min_bar_angle: " + io::shortest(min_bar_angle) + " rad is not in [0, pi/2)");
  return check_pose(robot, Pose(Eigen::Map<const Vector6>(v.data())),
                    {.reject_singular = reject_singular, .min_bar_angle = min_bar_angle});
}

}  // namespace

void bind_kinematics(py::module_& m) {
  m.def(
      "reference_pose", [] { return six_array(reference_pose()); },
      "The reference pose (0, 0, 400, 0, 0, 0): mm and rad.");
  m.def(
      "thesis_heights", [] { return six_array(thesis_example_heights()); },
      "The slider heights of the thesis' forward-kinematics example (its Fig. 4.2), mm:\n"
      "[1410, 1540.9, 1510.3, 1019.1, 931, 1297.9].");

  m.def("ik", &ik, py::arg("robot"), py::arg("poses"), py::arg("check") = true,
        R"(Inverse kinematics: the six slider heights of each pose (thesis eq. 4.4).

poses: (N, 6) or (6,) array of (x, y, z, rx, ry, rz): the platform centre C in mm (world frame,
  z up from the floor) and roll-pitch-yaw angles in rad, R = Rx(rx) Ry(ry) Rz(rz).
check: True (the default) returns the heights, (N, 6) or (6,) in mm, and raises
  hexaglide.Unreachable naming the first row outside the workspace, its legs and the reason,
  as `hexaglide ik --trajectory` does. False returns (heights, reachable): reachable is a
  boolean mask, (N,) or a bool; where it is False the heights are not a solution.
The workspace is the program's: every bar reaches its rail with the slider on the rail, and the
platform stays inside the base prism and above the floor (docs/model.md). Runs on every core
for large N, without the GIL.

>>> hexaglide.ik(hexaglide.Robot(), [200, 100, 400, math.pi / 6, 0, 0]))");

  py::enum_<FkStatus>(m, "FkStatus", py::arithmetic(), "How a forward-kinematics solve ended (fk's status array).")
      .value("converged", FkStatus::converged)
      .value("max_iterations", FkStatus::max_iterations)
      .value("direct_singularity", FkStatus::direct_singularity)
      .value("inverse_singularity", FkStatus::inverse_singularity)
      .value("angle_singularity", FkStatus::angle_singularity)
      .value("no_descent", FkStatus::no_descent)
      .value("stagnated", FkStatus::stagnated)
      .value("diverged", FkStatus::diverged)
      .value("unreachable_start", FkStatus::unreachable_start)
      .value("non_finite_input", FkStatus::non_finite_input)
      .value("invalid_options", FkStatus::invalid_options)
      .def_property_readonly(
          "description", [](FkStatus s) { return std::string(describe(s)); }, "The program's wording.");

  py::class_<FkSolutions>(m, "FkResult", R"(What fk found.

poses: (N, 6) (or (6,)) the poses, mm and rad (the last iterate where a solve failed);
iterations, errors: steps taken and the final residual |z(q) - z| (mm) of each row;
status: an int8 array of FkStatus values (or one FkStatus); converged: a boolean mask;
reachable: converged and inside the workspace; history: for one set of heights, the residual
at the start and after each step (mm), else None.)")
      .def_property_readonly(
          "poses", [](const FkSolutions& r) { return read_only(r.poses); },
          "(N, 6) or (6,): the poses, mm and rad (the last iterate where a solve failed).")
      .def_property_readonly(
          "iterations", [](const FkSolutions& r) { return read_only(r.iterations); },
          "Steps taken for each row (a count).")
      .def_property_readonly(
          "errors", [](const FkSolutions& r) { return read_only(r.errors); },
          "The final residual |z(q) - z| of each row (mm).")
      .def_property_readonly(
          "status", [](const FkSolutions& r) { return read_only(r.status); },
          "An int8 array of FkStatus values (or one FkStatus).")
      .def_property_readonly(
          "converged", [](const FkSolutions& r) { return read_only(r.converged); },
          "A boolean mask (or one bool): the row's solve converged.")
      .def_property_readonly(
          "reachable", [](const FkSolutions& r) { return read_only(r.reachable); },
          "A boolean mask (or one bool): True where converged and inside the workspace.")
      .def_property_readonly(
          "history", [](const FkSolutions& r) { return read_only(r.history); },
          "For one set of heights, the residual at the start and after each step (mm); else None.");

  m.def("fk", &fk, py::arg("robot"), py::arg("heights"), py::arg("initial") = py::none(), py::arg("method") = "newton",
        py::arg("tolerance") = 1e-9, py::arg("max_iterations") = 100,
        R"(Forward kinematics: the pose for each row of slider heights (thesis section 4.2).

heights: (N, 6) or (6,) slider heights in mm.
initial: where the first solve starts (a pose, mm and rad; default the reference pose
  (0, 0, 400, 0, 0, 0)); each later row starts from the last converged pose, as
  `hexaglide fk --actuators-file` does, so a sampled motion is followed.
method: "newton" (analytic derivative, backtracking) or "seed" (the thesis' iteration).
tolerance: stop when |z(q) - z| <= tolerance (mm).
Returns an FkResult (poses, iterations, errors, status, converged, reachable, history).
Runs without the GIL.

>>> r = hexaglide.fk(hexaglide.Robot(), hexaglide.thesis_heights()); r.poses, r.history)");

  py::class_<JacobianAnalysis>(m, "Jacobian", R"(The Jacobian matrices at a pose (thesis chapters 5 and 7).

jac: the inverse Jacobian Jinv (6, 6), lambda_dot = Jac (v_C, omega), option 4's `Jac`;
phi_q: Phi_q (6, 6); phi_lambda: the diagonal of Phi_Lambda (6,);
det_phi_q: det(Phi_q) (mm^3); scaled_det_phi_q: unit-free (rotational columns / s_2);
condition_number: of Jac scaled (option 4's figure); phi_q_condition_number: closeness to a
direct singularity (infinite at one).)")
      .def_readonly("jac", &JacobianAnalysis::jinv,
                    "Jinv (6, 6): lambda_dot (mm/s) = Jac (v_C mm/s, omega rad/s); rows [n_i^T, (n_i x B_iC)^T] / "
                    "(a_i^T n_i): option 4's Jac.")
      .def_readonly(
          "phi_q", &JacobianAnalysis::phi_q,
          "Phi_q (6, 6), rows [n_i^T, (n_i x B_iC)^T] (n_i unitless, B_iC in mm); singular at direct singularities.")
      .def_readonly(
          "phi_lambda", &JacobianAnalysis::phi_lambda,
          "The diagonal of Phi_Lambda = -diag(a_i^T n_i) (6,), unitless; 0 where a bar is perpendicular to its rail.")
      .def_readonly("det_phi_q", &JacobianAnalysis::det_phi_q, "det(Phi_q), raw (mm^3): what option 4 prints.")
      .def_readonly("scaled_det_phi_q", &JacobianAnalysis::scaled_det_phi_q,
                    "det(Phi_q) with its rotational columns divided by the joint radius s_2: unitless (-2.204756 at "
                    "the Fig. 5.2 pose).")
      .def_readonly("condition_number", &JacobianAnalysis::condition_number,
                    "The 2-norm condition number of Jac with its rotational columns divided by s_2, unitless (option "
                    "4's figure; inf where singular).")
      .def_readonly(
          "phi_q_condition_number", &JacobianAnalysis::phi_q_condition_number,
          "The scaled Phi_q's condition number, unitless: closeness to a direct singularity (infinite at one).");
  m.def("jacobian", &jacobian, py::arg("robot"), py::arg("pose"),
        R"(The Jacobian analysis at one pose (mm, rad): a Jacobian. As `hexaglide jacobian`, raises
hexaglide.Unreachable with its reason for a pose outside the workspace (docs/model.md: a bar
that does not reach its rail, a slider off its rail, the platform outside the base prism or
below the floor) or where Jac is undefined (a bar horizontal).

>>> hexaglide.jacobian(hexaglide.Robot(), [200, 100, 400, math.pi / 6, 0, 0]).det_phi_q
-35960900.4...)");

  py::enum_<PoseFault>(m, "PoseFault", "The first workspace condition a pose fails (check_pose).")
      .value("none", PoseFault::none)
      .value("non_finite", PoseFault::non_finite)
      .value("leg", PoseFault::leg)
      .value("outside_base", PoseFault::outside_base)
      .value("above_base", PoseFault::above_base)
      .value("below_floor", PoseFault::below_floor)
      .value("bar_too_flat", PoseFault::bar_too_flat)
      .value("direct_singularity", PoseFault::direct_singularity);
  py::class_<PoseCheck>(m, "PoseCheck", "Whether a pose is in the workspace, and if not why and where.")
      .def_property_readonly("inside", &PoseCheck::inside, "True when the pose is in the workspace.")
      .def_readonly("fault", &PoseCheck::fault,
                    "A PoseFault: the first condition the pose fails (PoseFault.none inside).")
      .def_property_readonly(
          "reason", [](const PoseCheck& c) { return c.inside() ? std::string() : io::unreachable_reason(c); },
          "The program's wording of the fault ('' inside).")
      .def_property_readonly(
          "leg",
          [](const PoseCheck& c) { return c.leg >= 0 ? py::object(py::int_(c.leg + 1)) : py::object(py::none()); },
          "The first leg at fault (1-based), or None.")
      .def_property_readonly(
          "point_position",
          [](const PoseCheck& c) {
            return c.point >= 0 ? py::object(py::array_t<double>(3, c.p_W.data())) : py::object(py::none());
          },
          "For a platform point outside the base prism or below the floor: where it is (mm), else None.")
      .def_property_readonly(
          "heights", [](const PoseCheck& c) { return six_array(c.ik.z); }, "The pose's slider heights (mm).")
      .def("__bool__", &PoseCheck::inside)
      .def("__repr__", [](const PoseCheck& c) {
        return c.inside() ? std::string("hexaglide.PoseCheck(inside)")
                          : "hexaglide.PoseCheck(" + io::unreachable_reason(c) + ")";
      });
  m.def("check_pose", &check, py::arg("robot"), py::arg("pose"), py::arg("reject_singular") = false,
        py::arg("min_bar_angle") = 0.0,
        R"(Whether a pose (mm, rad) is in the workspace (docs/model.md's four conditions): a PoseCheck,
true when inside. reject_singular also refuses direct singularities; min_bar_angle (rad) bars
flatter than that.)");
}

}  // namespace hexaglide::python
