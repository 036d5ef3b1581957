// fieldstar CLI: `fieldstar plan`, one query.
#include "commands.hpp"
#include "report.hpp"
#include "svg.hpp"

#include "fieldstar/assets.hpp"
#include "fieldstar/io/files.hpp"

#include <algorithm>

namespace fieldstar::cli {

int runPlan(const PlanOptions& o) {
  if (o.format != "json" && o.format != "text" && o.format != "svg")
    throw UsageError("--format '" + o.format + "': must be json, text or svg");
  const Algorithm algo = parseAlgorithmFlag(o.planner.algo.empty() ? "hybrid" : o.planner.algo);
  requireMemoryFlag(o.maxMemoryMB);
  const io::ReadLimits limits = readLimitsFor(algo, o.maxMemoryMB);

  // Input: a scenario (built-in or file) or a map with start and goal.
  RunInfo info;
  info.algorithm = algo;
  OccupancyGrid grid;
  CostMap scenarioCosts;  // the scenario's "costs"; --costs replaces them
  PlannerConfig base = defaultPlannerConfig();
  if (!o.scenario.empty() && !o.map.empty()) throw UsageError("give either --scenario or --map, not both");
  if (!o.scenario.empty()) {
    io::Scenario s = loadScenarioFlag(o.scenario, limits);
    info.scenario = o.scenario;
    grid = std::move(s.grid);
    scenarioCosts = std::move(s.costs);
    base = s.config;
    info.start = s.start;
    info.goal = s.goal;
  } else if (!o.map.empty()) {
    if (o.start.empty() || o.goal.empty()) throw UsageError("--map " + o.map + " needs --start X,Y and --goal X,Y");
    grid = io::loadMap(o.map, limits);
    info.map = o.map;
  } else {
    throw UsageError("plan needs --scenario NAME or --map FILE --start X,Y --goal X,Y (see fieldstar plan --help)");
  }
  if (!o.start.empty()) info.start = parseCellFlag("--start", o.start);
  if (!o.goal.empty()) info.goal = parseCellFlag("--goal", o.goal);
  requireFreeCell(grid, info.start, "start");
  requireFreeCell(grid, info.goal, "goal");
  info.config = applyFlags(base, o.planner);
  info.width = grid.width();
  info.height = grid.height();

  Output output(o.output);  // open before planning: a bad -o is bad usage, whatever the result

  World world(std::move(grid), info.config.field);
  world.setMemoryLimitMB(o.maxMemoryMB);
  if (o.costs.empty() && !scenarioCosts.empty()) world.setCosts(std::move(scenarioCosts));
  applyCostsFlag(world, o.costs, limits);
  requireFreeCell(world.grid(), info.start, "start");  // a wall of the cost map may cover it
  requireFreeCell(world.grid(), info.goal, "goal");
  const Query query{centreOf(info.start), centreOf(info.goal)};
  // Refuses a run over the budget before allocating; builds the field if the planner needs it.
  const auto planner = makePlanner(algo, world, info.config);
  info.fieldMs = world.fieldBuildMs();
  const PlanResult result = planner->plan(query);  // timed run: no event sink attached
  if (result.status == Status::InvalidStart || result.status == Status::InvalidGoal)
    throw UsageError(std::string(statusName(result.status)) + ": " + result.message);

  info.grid = &world.grid();
  if (o.format == "json") {
    output.stream() << planJson(info, result).dump() << "\n";
  } else if (o.format == "text") {
    writePlanText(output.stream(), info, result);
  } else {
    // The search area from a second run (searchAreaOf): the timed result above stays sink-free.
    const auto drawn = makePlanner(algo, world, info.config);
    const SvgScene scene = planFigure(world, info, query, result, searchAreaOf(*drawn, query));
    output.stream() << renderSvg(scene);
  }
  output.finish();
  return exitCodeFor(result.status);
}

}  // namespace fieldstar::cli
