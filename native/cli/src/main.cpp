// fieldstar: the command-line tool. Parses the line with CLI11 and runs one command; nothing
// escapes main: bad usage and bad input print one line on stderr and exit with 2.
#include "commands.hpp"

#include "fieldstar/io/read_error.hpp"
#include "fieldstar/registry.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <new>

#ifndef FIELDSTAR_VERSION
#define FIELDSTAR_VERSION "unknown"
#endif

namespace fieldstar::cli {
namespace {

using run::oneLine;

/// The planner flags: --algo and one flag per parameterTable() row (generated, so a new
/// parameter gets its flag for free). Values stay text; applyFlags validates them.
/// Without `defaultAlgo` there is no --algo (bench runs every algorithm).
std::vector<CLI::Option*> addPlannerFlags(CLI::App& app, PlannerFlags& f, const std::string& defaultAlgo) {
  if (!defaultAlgo.empty())
    app.add_option("--algo", f.algo,
                   plannerIdList(false, " | ") + " (hybrid = the fusion manager; default " + defaultAlgo + ")")
        ->type_name("ALGO");
  const auto& table = parameterTable();
  f.values.assign(table.size(), std::string());
  f.given.assign(table.size(), false);
  std::vector<CLI::Option*> options;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const ParameterInfo& p = table[i];
    const char* type = p.kind == ParameterKind::Integer ? "INT"
                       : p.kind == ParameterKind::Bool  ? "BOOL"
                       : p.kind == ParameterKind::Choice ? "NAME"
                                                          : "NUM";
    options.push_back(app.add_option("--" + std::string(p.name), f.values[i],
                                     std::string(p.description) + " " + p.summary())
                          ->type_name(type)
                          ->group("Planner parameters"));
  }
  return options;
}

void markGiven(PlannerFlags& f, const std::vector<CLI::Option*>& options) {
  for (std::size_t i = 0; i < options.size() && i < f.given.size(); ++i) f.given[i] = options[i]->count() > 0;
}

void addMemoryFlag(CLI::App& app, double& maxMemoryMB) {
  app.add_option("--max-memory", maxMemoryMB,
                 "memory budget of the run [MB]: a run that would need more (grid, distance field, search, path, APF "
                 "history) is refused before it allocates, exit 2 (default " + format("%g", kDefaultMemoryLimitMB) + ")")
      ->type_name("MB");
}

int run(int argc, char** argv) {
  CLI::App app{"fieldstar " FIELDSTAR_VERSION
               ": path planning with an artificial potential field fused with A* (the enhanced hybrid APF / A* "
               "paper).\nExit codes: 0 goal reached, 1 planned but not reached, 2 bad usage or bad input.",
               "fieldstar"};
  app.set_version_flag("--version", "fieldstar " FIELDSTAR_VERSION);
  app.require_subcommand(1, 1);

  PlanOptions plan;
  CLI::App* planCmd = app.add_subcommand("plan", "Plan one query (a built-in scenario or a map with start and goal)");
  planCmd->add_option("--scenario", plan.scenario, "a built-in scenario (see `fieldstar scenarios`) or a scenario .json file")
      ->type_name("NAME");
  planCmd->add_option("--map", plan.map, "a Moving AI .map or a PGM image")->type_name("FILE");
  planCmd->add_option("--costs", plan.costs, "terrain costs: a PGM or PNG of the map's size; grey 0 is a wall, grey g costs 255 / g (white 1); the grid searches minimise the cost")->type_name("FILE");
  planCmd->add_option("--start", plan.start, "start cell X,Y (x = column, y = row); overrides the scenario's")
      ->type_name("X,Y");
  planCmd->add_option("--goal", plan.goal, "goal cell X,Y; overrides the scenario's")->type_name("X,Y");
  planCmd->add_option("--format", plan.format, "json | text | svg (default json)")->type_name("FORMAT");
  planCmd->add_option("-o,--output", plan.output, "write to FILE instead of stdout")->type_name("FILE");
  addMemoryFlag(*planCmd, plan.maxMemoryMB);
  const auto planParams = addPlannerFlags(*planCmd, plan.planner, "hybrid");

  BatchOptions batch;
  CLI::App* batchCmd = app.add_subcommand("batch", "Run every query of a Moving AI scenario file (.map.scen, version 1)");
  batchCmd->add_option("--map", batch.map, "the Moving AI .map (default: the .scen name without .scen)")->type_name("FILE");
  batchCmd->add_option("--costs", batch.costs, "terrain costs: a PGM or PNG of the map's size; grey 0 is a wall, grey g costs 255 / g (white 1); the grid searches minimise the cost")->type_name("FILE");
  batchCmd->add_option("--scen", batch.scen, "the Moving AI .map.scen")->type_name("FILE")->required();
  batchCmd->add_option("--limit", batch.limit, "run only the first N queries")->type_name("N");
  batchCmd->add_option("--format", batch.format, "json | text (default json: one line per query, then a summary line)")
      ->type_name("FORMAT");
  batchCmd->add_option("-o,--output", batch.output, "write to FILE instead of stdout")->type_name("FILE");
  addMemoryFlag(*batchCmd, batch.maxMemoryMB);
  CLI::Option* jobsOption = batchCmd->add_option("--jobs", batch.jobs,
                       "worker threads, each with its own planner (default: the machine's cores); the output is "
                       "the same for every N, in file order")
      ->type_name("N");
  const auto batchParams = addPlannerFlags(*batchCmd, batch.planner, "astar");

  BenchOptions bench;
  CLI::App* benchCmd = app.add_subcommand("bench", "The paper's Table 6 (Case, Algorithm, Time, Distance): ours beside the paper's");
  benchCmd->add_option("--scenario", bench.scenario, "case1 | case2 | all (the paper's two cases; default all) or any built-in")
      ->type_name("NAME");
  benchCmd->add_option("--costs", bench.costs, "terrain costs: a PGM or PNG of the map's size; grey 0 is a wall, grey g costs 255 / g (white 1); the grid searches minimise the cost" " (one --scenario only)")->type_name("FILE");
  benchCmd->add_option("--suite", bench.suite,
                       "movingai: the hybrid against A*, A* PS, JPS, JPS PS and Theta* on every bundled Moving AI map "
                       "(and --maps): time, reached, length / the octile optimum; dynamic: the simulation on --queries seeded hard "
                       "scenes (default 200) and the moving_* scenarios, for hybrid, A* and APF")
      ->type_name("NAME");
  benchCmd->add_option("--maps", bench.maps, "suite: also every .map in DIR (its .map.scen where there is one)")
      ->type_name("DIR");
  benchCmd->add_flag("!--no-bundled", bench.bundled, "suite: leave out the bundled maps (dynamic: the moving_* scenarios)");
  benchCmd->add_option("--planners", bench.planners,
                       "suite: the rows, comma-separated: astar, astar-ps, jps, jps-ps, theta, astar-taut, hybrid "
                       "(as the flags say), hybrid-astar, hybrid-jps (search astar / jps); default astar, astar-ps, "
                       "jps, jps-ps, theta, hybrid")
      ->type_name("LIST");
  benchCmd->add_option("--queries", bench.queries,
                       "suite: at most N queries per map, spread over the .scen (0 = all; default 200)")
      ->type_name("N");
  benchCmd->add_option("--repeat", bench.repeat,
                       "runs per row; the median time is reported (suite: the minimum per query; default 5)")
      ->type_name("N");
  benchCmd->add_option("--format", bench.format, "text | json (default text)")->type_name("FORMAT");
  benchCmd->add_option("-o,--output", bench.output, "write to FILE instead of stdout")->type_name("FILE");
  addMemoryFlag(*benchCmd, bench.maxMemoryMB);
  const auto benchParams = addPlannerFlags(*benchCmd, bench.planner, "");

  SimulateOptions simulate;
  CLI::App* simulateCmd = app.add_subcommand(
      "simulate", "Drive a robot (the scenario's \"robot\") toward the goal among moving obstacles (\"moving\"), "
                  "replanning when needed; exit 0 reached without collision, 1 otherwise");
  simulateCmd->add_option("--scenario", simulate.scenario, "a built-in scenario (see `fieldstar scenarios`) or a scenario .json file")
      ->type_name("NAME");
  simulateCmd->add_option("--costs", simulate.costs, "terrain costs: a PGM or PNG of the map's size; grey 0 is a wall, grey g costs 255 / g (white 1); the grid searches minimise the cost")->type_name("FILE");
  simulateCmd->add_option("--dt", simulate.dt, "tick length [s] (default 0.05)")->type_name("S");
  simulateCmd->add_option("--max-time", simulate.maxTime, "the run ends with timeout at this time [s] (default 60)")->type_name("S");
  simulateCmd->add_option("--format", simulate.format, "json | text | svg (default json)")->type_name("FORMAT");
  simulateCmd->add_option("-o,--output", simulate.output, "write to FILE instead of stdout")->type_name("FILE");
  addMemoryFlag(*simulateCmd, simulate.maxMemoryMB);
  const auto simulateParams = addPlannerFlags(*simulateCmd, simulate.planner, "hybrid");

  ScenariosOptions scenarios;
  CLI::App* scenariosCmd = app.add_subcommand("scenarios", "List the built-in scenarios, one line each");
  scenariosCmd->add_option("--format", scenarios.format, "text | json (default text)")->type_name("FORMAT");
  scenariosCmd->add_option("-o,--output", scenarios.output, "write to FILE instead of stdout")->type_name("FILE");

  if (argc > 1 && argv[1][0] != '-') {
    const std::string command = argv[1];
    const bool known = command == "plan" || command == "batch" || command == "bench" || command == "scenarios" ||
                       command == "simulate";
    if (!known)
      throw UsageError("unknown command '" + command + "' (plan, batch, bench, simulate, scenarios; see fieldstar --help)");
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string where = "fieldstar";
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    std::fprintf(stderr, "%s: %s (see %s --help)\n", where.c_str(), oneLine(e.what()).c_str(), where.c_str());
    return kExitBadInput;
  }

  if (*planCmd) {
    markGiven(plan.planner, planParams);
    return runPlan(plan);
  }
  if (*batchCmd) {
    markGiven(batch.planner, batchParams);
    batch.jobsGiven = jobsOption->count() > 0;
    return runBatch(batch);
  }
  if (*benchCmd) {
    markGiven(bench.planner, benchParams);
    return runBench(bench);
  }
  if (*simulateCmd) {
    markGiven(simulate.planner, simulateParams);
    return runSimulate(simulate);
  }
  if (*scenariosCmd) return runScenarios(scenarios);
  std::fprintf(stderr, "fieldstar: no command (see fieldstar --help)\n");
  return kExitBadInput;
}

}  // namespace
}  // namespace fieldstar::cli

int main(int argc, char** argv) {
  using fieldstar::cli::kExitBadInput;
  using fieldstar::cli::oneLine;
  try {
    return fieldstar::cli::run(argc, argv);
  } catch (const fieldstar::cli::UsageError& e) {
    std::fprintf(stderr, "fieldstar: %s\n", oneLine(e.what()).c_str());
  } catch (const fieldstar::io::ReadError& e) {
    std::fprintf(stderr, "fieldstar: %s\n", oneLine(e.what()).c_str());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "fieldstar: out of memory\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fieldstar: %s\n", oneLine(e.what()).c_str());
  } catch (...) {
    std::fprintf(stderr, "fieldstar: unexpected error\n");
  }
  std::fflush(stdout);
  return kExitBadInput;
}
