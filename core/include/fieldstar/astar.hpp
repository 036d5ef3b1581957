// fieldstar: traditional A* on the occupancy grid.
//
// Source: P. E. Hart, N. J. Nilsson, B. Raphael, "A Formal Basis for the Heuristic Determination
// of Minimum Cost Paths", IEEE Trans. Systems Science and Cybernetics 4(2), 1968.
// 4- or 8-connected; 8-connected moves never cut a corner (a diagonal step needs both orthogonal
// neighbours free: the Moving AI rule). Step cost 1 straight, sqrt(2) diagonal.
// Flat per-cell arrays stamped with a search generation (no clearing per query, no allocation per
// node), a binary heap with lazy deletion, deterministic tie-breaking (lower f, then higher g,
// then lower cell index).
#pragma once

#include "fieldstar/config.hpp"
#include "fieldstar/grid.hpp"
#include "fieldstar/planner.hpp"

#include <cstdint>
#include <vector>

namespace fieldstar {

/// Asked once per expanded cell (row-major index): true ends the search there, with Reached,
/// as if that cell were the goal (the hybrid's escape search stops at a basin border this way).
class ExpansionTest {
 public:
  virtual ~ExpansionTest() = default;
  virtual bool stopAt(std::uint32_t cellIndex) = 0;
};

/// Reusable best-first search over grid cells; the engine under A*, modified A* and Theta*.
/// Buffers are sized once per grid and reused across queries.
class GridSearch {
 public:
  explicit GridSearch(const OccupancyGrid& grid);

  const OccupancyGrid& grid() const { return *grid_; }
  /// Starts a search; start and goal must be free cells.
  void begin(Cell start, Cell goal, const AStarParams& params, bool anyAngle);
  /// Expands up to `budget` nodes. Returns Running, Reached, NoPath or IterationLimit. With
  /// `stopAt`, the search also ends (Reached) at the first expanded cell it accepts.
  Status run(std::int64_t budget, EventSink* sink, Algorithm tag, ExpansionTest* stopAt = nullptr);
  std::int64_t expansions() const { return expansions_; }
  /// True once run() returned Reached.
  bool found() const { return found_; }
  /// g + weight * h of the cell expanded last: with weight 1 and a consistent heuristic, a lower
  /// bound on the cost of any route to the goal not found yet [cells].
  double lastExpandedF() const { return lastF_; }
  /// Cells from the start to the cell the search ended at (after Reached).
  std::vector<Cell> route() const;
  /// The cell the search ended at: the goal, or the cell `stopAt` accepted.
  Cell reachedCell() const { return Cell{int(reachedCell_ % std::uint32_t(width_)), int(reachedCell_ / std::uint32_t(width_))}; }
  /// Cost of the found route [cells].
  double routeCost() const;
  /// True when cell index i was expanded in the current search (for drawing the search area).
  bool expanded(std::size_t i) const { return nodes_[i].stamp == closedStamp(); }
  std::size_t expandedCount() const { return std::size_t(expansions_); }

 private:
  struct HeapItem {
    double f;
    double g;
    std::uint32_t cell;
  };
  /// Per-cell search state in one record, so a relaxation touches one cache line.
  struct Node {
    double g;
    std::uint32_t parent;
    std::uint32_t stamp;  // 2*generation: open, 2*generation+1: closed, else untouched
  };
  void push(const HeapItem& item);
  HeapItem pop();
  double heuristic(int x, int y) const;
  bool lineOfSight(std::uint32_t a, std::uint32_t b) const;
  std::uint32_t openStamp() const { return generation_ * 2u; }
  std::uint32_t closedStamp() const { return generation_ * 2u + 1u; }

  const OccupancyGrid* grid_;
  int width_ = 0;
  std::vector<Node> nodes_;
  std::vector<HeapItem> heap_;
  std::uint32_t generation_ = 0;
  std::uint32_t startCell_ = 0, goalCell_ = 0, reachedCell_ = 0;
  int goalX_ = 0, goalY_ = 0;
  AStarParams params_;
  bool anyAngle_ = false;
  bool found_ = false;
  double lastF_ = 0.0;
  std::int64_t expansions_ = 0;
};

/// Traditional A* as a Planner.
class AStarPlanner : public Planner {
 public:
  AStarPlanner(const OccupancyGrid& grid, const AStarParams& params = defaultAStarParams());
  const GridSearch& search() const { return search_; }
  const AStarParams& params() const { return params_; }

 protected:
  AStarPlanner(const OccupancyGrid& grid, const AStarParams& params, Algorithm tag, bool anyAngle);
  void start(const Query& query) override;
  void advance(std::int64_t budget) override;

 private:
  AStarParams params_;
  bool anyAngle_;
  GridSearch search_;
};

/// Theta* (A. Nash, K. Daniel, S. Koenig, A. Felner, "Theta*: Any-Angle Path Planning on Grids",
/// AAAI 2007): A* whose parent pointers jump along lines of sight, giving near-shortest
/// any-angle paths. The reference for path length.
class ThetaStarPlanner : public AStarPlanner {
 public:
  explicit ThetaStarPlanner(const OccupancyGrid& grid, const AStarParams& params = defaultAStarParams());
};

}  // namespace fieldstar
