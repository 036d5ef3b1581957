// fieldstar demo: the one parser of the demo's options. The same keys and values come from the
// page's URL (?scenario=case2&algo=hybrid&repulsive-gain=1000...), the desktop program's command
// line (--scenario case2 ...) and the JS API's plan()/load() objects ({"scenario": "case2", ...}).
// From the URL and the command line a bad value falls back to its default and leaves a notice;
// from the JS API the first bad value throws, naming it.
//
// Keys: scenario, map, start, goal (X,Y or [x, y]), algo (algorithm), mode, every planner
// parameter by its CLI flag name (repulsive-gain, connectivity, heuristic, ...; see
// fieldstar::parameterTable()), parameters ({name: value}, JS API), autoplay (play), speed, ui,
// layers, costs (terrain cost regions), compare, bench, simulate, path and events (plan(): leave them out of the answer).
#pragma once

#include "fieldstar/types.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fieldstar::app {

/// Which potential the heat map shows.
enum class FieldLayer : std::uint8_t { None, Attractive, Repulsive, Total };
std::string_view fieldLayerName(FieldLayer layer);

/// What is drawn over the map.
struct Layers {
  FieldLayer field = FieldLayer::Total;
  bool arrows = false;  ///< gradient (force) arrows of the shown layer
  bool search = true;   ///< A* search area
  bool path = true;     ///< the path, coloured per segment
  bool markers = true;  ///< local minima, border points
  bool basin = true;    ///< the hybrid's escape: the expanded cells of the current minimum's basin
  bool raw = true;      ///< the hybrid's path before shortening (thin, grey)
  bool legend = true;   ///< colour legend
  /// The cost layer the planners use (terrain and inflation, World::planningCosts) drawn as the
  /// heat map instead of the potential; off by default ("cost" in the list).
  bool cost = false;
  /// The modified APF's long steps and the disc each proved free (StepLayer); off by default.
  bool steps = false;
};
/// "total,search,path,markers,basin,raw,legend" style list (the `layers` URL parameter).
std::string layersToString(const Layers& layers);

/// Map edits carried by a permalink: the cells that differ from a base map (the scenario's, or an
/// all-free map of width x height for a map given to the API), as run lengths over the cells in
/// row-major order, alternating unchanged / flipped, starting with unchanged.
struct GridDiff {
  int width = 0, height = 0;
  bool fromEmpty = false;  ///< the base is an all-free map, not the scenario's
  std::vector<std::uint64_t> runs;
};

/// Terrain costs carried by a permalink: the whole cost map of width x height cells as runs of
/// equal stored values (CostMap::raw, 1/256 cost units) in row-major order.
struct CostRuns {
  int width = 0, height = 0;
  std::vector<std::pair<std::uint64_t, std::uint16_t>> runs;  ///< (cell count, raw cost)
};

struct AppOptions {
  std::string scenario = "case2";   ///< a built-in scenario id or "map:NAME" (bundled Moving AI map)
  std::string algo = "hybrid";      ///< a kAlgorithms id other than hybrid-paper (that sets mode)
  std::string mode;                 ///< robust, paper; empty = the scenario's own setting
  std::optional<Cell> start, goal;  ///< empty: the scenario's
  /// Planner parameters by table name, as text, each already checked against the table.
  std::vector<std::pair<std::string, std::string>> parameters;
  std::optional<nlohmann::json> map;  ///< JS API: Moving AI text or a scenario-style map object
  bool autoplay = true;
  double speed = 4.0;     ///< APF steps per frame (A* expansions: 50x that)
  bool speedMax = false;  ///< as fast as a frame allows (time budget per frame)
  bool minimalUi = false;
  bool compare = false;
  bool bench = false;  ///< rebuild the field texture every frame (frame-time measurement)
  /// Run the robot among the moving obstacles (simulation_view.hpp); when not given, on exactly
  /// when the scenario has moving obstacles.
  bool simulate = false;
  bool path = true;    ///< plan(): include the path
  bool events = true;  ///< plan(): include the events
  /// plan(): the run stops with an error after this long, so the tab never freezes [ms].
  double timeLimitMs = 5000.0;
  Layers layers;
  std::optional<GridDiff> gridDiff;  ///< from a permalink (#s=...): edits to the scenario's map
  /// Terrain costs in the scenario's "costs" syntax (an array of {"rect": [x0, y0, x1, y1],
  /// "cost": c} or {"regions": [...]}), replacing the scene's; checked when applied to the map.
  std::optional<nlohmann::json> costs;
  std::optional<CostRuns> costRuns;  ///< from a permalink: the terrain costs, replacing the scenario's
  std::set<std::string> given;       ///< the keys given (canonical: "algo" for "algorithm", ...)
  std::vector<std::string> notices;  ///< one line per bad value that was replaced by its default

  bool has(const std::string& key) const { return given.count(key) != 0; }
};

/// Parses a URL query ("scenario=case2&algo=hybrid", a leading '?' is allowed). Unknown keys and
/// bad values give notices; the result always holds usable values.
AppOptions parseQuery(std::string_view query);

/// Command-line form: "--scenario case2 --algo=apf --autoplay 1 ..." and bare "key=value&..."
/// arguments; the same keys as the URL.
AppOptions parseArguments(const std::vector<std::string>& args);

/// The JS API's options: a JSON object's text ("" is {}). Throws std::invalid_argument naming the
/// first unknown key or bad value.
AppOptions parseOptionsJson(std::string_view text);

/// The longest message the page shows or answers for one problem [bytes].
constexpr std::size_t kMaxMessageBytes = 300;
/// A message as the page shows and answers it: one line (control characters become '?'), valid
/// UTF-8 (an invalid byte or a sequence cut short becomes U+FFFD: JSON cannot carry it, and
/// writing it would throw), at most kMaxMessageBytes ("..." marks a cut, at a character boundary).
std::string messageLine(std::string_view text);

/// One line per option ("  --speed N|max   APF steps per frame ..."), then the planner parameters
/// line: the desktop demo's --help (flagPrefix "--"), from the table apply() uses.
std::string optionsHelp(std::string_view flagPrefix);

/// Escapes a query value for parseQuery ('%', '&', '+', '=', '#').
std::string queryEscape(const std::string& value);

/// A layer list ("repulsive,arrows,path"); throws std::invalid_argument naming a bad item.
Layers parseLayers(std::string_view text);

/// Canonical scenario id for a name: "case2" (built-in scenario), "map:arena" (bundled map,
/// also found as plain "arena" when no scenario has that name). Empty when unknown.
std::string resolveScenarioId(std::string_view name);
/// Every id resolveScenarioId() accepts: the scenarios, then "map:NAME" for each bundled map.
std::vector<std::string> scenarioIds();

}  // namespace fieldstar::app
