// fieldstar::io: scenario files (JSON). One scenario = a map, a start, a goal, parameters and
// the expected outcome; the same files feed the tests, the CLI, the benchmarks and the demo.
//
// {
//   "name": "case2", "description": "...",
//   "map": {"width": W, "height": H, "obstacles": [{"rect": [x0,y0,x1,y1]}, {"circle": [cx,cy,r]},
//                                                   {"segment": [x0,y0,x1,y1,halfWidth]}]}
//        | {"file": "maps/arena.map"}        (Moving AI .map or .pgm, relative to the scenario)
//        | {"rows": ["....@@..", ...]}
//        | {"generator": "random", "width": W, "height": H, "density": 0.2, "seed": 7}
//        | {"generator": "maze", "cols": C, "rows": R, "corridor": 4, "wall": 2, "seed": 3},
//   "start": [x, y], "goal": [x, y],
//   "costs": {"file": "terrain.pgm", "regions": [{"rect": [x0,y0,x1,y1], "cost": 4}]}
//          | [{"rect": [x0,y0,x1,y1], "cost": 4}, ...]    (terrain costs, fieldstar/costs.hpp;
//            the file is a PGM or PNG of the map's size; regions paint over it, cost in [1, 255])
//   "robot": {"radius": 0.5, "speed": 4},                       (cells, cells/s; for simulate; a given
//                                                                radius is also every planner's `radius`)
//   "moving": [{"radius": 1, "path": [[x, y], ...], "speed": 2}],  (ping-pong discs; simulate)
//   "parameters": {"repulsive-gain": 500, "connectivity": 8, "heuristic": "octile", "mode": "robust", ...},
//   "expected": {"astar": "reached", "apf": "local_minimum", "hybrid": "reached",
//                "hybrid_min_local_minima": 2, "hybrid_first_astar_ends_at": "border"}
// }
#pragma once

#include "fieldstar/config.hpp"
#include "fieldstar/costs.hpp"
#include "fieldstar/grid.hpp"
#include "fieldstar/io/read_error.hpp"
#include "fieldstar/simulation.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fieldstar::io {

struct ExpectedOutcome {
  std::map<std::string, std::string> status;  ///< algorithm name -> status name
  int hybridMinLocalMinima = -1;              ///< -1: not stated
  std::string hybridFirstAStarEndsAt;         ///< "border", "goal" or empty
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source;  ///< file it came from
  OccupancyGrid grid;
  Cell start, goal;
  PlannerConfig config = defaultPlannerConfig();
  ExpectedOutcome expected;
  RobotParams robot;               ///< the robot of `simulate` (defaults when not given)
  std::vector<MovingDisc> moving;  ///< moving obstacles of `simulate` (plan ignores them)
  CostMap costs;                   ///< terrain costs (\"costs\"); empty when not given
};

/// Most points of one moving obstacle's path, most moving obstacles, and most path points in all,
/// a scenario may give (the simulation's cost per tick grows with them).
constexpr std::size_t kMaxMovingPathPoints = 10000;
constexpr std::size_t kMaxMovingObstacles = 1000;
constexpr std::size_t kMaxMovingPointsInAll = 100000;

/// Returns the text of a file named in a scenario (relative path as written), or nullopt.
using Resolver = std::function<std::optional<std::string>(const std::string& path)>;

/// Parses a scenario. Map files are read through `resolve`. Throws ReadError naming the source,
/// the JSON line where possible and the offending value.
Scenario parseScenario(std::string_view json, const std::string& source, const Resolver& resolve, const ReadLimits& limits = {});

/// A scenario's "costs" value alone (a {"file", "regions"} object or an array of regions, as above)
/// for a width x height map: the page's load({costs}). Throws ReadError naming `source` and the
/// offending value.
CostMap parseCosts(const nlohmann::json& costs, int width, int height, const std::string& source, const Resolver& resolve,
                   const ReadLimits& limits = {});

/// Parses a map file by its extension (.map, .pgm); throws ReadError.
OccupancyGrid parseMapFile(std::string_view content, const std::string& source, const ReadLimits& limits = {});

}  // namespace fieldstar::io
