// fieldstar CLI: `fieldstar simulate`, a robot driving among moving obstacles (fieldstar::Simulation).
#include "commands.hpp"
#include "report.hpp"
#include "svg.hpp"

#include "fieldstar/run.hpp"

#include <CLI/CLI.hpp>

#include <memory>

namespace fieldstar::cli {

int runSimulate(const SimulateOptions& o) {
  if (o.format != "json" && o.format != "text" && o.format != "svg")
    throw UsageError("--format '" + o.format + "': must be json, text or svg");
  // Read and checked by fieldstar/run.hpp, as the Python module's Simulation is.
  run::SimulationRequest request;
  request.planner = o.planner;
  request.scenario = o.scenario;
  request.costs = o.costs;
  request.dt = o.dt;
  request.maxTime = o.maxTime;
  request.maxMemoryMB = o.maxMemoryMB;
  run::SimulationSetup setup = run::readSimulation(request);
  const RunInfo& info = setup.info;
  const SimulationParams& params = setup.params;
  const Algorithm algo = info.algorithm;

  Output output(o.output);  // a bad -o is bad usage, whatever the result
  const std::unique_ptr<Simulation> sim = run::makeSimulation(setup);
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
    scene.title =
        o.scenario + ": simulate " + std::string(algorithmName(algo)) + ", " + std::string(simulationStatusName(sim->status()));
    scene.subtitle = format(
        "t %.2f s, length %.1f cells, %d replans, min clearance %.2f cells; robot radius %g speed %g, "
        "%zu moving obstacles",
        sim->time(), sim->length(), sim->replans(), sim->minClearance(), sim->robot().radius, sim->robot().speed,
        sim->moving().size());
    output.stream() << renderSimulationSvg(scene);
  }
  output.finish();
  return sim->status() == SimulationStatus::Reached ? kExitReached : kExitNotReached;
}

Command simulateCommand() {
  const auto o = std::make_shared<SimulateOptions>();
  Command c;
  c.name = "simulate";
  c.description =
      "Drive a robot (the scenario's \"robot\") toward the goal among moving obstacles (\"moving\"), "
      "replanning when needed; exit 0 reached without collision, 1 otherwise";
  c.addFlags = [o](CLI::App& app) {
    addScenarioFlag(app, o->scenario);
    addCostsFlag(app, o->costs);
    app.add_option("--dt", o->dt, "tick length [s] (default 0.05)")->type_name("S");
    app.add_option("--max-time", o->maxTime, "the run ends with timeout at this time [s] (default 60)")->type_name("S");
    addOutputFlags(app, o->format, "json | text | svg (default json)", o->output, o->maxMemoryMB);
  };
  c.planner = &o->planner;
  c.defaultAlgo = "hybrid";
  c.run = [o] { return runSimulate(*o); };
  return c;
}

}  // namespace fieldstar::cli
