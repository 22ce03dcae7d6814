// forward_dynamics and inverse_dynamics (docs/python.md "Dynamics").
#include <memory>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "hexaglide/dynamics/actuator_sizing.hpp"
#include "hexaglide/dynamics/forward_dynamics.hpp"
#include "hexaglide/dynamics/inverse_dynamics.hpp"
#include "io/force_table.hpp"
#include "io/report_format.hpp"

namespace hexaglide::python {
namespace {

/// Forces from a Python callable of t. The core's profile must not throw: an exception or a
/// value that is not six finite numbers becomes NaN forces, which stop the simulation, and is
/// raised again once it has stopped.
class CallableForces final : public ActuatorForceProfile {
 public:
  explicit CallableForces(py::function f) : f_(std::move(f)) {}
  Vector6 forces(double t) override {
    if (error_) return Vector6::Constant(std::nan(""));
    try {
      const std::vector<double> v = vector_argument(f_(t), 6, "forces(t)", "force");
      return Vector6(Eigen::Map<const Vector6>(v.data()));
    } catch (py::error_already_set& e) {
      error_ = std::make_unique<py::error_already_set>(std::move(e));
    } catch (const std::exception& e) {
      error_message_ = "forces(" + io::shortest(t) + "): " + e.what();
    }
    if (!error_ && error_message_.empty()) error_message_ = "forces(t) failed";
    return Vector6::Constant(std::nan(""));
  }
  /// Raises what the callable raised, if it did.
  void raise_if_failed() {
    if (error_) throw std::move(*error_);
    if (!error_message_.empty()) throw py::value_error(error_message_);
  }

