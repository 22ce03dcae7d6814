// BallSimulation and simulate_ball (docs/python.md "The ball"): the ball's plant one tick at a
// time for a controller of one's own, and whole runs with the reference controller.
#include <cmath>
#include <optional>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "hexaglide/ball/figures.hpp"
#include "hexaglide/ball/simulation.hpp"
#include "io/ball_columns.hpp"
#include "io/report_format.hpp"

namespace hexaglide::python {
namespace {

/// Longest run (s), as `hexaglide ball --time`.
constexpr double kMaxBallTime = 600.0;

void require(bool ok, const std::string& name, double value, const char* rule) {
  if (!ok) throw py::value_error(name + ": " + io::shortest(value) + " is not " + rule);
}
void require_positive(const std::string& name, double value, double most) {
  require(std::isfinite(value) && value > 0.0 && value <= most, name, value,
          ("a positive number up to " + io::shortest(most)).c_str());
}
void require_nonnegative(const std::string& name, double value, double most) {
  require(std::isfinite(value) && value >= 0.0 && value <= most, name, value,
          ("a number from 0 to " + io::shortest(most)).c_str());
}

Vector2 vector2(const py::object& value, const char* name) {
  const std::vector<double> v = vector_argument(value, 2, name, "coordinate");
  return Vector2(v[0], v[1]);
}

/// The scenario's plant and camera from the keyword arguments both calls share; checks them as
/// the ball command does.
BallScenario scenario_of(const Robot& robot, const py::object& start, const py::object& velocity,
                         const py::object& centre, const py::object& level_error, double camera_fps, double latency,
                         double noise, std::uint64_t seed, const py::object& kick, double kick_time) {
  BallScenario s;
  s.start_position = vector2(start, "start");
  s.start_velocity = vector2(velocity, "velocity");
  s.level_error = vector2(level_error, "level_error");
  for (int a = 0; a < 2; ++a)
    require(std::abs(s.level_error[a]) <= 0.1, "level_error", s.level_error[a], "within 0.1 rad");
  if (!centre.is_none()) {
    const std::vector<double> q = vector_argument(centre, 6, "centre", "coordinate");
    s.controller.centre = Pose(Eigen::Map<const Vector6>(q.data()));
  }
  if (const PoseCheck c = check_pose(robot, s.controller.centre, {.reject_singular = true, .min_bar_angle = 0.0});
      !c.inside())
    raise_unreachable(std::nullopt, s.controller.centre.data(), c, "centre");
  require_positive("camera_fps", camera_fps, 1000.0);
  require_nonnegative("latency", latency, 1000.0);
  require(latency / camera_fps <= 10.0, "latency", latency, "at most 10 s of frames");
  require_nonnegative("noise", noise, 100.0);
  s.camera.frame_rate = camera_fps;
  s.camera.latency_frames = latency;
  s.camera.noise = noise;
  s.camera.seed = seed;
  if (!kick.is_none()) {
    require_nonnegative("kick_time", kick_time, kMaxBallTime);
    s.kick = BallKick{kick_time, vector2(kick, "kick")};
  }
  const BallModel model(robot);
  if (!model.on_face(s.start_position))
    throw py::value_error("start: " + io::format_vector(std::span<const double>(s.start_position.data(), 2), 4) +
                          " mm is not on the plate's face");
  return s;
}

/// The plant and what a user's controller sees of it.
class PythonBallSimulation {
 public:
  PythonBallSimulation(const Robot& robot, const BallScenario& scenario)
      : robot_(robot), centre_(scenario.controller.centre), plant_(robot, scenario) {}
  bool step(const Vector2& tilt_acceleration) {
    if (!event().empty() && event() != "rolling")
      throw py::value_error("the run has ended: " + event() + " at t = " + io::shortest(last_.t) + " s");
    if (!tilt_acceleration.allFinite()) throw py::value_error("tilt_acceleration: every value must be a finite number");
    last_ = plant_.advance(tilt_acceleration);
    // The plant moves the plate as asked; where the robot cannot follow (the reference
    // controller holds its pose there), the run ends and says why.
    if (const PoseCheck c = check_pose(robot_, pose(), {.reject_singular = true, .min_bar_angle = 0.0}); !c.inside())
      left_ = "platform left the workspace (" + io::unreachable_reason(c) + ")";
    return event() == "rolling";
  }
  /// "rolling", what ended the ball's rolling, or why the platform cannot be where it was asked.
  std::string event() const {
    if (plant_.event() != BallEvent::none) return std::string(describe(plant_.event()));
    return left_.empty() ? "rolling" : left_;
  }
  const BallSimulation& plant() const { return plant_; }
  const BallSample& last() const { return last_; }
  Pose pose() const { return tilted_pose(centre_, plant_.tilt().angle); }
  const Robot& robot() const { return robot_; }

