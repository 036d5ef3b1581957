// fieldstar: D* Lite, incremental A* for a goal that stays while cells change.
//
// Source: S. Koenig, M. Likhachev, "D* Lite", AAAI 2002 (the optimised version, Fig. 4 of the
// paper): a backward search from the goal keeps g (the cost to the goal as last computed) and rhs
// (its one-step lookahead) per cell; a cell whose two differ is on the priority queue with key
// [min(g, rhs) + h(start, s) + km; min(g, rhs)]. When cells change, only the cells around them
// get a new rhs, and ComputeShortestPath re-expands what the change makes inconsistent up to the
// start; a start that moved raises km by h(old start, new start) instead of re-keying the queue.
//
// Here: the grid moves of A* (4- or 8-connected, no corner cutting; integer step costs of
// GridSearch, so equal costs tie exactly) with the consistent heuristic of that connectivity
// (Manhattan or octile). The cells that changed are found by comparing the grid with the copy the
// last search saw: a cell's 3x3 neighbourhood gets its rhs recomputed (the diagonal moves past a
// corner change with it). Its routes are optimal, as A*'s: the same cost, possibly another of the
// equal-cost routes. Uniform costs only (the simulation falls back to A* with terrain costs).
#pragma once

#include "fieldstar/config.hpp"
#include "fieldstar/grid.hpp"
#include "fieldstar/planner.hpp"

#include <cstdint>
#include <vector>

namespace fieldstar {

class DStarLitePlanner : public Planner {
 public:
  /// Plans on `grid` (not owned; edited in place between queries, as World::planningGrid is).
  explicit DStarLitePlanner(const OccupancyGrid& grid, const AStarParams& params = defaultAStarParams());

  /// True when the last reset() repaired the previous search (same goal and grid size) instead
  /// of starting over.
  bool repaired() const { return repaired_; }
  /// Cells whose blocked state changed since the previous search (0 for a fresh one).
  std::size_t changedCells() const { return changed_; }
  /// Queue entries of this search popped only to be re-queued with their current key (not
  /// expansions: PlanResult::expansions counts the cells expanded).
  std::int64_t rekeyed() const { return rekeyed_; }
  /// Memory of the per-cell records [bytes per cell]: g, rhs, heap position, the grid's copy.
  static std::size_t bytesPerCell() { return 2 * sizeof(std::uint64_t) + sizeof(std::uint32_t) + 1; }

 protected:
  void start(const Query& query) override;
  void advance(std::int64_t budget) override;

 private:
  struct Key {
    std::uint64_t k1, k2;
  };
  struct HeapItem {
    Key key;
    std::uint32_t cell;
  };
  static bool before(const HeapItem& a, const HeapItem& b);
  void initialize();
  void repair();
  std::uint64_t heuristic(std::uint32_t a, std::uint32_t b) const;
  Key keyOf(std::uint32_t s) const;
  /// min over the successors s' of c(s, s') + g(s'); infinity for a blocked cell.
  std::uint64_t bestSuccessor(std::uint32_t s, std::uint32_t* argmin = nullptr) const;
  void updateVertex(std::uint32_t s);
  bool moveCost(std::uint32_t from, int direction, std::uint32_t& to, std::uint64_t& cost) const;
  bool done() const;
  void extractPath();
  // The queue: a binary heap with each cell's position (kNotQueued when not on it).
  void heapPush(const HeapItem& item);
  void heapRemove(std::uint32_t pos);
  void heapUpdate(std::uint32_t pos, const Key& key);
  void siftUp(std::uint32_t pos);
  void siftDown(std::uint32_t pos);

  AStarParams params_;
  int width_ = 0, height_ = 0;
  bool ready_ = false;
  bool repaired_ = false;
  std::size_t changed_ = 0;
  std::int64_t rekeyed_ = 0;
  std::uint32_t start_ = 0, goal_ = 0, lastStart_ = 0;
  std::uint64_t km_ = 0;
  std::vector<std::uint64_t> g_, rhs_;
  std::vector<std::uint32_t> heapPos_;
  std::vector<std::uint8_t> seen_;  ///< the blocked state each cell had in the last search
  std::vector<HeapItem> heap_;
};

}  // namespace fieldstar
