// fieldstar: traditional A* on the occupancy grid.
//
// Source: P. E. Hart, N. J. Nilsson, B. Raphael, "A Formal Basis for the Heuristic Determination
// of Minimum Cost Paths", IEEE Trans. Systems Science and Cybernetics 4(2), 1968.
// 4- or 8-connected; 8-connected moves never cut a corner (a diagonal step needs both orthogonal
// neighbours free: the Moving AI rule). Step cost 1 straight, sqrt(2) diagonal.
// One record per cell stamped with a search generation (no clearing per query, no allocation per
// node), a binary heap with decrease-key, deterministic tie-breaking (lower f, then higher g);
// GridSearch below says how.
#pragma once

#include "fieldstar/config.hpp"
#include "fieldstar/grid.hpp"
#include "fieldstar/costs.hpp"
#include "fieldstar/planner.hpp"
#include "fieldstar/search_space.hpp"

#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

namespace fieldstar {

/// Asked once per expanded cell (row-major index): true ends the search there, with Reached,
/// as if that cell were the goal (the hybrid's escape search stops at a basin border this way).
class ExpansionTest {
 public:
  virtual ~ExpansionTest() = default;
  virtual bool stopAt(std::uint32_t cellIndex) = 0;
  /// Asked after each expansion (its neighbours generated): true ends this run() call with
  /// Running, to be resumed by the next one (the hybrid's slices count its hedge's work too).
  virtual bool pause() { return false; }
};

/// What GridSearch runs over the grid.
enum class SearchKind : std::uint8_t {
  AStar,      ///< A* over single cell moves
  LazyTheta,  ///< Lazy Theta* (any-angle; one line-of-sight check per expansion)
  JumpPoint,  ///< Jump Point Search (8-connected, octile; see fieldstar/jps.hpp)
};

/// Reusable best-first search over grid cells; the engine under A*, JPS, modified A* and Theta*.
/// Its arrays (search_space.hpp) are sized when it meets a grid (prepare(), which the planners
/// call when they are made) and reused across queries; with a SearchWorkspace (a World's) they
/// are borrowed from it, so planners made per query reuse them too. A query's result never
/// depends on the ones before it.
///
/// Inside (docs/performance.md has the measurements):
/// - path costs are integers: a straight step costs kStraightCost, a diagonal kDiagonalCost, a
///   Pell convergent of sqrt(2) from above (error 5.4e-11 cells per diagonal step), so equal
///   costs tie exactly and the octile heuristic is exactly consistent; under terrain costs g and
///   f are doubles over the exact cell costs instead (costKey), so the route is optimal for the
///   documented formula (docs/algorithm.md, "Terrain costs");
/// - 16 bytes per cell in three dense arrays (g with a 16-bit stamp, parent, heap position);
///   stamps mark a cell as belonging to the current search, so nothing is cleared between
///   queries;
/// - a binary heap of 16-byte items (f, tie, cell) with decrease-key: no duplicates, f then the
///   larger g (smaller h) first;
/// - the legal moves of every cell precomputed as one byte (no bounds checks, no corner tests in
///   the loop), and the loop instantiated per connectivity, heuristic and event reporting;
/// - A* and JPS stop when the goal is generated: with the octile (8-connected) or Manhattan
///   (4-connected) heuristic a neighbour's h equals the step cost, so the goal's g then equals the
///   smallest f on the open list, which no path can beat (the expansion that generates it is the
///   last one). Lazy Theta* stops when the goal is expanded.
class GridSearch {
 public:
  static constexpr std::uint64_t kStraightCost = 80782;   ///< one straight step [cost units]
  static constexpr std::uint64_t kDiagonalCost = 114243;  ///< one diagonal step: > sqrt(2) * kStraightCost

  /// A search over `grid`; with a workspace its arrays are that workspace's (it must outlive the
  /// search), else its own.
  explicit GridSearch(const OccupancyGrid& grid, SearchWorkspace* workspace = nullptr);

