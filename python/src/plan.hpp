// fieldstar Python module: plan, plan_scenario, plan_map, World and their Result.
#pragma once

#include "fieldstar/io/run_json.hpp"

#include <pybind11/pybind11.h>

#include <vector>

namespace fieldstar::python {

namespace py = pybind11;

/// A finished plan: the run JSON (io::planJson, what `fieldstar plan --format json` prints) and
/// the path at full precision (the JSON rounds it to 4 decimals).
struct PlanOutcome {
  io::Json json;
  std::vector<Vec2> path;
};

void bindPlan(py::module_& m);

}  // namespace fieldstar::python
