#pragma once
/// The parts of the module, each defined in its file (module.cpp calls them in order).
#include <pybind11/pybind11.h>

namespace hexaglide::python {

void bind_robot(pybind11::module_& m);
void bind_kinematics(pybind11::module_& m);
void bind_workspace(pybind11::module_& m);
void bind_certify(pybind11::module_& m);
void bind_dynamics(pybind11::module_& m);
void bind_ball(pybind11::module_& m);
void bind_calibration(pybind11::module_& m);
void bind_identification(pybind11::module_& m);
/// A repr for every type of `m` that words none of its own (property_repr.cpp): called last.
void add_property_reprs(pybind11::module_& m);

}  // namespace hexaglide::python
