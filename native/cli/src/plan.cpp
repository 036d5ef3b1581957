// fieldstar CLI: `fieldstar plan`, one query.
#include "commands.hpp"
#include "report.hpp"
#include "svg.hpp"

#include "fieldstar/run.hpp"

#include <CLI/CLI.hpp>

#include <memory>

namespace fieldstar::cli {

int runPlan(const PlanOptions& o) {
  if (o.format != "json" && o.format != "text" && o.format != "svg")
    throw UsageError("--format '" + o.format + "': must be json, text or svg");
  const Algorithm algo = parseAlgorithmFlag(o.planner.algo.empty() ? "hybrid" : o.planner.algo);
  requireMemoryFlag(o.maxMemoryMB);
  const io::ReadLimits limits = readLimitsFor(algo, o.maxMemoryMB);

  // Input: a scenario (built-in or file) or a map with start and goal (fieldstar/run.hpp: the
  // Python module makes its runs with the same stages).
  run::PlanProblem problem = run::readPlanProblem(o.scenario, o.map, !o.start.empty() && !o.goal.empty(), algo, limits);
  if (!o.start.empty()) problem.info.start = parseCellFlag("--start", o.start);
  if (!o.goal.empty()) problem.info.goal = parseCellFlag("--goal", o.goal);
  run::configure(problem, o.planner);

  Output output(o.output);  // open before planning: a bad -o is bad usage, whatever the result

  RunInfo info = problem.info;
  const std::unique_ptr<World> world = run::makePlanWorld(std::move(problem), o.costs, o.maxMemoryMB, limits);
  const PlanResult result = run::planQuery(*world, info);  // timed run: no event sink attached

  if (o.format == "json") {
    output.stream() << planJson(info, result).dump() << "\n";
  } else if (o.format == "text") {
    writePlanText(output.stream(), info, result);
  } else {
    // The search area from a second run (searchAreaOf): the timed result above stays sink-free.
    const Query query{centreOf(info.start), centreOf(info.goal)};
    const auto drawn = makePlanner(algo, *world, info.config);
    const SvgScene scene = planFigure(*world, info, query, result, searchAreaOf(*drawn, query));
    output.stream() << renderSvg(scene);
  }
  output.finish();
  return exitCodeFor(result.status);
}

Command planCommand() {
  const auto o = std::make_shared<PlanOptions>();
  Command c;
  c.name = "plan";
  c.description = "Plan one query (a built-in scenario or a map with start and goal)";
  c.addFlags = [o](CLI::App& app) {
    addScenarioFlag(app, o->scenario);
    app.add_option("--map", o->map, "a Moving AI .map or a PGM image")->type_name("FILE");
    addCostsFlag(app, o->costs);
    app.add_option("--start", o->start, "start cell X,Y (x = column, y = row); overrides the scenario's")->type_name("X,Y");
    app.add_option("--goal", o->goal, "goal cell X,Y; overrides the scenario's")->type_name("X,Y");
    addOutputFlags(app, o->format, "json | text | svg (default json)", o->output, o->maxMemoryMB);
  };
  c.planner = &o->planner;
  c.defaultAlgo = "hybrid";
  c.run = [o] { return runPlan(*o); };
  return c;
}

}  // namespace fieldstar::cli
