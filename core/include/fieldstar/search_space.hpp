// fieldstar: the per-map and per-search arrays of the grid searches, sized once when a search
// meets a map and reused by every query after it (docs/performance.md, "cold start").
//
// SearchGraph: what a grid's searches read and never write: the legal moves of every cell and
// the free cells as bit rows and columns (JPS's 64-cell jumps, the exact line-of-sight walk).
// SearchRecords: what one search writes: g with a generation stamp, parent, heap position, the
// costed g and the open list. SearchWorkspace (one per World) keeps one graph per grid and lends
// records to the planners made on that world, so a planner made per query allocates nothing.
#pragma once

#include "fieldstar/big_alloc.hpp"
#include "fieldstar/grid.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace fieldstar {

template <class T>
using CellArray = std::vector<T, detail::BigAllocator<T>>;

class SearchWorkspace;

/// The legal moves and the bit rows of one grid. Rebuilt by refresh() when the grid changed
/// (revision or size); read-only between refreshes, so searches on several threads may share it
/// once it is refreshed and its bits are built (SearchWorkspace does both under its lock).
class SearchGraph {
 public:
  explicit SearchGraph(const OccupancyGrid& grid) : grid_(&grid) {}
  const OccupancyGrid& grid() const { return *grid_; }

  /// Rebuilds the moves (and, if built before, the bits) when the grid changed since the last call.
  void refresh();
  /// True when the arrays describe the grid as it is now.
  bool current() const;
  /// Builds the bit rows and columns for the grid as it is (once per grid revision).
  void buildBits();
  /// Builds the bits and the blocked-cell sums that give lineOfSight its free-box answer (once
  /// per grid revision; sightBytesPerCell() more).
  void buildSight();

  /// Per cell, bit d set when move d is legal (grid_search_impl.hpp: W E N S NW NE SW SE; a
  /// diagonal needs both orthogonal neighbours free).
  const std::uint8_t* moves() const { return moves_.data(); }
  /// Padded bit rows: cell (x, y) is bit x + 1 of row y + 1, rows `rowStride()` words apart, one
  /// guard word before each row (rowBits() points past the first guard word); the border is 0.
  const std::uint64_t* rowBits() const { return rowBits_.data() + 1; }
  const std::uint64_t* colBits() const { return colBits_.data() + 1; }
  std::size_t rowStride() const { return rowStride_; }
  std::size_t colStride() const { return colStride_; }

  /// The straight segment between the centres of two cells touches no blocked cell (closed
  /// cells: a corner or an edge touched counts), exactly OccupancyGrid::segmentIsFree's answer
  /// for cell centres; needs buildBits(). True at once when the ends' bounding box holds no
  /// blocked cell (after buildSight(): four sums), else walks the rows (or columns) the segment
  /// crosses with integer arithmetic and tests each row's run of cells 64 at a time.
  bool lineOfSight(int x0, int y0, int x1, int y1) const;
  /// For any segment: true when it stays in the map and no blocked cell (closed square) comes
  /// closer than `clearance` to it; with clearance 0, when it touches no blocked cell
  /// (OccupancyGrid::segmentIsFree's rule). For clearance > 0 the map's edge counts as an
  /// obstacle. Exact distances (clearance.hpp's), tested only for the blocked cells the bit rows
  /// show near the segment; needs buildBits().
  bool segmentClear(const Vec2& a, const Vec2& b, double clearance) const;
  /// min(limit, the exact distance from p to the nearest blocked cell or the map's edge); 0 in a
  /// blocked cell or outside. Scans only the cells within `limit` (which must be finite) [cells].
  double pointClearance(const Vec2& p, double limit) const;

  /// Memory of the moves [bytes per cell]; the bits add 2 bits per cell.
  static constexpr std::size_t bytesPerCell() { return sizeof(std::uint8_t); }
  /// Memory of buildSight()'s sums [bytes per cell] (a row and a column more than the map).
  static constexpr std::size_t sightBytesPerCell() { return sizeof(std::uint16_t); }
  /// Words of one padded bit line of `cells` cells (the border ring and a guard word each side).
  static constexpr std::size_t wordsPerLine(std::size_t cells) { return (cells + 2 + 63) / 64 + 2; }
  /// Memory of buildBits()'s rows and columns for a width x height grid [bytes] (in doubles, for
  /// estimates of any size).
  static double bitsBytes(double width, double height);
  /// Memory of buildSight()'s sums for a width x height grid [bytes].
  static double sightBytes(double width, double height) { return double(sightBytesPerCell()) * (width + 1) * (height + 1); }

 private:
  void buildMoves();
  const OccupancyGrid* grid_;
  std::uint64_t revision_ = 0;
  int width_ = -1, height_ = -1;
  bool movesReady_ = false;
  bool bitsReady_ = false;
  bool sightReady_ = false;
  CellArray<std::uint8_t> moves_;
  std::vector<std::uint64_t> rowBits_, colBits_;
  std::size_t rowStride_ = 0, colStride_ = 0;
  // Blocked cells in [0, x) x [0, y) at x + y (width + 1), modulo 2^16: a box of fewer than 2^16
  // cells is free when four of them sum to 0 (differences modulo 2^16 are exact below 2^16).
  CellArray<std::uint16_t> blockedSums_;
  void buildSums();
  bool boxFree(int x0, int y0, int x1, int y1) const;
};

