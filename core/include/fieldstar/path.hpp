// fieldstar: checks that a path is something a robot could drive.
#pragma once

#include "fieldstar/grid.hpp"

#include <string>
#include <vector>

namespace fieldstar {

struct PathCheck {
  bool valid = true;
  int index = -1;       ///< the first offending point (or segment start)
  std::string problem;  ///< empty when valid
};

/// A path is valid when it is not empty, starts at `start` and ends at `goal` (within
/// `tolerance` cells), every point is in a free cell and every segment between consecutive
/// points touches no blocked cell (OccupancyGrid::segmentIsFree).
PathCheck validatePath(const OccupancyGrid& grid, const std::vector<Vec2>& path, const Vec2& start,
                       const Vec2& goal, double tolerance = 1e-6);

}  // namespace fieldstar