  const OccupancyGrid& grid() const { return *grid_; }
  /// Sizes every array a search of `kind` needs on the grid as it is now (the moves, the bit rows
  /// for JPS and Lazy Theta*'s lines of sight, the records) and touches their pages, so that the
  /// first query costs what a repeat does. begin() does it too; calling it first moves the cost
  /// out of the query. Again after the grid changed.
  void prepare(SearchKind kind);
  /// Terrain costs (fieldstar/costs.hpp; not owned, same size as the grid; nullptr: uniform, the
  /// default). Taken at the next begin(). With costs a move costs its length times the mean of its
  /// two cells' costs, the heuristic is scaled by the smallest cell cost (still admissible), the
  /// search stops when the goal is expanded, and g lives in a separate 64-bit array; JPS and Lazy
  /// Theta* run this costed A* instead (JPS's pruning and Theta*'s straight-line costs assume
  /// uniform costs): kind() then says AStar. Without costs nothing changes: the uniform loops
  /// are separate instantiations.
  void setCosts(const CostMap* costs) { costs_ = costs; }
  const CostMap* costs() const { return costs_; }
  /// True when the current search runs under costs.
  bool costed() const { return costed_; }
  /// The grid Lazy Theta*'s lines of sight are checked on (the same size as grid(); grid() until
  /// set): a robot disc needs whole cells clear along a line, only centres along grid moves.
  void setLineOfSightGrid(const OccupancyGrid& grid) {
    losGrid_ = &grid;
    losGraph_ = nullptr;  // found again by the next prepare()
  }
  /// The search's records (nullptr before the first prepare(); tests compare them).
  const SearchRecords* records() const { return records_.get(); }
  /// Starts a search; start and goal must be free cells. `anyAngle` selects Lazy Theta*.
  void begin(Cell start, Cell goal, const AStarParams& params, bool anyAngle);
  void begin(Cell start, Cell goal, const AStarParams& params, SearchKind kind);
  /// Expands up to `budget` nodes. Returns Running, Reached, NoPath or IterationLimit. With
  /// `stopAt`, the search also ends (Reached) at the first expanded cell it accepts.
  Status run(std::int64_t budget, EventSink* sink, Algorithm tag, ExpansionTest* stopAt = nullptr);
  std::int64_t expansions() const { return expansions_; }
  /// Line-of-sight tests made by Lazy Theta* in the current search, with those of its final
  /// string pulling (0 for A* and JPS).
  std::int64_t lineOfSightChecks() const { return losChecks_; }
  /// The part of lineOfSightChecks() made by the final string pulling.
  std::int64_t stringPullingChecks() const { return pullChecks_; }
  /// True once run() returned Reached.
  bool found() const { return found_; }
  /// g + weight * h of the cell expanded last: with weight 1 and a consistent heuristic, a lower
  /// bound on the cost of any route to the goal not found yet [cells; cost x cells with costs].
  double lastExpandedF() const { return costed_ ? costValue(lastF_) : unitsToCells(lastF_); }
  /// A lower bound on the cost of any route to the goal not found yet: the largest of the
  /// start's heuristic and lastExpandedF() (weight 1, consistent heuristic) [as lastExpandedF()].
  double lowerBound() const {
    const std::uint64_t f = std::max(lastF_, startH_);  // costKey orders as the values do
    return costed_ ? costValue(f) : unitsToCells(f);
  }
  /// Cells from the start to the cell the search ended at (after Reached): every cell for A* and
  /// JPS (a JPS route is the jump points joined by their straight and diagonal runs), the
  /// turning points for Theta*.
  std::vector<Cell> route() const;
  /// The same route appended to `out` as cell centres (no temporary vectors).
  void appendRoute(std::vector<Vec2>& out) const;
  /// The parent chain from the start to the cell the search ended at: the jump points for JPS.
  std::vector<Cell> chain() const;
  /// The cell the search ended at: the goal, or the cell `stopAt` accepted.
  Cell reachedCell() const { return Cell{int(reachedCell_ % std::uint32_t(width_)), int(reachedCell_ / std::uint32_t(width_))}; }
  /// Cost of the found route [cells; cost x cells with costs, = pathCost of the route].
  double routeCost() const;
  /// True when cell index i was expanded in the current search (for drawing the search area).
  bool expanded(std::size_t i) const;
  SearchKind kind() const { return kind_; }
  /// JPS: the jump points expanded so far, in order (row-major cell indices).
  const std::vector<std::uint32_t>& expandedJumpPoints() const { return jumpTrail_; }
  /// Memory of the per-cell search records [bytes per cell] (the memory budget counts it): g and
  /// stamp, parent, heap position, legal moves. The open list stays far smaller than the map
  /// (measured in docs/robustness.md) and JPS's bit rows take 2 bits a cell: neither has a term.
  static std::size_t bytesPerCell() { return SearchRecords::bytesPerCell() + SearchGraph::bytesPerCell(); }
  /// What a costed search adds: its 64-bit g per cell [bytes per cell].
  static std::size_t costedBytesPerCell() { return sizeof(std::uint64_t); }

 private:
  using HeapItem = SearchHeapItem;
  // The search loops, one instantiation per connectivity, heuristic and event reporting, so
  // nothing in them is decided at run time (defined in astar.cpp and jps.cpp).
  template <int Connectivity, Heuristic H, bool Report, bool Costed>
  Status runAStar(std::int64_t budget, EventSink* sink, Algorithm tag, ExpansionTest* stopAt);
  template <Heuristic H, bool Report>
  Status runLazyTheta(std::int64_t budget, EventSink* sink, Algorithm tag, ExpansionTest* stopAt);
  template <bool Report>
  Status runJumpPoint(std::int64_t budget, EventSink* sink, Algorithm tag, ExpansionTest* stopAt);
  Status runJumpPointSearch(std::int64_t budget, EventSink* sink, Algorithm tag, ExpansionTest* stopAt);

