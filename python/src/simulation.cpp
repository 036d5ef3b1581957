// fieldstar Python module: fieldstar.Simulation and simulate(), made as `fieldstar simulate` makes
// its run (fieldstar/run.hpp) and stepped without the GIL.
#include "simulation.hpp"

#include "arrays.hpp"
#include "convert.hpp"
#include "docs.hpp"
#include "interrupts.hpp"

#include "fieldstar/run.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <optional>

namespace fieldstar::python {

namespace {

class PySimulation {
 public:
  PySimulation(py::object scenario, const std::string& algo, py::object costs, py::object dt, py::object maxTime,
               double maxMemoryMB, const py::kwargs& parameters) {
    run::SimulationRequest request;
    request.planner = plannerFlags(algo, parameters);
    request.scenario = py::str(py::module_::import("os").attr("fspath")(scenario));
    request.dt = optionalNumberText("dt", dt);
    request.maxTime = optionalNumberText("max_time", maxTime);
    request.maxMemoryMB = maxMemoryMB;
    std::optional<ArrayView> costsArray;
    if (py::isinstance<py::str>(costs) || py::hasattr(costs, "__fspath__"))
      request.costs = py::str(py::module_::import("os").attr("fspath")(costs));
    else if (!costs.is_none()) costsArray = viewArray(costs, "costs", true);
    py::gil_scoped_release release;
    run::SimulationSetup setup = run::readSimulation(request);
    if (costsArray) {
      requireSameShape(*costsArray, setup.scenario.grid.width(), setup.scenario.grid.height());
      setup.scenario.costs = costsFrom(*costsArray);
    }
    info_ = setup.info;
    sim_ = run::makeSimulation(setup);
  }

  /// Ticks of dt until the run ends, as Simulation::run() (at most ceil(max_time / dt) + 1 ticks);
  /// Ctrl-C stops between two ticks.
  std::string run() {
    Interrupts interrupts;
    withoutGil(interrupts, [&] {
      const std::lock_guard<std::mutex> lock(mutex_);
      const double dt = sim_->params().dt;
      const auto ticks = std::int64_t(std::ceil(sim_->params().maxTime / dt)) + 1;
      for (std::int64_t i = 0; i < ticks && !sim_->finished(); ++i) {
        if (interrupts.requested()) return;
        sim_->step(dt);
      }
      sim_->run();  // ends the run as run() does; no tick is left in it
    });
    return status();
  }

  std::string step(py::object dt) {
    double seconds = sim_->params().dt;
    if (!dt.is_none() && !run::parseDouble(parameterText("dt", dt), seconds))
      throw run::InputError("dt=" + std::string(py::repr(dt)) + ": expected a number of seconds");
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(mutex_);
    sim_->step(seconds);
    return std::string(simulationStatusName(sim_->status()));
  }

  void setGoal(py::object goal) {
    const Vec2 g = pointFrom(goal, "goal");
    const std::lock_guard<std::mutex> lock(mutex_);
    sim_->setGoal(g);
  }

  std::string status() const { return std::string(simulationStatusName(sim_->status())); }
  io::Json json(bool full) {
    const std::lock_guard<std::mutex> lock(mutex_);
    io::RunJsonOptions options;
    options.path = options.events = full;
    return io::simulationJson(info_, *sim_, options);
  }
  const Simulation& sim() const { return *sim_; }
  std::mutex& mutex() { return mutex_; }

 private:
  io::RunInfo info_;
  std::unique_ptr<Simulation> sim_;
  std::mutex mutex_;
};

template <class F>
auto locked(F&& f) {
  return [f](PySimulation& s) {
    const std::lock_guard<std::mutex> lock(s.mutex());
    return f(s.sim());
  };
}

py::array_t<double> trajectoryArray(const Simulation& sim) {
  const auto& points = sim.trajectory();
  py::array_t<double> out({py::ssize_t(points.size()), py::ssize_t(3)});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    view(py::ssize_t(i), 0) = points[i].t;
    view(py::ssize_t(i), 1) = points[i].p.x();
    view(py::ssize_t(i), 2) = points[i].p.y();
  }
  return out;
}

py::list eventsList(const Simulation& sim) {
  py::list out;
  for (const SimulationEvent& e : sim.events()) {
    io::Json j = io::eventJson(e.event);
    j["time"] = e.time;
    out.append(toPython(j));
  }
  return out;
}

py::object simulationField(PySimulation& s, const std::string& name) {
  if (name.size() >= 2 && name.compare(0, 2, "__") == 0) throw py::attribute_error(name);
  const io::Json j = s.json(false);
  const auto it = j.find(name);
  if (it == j.end()) throw py::attribute_error("fieldstar.Simulation has no field '" + name + "'");
  return toPython(*it);
}

}  // namespace

