// fieldstar demo: start-up options, from the page's URL parameters (?scenario=case2&algo=hybrid...)
// or the desktop program's command line (--scenario case2 --algo hybrid ...). Bad values fall back
// to the defaults and leave a notice that the app shows.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fieldstar::app {

/// Which potential the heat map shows.
enum class FieldLayer : std::uint8_t { None, Attractive, Repulsive, Total };
std::string_view fieldLayerName(FieldLayer layer);

/// What is drawn over the map.
struct Layers {
  FieldLayer field = FieldLayer::Total;
  bool arrows = false;   ///< gradient (force) arrows of the shown layer
  bool search = true;    ///< A* search area
  bool path = true;      ///< the path, coloured per segment
  bool markers = true;   ///< local minima, border points
  bool legend = true;    ///< colour legend
};
/// "total,search,path,markers,legend" style list (the `layers` URL parameter).
std::string layersToString(const Layers& layers);

struct AppOptions {
  std::string scenario = "case2";  ///< a built-in scenario name or "map:NAME" (bundled Moving AI map)
  std::string algo = "hybrid";     ///< astar, theta, jps, apf, modified-apf, hybrid
  std::string mode;                ///< robust, paper; empty = the scenario's own setting
  bool autoplay = true;
  double speed = 4.0;              ///< APF steps per frame (A* expansions: 50x that)
  bool speedMax = false;           ///< as fast as a frame allows (time budget per frame)
  bool minimalUi = false;
  bool compare = false;
  bool bench = false;              ///< rebuild the field texture every frame (frame-time measurement)
  Layers layers;
  std::vector<std::string> notices;  ///< one line per bad value that was replaced by its default
};

/// Parses a URL query ("scenario=case2&algo=hybrid", a leading '?' is allowed). Unknown keys and
/// bad values give notices; the result always holds usable values.
AppOptions parseQuery(std::string_view query);

/// Command-line form: "--scenario case2 --algo=apf --autoplay 1 ..." and bare "key=value&..."
/// arguments; the same keys as the URL. Arguments in `ignore` (with their value) are skipped.
AppOptions parseArguments(const std::vector<std::string>& args);

/// Canonical scenario id for a name: "case2" (built-in scenario), "map:arena" (bundled map,
/// also found as plain "arena" when no scenario has that name). Empty when unknown.
std::string resolveScenarioId(std::string_view name);
/// Every id resolveScenarioId() accepts: the scenarios, then "map:NAME" for each bundled map.
std::vector<std::string> scenarioIds();

}  // namespace fieldstar::app
