// fieldstar CLI: the SVG figure of one run (what the paper's Figs. 8-20 show): obstacles, the total
// potential as a log-scale heat map with a colour legend, the A* search area, the path coloured by
// the algorithm of each segment, local minima, border points, start and goal.
#pragma once

#include "fieldstar/fieldstar.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace fieldstar::cli {

struct SvgScene {
  const OccupancyGrid* grid = nullptr;
  const DistanceField* distance = nullptr;
  FieldParams field;           ///< gains of the drawn field
  Vec2 start = Vec2::Zero();
  Vec2 goal = Vec2::Zero();
  const PlanResult* result = nullptr;
  std::vector<std::uint8_t> expanded;  ///< one flag per cell (A* search area); empty: none
  std::string title;
  std::string subtitle;
};

/// A complete, well-formed SVG document.
std::string renderSvg(const SvgScene& scene);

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

}  // namespace fieldstar::cli
