// fieldstar Python module: Python values to the run's inputs and results back.
#include "convert.hpp"

#include <cmath>
#include <limits>

namespace fieldstar::python {

namespace {

std::string typeName(py::handle value) { return py::str(py::type::handle_of(value).attr("__name__")); }

bool isNumpyBool(py::handle value) {
  const std::string type = typeName(value);
  return type == "bool_" || type == "bool";
}

/// `value` as a whole number when it is an int (or has __index__ and is not a bool or float).
bool integerText(py::handle value, std::string& out) {
  if (PyFloat_Check(value.ptr()) || !PyIndex_Check(value.ptr())) return false;
  out = py::str(py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr())));
  return true;
}

}  // namespace

std::string parameterText(const std::string& name, py::handle value) {
  if (PyBool_Check(value.ptr()) || isNumpyBool(value)) return value.cast<bool>() ? "true" : "false";
  std::string text;
  if (integerText(value, text)) return text;
  if (PyFloat_Check(value.ptr()) || py::isinstance(value, py::module_::import("numbers").attr("Real")))
    return py::repr(py::float_(py::reinterpret_borrow<py::object>(value)));
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  throw run::InputError(name + "=" + std::string(py::repr(value)) + ": expected a number, a bool or a string (" +
                        typeName(value) + " given)");
}

run::PlannerFlags plannerFlags(const std::string& algo, const py::kwargs& parameters) {
  run::PlannerFlags flags;
  flags.algo = algo;
  flags.values.assign(parameterTable().size(), std::string());
  flags.given.assign(parameterTable().size(), false);
  for (const auto& [key, value] : parameters) {
    const std::string name = py::str(key);
    if (!flags.give(name, parameterText(name, value)))
      throw run::InputError("unknown parameter '" + name + "' (fieldstar.parameters() lists them)");
  }
  return flags;
}

Cell cellFrom(py::handle value, const std::string& what) {
  const std::string expected = ": expected (x, y) with integer cell coordinates (x = column, y = row), got ";
  if (!PySequence_Check(value.ptr()) || py::isinstance<py::str>(value) || py::len(value) != 2)
    throw run::InputError(what + expected + std::string(py::repr(value)));
  const py::sequence s = py::reinterpret_borrow<py::sequence>(value);
  Cell c;
  int* out[2] = {&c.x, &c.y};
  for (std::size_t i = 0; i < 2; ++i) {
    std::string text;
    if (PyBool_Check(s[i].ptr()) || !integerText(s[i], text))
      throw run::InputError(what + expected + std::string(py::repr(value)));
    const long long v = py::int_(py::reinterpret_borrow<py::object>(s[i])).cast<long long>();
    if (v < -1000000000LL || v > 1000000000LL) throw run::InputError(what + expected + std::string(py::repr(value)));
    *out[i] = int(v);
  }
  return c;
}

Vec2 pointFrom(py::handle value, const std::string& what) {
  const std::string expected = ": expected (x, y), a point of the map [cells], got ";
  if (!PySequence_Check(value.ptr()) || py::isinstance<py::str>(value) || py::len(value) != 2)
    throw run::InputError(what + expected + std::string(py::repr(value)));
  const py::sequence s = py::reinterpret_borrow<py::sequence>(value);
  double xy[2];
  for (std::size_t i = 0; i < 2; ++i) {
    const py::object number = s[i];
    if (!py::isinstance(number, py::module_::import("numbers").attr("Real")))
      throw run::InputError(what + expected + std::string(py::repr(value)));
    xy[i] = number.cast<double>();
    if (!std::isfinite(xy[i])) throw run::InputError(what + expected + std::string(py::repr(value)));
  }
  return Vec2(xy[0], xy[1]);
}

std::string optionalNumberText(const std::string& flag, py::handle value) {
  if (value.is_none()) return std::string();
  return parameterText(flag, value);
}

py::object toPython(const io::Json& v) {
  switch (v.type()) {
    case io::Json::value_t::null: return py::none();
    case io::Json::value_t::boolean: return py::bool_(v.get<bool>());
    case io::Json::value_t::number_integer: return py::int_(v.get<std::int64_t>());
    case io::Json::value_t::number_unsigned: return py::int_(v.get<std::uint64_t>());
    case io::Json::value_t::number_float: return py::float_(v.get<double>());
    case io::Json::value_t::string: return py::str(v.get_ref<const std::string&>());
    case io::Json::value_t::array: {
      py::list list;
      for (const auto& item : v) list.append(toPython(item));
      return std::move(list);
    }
    case io::Json::value_t::object: {
      py::dict dict;
      for (const auto& [key, item] : v.items()) dict[py::str(key)] = toPython(item);
      return std::move(dict);
    }
    default: return py::none();  // binary and discarded values: never written by the serialisers
  }
}

py::array_t<double> pointsArray(const std::vector<Vec2>& points) {
  py::array_t<double> out({py::ssize_t(points.size()), py::ssize_t(2)});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    view(py::ssize_t(i), 0) = points[i].x();
    view(py::ssize_t(i), 1) = points[i].y();
  }
  return out;
}

}  // namespace fieldstar::python
