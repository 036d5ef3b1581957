// fieldstar Python module: Python values to the run's inputs (fieldstar/run.hpp) and results back.
#pragma once

#include "fieldstar/io/run_json.hpp"
#include "fieldstar/run.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace fieldstar::python {

namespace py = pybind11;

/// The text a keyword argument would have on the command line: True/False as "true"/"false",
/// integers in decimal, floats as repr() (shortest round trip), strings as they are. Anything
/// else is an InputError naming the parameter.
std::string parameterText(const std::string& name, py::handle value);
/// Keyword arguments (CLI flag names, '_' for '-') as the CLI's planner flags; an unknown name is
/// an InputError.
run::PlannerFlags plannerFlags(const std::string& algo, const py::kwargs& parameters);
/// An (x, y) pair of integers (any sequence of two; numpy integers too): "start" or "goal".
Cell cellFrom(py::handle value, const std::string& what);
/// An (x, y) pair of numbers, a point of the map [cells].
Vec2 pointFrom(py::handle value, const std::string& what);
/// A number given in seconds or MB, as the CLI's flag text ("" for None).
std::string optionalNumberText(const std::string& flag, py::handle value);

/// A JSON value as Python (objects as dict, arrays as list).
py::object toPython(const io::Json& value);
/// Points as a float64 array of shape (N, 2): x, y [cells].
py::array_t<double> pointsArray(const std::vector<Vec2>& points);

}  // namespace fieldstar::python
