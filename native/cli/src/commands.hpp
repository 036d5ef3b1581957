// fieldstar CLI: the commands. Each command's file defines its Command (its flags parse into one of
// these structs) and its run function, which returns the exit code and throws UsageError (exit 2)
// for bad usage or input; main.cpp parses the line with CLI11 and runs the command given.
#pragma once

#include "common.hpp"
#include "flags.hpp"

#include "fieldstar/io/read_error.hpp"
#include "fieldstar/io/scenario.hpp"
#include "fieldstar/memory.hpp"

#include <functional>
#include <string>
#include <vector>

namespace fieldstar::cli {

/// One subcommand of `fieldstar`: main.cpp adds each of commandTable() to CLI11 in order, then
/// runs the one on the command line. The functions share the command's options (captured state).
struct Command {
  std::string name;
  std::string description;                  ///< the line in `fieldstar --help`
  std::function<void(CLI::App&)> addFlags;  ///< adds the command's own flags to its CLI11 subcommand
  PlannerFlags* planner = nullptr;          ///< non-null: the planner flags follow the command's own
  std::string defaultAlgo;                  ///< --algo's default in its help; "": no --algo
  std::function<int()> run;                 ///< runs the command once parsed; returns the exit code
};

/// The commands, in `fieldstar --help` order (each defined in its own file).
Command planCommand();
Command batchCommand();
Command benchCommand();
Command simulateCommand();
Command scenariosCommand();

struct PlanOptions {
  PlannerFlags planner;
  std::string scenario;  ///< built-in name or a scenario .json file
  std::string map;       ///< Moving AI .map or PGM
  std::string costs;     ///< --costs: a terrain cost map (PGM or PNG) of the map's size
  std::string start;     ///< "X,Y"
  std::string goal;
  std::string format = "json";                 ///< json | text | svg
  std::string output;                          ///< -o FILE
  double maxMemoryMB = kDefaultMemoryLimitMB;  ///< --max-memory
};
int runPlan(const PlanOptions& options);

struct BatchOptions {
  PlannerFlags planner;
  std::string map;
  std::string costs;  ///< --costs: a terrain cost map (PGM or PNG) of the map's size
  std::string scen;
  long limit = -1;              ///< -1: every query
  std::string format = "json";  ///< json | text
  std::string output;
  double maxMemoryMB = kDefaultMemoryLimitMB;  ///< --max-memory
  std::string jobs;                            ///< worker threads, kept as text for the message
  bool jobsGiven = false;                      ///< false: one thread per core
};
int runBatch(const BatchOptions& options);

struct BenchOptions {
  PlannerFlags planner;           ///< on top of each case's or map's own configuration
  std::string scenario = "all";   ///< case1 | case2 | all (= the paper's two cases) | any built-in
  std::string costs;              ///< --costs: a terrain cost map for a single --scenario
  std::string suite;              ///< "movingai": hybrid vs 8-connected A* on every map (bench_suite.cpp)
  std::vector<std::string> maps;  ///< suite: extra folders of .map files (with .map.scen where there is one)
  bool bundled = true;            ///< suite: include the maps bundled in assets/maps
  int queries = 200;              ///< suite: at most this many queries per map (0 = every query of a .scen)
  std::string planners;           ///< suite: the rows, comma-separated (bench_suite.cpp; empty: the baselines and the hybrid)
  int repeat = 5;
  std::string format = "text";  ///< text | json
  std::string output;
  double maxMemoryMB = kDefaultMemoryLimitMB;  ///< --max-memory
};
int runBench(const BenchOptions& options);
/// bench's --suite, --maps, --no-bundled and --planners (main.cpp, beside the other planner lists).
void addBenchSuiteFlags(CLI::App* benchCmd, BenchOptions& bench);
/// `bench --suite movingai` (called by runBench).
int runBenchSuite(const BenchOptions& options);
/// `bench --suite dynamic` (bench_dynamic.cpp): the simulation on the seeded hard scenes
/// (--queries of them, default 200) and the built-in moving_* scenarios.
int runBenchDynamic(const BenchOptions& options);

// The --max-memory budget and the scenario names (fieldstar/run.hpp).
using run::loadScenarioFlag;
using run::readLimitsFor;
using run::requireMemoryFlag;

struct SimulateOptions {
  PlannerFlags planner;
  std::string scenario;         ///< built-in name or a scenario .json file (with "robot" and "moving")
  std::string costs;            ///< --costs: a terrain cost map (PGM or PNG) of the map's size
  std::string dt;               ///< tick [s], text until checked (default 0.05)
  std::string maxTime;          ///< [s] (default 60)
  std::string format = "json";  ///< json | text | svg
  std::string output;
  double maxMemoryMB = kDefaultMemoryLimitMB;
};
/// `fieldstar simulate` (simulate.cpp): exit 0 reached without collision, 1 otherwise, 2 bad input.
int runSimulate(const SimulateOptions& options);

struct ScenariosOptions {
  std::string format = "text";  ///< text | json
  std::string output;
};
int runScenarios(const ScenariosOptions& options);

}  // namespace fieldstar::cli
