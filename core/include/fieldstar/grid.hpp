// fieldstar: occupancy grid, the world every planner works in.
#pragma once

#include "fieldstar/checked.hpp"
#include "fieldstar/types.hpp"

#include <algorithm>
#include <cmath>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fieldstar {

/// Calls f(x, y) for every cell (x, y) of a width x height map whose centre lies within
/// `halfWidth` of the segment a-b [cells]: the brush of OccupancyGrid::fillSegment and
/// CostMap::fillSegment. Nothing for non-finite input.
template <class F>
void forEachCellNearSegment(int width, int height, const Vec2& a, const Vec2& b, double halfWidth, F&& f) {
  if (!a.allFinite() || !b.allFinite() || !(halfWidth >= 0.0) || !std::isfinite(halfWidth)) return;
  const int x0 = clampToInt(std::floor(std::min(a.x(), b.x()) - halfWidth), 0, width);
  const int x1 = clampToInt(std::ceil(std::max(a.x(), b.x()) + halfWidth), -1, width - 1);
  const int y0 = clampToInt(std::floor(std::min(a.y(), b.y()) - halfWidth), 0, height);
  const int y1 = clampToInt(std::ceil(std::max(a.y(), b.y()) + halfWidth), -1, height - 1);
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const Vec2 p(x, y);
      const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
      if ((a + t * d - p).norm() <= halfWidth) f(x, y);
    }
}

/// A width x height occupancy grid, row-major, one byte per cell (0 free, 1 blocked).
/// Everything outside the grid counts as blocked.
class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  /// A grid with every cell free. Throws std::invalid_argument for non-positive sizes.
  OccupancyGrid(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t cellCount() const { return cells_.size(); }
  bool empty() const { return cells_.empty(); }

  bool inBounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool inBounds(Cell c) const { return inBounds(c.x, c.y); }
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width_) + std::size_t(x); }

  /// Blocked or outside the grid.
  bool blocked(int x, int y) const { return !inBounds(x, y) || cells_[index(x, y)] != 0; }
  bool blocked(Cell c) const { return blocked(c.x, c.y); }
  bool free(int x, int y) const { return !blocked(x, y); }
  bool free(Cell c) const { return !blocked(c); }
  void setBlocked(int x, int y, bool isBlocked = true);

  /// Rasterisation helpers used by scenario files and the demo's paint brush.
  /// Cells are blocked when their centre lies inside the shape; parts outside the grid are ignored.
  void fillRect(int x0, int y0, int x1, int y1, bool isBlocked = true);  ///< inclusive corners
  void fillCircle(double cx, double cy, double radius, bool isBlocked = true);
  void fillSegment(const Vec2& a, const Vec2& b, double halfWidth, bool isBlocked = true);

  /// Takes the size and cells of `other` with a revision newer than both (a cached copy that is
  /// rebuilt in place stays distinguishable to the searches on it).
  void assign(const OccupancyGrid& other);

  std::size_t blockedCount() const;
  const std::vector<std::uint8_t>& cells() const { return cells_; }
  /// Changes with every edit, so searches know when to refresh their copy of the grid.
  std::uint64_t revision() const { return revision_; }

  /// True when p lies in the grid and in a free cell.
  bool pointIsFree(const Vec2& p) const;
  /// True when the straight segment a-b touches no blocked cell. A segment that runs exactly
  /// along a cell edge or through a cell corner counts as touching every cell it meets, so a
  /// diagonal step between two blocked orthogonal neighbours is refused (no corner cutting),
  /// consistent with the Moving AI rule.
  bool segmentIsFree(const Vec2& a, const Vec2& b) const;

  friend bool operator==(const OccupancyGrid& a, const OccupancyGrid& b) {
    return a.width_ == b.width_ && a.height_ == b.height_ && a.cells_ == b.cells_;  // revision ignored
  }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> cells_;
  std::uint64_t revision_ = 0;
};

}  // namespace fieldstar
