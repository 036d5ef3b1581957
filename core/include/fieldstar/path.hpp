// fieldstar: checks that a path is something a robot could drive.
#pragma once

#include "fieldstar/field.hpp"
#include "fieldstar/grid.hpp"
#include "fieldstar/search_space.hpp"

#include <string>
#include <vector>

namespace fieldstar {

class CostMap;

struct PathCheck {
  bool valid = true;
  int index = -1;       ///< the first offending point (or segment start)
  std::string problem;  ///< empty when valid
};

/// A path is valid when it is not empty, starts at `start` and ends at `goal` (within
/// `tolerance` cells), every point is in a free cell and every segment between consecutive
/// points touches no blocked cell (OccupancyGrid::segmentIsFree).
PathCheck validatePath(const OccupancyGrid& grid, const std::vector<Vec2>& path, const Vec2& start, const Vec2& goal,
                       double tolerance = 1e-6);

/// Removes detours from a collision-free path with line-of-sight shortcuts (greedy string
/// pulling): from each kept point, the farthest later point it sees is kept next. A shortcut is
/// taken only when it touches no blocked cell of the graph's grid and keeps a clearance of at
/// least min(clearance of the points it replaces, `clearance`) [cells], exactly (clearance.hpp's
/// distances): it never passes closer to an obstacle than both the path it replaces and the
/// parameter. Returns the indices of the kept points (first and last always kept); the shortened
/// path is path[kept[0]], path[kept[1]], ... With terrain costs (not null) a shortcut must also
/// cost no more than the stretch it replaces (pathCost), so the shortened path is never dearer.
/// The graph needs its bits (SearchGraph::buildBits).
std::vector<int> shortcutPath(const SearchGraph& graph, const std::vector<Vec2>& path, double clearance,
                              const CostMap* costs = nullptr);

}  // namespace fieldstar
