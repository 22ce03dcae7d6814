// The repr of every result and parameter type that does not word its own: the type's name and
// its properties in the order they are defined, numbers as the program writes them (the
// shortest text that reads back; docs/python.md "Results"), so that a result typed at the prompt says what it holds.
#include <string>

#include "arrays.hpp"
#include "bindings.hpp"
#include "io/report_format.hpp"

namespace hexaglide::python {
namespace {

/// The longest repr of a nested hexaglide object shown whole; a longer one is its type's name.
constexpr std::size_t kNestedReprLength = 120;
/// Arrays up to this many entries are shown whole, as lists; larger ones by their shape.
constexpr py::ssize_t kShownEntries = 9;

std::string value_text(const py::handle& value);

std::string sequence_text(const py::sequence& items, const char* open, const char* close) {
  std::string text = open;
  for (py::ssize_t k = 0; k < py::len(items); ++k) text += (k ? ", " : "") + value_text(items[k]);
  return text + close;
}

/// A small array as the nested list it holds, every entry; a larger one by its shape.
std::string array_text(const py::array& a) {
  if (a.size() > kShownEntries || a.ndim() > 2 || a.size() == 0) return "array(shape=" + shape_text(a) + ")";
  if (a.ndim() == 0) return value_text(a.attr("item")());
  const py::list rows = a.attr("tolist")();
  if (a.ndim() == 1) return sequence_text(rows, "[", "]");
  std::string text = "[";
  for (py::ssize_t k = 0; k < py::len(rows); ++k)
    text += (k ? ", " : "") + sequence_text(py::reinterpret_borrow<py::sequence>(rows[k]), "[", "]");
  return text + "]";
}

std::string value_text(const py::handle& value) {
  if (value.is_none()) return "None";
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "True" : "False";
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  if (py::isinstance<py::float_>(value)) return io::shortest(value.cast<double>());
  if (py::isinstance<py::str>(value)) return py::repr(value).cast<std::string>();
  if (py::isinstance<py::array>(value)) return array_text(py::reinterpret_borrow<py::array>(value));
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    const py::sequence items = py::reinterpret_borrow<py::sequence>(value);
    if (py::len(items) <= 3)
      return sequence_text(items, py::isinstance<py::list>(value) ? "[" : "(",
                           py::isinstance<py::list>(value) ? "]" : ")");
    return "[" + std::to_string(py::len(items)) + " items]";
  }
  if (py::isinstance<py::dict>(value) || py::hasattr(value, "keys"))
    return "{" + std::to_string(py::len(value)) + " keys}";
  const std::string repr = py::repr(value).cast<std::string>();
  if (repr.size() <= kNestedReprLength) return repr;
  return "hexaglide." + py::str(value.get_type().attr("__name__")).cast<std::string>() + "(...)";
}

/// hexaglide.Name(property=value, ...) of `self`; a property whose getter raises is left out.
std::string property_repr(const py::object& self) {
  const py::handle type = self.get_type();
  std::string text = "hexaglide." + py::str(type.attr("__name__")).cast<std::string>() + "(";
  bool first = true;
  const py::handle property_type = py::module_::import("builtins").attr("property");
  for (const auto& [name, attribute] : py::dict(type.attr("__dict__"))) {
    if (!py::isinstance(attribute, property_type)) continue;
    std::string shown;
    try {
      shown = value_text(self.attr(name));
    } catch (const py::error_already_set&) {
      continue;
    }
    text += (first ? "" : ", ") + name.cast<std::string>() + "=" + shown;
    first = false;
  }
  return text + ")";
}

}  // namespace

void add_property_reprs(py::module_& m) {
  for (const auto& [name, value] : m.attr("__dict__").cast<py::dict>()) {
    if (!py::isinstance<py::type>(value)) continue;
    const py::dict own(value.attr("__dict__"));  // a copy of the mappingproxy
    // Enums and exceptions word themselves; so do the types given their own repr.
    if (own.contains("__repr__") || own.contains("__members__") ||
        PyObject_IsSubclass(value.ptr(), PyExc_BaseException) == 1)
      continue;
    value.attr("__repr__") = py::cpp_function(property_repr, py::is_method(value));
  }
}

}  // namespace hexaglide::python
