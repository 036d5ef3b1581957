// fieldstar::run: the stages of a `plan` run (read, configure, world, plan).
#include "fieldstar/run.hpp"

#include "fieldstar/io/files.hpp"

namespace fieldstar::run {

PlanProblem readPlanProblem(const std::string& scenario, const std::string& map, bool cellsGiven, Algorithm algorithm,
                            const io::ReadLimits& limits) {
  PlanProblem p;
  p.info.algorithm = algorithm;
  if (!scenario.empty() && !map.empty()) throw InputError("give either --scenario or --map, not both");
  if (!scenario.empty()) {
    io::Scenario s = loadScenarioFlag(scenario, limits);
    p.info.scenario = scenario;
    p.grid = std::move(s.grid);
    p.costs = std::move(s.costs);
    p.info.config = s.config;
    p.info.start = s.start;
    p.info.goal = s.goal;
  } else if (!map.empty()) {
    if (!cellsGiven) throw InputError("--map " + map + " needs --start X,Y and --goal X,Y");
    p.grid = io::loadMap(map, limits);
    p.info.map = map;
  } else {
    throw InputError("plan needs --scenario NAME or --map FILE --start X,Y --goal X,Y (see fieldstar plan --help)");
  }
  return p;
}

void configure(PlanProblem& p, const PlannerFlags& flags) {
  requireFreeCell(p.grid, p.info.start, "start");
  requireFreeCell(p.grid, p.info.goal, "goal");
  p.info.config = applyFlags(p.info.config, flags);
  p.info.width = p.grid.width();
  p.info.height = p.grid.height();
}

std::unique_ptr<World> makePlanWorld(PlanProblem p, const std::string& costsFile, double maxMemoryMB,
                                     const io::ReadLimits& limits) {
  auto world = std::make_unique<World>(std::move(p.grid), p.info.config.field);
  world->setMemoryLimitMB(maxMemoryMB);
  if (costsFile.empty() && !p.costs.empty()) world->setCosts(std::move(p.costs));
  applyCostsFlag(*world, costsFile, limits);
  return world;
}

PlanResult planQuery(const World& world, io::RunInfo& info, const Termination& termination, std::int64_t sliceBudget) {
  requireFreeCell(world.grid(), info.start, "start");  // a wall of the cost map may cover it
  requireFreeCell(world.grid(), info.goal, "goal");
  const Query query{centreOf(info.start), centreOf(info.goal)};
  // Refuses a run over the budget before allocating; builds the field if the planner needs it.
  const auto planner = makePlanner(info.algorithm, world, info.config);
  info.fieldMs = world.fieldBuildMs();
  planner->setTermination(termination);
  // Timed run: no event sink attached.
  if (sliceBudget > 0) {
    planner->reset(query);
    while (!isFinished(planner->step(sliceBudget))) {
    }
  } else {
    planner->plan(query);
  }
  PlanResult result = planner->result();
  if (result.status == Status::InvalidStart || result.status == Status::InvalidGoal)
    throw InputError(std::string(statusName(result.status)) + ": " + result.message);
  info.grid = &world.grid();
  return result;
}

}  // namespace fieldstar::run
