// fieldstar CLI: `fieldstar simulate`, a robot driving among moving obstacles (fieldstar::Simulation).
#include "commands.hpp"
#include "report.hpp"
#include "svg.hpp"

#include "fieldstar/assets.hpp"
#include "fieldstar/io/costmap.hpp"
#include "fieldstar/io/files.hpp"

#include <algorithm>
#include <cmath>

namespace fieldstar::cli {

namespace {

double positiveSeconds(const std::string& flag, const std::string& text) {
  double v = 0.0;
  if (!parseDouble(text, v) || !std::isfinite(v) || !(v > 0.0))
    throw UsageError(flag + " '" + text + "': must be a positive number of seconds");
  return v;
}

}  // namespace

int runSimulate(const SimulateOptions& o) {
  if (o.format != "json" && o.format != "text" && o.format != "svg")
    throw UsageError("--format '" + o.format + "': must be json, text or svg");
  const Algorithm algo = parseAlgorithmFlag(o.planner.algo.empty() ? "hybrid" : o.planner.algo);
  requireMemoryFlag(o.maxMemoryMB);
  SimulationParams params;
  params.memoryLimitMB = o.maxMemoryMB;
  if (!o.dt.empty()) params.dt = positiveSeconds("--dt", o.dt);
  if (!o.maxTime.empty()) params.maxTime = positiveSeconds("--max-time", o.maxTime);
  if (params.maxTime / params.dt > 2e6)
    throw UsageError("--max-time / --dt: " + format("%g", params.maxTime / params.dt) + " ticks, more than 2e6");
  if (o.scenario.empty()) throw UsageError("simulate needs --scenario NAME|FILE.json (see fieldstar simulate --help)");

  io::Scenario s = loadScenarioFlag(o.scenario, readLimitsFor(algo, o.maxMemoryMB));
  RunInfo info;
  info.algorithm = algo;
  info.scenario = o.scenario;
  info.start = s.start;
  info.goal = s.goal;
  info.width = s.grid.width();
  info.height = s.grid.height();
  info.config = applyFlags(s.config, o.planner);
  // --radius (or a radius from the scenario) is the robot's; without either the robot keeps its default.
  const std::size_t radiusRow = std::size_t(findParameter("radius") - parameterTable().data());
  const bool radiusFlag = radiusRow < o.planner.given.size() && o.planner.given[radiusRow];
  if (radiusFlag || info.config.footprint.radius > 0.0) s.robot.radius = info.config.footprint.radius;
  requireFreeCell(s.grid, info.start, "start");
  requireFreeCell(s.grid, info.goal, "goal");

  Output output(o.output);  // a bad -o is bad usage, whatever the result
  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(std::move(s.grid), centreOf(info.start), centreOf(info.goal), s.robot,
                                       std::move(s.moving), algo, info.config, params);
    if (o.costs.empty() && !s.costs.empty()) sim->setCosts(std::move(s.costs));
  } catch (const std::invalid_argument& e) {
    throw UsageError(o.scenario + ": " + e.what());
  }
  if (!o.costs.empty()) {
    CostMap costs = io::loadCostMap(o.costs, readLimitsFor(algo, o.maxMemoryMB));
    try {
      sim->setCosts(std::move(costs));
    } catch (const std::invalid_argument& e) {
      throw UsageError("--costs " + o.costs + ": " + e.what());
    }
  }
  sim->run();

  if (o.format == "json") {
    output.stream() << io::simulationJson(info, *sim).dump() << "\n";
  } else if (o.format == "text") {
    std::ostream& out = output.stream();
    out << format("scenario      %s\n", o.scenario.c_str());
    out << format("algorithm     %s\n", std::string(algorithmName(algo)).c_str());
    out << format("status        %s\n", std::string(simulationStatusName(sim->status())).c_str());
    out << format("time          %.3f s (dt %g s, max %g s)\n", sim->time(), params.dt, params.maxTime);
    out << format("length        %.2f cells\n", sim->length());
    out << format("replans       %d\n", sim->replans());
    out << format("min clearance %.3f cells (discs %.3f, static %.3f); %.1f%% of ticks within the margin %g\n",
                  sim->minClearance(), sim->minDiscClearance(), sim->minStaticClearance(), 100.0 * sim->timeBelowMargin(),
                  sim->prediction().safetyMargin);
    out << format("prediction    %s, horizon %g s\n", std::string(predictionName(sim->prediction().mode)).c_str(),
                  sim->prediction().horizon);
    const PlanCost& first = sim->firstPlanCost();
    const PlanCost& again = sim->replanCost();
    out << format("plan cost     first %.3f ms, %lld expansions; per replan %.3f ms, %.1f expansions (%d of %d incremental)\n",
                  first.ms, static_cast<long long>(first.expansions), again.plans ? again.ms / again.plans : 0.0,
                  again.plans ? double(again.expansions) / again.plans : 0.0, again.repaired, again.plans);
    out << format("robot         radius %g, speed %g; %zu moving obstacles\n", sim->robot().radius, sim->robot().speed,
                  sim->moving().size());
    for (const SimulationEvent& e : sim->events())
      if (e.event.type == EventType::Replan)
        out << format("  t=%7.2f s replan (%s) at (%.2f, %.2f)\n", e.time,
                      std::string(replanReasonName(ReplanReason(int(e.event.value)))).c_str(), e.event.at.x(), e.event.at.y());
    out << format("message       %s\n", sim->message().c_str());
  } else {
    SimulationSvgScene scene;
    scene.sim = sim.get();
    scene.start = centreOf(info.start);
    scene.title = o.scenario + ": simulate " + std::string(algorithmName(algo)) + ", " +
                  std::string(simulationStatusName(sim->status()));
    scene.subtitle = format("t %.2f s, length %.1f cells, %d replans, min clearance %.2f cells; robot radius %g speed %g, "
                            "%zu moving obstacles",
                            sim->time(), sim->length(), sim->replans(), sim->minClearance(), sim->robot().radius,
                            sim->robot().speed, sim->moving().size());
    output.stream() << renderSimulationSvg(scene);
  }
  output.finish();
  return sim->status() == SimulationStatus::Reached ? kExitReached : kExitNotReached;
}

}  // namespace fieldstar::cli
