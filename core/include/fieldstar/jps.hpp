// fieldstar: Jump Point Search on the occupancy grid.
//
// Sources: D. Harabor, A. Grastien, "Online Graph Pruning for Pathfinding on Grid Maps", AAAI
// 2011 (the algorithm); "The JPS Pathfinding System", SoCS 2012 (the rules without corner
// cutting used here: a diagonal step needs both orthogonal neighbours free, the Moving AI rule);
// "Improving Jump Point Search", ICAPS 2014 (jumps that scan 64 cells at a time).
//
// 8-connected, octile, optimal: the same path lengths as A* (AStarParams' connectivity and
// heuristic are not used; its heuristic weight and expansion bound are). The result's path is
// every cell of the route, as A*'s, so the two give the same JSON; the jump points are the
// expanded nodes: each one is a NodeExpanded event, and debugDraw() marks them.
#pragma once

#include "fieldstar/astar.hpp"

#include <vector>

namespace fieldstar {

class JpsPlanner : public AStarPlanner {
 public:
  explicit JpsPlanner(const OccupancyGrid& grid, const AStarParams& params = defaultAStarParams(),
                      SearchWorkspace* workspace = nullptr);
  /// The path, the jump points expanded so far (small) and, once reached, the route's jump
  /// points (large).
  void debugDraw(DebugDraw& draw) const override;
  /// The route's jump points, start to goal (after Reached).
  std::vector<Cell> jumpPoints() const { return search().chain(); }
};

}  // namespace fieldstar
