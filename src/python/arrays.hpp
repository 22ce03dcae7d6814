#pragma once
/// The module's boundary: NumPy arguments checked and viewed as rows of doubles, results made
/// as NumPy arrays, the module's exceptions, and rows worked on by every core.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "hexaglide/model/robot.hpp"
#include "hexaglide/workspace/pose_check.hpp"

namespace hexaglide::python {

namespace py = pybind11;

/// An argument as N rows of `width` doubles, C-contiguous: an (N, width) array, or one row
/// given as (width,) (`single`), from any array-like of real numbers (integers are converted).
struct Rows {
  py::array_t<double, py::array::c_style> array;
  std::size_t count = 0;
  std::size_t width = 0;
  bool single = false;
  const double* row(std::size_t k) const { return array.data() + k * width; }
};

/// The rows of `value`. Raises TypeError for what is not real numbers (booleans, complex,
/// strings, objects), ValueError for another shape, no rows, or a NaN or infinite entry
/// (naming `name` and the entry). `what` names one entry in messages ("coordinate", "height").
Rows rows_argument(const py::handle& value, std::size_t width, const char* name, const char* what);

/// One row of `width` (a shape (width,) array-like), with rows_argument's checks.
std::vector<double> vector_argument(const py::handle& value, std::size_t width, const char* name, const char* what);

/// A 1-D array of at least `min_count` finite, strictly increasing times (s), as `name`.
std::vector<double> times_argument(const py::handle& value, std::size_t min_count, const char* name);

/// An (N, width) array of doubles, or (width,) for a single row, to be filled.
py::array_t<double> new_rows(std::size_t count, std::size_t width, bool single);

/// `value` as a result's property gives it: an array made read-only (its flags, not a copy), so
/// that writing into a read-only property is an error rather than a change of the result; a
/// dict as a read-only view of it (types.MappingProxyType), its arrays read-only; anything
/// else as it is.
py::object read_only(const py::object& value);

/// A pose, heights or forces as a (6,) array (a copy).
inline py::array_t<double> six_array(const Vector6& v) { return py::array_t<double>(6, v.data()); }

/// Runs body(k) for k in [0, count) on every core (in slices, without the GIL) when there are
/// enough rows to pay for the threads; body must not touch Python objects.
void for_each_row(std::size_t count, const std::function<void(std::size_t begin, std::size_t end)>& body);

/// `hexaglide.Unreachable` (a ValueError): the program's message for the pose of row `row`
/// (none for a single pose) that fails `check`, with the attributes row, legs (1-based, the
/// legs at fault; empty when the fault is not a leg's), reason and pose.
[[noreturn]] void raise_unreachable(const std::optional<std::size_t>& row, const double* pose, const PoseCheck& check,
                                    const char* name);
/// The same with the reason given: the program's words for a pose that passes `check` and is
/// still refused (io::PoseJacobian::unreachable: a bar horizontal, where Jac is undefined).
[[noreturn]] void raise_unreachable(const std::optional<std::size_t>& row, const double* pose, const PoseCheck& check,
                                    const char* name, const std::string& reason);

/// Creates hexaglide.Unreachable in `m`.
void define_exceptions(py::module_& m);

/// An array's shape as Python writes it: "(1000, 6)", "(6,)".
std::string shape_text(const py::array& a);

/// "poses[3]" or "poses" (a single row).
std::string row_name(const char* name, const std::optional<std::size_t>& row);

}  // namespace hexaglide::python