/// What a search reads of a graph beyond the moves: the bit rows (JPS, segmentClear), and the sums
/// of lineOfSight's free-box answer (Lazy Theta*).
enum class GraphParts { Moves, Bits, Sight };

/// The graph of `grid`: the workspace's when there is one, else `own` (made or remade for that
/// grid), refreshed, with `parts` built.
SearchGraph* graphFor(const OccupancyGrid& grid, SearchWorkspace* workspace, GraphParts parts, std::unique_ptr<SearchGraph>& own);

/// One item of a grid search's open list (a binary heap with decrease-key).
struct SearchHeapItem {
  std::uint64_t f;
  std::uint32_t tie;  ///< f - g (clamped): the smaller goes first among equal f
  std::uint32_t node;
};

/// What one grid search writes per cell, sized for a cell count and reused query after query:
/// stamps (the generation travels with the arrays) mean nothing is cleared between queries.
struct SearchRecords {
  CellArray<std::uint64_t> gs;       ///< g << 16 | stamp (grid_search_impl.hpp)
  CellArray<std::uint32_t> parent;   ///< written before read
  CellArray<std::uint32_t> heapPos;  ///< written before read
  CellArray<std::uint64_t> costG;    ///< costed searches' g; sized on the first costed search
  std::vector<SearchHeapItem> heap;  ///< the open list's storage (its size is the capacity)
  std::uint32_t generation = 0;      ///< the last search's generation (stamps 2g, 2g + 1)

  /// Sizes the arrays for `cells` (nothing when already that size) and touches every page, so
  /// that the first query does not pay for the page faults.
  void fit(std::size_t cells);
  /// Sizes costG for `cells`.
  void fitCosted(std::size_t cells);
  std::size_t cells() const { return gs.size(); }
  /// Memory per cell [bytes]: g and stamp, parent, heap position, and the open list reserved
  /// when fitted (an item per kHeapCellsPerItem cells, up to kMaxReservedHeap items).
  static constexpr std::size_t bytesPerCell() {
    return sizeof(std::uint64_t) + 2 * sizeof(std::uint32_t) + sizeof(SearchHeapItem) / kHeapCellsPerItem;
  }
  static constexpr std::size_t kHeapCellsPerItem = 8;
  static constexpr std::size_t kMaxReservedHeap = std::size_t(1) << 16;
};

/// The cells of a BasinMap (fieldstar/basins.hpp): sink and stamp per cell and the walk scratch.
struct BasinRecords {
  std::vector<std::uint32_t> sink;
  std::vector<std::uint32_t> stamp;
  std::vector<std::uint32_t> walk;
  std::uint32_t generation = 0;
  void fit(std::size_t cells);
  std::size_t cells() const { return sink.size(); }
};

/// Records on loan from a workspace (given back when the lease ends), or owned when there is no
/// workspace.
template <class Records>
struct RecordsReturn {
  SearchWorkspace* pool = nullptr;
  void operator()(Records* r) const;
};
template <class Records>
using RecordsLease = std::unique_ptr<Records, RecordsReturn<Records>>;

/// The per-map arrays of every search on one World: a graph per grid and a small pool of records.
/// Thread-safe: the planners of `fieldstar batch --jobs N` and of Python threads borrow from it.
class SearchWorkspace {
 public:
  SearchWorkspace() = default;
  SearchWorkspace(const SearchWorkspace&) = delete;
  SearchWorkspace& operator=(const SearchWorkspace&) = delete;

  /// The graph of `grid` (a grid of the World, which outlives the workspace's users), refreshed
  /// for the grid as it is now, with `parts` built.
  SearchGraph& graph(const OccupancyGrid& grid, GraphParts parts);
  /// Records for `cells` cells, fitted (pages touched); from the pool when it has some.
  RecordsLease<SearchRecords> searchRecords(std::size_t cells);
  RecordsLease<BasinRecords> basinRecords(std::size_t cells);
  /// Records currently kept for the next planner (for tests and the memory figures).
  std::size_t idleRecords() const;

  /// At most this many idle records of each kind are kept: one hybrid's worth (its escape and
  /// its hedge search; one basin map). More would hold memory the budget does not count.
  static constexpr std::size_t kMaxIdleSearch = 2;
  static constexpr std::size_t kMaxIdleBasin = 1;

 private:
  template <class Records>
  friend struct RecordsReturn;
  void giveBack(SearchRecords* r);
  void giveBack(BasinRecords* r);
  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<SearchGraph>> graphs_;
  std::vector<std::unique_ptr<SearchRecords>> idleSearch_;
  std::vector<std::unique_ptr<BasinRecords>> idleBasin_;
};

template <class Records>
void RecordsReturn<Records>::operator()(Records* r) const {
  if (pool != nullptr) pool->giveBack(r);
  else delete r;
}

}  // namespace fieldstar