 private:
  Robot robot_;
  Pose centre_;
  BallSimulation plant_;
  BallSample last_;
  std::string left_;  // why the platform left the workspace, once it has
};

py::dict simulate_ball(const Robot& robot, double duration, const py::object& start, const py::object& velocity,
                       const py::object& target, const std::string& path, double path_radius, double path_period,
                       const py::object& kick, double kick_time, const py::object& centre,
                       const py::object& level_error, double camera_fps, double latency, double noise,
                       std::uint64_t seed, double max_tilt, double max_slider_speed, double max_slider_acceleration) {
  require_positive("duration", duration, kMaxBallTime);
  BallScenario s =
      scenario_of(robot, start, velocity, centre, level_error, camera_fps, latency, noise, seed, kick, kick_time);
  s.duration = duration;
  require_positive("max_tilt", max_tilt, 1.0);
  require_positive("max_slider_speed", max_slider_speed, 1e5);
  require_positive("max_slider_acceleration", max_slider_acceleration, 1e7);
  s.controller.max_tilt = max_tilt;
  s.controller.max_slider_speed = max_slider_speed;
  s.controller.max_slider_acceleration = max_slider_acceleration;
  if (path == "point") {
    s.target = BallPath::point(vector2(target, "target"));
  } else if (path == "circle" || path == "figure8" || path == "eight") {
    // "eight" was this module's name before it took the program's (`ball --path figure8`).
    if (path == "eight" &&
        PyErr_WarnEx(PyExc_DeprecationWarning, "path 'eight' is now 'figure8', as in `hexaglide ball --path`", 1) < 0)
      throw py::error_already_set();
    require_positive("path_radius", path_radius, 1e4);
    require_positive("path_period", path_period, 1e6);
    s.target = path == "circle" ? BallPath::circle(path_radius, path_period)
                                : BallPath::figure_eight(path_radius, path_period);
  } else {
    throw py::value_error("path: '" + path + "' is not a path (point, circle, figure8)");
  }
  if (const std::optional<TiltBoxFault> fault = find_tilt_box_fault(robot, s.controller)) {
    throw py::value_error(
        "The controller cannot tilt the platform by up to " + io::shortest(max_tilt) + " rad about " +
        io::format_vector(s.controller.centre, 4) + ": at " + io::format_vector(fault->pose, 4) + " " +
        (fault->check.inside() ? "the scaled Phi_q has condition number " + io::fixed(fault->condition, 1) +
                                     " (too close to a direct singularity)"
                               : "the pose is unreachable: " + io::unreachable_reason(fault->check)));
  }
  BallRun run;
  {
    py::gil_scoped_release release;
    run = run_ball_scenario(robot, s);
  }
  // The columns of ball.csv (docs/interface.md "Files").
  const std::size_t n = run.samples.size();
  std::array<py::array_t<double>, io::kBallColumns.size()> columns;
  for (auto& c : columns) c = py::array_t<double>(static_cast<py::ssize_t>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const auto row = io::ball_csv_row(run.samples[k]);
    for (std::size_t c = 0; c < row.size(); ++c) columns[c].mutable_data()[k] = row[c];
  }
  py::dict d;
  for (std::size_t c = 0; c < columns.size(); ++c) d[py::str(std::string(io::kBallColumns[c]))] = columns[c];
  d["stopped"] = run.stop == BallEvent::none ? py::object(py::none()) : py::object(py::str(describe(run.stop)));
  const BallFigures f = ball_figures(run, s);
  py::dict figures;
  figures["settling_time"] = f.settling_time;
  figures["overshoot"] = f.overshoot;
  figures["rms_error"] = f.rms_error;
  figures["peak_error"] = f.peak_error;
  figures["path_rms_error"] = f.path_rms_error;
  figures["recovery_time"] = f.recovery_time;
  figures["peak_tilt"] = f.peak_tilt;
  figures["peak_slider_speed"] = f.peak_slider_speed;
  figures["min_normal_force"] = f.min_normal_force;
  figures["max_friction_use"] = f.max_friction_use;
  d["figures"] = figures;
  return d;
}

}  // namespace

void bind_ball(py::module_& m) {
  py::class_<PythonBallSimulation>(
      m, "BallSimulation", R"(The ball on the platform, one control tick at a time, for a controller of one's own.

The plate tilts about the centre pose (default the reference pose) by two angles theta
(docs/ball_model.md's B10 axes: theta_x = ry, theta_y = -rx, rad); each step holds the
tilt acceleration you give (rad/s^2) over one tick and integrates the ball (RK4, the rolling
model B1-B9). The camera sees the ball `latency` frames late at camera_fps with `noise` mm.

    sim = hexaglide.BallSimulation(robot, start=(60, 0))
    while sim.t < 5:
        p, v = sim.position, sim.velocity        # or sim.measurement: the camera's
        sim.step(my_controller(p, v, sim.tilt, sim.tilt_rate))
)")
      .def(py::init([](const Robot& robot, const py::object& start, const py::object& velocity,
                       const py::object& centre, const py::object& level_error, double tick, double camera_fps,
                       double latency, double noise, std::uint64_t seed, const py::object& kick, double kick_time) {
             require_positive("tick", tick, 0.1);
             BallScenario s = scenario_of(robot, start, velocity, centre, level_error, camera_fps, latency, noise, seed,
                                          kick, kick_time);
             s.controller.tick = tick;
             return PythonBallSimulation(robot, s);
           }),
           py::arg("robot"), py::arg("start") = py::make_tuple(0.0, 0.0),
           py::arg("velocity") = py::make_tuple(0.0, 0.0), py::arg("centre") = py::none(),
           py::arg("level_error") = py::make_tuple(0.0, 0.0), py::arg("tick") = 0.001, py::arg("camera_fps") = 60.0,
           py::arg("latency") = 2.0, py::arg("noise") = 0.5, py::arg("seed") = 1, py::arg("kick") = py::none(),
           py::arg("kick_time") = 0.0)
      .def("step", &PythonBallSimulation::step, py::arg("tilt_acceleration"),
           "One tick with this tilt acceleration (2,), rad/s^2. True while the ball rolls on the plate;\n"
           "False once it left it, slipped or lost contact, or the platform left the workspace (event\n"
           "says which; further steps raise).")
      .def_property_readonly(
          "t", [](const PythonBallSimulation& s) { return s.plant().time(); }, "Time (s).")
      .def_property_readonly(
          "tick", [](const PythonBallSimulation& s) { return s.plant().tick(); },
          "Tick number (a count of the controller's 1 ms ticks).")
      .def_property_readonly(
          "position", [](const PythonBallSimulation& s) { return s.plant().ball().p_PQ; },
          "The ball's contact point (x, y) on the plate, platform frame (mm).")
      .def_property_readonly(
          "velocity", [](const PythonBallSimulation& s) { return s.plant().ball().v_PQ; }, "Its rate (mm/s).")
      .def_property_readonly(
          "tilt", [](const PythonBallSimulation& s) { return s.plant().tilt().angle; }, "The plate's tilt (rad).")
      .def_property_readonly(
          "tilt_rate", [](const PythonBallSimulation& s) { return s.plant().tilt().rate; }, "Its rate (rad/s).")
      .def_property_readonly(
          "measurement",
          [](const PythonBallSimulation& s) -> py::object {
            const auto& m = s.plant().measurement();
            if (!m) return py::none();
            return py::make_tuple(m->p_PQ, m->tick);
          },
          "What the camera delivers at this tick: (position (2,), the tick it was exposed at), or None.")
      .def_property_readonly(
          "event", &PythonBallSimulation::event,
          "'rolling', or why the run ended: the ball's 'left the plate', 'slipped' or 'contact lost',\n"
          "or 'platform left the workspace (why)' when the tilt asked takes it there.")
      .def_property_readonly(
          "pose", [](const PythonBallSimulation& s) { return Vector6(s.pose()); },
          "The commanded platform pose at this tick (mm, rad).")
      .def_property_readonly(
          "heights", [](const PythonBallSimulation& s) { return Vector6(inverse_kinematics(s.robot(), s.pose()).z); },
          "Its slider heights (mm).")
      .def_property_readonly(
          "normal_force", [](const PythonBallSimulation& s) { return s.last().contact.normal_force; },
          "The plate's normal force on the ball at the start of the last tick (N).")
      .def_property_readonly(
          "friction_use", [](const PythonBallSimulation& s) { return s.last().contact.friction_use; },
          "|F_t| / (mu N) at the start of the last tick: above 1 the ball slips.");

  m.def("simulate_ball", &simulate_ball, py::arg("robot"), py::arg("duration") = 10.0,
        py::arg("start") = py::make_tuple(0.0, 0.0), py::arg("velocity") = py::make_tuple(0.0, 0.0),
        py::arg("target") = py::make_tuple(0.0, 0.0), py::arg("path") = "point", py::arg("path_radius") = 100.0,
        py::arg("path_period") = 4.0, py::arg("kick") = py::none(), py::arg("kick_time") = 0.0,
        py::arg("centre") = py::none(), py::arg("level_error") = py::make_tuple(0.0, 0.0), py::arg("camera_fps") = 60.0,
        py::arg("latency") = 2.0, py::arg("noise") = 0.5, py::arg("seed") = 1, py::arg("max_tilt") = 0.15,
        py::arg("max_slider_speed") = 400.0, py::arg("max_slider_acceleration") = 5000.0,
        R"(A whole run of the reference controller (`hexaglide ball`): the ball from `start` (mm,
platform frame) held at `target` (path "point") or led along a "circle" or "figure8" of
path_radius mm and path_period s, with an optional kick (mm/s) at kick_time (s).
Returns a dict: the columns of ball.csv as arrays (t, xp, yp, xw, yw, zw, xe, ye, x, y, z, rx,
ry, rz, z1..z6, normal_force, friction_use), "stopped" (None, or why the run ended) and
"figures" (settling_time, overshoot, rms_error, ...). Without the GIL.)");
}

}  // namespace hexaglide::python
