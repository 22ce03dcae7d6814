// The Python module `hexaglide` (docs/python.md): the core on NumPy arrays. Thin: every figure
// is the core's; this layer checks arguments, converts arrays and releases the GIL.
#include "arrays.hpp"
#include "bindings.hpp"

PYBIND11_MODULE(hexaglide, m) {
  m.doc() = R"(The Hexaglide parallel robot: kinematics, dynamics, workspace, singularities and the ball.

The core of the hexaglide program (docs/model.md) on NumPy arrays. Units: mm, rad, s, N, kg.
Poses are (x, y, z, rx, ry, rz): the platform centre in the world frame and roll-pitch-yaw
angles, R = Rx(rx) Ry(ry) Rz(rz). Slider heights are the six sliders' z (mm).

    import hexaglide, math
    robot = hexaglide.Robot()
    z = hexaglide.ik(robot, [200, 100, 400, math.pi / 6, 0, 0])
    pose = hexaglide.fk(robot, z).poses

Bad input raises ValueError (TypeError for arrays of the wrong kind) with the program's own
message; a pose outside the workspace raises hexaglide.Unreachable, a ValueError.)";
  m.attr("__version__") = HEXAGLIDE_VERSION;
  hexaglide::python::define_exceptions(m);
  hexaglide::python::bind_robot(m);
  hexaglide::python::bind_kinematics(m);
  hexaglide::python::bind_workspace(m);
  hexaglide::python::bind_certify(m);
  hexaglide::python::bind_dynamics(m);
  hexaglide::python::bind_ball(m);
  hexaglide::python::bind_calibration(m);
  hexaglide::python::bind_identification(m);
  hexaglide::python::add_property_reprs(m);
}
