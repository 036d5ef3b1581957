// fieldstar::io: Moving AI benchmark formats (N. Sturtevant, "Benchmarks for Grid-Based
// Pathfinding", IEEE TCIAIG 4(2), 2012). `.map`: "type octile", "height H", "width W", "map",
// then H rows of W characters; '.', 'G' and 'S' passable, '@', 'O', 'T' and 'W' blocked.
// `.map.scen` version 1: tab-separated queries. CRLF line endings and a missing final newline are
// accepted.
#pragma once

#include "fieldstar/grid.hpp"
#include "fieldstar/io/read_error.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace fieldstar::io {

OccupancyGrid parseMovingAiMap(std::string_view text, const std::string& source, const ReadLimits& limits = {});

struct ScenQuery {
  int bucket = 0;
  std::string map;
  int mapWidth = 0, mapHeight = 0;
  Cell start, goal;
  double optimalLength = 0.0;  ///< 1 per straight step, sqrt(2) per diagonal, no corner cutting
  long line = 0;               ///< where it came from (for messages)
};

std::vector<ScenQuery> parseMovingAiScen(std::string_view text, const std::string& source, const ReadLimits& limits = {});

/// Writes a grid as a Moving AI map ('.' free, '@' blocked).
std::string formatMovingAiMap(const OccupancyGrid& grid);

}  // namespace fieldstar::io
