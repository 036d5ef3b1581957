// fieldstar demo: what is planned on: a map, a start, a goal and the planner configuration.
// Built from a built-in scenario, a bundled Moving AI map, or the options of the JS API.
#pragma once

#include "fieldstar/fieldstar.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace fieldstar::app {

struct Scene {
  std::string id;           ///< "case2", "map:arena", "custom"
  std::string description;
  OccupancyGrid grid;
  Cell start, goal;
  PlannerConfig config = defaultPlannerConfig();
  int expectedMinMinima = -1;  ///< from the scenario's "expected" block, -1 when not stated
};

/// Loads a scene by id ("case2", "map:arena"; see resolveScenarioId). Throws std::runtime_error
/// (io::ReadError) when unknown. For bundled maps the start and the goal are the cells of the
/// largest 4-connected free region nearest to the top-left and the bottom-right corners.
Scene loadScene(const std::string& id);

/// Picks a start and a goal on a grid as loadScene does for maps. False when the grid has fewer
/// than two free cells.
bool pickEndpoints(const OccupancyGrid& grid, Cell& start, Cell& goal);

/// The query of the JS API's plan() / load(), resolved:
///   {scenario, map (bundled name | Moving AI text | scenario-style map object), start:[x,y],
///    goal:[x,y], algo, mode, parameters:{name:value}}
/// Missing parts come from `current` (the scene on screen) when given. Throws std::exception
/// with a one-line message on bad input.
struct Request {
  Scene scene;
  Algorithm algorithm = Algorithm::Hybrid;
  bool algorithmGiven = false;
  bool sceneChanged = false;  ///< map / scenario replaced (not just start, goal or parameters)
};
Request resolveRequest(const nlohmann::json& options, const Scene* current, Algorithm currentAlgorithm);

/// Applies {name: value} settings (io::applySetting names: every parameterTable() entry plus
/// connectivity, heuristic, mode, replan-stretch, border-is-obstacle). Throws std::invalid_argument.
void applySettings(PlannerConfig& config, const nlohmann::json& parameters);

}  // namespace fieldstar::app
