// fieldstar demo: what is planned on: a map, a start, a goal and the planner configuration.
// Built from a built-in scenario, a bundled Moving AI map, or the options (options.hpp) of the
// URL and the JS API.
#pragma once

#include "options.hpp"

#include "fieldstar/fieldstar.hpp"
#include "fieldstar/io/read_error.hpp"
#include "fieldstar/io/run_json.hpp"

#include <string>
#include <vector>

namespace fieldstar::app {

struct Scene {
  std::string id;  ///< "case2", "map:arena", "custom"
  std::string description;
  OccupancyGrid grid;
  Cell start, goal;
  PlannerConfig config = defaultPlannerConfig();
  int expectedMinMinima = -1;      ///< from the scenario's "expected" block, -1 when not stated
  RobotParams robot;               ///< the scenario's "robot" (the simulation's; defaults for maps)
  std::vector<MovingDisc> moving;  ///< the scenario's "moving" obstacles (simulation_view.hpp)
  /// Terrain costs (fieldstar/costs.hpp; the scenario's "costs", the cost brush, load({costs}));
  /// empty: cost 1 everywhere. Their walls are blocked cells of `grid` too.
  CostMap costs;
};

/// The CLI's description of a run of `algorithm` on `scene` (io::RunInfo: scenario, map size,
/// start, goal, parameters) for its serialisers: planJson, simulationJson and the SVG figure.
io::RunInfo runInfoOf(const Scene& scene, Algorithm algorithm);

/// Loads a scene by id ("case2", "map:arena"; see resolveScenarioId). Throws std::runtime_error
/// (io::ReadError) when unknown. For bundled maps the start and the goal are the cells of the
/// largest 4-connected free region nearest to the top-left and the bottom-right corners.
Scene loadScene(const std::string& id);

/// Picks a start and a goal on a grid as loadScene does for maps. False when the grid has fewer
/// than two free cells.
bool pickEndpoints(const OccupancyGrid& grid, Cell& start, Cell& goal);

/// Replaces the scene's terrain costs: the options' "costs" regions (the scenario's syntax, read by
/// io::parseCosts) when given, else a permalink's cost runs; the cost map's walls block the map's
/// cells. Throws std::exception naming the problem (the scene is then unchanged).
void applyCostOptions(Scene& scene, const AppOptions& options);

/// `costs`, or an empty map when every cell costs 1 (no walls): the demo then plans with the
/// uniform searches, as the CLI without --costs.
CostMap terrainOrNone(CostMap costs);

/// A permalink's cost runs as a cost map. Throws std::invalid_argument when the size differs from
/// width x height or the runs do not cover the map exactly.
CostMap costMapFromRuns(const CostRuns& runs, int width, int height);

/// The options' mode and planner parameters applied to `config` in table order (mode first, so a
/// parameter given with mode=paper overrides what paper mode sets), then validated. Throws
/// std::invalid_argument.
void applyParameters(PlannerConfig& config, const AppOptions& options);

/// The scene the URL options ask for: the scenario (case2 when it cannot be loaded, an empty map
/// when nothing loads), then the mode, the parameters, the start and the goal. A bad value leaves
/// the scenario's and a line in `notices` (a start or goal must be a free cell of the map).
Scene startupScene(const AppOptions& options, std::vector<std::string>& notices);

/// The query of the JS API's plan() / load(), resolved: the scenario or map, start, goal,
/// algorithm, mode and parameters of `options`; what is not given comes from `current` (the
/// scene on screen, with its edits) when given, else from case2. Throws std::exception with a
/// one-line message on bad input.
struct Request {
  Scene scene;
  Algorithm algorithm = Algorithm::Hybrid;
  bool sceneChanged = false;  ///< map / scenario replaced (not just start, goal or parameters)
};
Request resolveRequest(const AppOptions& options, const Scene* current, Algorithm currentAlgorithm);

/// The page's memory budget [MB]: the CLI's default halved (a tab's wasm memory is at most 2 GB;
/// the estimates are upper bounds, about twice what the runs take on open maps). Everything the
/// page runs at once counts against it by the core's estimates (memory.hpp): the run on screen,
/// its replay, the compare rows, a plan() call, and the page's own parts per cell.
constexpr double kPageMemoryLimitMB = 1024.0;
/// The page's own bytes per cell of its map besides the runs [bytes]: the heat map (two RGBA
/// images, the searched mask and a float a cell: 13), the grid copies of the scene and the editor
/// (2), and while a map is loaded pickEndpoints' labels and queue (8). Measured with
/// state().memory.heap_in_use: 44-65 bytes a cell in all with the hybrid's run on open maps of
/// 1000 x 1000 to 3250 x 3250 (docs/robustness.md, "Budgets in the page").
constexpr double kPageBytesPerCell = 23.0;
/// The readers' limits for maps given to the page (load(), a dropped file): the map on screen
/// with a run of the hybrid (the dearest per cell) and the page's own parts within the budget, so
/// a header past it is refused before its grid exists: "map of WxH cells needs N MB, limit M MB".
io::ReadLimits pageReadLimits();
/// The page's parts for a width x height map, as a MemoryEstimate (its grid term).
MemoryEstimate pageOwnMemory(long long width, long long height);
/// Throws MemoryLimitError ("WHAT needs N MB, limit M MB (...)", the limit being what is left of
/// kPageMemoryLimitMB) when `more` would not fit beside the `heldBytes` the page holds already.
void requirePageMemory(const MemoryEstimate& more, std::uint64_t heldBytes, const std::string& what);

}  // namespace fieldstar::app
