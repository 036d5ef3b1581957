// fieldstar Python module: plan, plan_scenario, plan_map, World and their Result. Each run goes
// through fieldstar/run.hpp's stages, as `fieldstar plan` does, without the GIL.
#include "plan.hpp"

#include "arrays.hpp"
#include "convert.hpp"
#include "docs.hpp"
#include "interrupts.hpp"

#include "fieldstar/run.hpp"

#include <pybind11/stl.h>

#include <memory>
#include <mutex>
#include <optional>

namespace fieldstar::python {

namespace {

/// The costs argument of plan_scenario and plan_map: a file (str or os.PathLike) or an array.
struct CostsArgument {
  std::string file;
  std::optional<ArrayView> array;
};

CostsArgument costsArgument(py::object costs) {
  CostsArgument c;
  if (costs.is_none()) return c;
  if (py::isinstance<py::str>(costs) || py::hasattr(costs, "__fspath__"))
    c.file = py::str(py::module_::import("os").attr("fspath")(costs));
  else c.array = viewArray(costs, "costs", true);
  return c;
}

std::string pathText(py::object value) { return py::str(py::module_::import("os").attr("fspath")(value)); }

/// World, plan and JSON for a configured problem (no GIL).
PlanOutcome planProblem(run::PlanProblem problem, const CostsArgument& costs, double maxMemoryMB, const io::ReadLimits& limits,
                        Interrupts& interrupts) {
  if (costs.array) {
    requireSameShape(*costs.array, problem.grid.width(), problem.grid.height());
    problem.costs = costsFrom(*costs.array);
  }
  io::RunInfo info = problem.info;
  const std::unique_ptr<World> world = run::makePlanWorld(std::move(problem), costs.file, maxMemoryMB, limits);
  const PlanResult result = run::planQuery(*world, info, interrupts.termination(), Interrupts::kSliceBudget);
  return PlanOutcome{io::planJson(info, result), result.path};
}

PlanOutcome plan(py::object grid, py::object start, py::object goal, const std::string& algo, py::object costs,
                 double maxMemoryMB, const py::kwargs& parameters) {
  run::PlanProblem p;
  p.info.algorithm = run::parseAlgorithmFlag(algo);
  run::requireMemoryFlag(maxMemoryMB);
  const run::PlannerFlags flags = plannerFlags(algo, parameters);
  const ArrayView view = viewArray(grid, "grid", false);
  CostsArgument c;
  if (!costs.is_none()) c.array = viewArray(costs, "costs", true);
  p.info.start = cellFrom(start, "start");
  p.info.goal = cellFrom(goal, "goal");
  const io::ReadLimits limits = run::readLimitsFor(p.info.algorithm, maxMemoryMB);
  Interrupts interrupts;
  return withoutGil(interrupts, [&] {
    p.grid = gridFrom(view);
    run::configure(p, flags);
    return planProblem(std::move(p), c, maxMemoryMB, limits, interrupts);
  });
}

/// plan_scenario and plan_map: read as the CLI reads --scenario / --map.
PlanOutcome planRead(const std::string& scenario, const std::string& map, py::object start, py::object goal,
                     const std::string& algo, py::object costs, double maxMemoryMB, const py::kwargs& parameters) {
  const Algorithm algorithm = run::parseAlgorithmFlag(algo);
  run::requireMemoryFlag(maxMemoryMB);
  const run::PlannerFlags flags = plannerFlags(algo, parameters);
  const CostsArgument c = costsArgument(costs);
  std::optional<Cell> startCell, goalCell;
  if (!start.is_none()) startCell = cellFrom(start, "start");
  if (!goal.is_none()) goalCell = cellFrom(goal, "goal");
  const io::ReadLimits limits = run::readLimitsFor(algorithm, maxMemoryMB);
  Interrupts interrupts;
  return withoutGil(interrupts, [&] {
    run::PlanProblem p = run::readPlanProblem(scenario, map, startCell && goalCell, algorithm, limits);
    if (startCell) p.info.start = *startCell;
    if (goalCell) p.info.goal = *goalCell;
    run::configure(p, flags);
    return planProblem(std::move(p), c, maxMemoryMB, limits, interrupts);
  });
}

/// fieldstar.World: one grid, its distance field and cost layers kept for many queries. Its caches
/// are shared, so one query runs at a time (the mutex); plans on different worlds run in parallel.
class PyWorld {
 public:
  PyWorld(py::object grid, py::object costs, double maxMemoryMB) {
    run::requireMemoryFlag(maxMemoryMB);
    const ArrayView view = viewArray(grid, "grid", false);
    std::optional<ArrayView> c;
    if (!costs.is_none()) {
      c = viewArray(costs, "costs", true);
      requireSameShape(*c, view.width, view.height);
    }
    py::gil_scoped_release release;
    world_ = std::make_unique<World>(gridFrom(view), defaultFieldParams());
    world_->setMemoryLimitMB(maxMemoryMB);
    if (c) world_->setCosts(costsFrom(*c));
  }