void bindSimulation(py::module_& m) {
  auto xy = [](const Vec2& p) { return py::make_tuple(p.x(), p.y()); };
  py::class_<PySimulation>(m, "Simulation", docs::kSimulation)
      .def(py::init<py::object, const std::string&, py::object, py::object, py::object, double, const py::kwargs&>(),
           py::arg("scenario"), py::arg("algo") = "hybrid", py::arg("costs") = py::none(), py::kw_only(),
           py::arg("dt") = py::none(), py::arg("max_time") = py::none(), py::arg("max_memory") = kDefaultMemoryLimitMB,
           docs::kSimulationInit)
      .def("run", &PySimulation::run, docs::kSimulationRun)
      .def("step", &PySimulation::step, py::arg("dt") = py::none(), docs::kSimulationStep)
      .def("set_goal", &PySimulation::setGoal, py::arg("goal"), docs::kSimulationSetGoal)
      .def(
          "to_json", [](PySimulation& s) { return s.json(true).dump(); }, docs::kSimulationToJson)
      .def(
          "to_dict", [](PySimulation& s) { return toPython(s.json(true)); }, docs::kSimulationToDict)
      .def("__getattr__", &simulationField, py::arg("name"), docs::kSimulationGetattr)
      .def_property_readonly("status", locked([](const Simulation& s) { return std::string(simulationStatusName(s.status())); }),
                             docs::kSimulationStatus)
      .def_property_readonly("finished", locked([](const Simulation& s) { return s.finished(); }), docs::kSimulationFinished)
      .def_property_readonly("time", locked([](const Simulation& s) { return s.time(); }), docs::kSimulationTime)
      .def_property_readonly("position", locked([xy](const Simulation& s) { return xy(s.position()); }),
                             docs::kSimulationPosition)
      .def_property_readonly("trajectory", locked(&trajectoryArray), docs::kSimulationTrajectory)
      .def_property_readonly("plan", locked([](const Simulation& s) { return pointsArray(s.plan()); }), docs::kSimulationPlan)
      .def_property_readonly("events", locked(&eventsList), docs::kSimulationEvents)
      .def_property_readonly("replans", locked([](const Simulation& s) { return s.replans(); }), docs::kSimulationReplans)
      .def_property_readonly("plans", locked([](const Simulation& s) { return s.plans(); }), docs::kSimulationPlans)
      .def_property_readonly("min_clearance", locked([](const Simulation& s) { return s.minClearance(); }),
                             docs::kSimulationMinClearance)
      .def_property_readonly("length", locked([](const Simulation& s) { return s.length(); }), docs::kSimulationLength)
      .def_property_readonly("message", locked([](const Simulation& s) { return s.message(); }), docs::kSimulationMessage);

  m.def(
      "simulate",
      [](py::object scenario, const std::string& algo, py::object costs, py::object dt, py::object maxTime, double maxMemoryMB,
         const py::kwargs& parameters) {
        auto sim = std::make_unique<PySimulation>(scenario, algo, costs, dt, maxTime, maxMemoryMB, parameters);
        sim->run();
        return sim;
      },
      py::arg("scenario"), py::arg("algo") = "hybrid", py::arg("costs") = py::none(), py::kw_only(), py::arg("dt") = py::none(),
      py::arg("max_time") = py::none(), py::arg("max_memory") = kDefaultMemoryLimitMB, docs::kSimulate);
}

}  // namespace fieldstar::python
