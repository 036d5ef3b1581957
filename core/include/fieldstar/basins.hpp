// fieldstar: basins of attraction of the potential field on the grid, for the hybrid's escape
// search ("is this cell still inside the local minimum's area?").
//
// Each free cell drains by steepest descent to one sink: the free 8-neighbour (no corner cutting,
// the A* rule) with the steepest drop of the potential at cell centres, drop / step length; a cell
// with no lower neighbour is a sink. Labels are memoised per field (goal and gains): a cell's sink
// is computed once, by walking down until a labelled cell or a sink and labelling the whole walk,
// so asking for many cells costs O(1) amortised each. See docs/algorithm.md ("basins").
#pragma once

#include "fieldstar/field.hpp"
#include "fieldstar/grid.hpp"
#include "fieldstar/search_space.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace fieldstar {

class BasinMap {
 public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  /// With a workspace (a World's, which must outlive the map) the labels are borrowed from it.
  explicit BasinMap(const OccupancyGrid& grid, SearchWorkspace* workspace = nullptr);
  /// Sizes the labels for the grid as it is (the planner calls it when it is made).
  void prepare();
  /// Forgets every label and takes the field whose basins are asked for next (its goal and gains
  /// are copied; its DistanceField and cost layer must outlive the queries). No allocation after
  /// prepare() on a grid of the same size.
  void reset(const PotentialField& field);

  /// The sink steepest descent from free cell `cell` (row-major index) ends in; kNone for a
  /// blocked cell or before reset().
  std::uint32_t sinkOf(std::uint32_t cell);
  std::uint32_t sinkOf(Cell c) { return grid_->inBounds(c) ? sinkOf(index(c)) : kNone; }
  /// The cells of the descent from `cell` to its sink, `cell` first and the sink last.
  std::vector<Cell> descent(Cell from);
  /// The potential at the centre of free cell `cell`.
  double potentialAt(std::uint32_t cell) const;

  std::uint32_t index(Cell c) const { return std::uint32_t(grid_->index(c.x, c.y)); }
  Cell cellAt(std::uint32_t i) const { return Cell{int(i % std::uint32_t(width_)), int(i / std::uint32_t(width_))}; }
  /// Cells labelled since reset() (for statistics and tests).
  std::size_t labelledCount() const { return labelled_; }

 private:
  /// The steepest lower neighbour of `cell`, or `cell` itself when it is a sink.
  std::uint32_t downhill(std::uint32_t cell) const;

  const OccupancyGrid* grid_;
  SearchWorkspace* workspace_;
  std::optional<PotentialField> field_;  // the field of the last reset()
  int width_ = 0;
  // sink is valid where stamp == generation; walk is the scratch of the current walk.
  RecordsLease<BasinRecords> records_;
  std::size_t labelled_ = 0;
};

}  // namespace fieldstar