  PlanOutcome plan(py::object start, py::object goal, const std::string& algo, const py::kwargs& parameters) {
    io::RunInfo info;
    info.algorithm = run::parseAlgorithmFlag(algo);
    const run::PlannerFlags flags = plannerFlags(algo, parameters);
    info.start = cellFrom(start, "start");
    info.goal = cellFrom(goal, "goal");
    Interrupts interrupts;
    return withoutGil(interrupts, [&] {
      const std::lock_guard<std::mutex> lock(mutex_);
      run::requireFreeCell(world_->grid(), info.start, "start");
      run::requireFreeCell(world_->grid(), info.goal, "goal");
      info.config = run::applyFlags(defaultPlannerConfig(), flags);
      info.width = world_->grid().width();
      info.height = world_->grid().height();
      world_->setFieldParams(info.config.field);  // rebuilt only when these parameters change
      const PlanResult result = run::planQuery(*world_, info, interrupts.termination(), Interrupts::kSliceBudget);
      return PlanOutcome{io::planJson(info, result), result.path};
    });
  }

  int width() const { return world_->grid().width(); }
  int height() const { return world_->grid().height(); }
  bool hasDistanceField() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return world_->hasDistanceField();
  }
  double maxMemory() const { return world_->memoryLimitMB(); }
  void setMaxMemory(double mb) {
    run::requireMemoryFlag(mb);
    const std::lock_guard<std::mutex> lock(mutex_);
    world_->setMemoryLimitMB(mb);
  }
  /// The grid the planners see (the cost map's walls included): uint8, 1 = wall.
  py::array_t<std::uint8_t> grid() {
    const std::lock_guard<std::mutex> lock(mutex_);
    const OccupancyGrid& g = world_->grid();
    py::array_t<std::uint8_t> out({py::ssize_t(g.height()), py::ssize_t(g.width())});
    std::copy(g.cells().begin(), g.cells().end(), out.mutable_data());
    return out;
  }

 private:
  std::unique_ptr<World> world_;
  std::mutex mutex_;
};

py::object resultField(const PlanOutcome& r, const std::string& name) {
  if (name.size() >= 2 && name.compare(0, 2, "__") == 0) throw py::attribute_error(name);
  const auto it = r.json.find(name);
  if (it == r.json.end()) throw py::attribute_error("fieldstar.Result has no field '" + name + "'");
  return toPython(*it);
}

std::string resultRepr(const PlanOutcome& r) {
  char text[160];
  std::snprintf(text, sizeof text, "<fieldstar.Result %s %s, length %.2f, %zu points>",
                r.json.value("algo", std::string()).c_str(), r.json.value("status", std::string()).c_str(),
                r.json.value("length", 0.0), r.path.size());
  return text;
}

py::object optionalField(const PlanOutcome& r, const char* name) {
  const auto it = r.json.find(name);
  return it == r.json.end() ? py::none() : toPython(*it);
}

}  // namespace

