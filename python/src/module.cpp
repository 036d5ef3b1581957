// fieldstar Python module (pybind11): the planners of the core on numpy grids. Each run is made by
// fieldstar/run.hpp as the CLI makes it and written by io::planJson / io::simulationJson.
#include "convert.hpp"
#include "docs.hpp"
#include "interrupts.hpp"
#include "plan.hpp"
#include "simulation.hpp"

#include "fieldstar/assets.hpp"
#include "fieldstar/fieldstar.hpp"
#include "fieldstar/io/read_error.hpp"
#include "fieldstar/run.hpp"

#include <pybind11/stl.h>

#include <string_view>

#ifndef FIELDSTAR_VERSION
#define FIELDSTAR_VERSION "unknown"
#endif

namespace fieldstar::python {

namespace {

using run::oneLine;  // the message as the CLI prints it

/// A reader's refusal of a map the memory budget cannot afford ("needs N MB, limit M MB", written
/// by gridSizeProblem in core/io/src/text.hpp) is a MemoryError like the planners' own refusal.
bool overBudget(const io::ReadError& e) {
  const std::string_view what = e.what();
  return what.find(" needs ") != std::string_view::npos && what.find(" MB, limit ") != std::string_view::npos;
}

void translateErrors(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const MemoryLimitError& e) {
    PyErr_SetString(PyExc_MemoryError, oneLine(e.what()).c_str());
  } catch (const io::ReadError& e) {
    PyErr_SetString(overBudget(e) ? PyExc_MemoryError : PyExc_ValueError, oneLine(e.what()).c_str());
  } catch (const run::InputError& e) {
    PyErr_SetString(PyExc_ValueError, oneLine(e.what()).c_str());
  }
}

py::object typedValue(const ParameterInfo& p, double v) {
  switch (p.kind) {
    case ParameterKind::Integer: return py::int_(static_cast<long long>(v));
    case ParameterKind::Bool: return py::bool_(v != 0.0);
    case ParameterKind::Choice: return py::str(std::string(p.choices.at(std::size_t(v))));
    default: return py::float_(v);
  }
}

py::list parameters() {
  py::list out;
  for (const ParameterInfo& p : parameterTable()) {
    py::dict d;
    std::string pythonName(p.name);
    for (char& c : pythonName)
      if (c == '-') c = '_';
    d["name"] = std::string(p.name);
    d["python_name"] = pythonName;
    d["kind"] = std::string(parameterKindName(p.kind));
    const bool choice = p.kind == ParameterKind::Choice;  // its range is `choices`
    d["minimum"] = choice ? py::object(py::none()) : typedValue(p, p.minimum);
    d["maximum"] = choice ? py::object(py::none()) : typedValue(p, p.maximum);
    d["default"] = typedValue(p, p.defaultValue());
    d["default_text"] = p.text(defaultPlannerConfig());
    py::list choices;
    for (std::string_view c : p.choices) choices.append(std::string(c));
    d["choices"] = choices;
    d["unit"] = std::string(p.unit);
    d["description"] = std::string(p.description);
    out.append(d);
  }
  return out;
}

py::list algorithms() {
  py::list out;
  for (const PlannerInfo& p : planners()) out.append(std::string(p.id));
  return out;
}

}  // namespace

}  // namespace fieldstar::python

PYBIND11_MODULE(fieldstar, m) {
  namespace fp = fieldstar::python;
  m.doc() = fp::docs::kModule;
  m.attr("__version__") = FIELDSTAR_VERSION;
  fp::recordMainThread();
  pybind11::register_exception_translator(&fp::translateErrors);
  fp::bindPlan(m);
  fp::bindSimulation(m);
  m.def("parameters", &fp::parameters, fp::docs::kParameters);
  m.def("scenarios", &fieldstar::assets::scenarioNames, fp::docs::kScenarios);
  m.def("algorithms", &fp::algorithms, fp::docs::kAlgorithms);
  m.def("_runs_in_progress", &fp::RunInProgress::count, fp::docs::kRunsInProgress);
  m.def("_cancelled_runs", &fp::Interrupts::cancelledRuns, fp::docs::kCancelledRuns);
}
