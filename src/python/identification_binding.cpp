// identify, plan_excitation and simulate_log (docs/python.md "Identifying masses and
// friction"): the program's dynamic identification from a log of readings and forces, the
// excitation it plans and the log a robot would produce.
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "hexaglide/identification/excitation.hpp"
#include "hexaglide/identification/identification.hpp"
#include "hexaglide/identification/log_simulation.hpp"
#include "io/parameter_list.hpp"
#include "io/report_format.hpp"

namespace hexaglide::python {
namespace {

/// What identify returns: the core's result and the identified robot.
struct Identification {
  IdentificationResult result;
  Robot robot;
};

/// The indices a list of names and groups selects, as `identify --parameters` reads them
/// (io::InputError, a ValueError in Python, for an unknown one).
std::vector<int> parameter_indices(const py::object& parameters) {
  if (parameters.is_none()) return all_dynamic_parameters();
  std::string list;
  for (const py::handle name : parameters) list += (list.empty() ? "" : ",") + py::str(name).cast<std::string>();
  return io::parse_dynamic_parameter_list(list);
}

Identification identify(const Robot& robot, const py::object& times, const py::object& readings,
                        const py::object& forces, const py::object& parameters, double cutoff) {
  const std::vector<double> t = times_argument(times, 8, "t");
  const Rows z = rows_argument(readings, 6, "readings", "reading");
  const Rows f = rows_argument(forces, 6, "forces", "force");
  if (z.count != t.size() || f.count != t.size())
    throw py::value_error("t, readings and forces: " + std::to_string(t.size()) + ", " + std::to_string(z.count) +
                          " and " + std::to_string(f.count) + " rows: one row of readings and forces per time");
  IdentificationOptions options;
  options.parameters = parameter_indices(parameters);
  std::vector<SliderHeights> heights(z.count);
  std::vector<Vector6> measured(f.count);
  for (std::size_t k = 0; k < z.count; ++k) {
    heights[k] = SliderHeights(Eigen::Map<const Vector6>(z.row(k)));
    measured[k] = Eigen::Map<const Vector6>(f.row(k));
  }
  LogMotionResult motion;
  IdentificationResult result;
  {
    py::gil_scoped_release release;
    motion = logged_motion(robot, t, heights, cutoff);
    if (motion.status == LogMotionStatus::done) result = identify_dynamics(robot, motion.motion, measured, options);
  }
  const auto where = [](int sample) { return sample >= 0 ? "row " + std::to_string(sample) + ": " : std::string(); };
  if (motion.status != LogMotionStatus::done) throw py::value_error(where(motion.sample) + motion.message);
  if (!result.solved()) throw py::value_error(where(result.sample) + result.message);
  Robot identified(result.identified_robot);
  return {std::move(result), std::move(identified)};
}

py::list names(const std::vector<int>& indices) {
  py::list out;
  for (const int j : indices) out.append(dynamic_parameter_name(j));
  return out;
}

/// An excitation's samples as (t, poses).
py::tuple plan_excitation_py(const Robot& robot, double duration, int harmonics, double rate, unsigned seed) {
  if (!(duration > 0.0)) throw py::value_error("duration: must be above 0 s");
  if (harmonics < 2) throw py::value_error("harmonics: must be at least 2");
  if (!(rate > 0.0)) throw py::value_error("rate: must be above 0 samples per second");
  ExcitationOptions options;
  options.duration = duration;
  options.harmonics = harmonics;
  options.rate = rate;
  options.seed = seed;
  ExcitationPlan plan;
  {
    py::gil_scoped_release release;
    plan = hexaglide::plan_excitation(robot, options);
  }
  if (!plan.found) throw py::value_error(plan.message);
  py::array_t<double> t(static_cast<py::ssize_t>(plan.t.size()), plan.t.data());
  py::array_t<double> q = new_rows(plan.q.size(), 6, false);
  for (std::size_t k = 0; k < plan.q.size(); ++k)
    std::copy(plan.q[k].data(), plan.q[k].data() + 6, q.mutable_data() + 6 * k);
  py::dict info;
  info["condition_number"] = plan.condition_number;
  info["feasible"] = plan.feasible;
  return py::make_tuple(t, q, info);
}

py::tuple simulate_log_py(const Robot& robot, const py::object& times, const py::object& poses, double noise,
                          unsigned seed) {
  const std::vector<double> t = times_argument(times, 3, "t");
  const Rows q = rows_argument(poses, 6, "poses", "coordinate");
  if (q.count != t.size())
    throw py::value_error("t and poses: " + std::to_string(t.size()) + " and " + std::to_string(q.count) +
                          " rows: one pose per time");
  if (!(noise >= 0.0)) throw py::value_error("noise: must be at least 0 N");
  std::vector<Pose> path(q.count);
  for (std::size_t k = 0; k < q.count; ++k) path[k] = Pose(Eigen::Map<const Vector6>(q.row(k)));
  LogSimulationOptions options;
  options.force_noise = noise;
  options.seed = seed;
  LogSimulation log;
  {
    py::gil_scoped_release release;
    log = simulate_log(robot, t, path, options);
  }
  if (!log.done) throw py::value_error("poses[" + std::to_string(log.sample) + "]: " + log.message);
  py::array_t<double> z = new_rows(log.rows.size(), 6, false), f = new_rows(log.rows.size(), 6, false);
  for (std::size_t k = 0; k < log.rows.size(); ++k) {
    std::copy(log.rows[k].z.data(), log.rows[k].z.data() + 6, z.mutable_data() + 6 * k);
    std::copy(log.rows[k].forces.data(), log.rows[k].forces.data() + 6, f.mutable_data() + 6 * k);
  }
  return py::make_tuple(z, f);
}

}  // namespace

void bind_identification(py::module_& m) {
  py::class_<Identification>(m, "Identification", "What identify found (docs/identification.md).")
      .def_property_readonly(
          "robot", [](const Identification& i) { return i.robot; },
          "The identified robot: the input robot with the identified masses, centre of mass, inertia and friction.")
      .def_property_readonly(
          "parameters",
          [](const Identification& i) {
            py::list out;
            for (const BaseParameter& b : i.result.base) {
              py::dict row;
              row["name"] = b.name;
              row["identified"] = b.identified;
              row["sd"] = b.sd;
              out.append(row);
            }
            return out;
          },
          "Each base parameter: {'name' (a parameter, or the combination it stands for, e.g. "
          "'legs.3.slider_mass + 0.5 legs.3.bar_mass'), 'identified', 'sd'} in the first parameter's unit (kg, "
          "kg mm, kg m^2, N s/m, N).")
      .def_property_readonly(
          "not_separable", [](const Identification& i) { return names(i.result.not_separable); },
          "The parameters the motion cannot tell from others: held at the robot's values and folded into the "
          "combinations named in parameters.")
      .def_property_readonly(
          "not_determined", [](const Identification& i) { return names(i.result.not_determined); },
          "The parameters the motion excites too little to determine: held at the robot's values.")
      .def_property_readonly(
          "residual_rms", [](const Identification& i) { return i.result.residual_rms; },
          "RMS of the measured minus the fitted forces over every sample and leg, N.")
      .def_property_readonly(
          "force_sd", [](const Identification& i) { return six_array(i.result.force_sd); },
          "Each leg's force noise estimated from its residuals, N.")
      .def_property_readonly(
          "condition_number", [](const Identification& i) { return i.result.condition_number; },
          "Of the stacked base regressor, each column scaled to unit length, unitless.")
      .def_property_readonly(
          "samples", [](const Identification& i) { return i.result.samples; }, "Rows of the log (a count).")
      .def("__repr__", [](const Identification& i) {
        return "hexaglide.Identification(samples=" + std::to_string(i.result.samples) +
               ", parameters=" + std::to_string(i.result.base.size()) +
               ", not_separable=" + std::to_string(i.result.not_separable.size()) +
               ", not_determined=" + std::to_string(i.result.not_determined.size()) +
               ", residual_rms=" + io::shortest(i.result.residual_rms) +
               " N, condition_number=" + io::shortest(i.result.condition_number) + ")";
      });

  m.def("identify", &identify, py::arg("robot"), py::arg("t"), py::arg("readings"), py::arg("forces"),
        py::arg("parameters") = py::none(), py::arg("cutoff") = kDefaultReadingCutoff,
        R"(Masses and friction from a logged motion (docs/identification.md), as
`hexaglide identify --log` does: the readings low-passed (zero phase, cut-off Hz), the poses by
forward kinematics, the stacked regressor reduced to its base parameters, weighted least squares.

robot: the robot file's robot (its geometry is taken as known; its values hold what is not
identified). t: (N,) times, s, evenly spaced. readings: (N, 6) slider readings, mm. forces:
(N, 6) actuator forces, N, with id's sign convention. parameters: names (platform.mass,
legs.3.bar_mass) and groups (platform, friction, bar_mass, legs.3, ...); None: all 34.
Raises ValueError for a log that cannot be identified (uneven times, too few rows, readings
with no pose).)");

  m.def("plan_excitation", &plan_excitation_py, py::arg("robot"), py::arg("duration") = 20.0,
        py::arg("harmonics") = kDefaultExcitationHarmonics, py::arg("rate") = 1000.0, py::arg("seed") = 1u,
        R"(An excitation trajectory (docs/identification.md), as `hexaglide identify --plan` makes:
a finite Fourier series per pose coordinate, at rest at the reference pose at both ends, that
makes the stacked regressor well conditioned within the robot's limits. Returns (t (N,) s,
poses (N, 6) mm and rad, {'condition_number', 'feasible'}).)");

  m.def("simulate_log", &simulate_log_py, py::arg("robot"), py::arg("t"), py::arg("poses"), py::arg("noise") = 0.0,
        py::arg("seed") = 1u,
        R"(The log `robot` would produce along poses at times t (docs/identification.md), as
`hexaglide identify --simulate` writes it: readings quantised to the encoders' 1 um and the
inverse dynamics' forces with Gaussian noise of `noise` N. Returns (readings (N, 6) mm, forces
(N, 6) N).)");
}

}  // namespace hexaglide::python