 private:
  py::function f_;
  std::unique_ptr<py::error_already_set> error_;
  std::string error_message_;
};

/// What forward_dynamics returns.
struct ForwardRun {
  ForwardDynamicsSummary summary;
  py::array_t<double> t, poses, heights, twists;
};

ForwardRun forward_dynamics(const Robot& robot, const py::object& forces, double t_end, double dt,
                            const py::object& initial, bool reject_singular) {
  ForwardDynamicsOptions options;
  options.duration = t_end;
  options.dt = dt;
  options.workspace.reject_singular = reject_singular;
  const long long steps = step_count(options);
  if (steps == 0)
    throw py::value_error("t_end " + io::shortest(t_end) + " s and dt " + io::shortest(dt) +
                          " s: both must be positive and finite, dt at most t_end");
  // As `fd`: a million steps at the most (each kept, about 200 bytes).
  if (steps > 1'000'000)
    throw py::value_error("t_end " + io::shortest(t_end) + " s at dt " + io::shortest(dt) + " s is " +
                          std::to_string(steps) + " steps, more than the 1000000 a run may take");
  Pose q0 = reference_pose();
  if (!initial.is_none()) {
    const std::vector<double> v = vector_argument(initial, 6, "initial", "coordinate");
    q0 = Pose(Eigen::Map<const Vector6>(v.data()));
  }
  if (const PoseCheck c = check_pose(robot, q0, options.workspace); !c.inside())
    raise_unreachable(std::nullopt, q0.data(), c, "initial");

  std::unique_ptr<ActuatorForceProfile> profile;
  CallableForces* callable = nullptr;
  if (py::isinstance<py::function>(forces)) {
    auto f = std::make_unique<CallableForces>(forces.cast<py::function>());
    callable = f.get();
    profile = std::move(f);
  } else if (const py::array raw = py::module_::import("numpy").attr("asarray")(forces);
             raw.ndim() == 1 && raw.shape(0) == kLegs) {
    const std::vector<double> tau = vector_argument(raw, 6, "forces", "force");
    profile = std::make_unique<ConstantForces>(Vector6(Eigen::Map<const Vector6>(tau.data())));
  } else {
    const Rows table = rows_argument(raw, 7, "forces", "value");
    if (table.single) throw py::value_error("forces: a table needs at least 2 rows t, f1..f6");
    std::vector<double> t(table.count);
    std::vector<Vector6> f(table.count);
    for (std::size_t k = 0; k < table.count; ++k) {
      t[k] = table.row(k)[0];
      f[k] = Eigen::Map<const Vector6>(table.row(k) + 1);
      if (k > 0 && !(t[k] > t[k - 1]))
        throw py::value_error("forces[" + std::to_string(k) + ", 0]: t = " + io::shortest(t[k]) +
                              " s is not after the row before: times must increase strictly");
    }
    if (table.count < 2) throw py::value_error("forces: a table needs at least 2 rows");
    // Interpolation only, as `fd --forces-file`: the table must cover [0, t_end].
    if (t.front() > 0.0 || t.back() < t_end)
      throw py::value_error("forces: the table covers t = " + io::shortest(t.front()) + " to " +
                            io::shortest(t.back()) + " s, not the simulation's 0 to " + io::shortest(t_end) + " s");
    profile = std::make_unique<io::ForceTable>(std::move(t), std::move(f));
  }
  ForwardRun run;
  std::vector<DynamicsSample> samples;
  samples.reserve(static_cast<std::size_t>(steps) + 1);
  const auto keep = [&samples](const DynamicsSample& s) { samples.push_back(s); };
  if (callable) {
    run.summary = simulate_forward_dynamics(robot, *profile, PlatformState::at_rest(q0), options, keep);
    callable->raise_if_failed();
  } else {
    py::gil_scoped_release release;
    run.summary = simulate_forward_dynamics(robot, *profile, PlatformState::at_rest(q0), options, keep);
  }
  const std::size_t n = samples.size();
  run.t = py::array_t<double>(static_cast<py::ssize_t>(n));
  run.poses = new_rows(n, 6, false);
  run.heights = new_rows(n, 6, false);
  run.twists = new_rows(n, 6, false);
  for (std::size_t k = 0; k < n; ++k) {
    run.t.mutable_data()[k] = samples[k].t;
    Eigen::Map<Vector6>(run.poses.mutable_data() + 6 * k) = samples[k].pose;
    Eigen::Map<Vector6>(run.heights.mutable_data() + 6 * k) = samples[k].z;
    Eigen::Map<Vector6>(run.twists.mutable_data() + 6 * k) = samples[k].state.twist();
  }
  return run;
}

/// What inverse_dynamics returns.
struct InverseRun {
  py::array_t<double> forces, slider_velocity, slider_acceleration;
  py::dict sizing;
};

InverseRun inverse_dynamics(const Robot& robot, const py::object& times, const py::object& poses) {
  const std::vector<double> t = times_argument(times, 3, "t");
  const Rows q = rows_argument(poses, 6, "poses", "coordinate");
  if (q.count != t.size())
    throw py::value_error("poses: " + std::to_string(q.count) + " rows for " + std::to_string(t.size()) + " times");
  std::vector<Pose> pose(q.count);
  for (std::size_t k = 0; k < q.count; ++k) {
    pose[k] = Pose(Eigen::Map<const Vector6>(q.row(k)));
    // As `id`: every pose in the workspace and none at a direct singularity.
    if (const PoseCheck c = check_pose(robot, pose[k], {.reject_singular = true, .min_bar_angle = 0.0}); !c.inside())
      raise_unreachable(k, q.row(k), c, "poses");
  }
  std::vector<Vector6> twist(q.count), acceleration(q.count);
  std::vector<Matrix3> rotations(q.count);
  std::vector<ActuatorLoads> loads(q.count);
  differentiate_trajectory(t, pose, rotations, TrajectoryMotion{twist, acceleration});
  for (std::size_t k = 0; k < q.count; ++k) {
    InverseDynamicsFault fault = InverseDynamicsFault::none;
    const std::optional<ActuatorLoads> l = actuator_loads(robot, pose[k], twist[k], acceleration[k], &fault);
    if (!l) throw py::value_error("poses[" + std::to_string(k) + "]: no forces: " + std::string(describe(fault)));
    if (!l->forces.allFinite() || !l->slider_velocity.allFinite())
      throw py::value_error("poses[" + std::to_string(k) +
                            "]: the forces are not finite there (times too close together for the motion?)");
    loads[k] = *l;
  }
  InverseRun run;
  run.forces = new_rows(q.count, 6, false);
  run.slider_velocity = new_rows(q.count, 6, false);
  run.slider_acceleration = new_rows(q.count, 6, false);
  for (std::size_t k = 0; k < q.count; ++k) {
    Eigen::Map<Vector6>(run.forces.mutable_data() + 6 * k) = loads[k].forces;
    Eigen::Map<Vector6>(run.slider_velocity.mutable_data() + 6 * k) = loads[k].slider_velocity;
    Eigen::Map<Vector6>(run.slider_acceleration.mutable_data() + 6 * k) = loads[k].slider_acceleration;
  }
  const std::array<ActuatorSizing, kLegs> s = actuator_sizing(robot, t, loads);
  const auto column = [&s](auto member) {
    py::array_t<double> a(kLegs);
    for (int i = 0; i < kLegs; ++i) a.mutable_data()[i] = s[static_cast<std::size_t>(i)].*member;
    return a;
  };
  // The keys of `id --json` (docs/interface.md "id").
  run.sizing["max_abs_force"] = column(&ActuatorSizing::peak_force);
  run.sizing["max_abs_force_time"] = column(&ActuatorSizing::peak_force_time);
  run.sizing["rms_force"] = column(&ActuatorSizing::rms_force);
  run.sizing["max_abs_slider_speed"] = column(&ActuatorSizing::peak_speed);
  run.sizing["max_abs_power"] = column(&ActuatorSizing::peak_power);
  if (robot.parameters().drives.screw_lead) {
    run.sizing["max_abs_motor_torque"] = column(&ActuatorSizing::peak_torque);
    run.sizing["rms_motor_torque"] = column(&ActuatorSizing::rms_torque);
    run.sizing["max_abs_motor_speed"] = column(&ActuatorSizing::peak_rpm);
  }
  return run;
}

}  // namespace

void bind_dynamics(py::module_& m) {
  py::enum_<DynamicsStop>(m, "DynamicsStop", "Why a forward-dynamics run ended.")
      .value("completed", DynamicsStop::completed)
      .value("left_workspace", DynamicsStop::left_workspace)
      .value("wrench_undefined", DynamicsStop::wrench_undefined)
      .value("non_finite_forces", DynamicsStop::non_finite_forces)
      .value("invalid_options", DynamicsStop::invalid_options);
  py::class_<ForwardRun>(m, "ForwardDynamicsRun", R"(A forward-dynamics run.

t: (K,) s; poses, heights, twists: (K, 6), the platform's pose (mm, rad), the slider heights
(mm) and (v_C mm/s, omega rad/s) at each step kept; stop: a DynamicsStop; reason: why it left
the workspace ('' otherwise); exit_time: the end of the step that failed (s); peak_speed (mm/s),
peak_angular_speed (rad/s).)")
      .def_property_readonly(
          "t", [](const ForwardRun& r) { return read_only(r.t); }, "(K,): the time of each step kept (s).")
      .def_property_readonly(
          "poses", [](const ForwardRun& r) { return read_only(r.poses); },
          "(K, 6): the platform's pose at each (mm, rad).")
      .def_property_readonly(
          "heights", [](const ForwardRun& r) { return read_only(r.heights); },
          "(K, 6): the slider heights at each (mm).")
      .def_property_readonly(
          "twists", [](const ForwardRun& r) { return read_only(r.twists); },
          "(K, 6): (v_C mm/s, omega rad/s) at each, world frame.")
      .def_property_readonly(
          "stop", [](const ForwardRun& r) { return r.summary.stop; }, "A DynamicsStop: why the run ended.")
      .def_property_readonly(
          "reason",
          [](const ForwardRun& r) {
            if (r.summary.stop == DynamicsStop::left_workspace) return io::unreachable_reason(r.summary.exit_check);
            return r.summary.stop == DynamicsStop::completed ? std::string() : std::string(describe(r.summary.stop));
          },
          "Why it left the workspace, as the program words it ('' when completed).")
      .def_property_readonly(
          "exit_time", [](const ForwardRun& r) { return r.summary.exit_time; },
          "The end of the step that failed (s); 0 when completed.")
      .def_property_readonly(
          "peak_speed", [](const ForwardRun& r) { return r.summary.peak_speed; }, "The largest |v_C| (mm/s).")
      .def_property_readonly(
          "peak_angular_speed", [](const ForwardRun& r) { return r.summary.peak_angular_speed; },
          "The largest |omega| (rad/s).");
  m.def("forward_dynamics", &forward_dynamics, py::arg("robot"), py::arg("forces"), py::arg("t_end") = 1.0,
        py::arg("dt") = 1e-3, py::arg("initial") = py::none(), py::arg("reject_singular") = true,
        R"(Forward dynamics (thesis section 8.1, option 6): the platform's motion under actuator
forces, from rest at `initial` (a pose, default the reference pose), integrated by RK4 with
step dt up to t_end (s), stopping where it leaves the workspace.

forces (N, positive pushes the slider down): six constant forces (6,), an (N, 7) table of rows t, f1..f6, linear between
rows and covering 0 to t_end (what `id` writes), or a callable f(t) returning six forces (it
holds the GIL; an exception it raises is raised here once the run stops).
A ForwardDynamicsRun.)");

  py::class_<InverseRun>(m, "InverseDynamics", R"(The actuator forces of a motion.

forces: (N, 6) N; slider_velocity, slider_acceleration: (N, 6), mm/s and mm/s^2 (positive
down the rail); sizing: a dict with the keys of `id --json`: max_abs_force, max_abs_force_time,
rms_force, max_abs_slider_speed, max_abs_power (each (6,): N, s, N, mm/s, W), and with a drive
max_abs_motor_torque, rms_motor_torque (N m) and max_abs_motor_speed (rpm).)")
      .def_property_readonly(
          "forces", [](const InverseRun& r) { return read_only(r.forces); },
          "(N, 6): the actuator forces (N, positive pushes the slider down).")
      .def_property_readonly(
          "slider_velocity", [](const InverseRun& r) { return read_only(r.slider_velocity); },
          "(N, 6): the sliders' velocities (mm/s, positive down the rail).")
      .def_property_readonly(
          "slider_acceleration", [](const InverseRun& r) { return read_only(r.slider_acceleration); },
          "(N, 6): their accelerations (mm/s^2, positive down the rail).")
      .def_property_readonly(
          "sizing", [](const InverseRun& r) { return read_only(r.sizing); },
          "A dict with the keys of `id --json`: max_abs_force, max_abs_force_time, rms_force, max_abs_slider_speed, "
          "max_abs_power (each (6,): N, s, N, mm/s, W), and with a drive max_abs_motor_torque, rms_motor_torque (N m) "
          "and max_abs_motor_speed (rpm).");
  m.def("inverse_dynamics", &inverse_dynamics, py::arg("robot"), py::arg("t"), py::arg("poses"),
        R"(Inverse dynamics (thesis section 8.2, option 8): the forces that make the platform follow
poses (N, 6; mm, rad) at times t (N,; s, strictly increasing, any spacing, N >= 3), the
motion differentiated to second order as `hexaglide id` does. Raises hexaglide.Unreachable for
a pose outside the workspace or at a direct singularity. An InverseDynamics.)");
}

}  // namespace hexaglide::python
