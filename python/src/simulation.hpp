// fieldstar Python module: fieldstar.Simulation and fieldstar.simulate.
#pragma once

#include <pybind11/pybind11.h>

namespace fieldstar::python {

void bindSimulation(pybind11::module_& m);

}  // namespace fieldstar::python