void bindPlan(py::module_& m) {
  py::class_<PlanOutcome>(m, "Result", docs::kResult)
      .def_property_readonly(
          "path", [](const PlanOutcome& r) { return pointsArray(r.path); }, docs::kResultPath)
      .def_property_readonly(
          "scenario", [](const PlanOutcome& r) { return optionalField(r, "scenario"); }, docs::kResultScenario)
      .def_property_readonly(
          "map", [](const PlanOutcome& r) { return optionalField(r, "map"); }, docs::kResultMap)
      .def("__getattr__", &resultField, py::arg("name"), docs::kResultGetattr)
      .def(
          "__dir__",
          [](const PlanOutcome& r) {
            py::list names;
            for (const char* own : {"path", "scenario", "map", "to_json", "to_dict"}) names.append(own);
            for (const auto& item : r.json.items())
              if (item.key() != "path" && item.key() != "scenario" && item.key() != "map") names.append(item.key());
            return names;
          },
          docs::kResultDir)
      .def(
          "to_json", [](const PlanOutcome& r) { return r.json.dump(); }, docs::kResultToJson)
      .def(
          "to_dict", [](const PlanOutcome& r) { return toPython(r.json); }, docs::kResultToDict)
      .def("__repr__", &resultRepr);

  m.def("plan", &plan, py::arg("grid"), py::arg("start"), py::arg("goal"), py::arg("algo") = "hybrid",
        py::arg("costs") = py::none(), py::kw_only(), py::arg("max_memory") = kDefaultMemoryLimitMB, docs::kPlan);
  m.def(
      "plan_scenario",
      [](py::object scenario, const std::string& algo, py::object costs, py::object start, py::object goal, double maxMemoryMB,
         const py::kwargs& parameters) {
        return planRead(pathText(scenario), "", start, goal, algo, costs, maxMemoryMB, parameters);
      },
      py::arg("name_or_file"), py::arg("algo") = "hybrid", py::arg("costs") = py::none(), py::kw_only(),
      py::arg("start") = py::none(), py::arg("goal") = py::none(), py::arg("max_memory") = kDefaultMemoryLimitMB,
      docs::kPlanScenario);
  m.def(
      "plan_map",
      [](py::object map, py::object start, py::object goal, const std::string& algo, py::object costs, double maxMemoryMB,
         const py::kwargs& parameters) { return planRead("", pathText(map), start, goal, algo, costs, maxMemoryMB, parameters); },
      py::arg("path_to_map"), py::arg("start"), py::arg("goal"), py::arg("algo") = "hybrid", py::arg("costs") = py::none(),
      py::kw_only(), py::arg("max_memory") = kDefaultMemoryLimitMB, docs::kPlanMap);

  py::class_<PyWorld>(m, "World", docs::kWorld)
      .def(py::init<py::object, py::object, double>(), py::arg("grid"), py::arg("costs") = py::none(), py::kw_only(),
           py::arg("max_memory") = kDefaultMemoryLimitMB, docs::kWorldInit)
      .def("plan", &PyWorld::plan, py::arg("start"), py::arg("goal"), py::arg("algo") = "hybrid", docs::kWorldPlan)
      .def_property_readonly("width", &PyWorld::width, docs::kWorldWidth)
      .def_property_readonly("height", &PyWorld::height, docs::kWorldHeight)
      .def_property_readonly("grid", &PyWorld::grid, docs::kWorldGrid)
      .def_property_readonly("has_distance_field", &PyWorld::hasDistanceField, docs::kWorldHasField)
      .def_property("max_memory", &PyWorld::maxMemory, &PyWorld::setMaxMemory, docs::kWorldMaxMemory);
}

}  // namespace fieldstar::python
