// fieldstar::run: a `plan` or `simulate` run made from what a person gives (flag texts, a scenario
// name or file, a map file, cells), with the checks and the messages of the CLI. The CLI
// (native/cli) and the Python module (python/) both make their runs here, so the same input is
// refused with the same words and planned with the same configuration; io::planJson and
// io::simulationJson write the result for both.
#pragma once

#include "fieldstar/fieldstar.hpp"
#include "fieldstar/io/read_error.hpp"
#include "fieldstar/io/run_json.hpp"
#include "fieldstar/io/scenario.hpp"

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fieldstar::run {

/// Bad usage or bad input: what() names the flag or file and the value as given (the CLI prints
/// it and exits with 2; Python raises ValueError with it).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The planner flags of a command, kept as text until every flag is parsed so that each message
/// can name the flag and the value exactly as given.
struct PlannerFlags {
  std::string algo;  ///< empty: the command's default
  /// One entry per fieldstar::parameterTable() row, same order; `given` says which were given.
  std::vector<std::string> values;
  std::vector<bool> given;
  /// Marks the flag of table parameter `name` ('_' or '-') as given with `text`; false for an
  /// unknown name.
  bool give(std::string_view name, std::string text);
  /// Whether table parameter `name` was given.
  bool isGiven(std::string_view name) const;
};

/// "astar", "apf", "modified-apf", "modified-astar", "hybrid", "theta", "jps" (fieldstar::parseAlgorithm).
/// Throws InputError "--algo 'NAME': unknown algorithm (...)".
Algorithm parseAlgorithmFlag(const std::string& value);
/// `base` with the given flags applied in table order (setParameterText), then validated. Throws
/// InputError "--NAME 'TEXT': why" or "invalid configuration: why".
PlannerConfig applyFlags(PlannerConfig base, const PlannerFlags& flags);

/// An error message as one line: newlines become spaces, trailing spaces go (the CLI's stderr,
/// the Python module's exceptions).
std::string oneLine(std::string message);
/// A decimal number, the whole string (NaN and infinities parse; the caller refuses them).
bool parseDouble(const std::string& text, double& out);
/// "(x,y)".
std::string cellText(Cell c);
/// Throws InputError when `c` is outside `grid` or blocked; `what` is "start" or "goal".
void requireFreeCell(const OccupancyGrid& grid, Cell c, const std::string& what);

/// --max-memory MB: a positive, finite number; throws InputError.
void requireMemoryFlag(double maxMemoryMB);
/// What the readers may allocate for a run of `algorithm` under --max-memory: a map header the
/// run could not afford, or a file larger than the budget, is refused before it is allocated.
io::ReadLimits readLimitsFor(Algorithm algorithm, double maxMemoryMB);
/// A built-in scenario name, else a scenario .json file; a name that is neither gets the
/// built-in loader's error, which lists the names (io::ReadError).
io::Scenario loadScenarioFlag(const std::string& nameOrFile, const io::ReadLimits& limits);
/// `--costs FILE`: reads the cost map (PGM or PNG) into `world`; a size that does not match the
/// map is an InputError naming the flag and the file. "" does nothing.
void applyCostsFlag(World& world, const std::string& path, const io::ReadLimits& limits);

/// What `plan` plans: the map, its terrain costs and what the run is about (io::RunInfo).
struct PlanProblem {
  io::RunInfo info;
  OccupancyGrid grid;
  CostMap costs;  ///< the scenario's terrain costs (empty: none); a costs file replaces them
};

/// `--scenario NAME|FILE` or `--map FILE` (exactly one; `cellsGiven`: the caller has a start and
/// a goal, which a map needs) read under `limits`: the grid, the scenario's costs, start, goal and
/// parameters, and info.scenario or info.map. Throws InputError or io::ReadError.
PlanProblem readPlanProblem(const std::string& scenario, const std::string& map, bool cellsGiven, Algorithm algorithm,
                            const io::ReadLimits& limits);
/// Checks the start and goal cells on the grid and applies the flags to the scenario's (or the
/// default) configuration; sets the size. Throws InputError.
void configure(PlanProblem& problem, const PlannerFlags& flags);
/// The world of a run: the grid, the memory budget [MB] and the terrain (`costsFile` when given,
/// else the problem's costs).
std::unique_ptr<World> makePlanWorld(PlanProblem problem, const std::string& costsFile, double maxMemoryMB,
                                     const io::ReadLimits& limits);
/// Plans info's query with info's algorithm and configuration on `world` (whose cost walls may
/// cover the start or goal: InputError), under `termination`, checked between slices of
/// `sliceBudget` units of work (0: Planner::plan(); a sliced run gives the same result); sets
/// info.fieldMs and info.grid (then io::planJson(info, result) is what `fieldstar plan --format
/// json` prints). Throws InputError for a start or goal the planner refuses, MemoryLimitError
/// over the budget.
PlanResult planQuery(const World& world, io::RunInfo& info, const Termination& termination = {}, std::int64_t sliceBudget = 0);

/// What `simulate` gets: the scenario and the flags, as text.
struct SimulationRequest {
  PlannerFlags planner;
  std::string scenario;  ///< built-in name or a scenario .json file (with "robot" and "moving")
  std::string costs;     ///< a terrain cost map file (PGM or PNG); replaces the scenario's
  std::string dt;        ///< [s], text until checked; empty: the default
  std::string maxTime;   ///< [s]; empty: the default
  double maxMemoryMB = kDefaultMemoryLimitMB;
};

/// A simulation read and checked, not yet made.
struct SimulationSetup {
  io::RunInfo info;
  io::Scenario scenario;  ///< grid, robot (its radius from the flags), moving obstacles, costs
  SimulationParams params;
  std::string costsFile;
};

/// Reads and checks the request (flags, --dt, --max-time, the scenario, start and goal). Throws
/// InputError or io::ReadError.
SimulationSetup readSimulation(const SimulationRequest& request);
/// The Simulation of a setup (its grid, moving obstacles and costs are moved into it). Throws
/// InputError for a bad robot, disc or costs file, MemoryLimitError over the budget.
std::unique_ptr<Simulation> makeSimulation(SimulationSetup& setup);

}  // namespace fieldstar::run
