// The module's boundary: arrays.hpp.
#include "arrays.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "io/report_format.hpp"

namespace hexaglide::python {
namespace {

/// Rows below which one thread does the work: starting a thread costs about what 100 poses'
/// checks do.
constexpr std::size_t kRowsPerThread = 20000;

/// hexaglide.Unreachable; the module holds the reference (a py::object here would be released
/// after the interpreter is gone).
PyObject* unreachable_type = nullptr;

}  // namespace

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string row_name(const char* name, const std::optional<std::size_t>& row) {
  return row ? std::string(name) + "[" + std::to_string(*row) + "]" : std::string(name);
}

Rows rows_argument(const py::handle& value, std::size_t width, const char* name, const char* what) {
  const py::array raw = py::module_::import("numpy").attr("asarray")(value);
  const char kind = raw.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error(std::string(name) + ": expected real numbers, got an array of dtype " +
                         py::str(raw.dtype()).cast<std::string>());
  Rows rows;
  rows.width = width;
  const bool one = raw.ndim() == 1 && raw.shape(0) == static_cast<py::ssize_t>(width);
  const bool many = raw.ndim() == 2 && raw.shape(1) == static_cast<py::ssize_t>(width);
  if (!one && !many)
    throw py::value_error(std::string(name) + ": expected an array of shape (N, " + std::to_string(width) + ") or (" +
                          std::to_string(width) + ",), got shape " + shape_text(raw));
  rows.single = one;
  rows.count = one ? 1 : static_cast<std::size_t>(raw.shape(0));
  if (rows.count == 0) throw py::value_error(std::string(name) + ": no rows (shape " + shape_text(raw) + ")");
  rows.array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(raw);
  if (!rows.array) throw py::error_already_set();
  const double* data = rows.array.data();
  const std::size_t n = rows.count * width;
  const double* bad = std::find_if(data, data + n, [](double v) { return !std::isfinite(v); });
  if (bad != data + n) {
    const std::size_t at = static_cast<std::size_t>(bad - data);
    const std::string where = rows.single || width == 1 ? std::string(name) + "[" + std::to_string(at) + "]"
                                                        : std::string(name) + "[" + std::to_string(at / width) + ", " +
                                                              std::to_string(at % width) + "]";
    throw py::value_error(where + " is " + io::shortest(*bad) + ": every " + what + " must be a finite number");
  }
  return rows;
}

std::vector<double> vector_argument(const py::handle& value, std::size_t width, const char* name, const char* what) {
  const Rows rows = rows_argument(value, width, name, what);
  if (!rows.single)
    throw py::value_error(std::string(name) + ": expected one row of " + std::to_string(width) + " values, got " +
                          std::to_string(rows.count) + " rows");
  return std::vector<double>(rows.row(0), rows.row(0) + width);
}

std::vector<double> times_argument(const py::handle& value, std::size_t min_count, const char* name) {
  const py::array raw = py::module_::import("numpy").attr("asarray")(value);
  if (raw.ndim() != 1)
    throw py::value_error(std::string(name) + ": expected a 1-D array of times, got shape " + shape_text(raw));
  const Rows rows = rows_argument(raw.attr("reshape")(-1, 1), 1, name, "time");
  std::vector<double> t(rows.row(0), rows.row(0) + rows.count);
  if (t.size() < min_count)
    throw py::value_error(std::string(name) + ": " + std::to_string(t.size()) + " times; at least " +
                          std::to_string(min_count) + " are needed");
  for (std::size_t k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1]))
      throw py::value_error(std::string(name) + "[" + std::to_string(k) + "] = " + io::shortest(t[k]) +
                            " s is not after " + name + "[" + std::to_string(k - 1) + "] = " + io::shortest(t[k - 1]) +
                            " s: times must increase strictly");
  return t;
}

py::array_t<double> new_rows(std::size_t count, std::size_t width, bool single) {
  if (single) return py::array_t<double>(static_cast<py::ssize_t>(width));
  return py::array_t<double>({static_cast<py::ssize_t>(count), static_cast<py::ssize_t>(width)});
}

void for_each_row(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body) {
  const std::size_t threads =
      std::clamp<std::size_t>(count / kRowsPerThread, 1, std::max(1u, std::thread::hardware_concurrency()));
  py::gil_scoped_release release;
  if (threads == 1) {
    body(0, count);
    return;
  }
  std::vector<std::thread> workers;
  const std::size_t slice = (count + threads - 1) / threads;
  for (std::size_t t = 1; t < threads; ++t)
    workers.emplace_back(body, std::min(count, t * slice), std::min(count, (t + 1) * slice));
  body(0, std::min(count, slice));
  for (std::thread& w : workers) w.join();
}

void raise_unreachable(const std::optional<std::size_t>& row, const double* pose, const PoseCheck& check,
                       const char* name) {
  raise_unreachable(row, pose, check, name, io::unreachable_reason(check));
}

void raise_unreachable(const std::optional<std::size_t>& row, const double* pose, const PoseCheck& check,
                       const char* name, const std::string& reason) {
  const Pose q{Vector6(Eigen::Map<const Vector6>(pose))};
  py::list legs;
  if (check.fault == PoseFault::leg) {
    for (int i = 0; i < kLegs; ++i)
      if (check.ik.faults[static_cast<std::size_t>(i)] != LegFault::none) legs.append(i + 1);
  } else if (check.leg >= 0) {
    legs.append(check.leg + 1);
  }
  py::object error = py::handle(unreachable_type)(row_name(name, row) + ": pose " + io::format_vector(q, 4) +
                                                  " unreachable: " + reason);
  error.attr("row") = row ? py::object(py::int_(*row)) : py::object(py::none());
  error.attr("legs") = legs;
  error.attr("reason") = reason;
  error.attr("pose") = py::array_t<double>(6, pose);
  PyErr_SetObject(unreachable_type, error.ptr());
  throw py::error_already_set();
}

void define_exceptions(py::module_& m) {
  unreachable_type = PyErr_NewExceptionWithDoc(
      "hexaglide.Unreachable",
      "A pose outside the workspace (docs/model.md \"Workspace for a fixed orientation\").\n\n"
      "A ValueError. Attributes: row (the row of the array, None for one pose), legs\n"
      "(1-based legs at fault), reason (the program's wording), pose.",
      PyExc_ValueError, nullptr);
  if (unreachable_type == nullptr) throw py::error_already_set();
  m.attr("Unreachable") = py::reinterpret_steal<py::object>(unreachable_type);
}

py::object read_only(const py::object& value) {
  if (py::isinstance<py::array>(value)) {
    value.attr("setflags")(py::arg("write") = false);
  } else if (py::isinstance<py::dict>(value)) {
    for (const auto& item : value.cast<py::dict>()) read_only(py::reinterpret_borrow<py::object>(item.second));
    return py::module_::import("types").attr("MappingProxyType")(value);
  }
  return value;
}

}  // namespace hexaglide::python
