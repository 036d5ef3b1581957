// fieldstar::run: a `simulate` run (fieldstar::Simulation) from the scenario and the flags.
#include "fieldstar/run.hpp"

#include "fieldstar/io/costmap.hpp"

#include <cmath>
#include <cstdio>

namespace fieldstar::run {

namespace {

double positiveSeconds(const std::string& flag, const std::string& text) {
  double v = 0.0;
  if (!parseDouble(text, v) || !std::isfinite(v) || !(v > 0.0))
    throw InputError(flag + " '" + text + "': must be a positive number of seconds");
  return v;
}

}  // namespace

SimulationSetup readSimulation(const SimulationRequest& r) {
  SimulationSetup s;
  const Algorithm algo = parseAlgorithmFlag(r.planner.algo.empty() ? "hybrid" : r.planner.algo);
  requireMemoryFlag(r.maxMemoryMB);
  s.params.memoryLimitMB = r.maxMemoryMB;
  if (!r.dt.empty()) s.params.dt = positiveSeconds("--dt", r.dt);
  if (!r.maxTime.empty()) s.params.maxTime = positiveSeconds("--max-time", r.maxTime);
  if (s.params.maxTime / s.params.dt > 2e6) {
    char ticks[64];
    std::snprintf(ticks, sizeof ticks, "%g", s.params.maxTime / s.params.dt);
    throw InputError("--max-time / --dt: " + std::string(ticks) + " ticks, more than 2e6");
  }
  if (r.scenario.empty()) throw InputError("simulate needs --scenario NAME|FILE.json (see fieldstar simulate --help)");

  s.scenario = loadScenarioFlag(r.scenario, readLimitsFor(algo, r.maxMemoryMB));
  io::Scenario& sc = s.scenario;
  s.info.algorithm = algo;
  s.info.scenario = r.scenario;
  s.info.start = sc.start;
  s.info.goal = sc.goal;
  s.info.width = sc.grid.width();
  s.info.height = sc.grid.height();
  s.info.config = applyFlags(sc.config, r.planner);
  // --radius (or a radius from the scenario) is the robot's; without either the robot keeps its default.
  if (r.planner.isGiven("radius") || s.info.config.footprint.radius > 0.0) sc.robot.radius = s.info.config.footprint.radius;
  requireFreeCell(sc.grid, s.info.start, "start");
  requireFreeCell(sc.grid, s.info.goal, "goal");
  s.costsFile = r.costs;
  return s;
}

std::unique_ptr<Simulation> makeSimulation(SimulationSetup& s) {
  io::Scenario& sc = s.scenario;
  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(std::move(sc.grid), centreOf(s.info.start), centreOf(s.info.goal), sc.robot,
                                       std::move(sc.moving), s.info.algorithm, s.info.config, s.params);
    if (s.costsFile.empty() && !sc.costs.empty()) sim->setCosts(std::move(sc.costs));
  } catch (const std::invalid_argument& e) {
    throw InputError(s.info.scenario + ": " + e.what());
  }
  if (!s.costsFile.empty()) {
    CostMap costs = io::loadCostMap(s.costsFile, readLimitsFor(s.info.algorithm, s.params.memoryLimitMB));
    try {
      sim->setCosts(std::move(costs));
    } catch (const std::invalid_argument& e) {
      throw InputError("--costs " + s.costsFile + ": " + e.what());
    }
  }
  return sim;
}

}  // namespace fieldstar::run