  void pullString();
  template <Heuristic H>
  std::uint64_t heuristicAt(int x, int y) const;
  /// The costed search's heuristic: the distance times the cheapest cell's cost [cost x cells].
  template <Heuristic H>
  double costedHeuristicAt(int x, int y) const;
  /// The costed search keeps g and f as doubles in 64-bit keys: the bits of a non-negative
  /// double order as its value does, so the heap and the records serve both searches.
  static std::uint64_t costKey(double v) {
    std::uint64_t k;
    std::memcpy(&k, &v, sizeof k);
    return k;
  }
  static double costValue(std::uint64_t k) {
    double v;
    std::memcpy(&v, &k, sizeof v);
    return v;
  }
  /// The costed tie (smaller h first among equal f): h in 2^-16 units of cost x cells.
  static std::uint64_t costedTie(double h) { return h < 1e12 ? std::uint64_t(h * 65536.0) : ~std::uint64_t(0); }
  static double unitsToCells(std::uint64_t units) { return double(units) / double(kStraightCost); }
  template <bool Costed>
  Status dispatchAStar(std::int64_t budget, EventSink* sink, Algorithm tag, ExpansionTest* stopAt, bool report);
  struct OpenList;  // the heap, worked on through local copies of its pointer and size
  bool lineOfSight(std::uint32_t a, std::uint32_t b) const;
  /// The row of cell index i without a division: (i + 0.5) / width lies at least 0.5 / width
  /// away from an integer, far more than the rounding error of the product on any grid.
  std::uint32_t rowOf(std::uint32_t i) const { return std::uint32_t((double(i) + 0.5) * inverseWidth_); }
  std::uint16_t openStamp() const { return std::uint16_t(records_->generation * 2u); }
  std::uint16_t closedStamp() const { return std::uint16_t(records_->generation * 2u + 1u); }

  const OccupancyGrid* grid_;
  const OccupancyGrid* losGrid_;
  SearchWorkspace* workspace_;
  // The grid's moves and bits (shared through the workspace), the line-of-sight grid's (Lazy
  // Theta*; the same graph unless setLineOfSightGrid gave another grid) and this search's
  // records. The hot loops take raw pointers into them once per run() call.
  SearchGraph* graph_ = nullptr;
  const SearchGraph* losGraph_ = nullptr;
  std::unique_ptr<SearchGraph> ownGraph_, ownLosGraph_;
  RecordsLease<SearchRecords> records_;
  int width_ = 0;
  int height_ = 0;
  double inverseWidth_ = 1.0;
  // Costs: g of the costed search lives in records_->costG [costKey of cost x cells], the
  // stamps staying in gs; with costs, lastF_ and startH_ are costKeys too.
  const CostMap* costs_ = nullptr;
  bool costed_ = false;
  double minCost_ = 1.0;  ///< the cheapest cell's cost (the costed heuristic's factor)
  std::uint32_t heapSize_ = 0;
  std::vector<std::uint32_t> jumpTrail_;
  std::uint32_t startCell_ = 0, goalCell_ = 0, reachedCell_ = 0;
  int goalX_ = 0, goalY_ = 0;
  AStarParams params_;
  SearchKind kind_ = SearchKind::AStar;
  bool found_ = false;
  std::uint64_t lastF_ = 0;   ///< [cost units]
  std::uint64_t startH_ = 0;  ///< the heuristic at the start [cost units]
  std::int64_t expansions_ = 0;
  std::int64_t losChecks_ = 0;
  std::int64_t pullChecks_ = 0;
};

/// Traditional A* as a Planner.
class AStarPlanner : public Planner {
 public:
  /// With a workspace (a World's; it must outlive the planner) the search borrows its arrays.
  AStarPlanner(const OccupancyGrid& grid, const AStarParams& params = defaultAStarParams(), SearchWorkspace* workspace = nullptr);
  const GridSearch& search() const { return search_; }
  const AStarParams& params() const { return params_; }
  bool inSearchPhase() const override { return true; }
  /// See GridSearch::setLineOfSightGrid (Theta* for a robot disc).
  void setLineOfSightGrid(const OccupancyGrid& grid) {
    search_.setLineOfSightGrid(grid);
    search_.prepare(kind_);
  }

 protected:
  AStarPlanner(const OccupancyGrid& grid, const AStarParams& params, Algorithm tag, SearchKind kind, SearchWorkspace* workspace);
  void start(const Query& query) override;
  void advance(std::int64_t budget) override;

 private:
  AStarParams params_;
  SearchKind kind_;
  GridSearch search_;
};

/// Theta* (A. Nash, K. Daniel, S. Koenig, A. Felner, "Theta*: Any-Angle Path Planning on Grids",
/// AAAI 2007) in its lazy form (A. Nash, S. Koenig, C. Tovey, "Lazy Theta*: Any-Angle Path
/// Planning and Path Length Analysis in 3D", AAAI 2010): A* whose parent pointers jump along
/// lines of sight, giving near-shortest any-angle paths; the line of sight is checked once per
/// expanded node instead of once per relaxation; a final string-pulling pass over the turning
/// points (each one joined to the farthest later one in sight) can only shorten the path. The
/// reference for path length.
class ThetaStarPlanner : public AStarPlanner {
 public:
  explicit ThetaStarPlanner(const OccupancyGrid& grid, const AStarParams& params = defaultAStarParams(),
                            SearchWorkspace* workspace = nullptr);
};

}  // namespace fieldstar
