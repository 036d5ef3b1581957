// fieldstar: the planner registry, one row per planner. Names, labels, colours, the memory
// estimate's terms and the factory of every planner come from here; the CLI, the demo, the
// Python module, the benchmarks and the tests iterate planners() instead of keeping lists.
// Adding a planner: its own files, one row in registry.cpp's table, one line in core/CMakeLists.txt
// (docs/architecture.md, "Adding a planner").
#pragma once

#include "fieldstar/config.hpp"
#include "fieldstar/debug_draw.hpp"
#include "fieldstar/types.hpp"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fieldstar {

class Planner;
class World;

/// What a planner adds to the memory estimate (fieldstar/memory.hpp, docs/robustness.md).
struct PlannerMemory {
  bool field = false;                ///< needs the distance field (4 bytes per cell)
  double searches = 0.0;             ///< grid searches per run (GridSearch records per cell each)
  double extraBytesPerCell = 0.0;    ///< other per-cell arrays (the hybrid's basin labels) [bytes]
  double bytesPerRoutePoint = 0.0;   ///< kept per route point (cells and points) [bytes]
  double historyBytesPerStep = 0.0;  ///< APF history per step at the iteration bound [bytes]
  /// Runs whose history is kept: this many, plus one per allowed handoff when historyPerHandoff.
  double historyRuns = 1.0;
  bool historyPerHandoff = false;
  /// Keeps a line-of-sight graph (Lazy Theta*): its own moves, bits and box sums.
  bool lineOfSight = false;
};

/// A planner made for a world (the common part, memory check, footprint, costs and shortening, is
/// makePlanner's). The grids come from `world.searchGrid`.
using PlannerFactory = std::unique_ptr<Planner> (*)(const World& world, const PlannerConfig& config);

struct PlannerInfo {
  Algorithm algorithm;
  std::string_view id;       ///< the --algo name and the results' "algo": "astar", ...
  std::string_view label;    ///< for people: "A*", "Theta*", "APF", ...
  std::string_view segment;  ///< the segments' "algo" (segmentName)
  Color color;               ///< its path segments' colour (colorFor)
  bool searches = false;     ///< a grid search: node expansions are its work units
  bool hasPhases = false;    ///< switches between phases (Planner::hasPhases)
  bool listed = true;        ///< offered to users (help texts, the demo's picker, the compare run)
  PlannerMemory memory;
  PlannerFactory make = nullptr;
};

/// Every registered planner, in a fixed order (built-in ones first, then registerPlanner's).
const std::vector<PlannerInfo>& planners();
/// The row of `a`; nullptr when not registered.
const PlannerInfo* findPlanner(Algorithm a);
/// The row whose id is `id`; nullptr when none.
const PlannerInfo* findPlanner(std::string_view id);
/// Adds a row (e.g. a test-only planner on an unused Algorithm value). Throws
/// std::invalid_argument when its Algorithm or id is taken, the id is empty or there is no factory.
/// Not thread-safe: register before planning.
void registerPlanner(const PlannerInfo& row);
/// "astar, jps, theta, ..." : the listed ids (all ids with `all`), for help texts and messages.
std::string plannerIdList(bool all = false, std::string_view separator = ", ");

}  // namespace fieldstar
