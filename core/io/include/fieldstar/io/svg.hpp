// fieldstar::io: the SVG figure of one run (the CLI's --format svg and the demo's "Save SVG") (what the paper's Figs. 8-20 show):
// obstacles, the total potential as a log-scale heat map with a colour legend, the A* search area, the path coloured by the
// algorithm of each segment, local minima, border points, start and goal.
#pragma once

#include "fieldstar/fieldstar.hpp"
#include "fieldstar/io/run_json.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace fieldstar::io {

struct SvgScene {
  const OccupancyGrid* grid = nullptr;
  const DistanceField* distance = nullptr;
  FieldParams field;                 ///< gains of the drawn field
  const CostMap* costs = nullptr;    ///< the planning cost layer: its cost potential is in the heat map
  const CostMap* terrain = nullptr;  ///< terrain costs: cells dearer than 1 are tinted (colormap.hpp)
  Vec2 start = Vec2::Zero();
  Vec2 goal = Vec2::Zero();
  const PlanResult* result = nullptr;
  std::vector<std::uint8_t> expanded;  ///< one flag per cell (A* search area); empty: none
  std::string title;
  std::string subtitle;
};

/// The figure's search area: one flag per cell of `planner`'s grid that its run on `query`
/// expanded (NodeExpanded) in the first `work` units (APF steps + A* expansions; default: the whole
/// run). Runs the planner again with a sink that wants the high-volume events (the planners are
/// deterministic; a timed run stays free of the sink's overhead).
std::vector<std::uint8_t> searchAreaOf(Planner& planner, const Query& query, std::int64_t work = std::int64_t(1) << 62);

/// A complete, well-formed SVG document.
std::string renderSvg(const SvgScene& scene);
/// The scene of a plan run as `fieldstar plan --format svg` and the demo's "Save SVG" draw it:
/// `world`'s map, field and cost layers for info.config, titles from info and `result`, and the
/// search area `expanded` (searchAreaOf). `world` and `result` must outlive the scene.
SvgScene planFigure(const World& world, const RunInfo& info, const Query& query, const PlanResult& result,
                    std::vector<std::uint8_t> expanded);
/// The figure's title and subtitle of a plan run: "case2: hybrid (robust mode), reached" and
/// "length ... cells, ... local minima, ..." (what `fieldstar plan --format svg` writes).
std::string planFigureTitle(const RunInfo& info, const PlanResult& result);
std::string planFigureSubtitle(const RunInfo& info, const PlanResult& result);

/// The SVG figure of a simulation: the static map, each moving obstacle's swept track (its
/// polyline drawn as wide as the disc) and where it is at the end, the robot's trajectory, the
/// replan points, start and goal.
struct SimulationSvgScene {
  const Simulation* sim = nullptr;
  Vec2 start = Vec2::Zero();
  std::string title;
  std::string subtitle;
};
std::string renderSimulationSvg(const SimulationSvgScene& scene);

/// PNG (8-bit, `channels` = 3 or 4, rows top to bottom) as base64, for a data: URI.
std::string encodePngBase64(int width, int height, int channels, const std::vector<std::uint8_t>& pixels);

/// Escapes &, <, >, " and ' for XML text and attribute values.
std::string xmlEscape(const std::string& text);

}  // namespace fieldstar::io
