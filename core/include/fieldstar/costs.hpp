// fieldstar: terrain costs, a per-cell weight for the grid searches (the layered costmap of
// nav2 / ROS costmap_2d, reduced to one terrain layer and one inflation layer).
//
// A move between neighbouring cells costs its length (1 or sqrt 2) times the mean of the two
// cells' costs: the line integral of the piecewise-constant cost along the segment joining the
// centres (half of it runs in each cell). pathCost() integrates any polyline the same way, so
// a grid route's cost and the search's g agree. docs/algorithm.md ("Terrain costs") has more.
#pragma once

#include "fieldstar/config.hpp"
#include "fieldstar/grid.hpp"
#include "fieldstar/types.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fieldstar {

class DistanceField;

/// Costs per cell as fixed point: raw = cost * kScale, in 16 bits, so that the searches add
/// integers (exact sums and ties) and a cell costs 2 bytes. raw 0 marks a wall (grey 0).
class CostMap {
 public:
  static constexpr std::uint32_t kScale = 256;  ///< raw units per unit of cost
  static constexpr double kMinCost = 1.0;       ///< the cost of open ground (white)
  static constexpr double kMaxCost = 65535.0 / kScale;  ///< the largest representable cost (about 256)

  CostMap() = default;
  /// A width x height map with every cell at cost 1. Throws std::invalid_argument for
  /// non-positive sizes.
  CostMap(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t cellCount() const { return raw_.size(); }
  bool empty() const { return raw_.empty(); }
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width_) + std::size_t(x); }

  /// The cost of cell i as stored (a multiple of 1 / kScale); 0 for a wall.
  double cost(std::size_t i) const { return double(raw_[i]) / double(kScale); }
  double cost(int x, int y) const { return cost(index(x, y)); }
  bool wall(std::size_t i) const { return raw_[i] == 0; }
  std::uint16_t raw(std::size_t i) const { return raw_[i]; }
  const std::vector<std::uint16_t>& rawCells() const { return raw_; }
  /// Sets cell i to `cost` rounded to the nearest 1 / kScale. Throws std::invalid_argument
  /// unless kMinCost <= cost <= kMaxCost.
  void setCost(std::size_t i, double cost);
  void setWall(std::size_t i);
  /// Every cell with its centre in the inclusive rectangle gets `cost` (parts outside are ignored).
  void fillRect(int x0, int y0, int x1, int y1, double cost);
  /// The smallest raw cost of a non-wall cell (kScale when every cell is a wall): the heuristic's
  /// factor, which keeps it admissible.
  std::uint16_t minRaw() const;
  /// Changes with every edit (searches and caches compare it).
  std::uint64_t revision() const { return revision_; }

  /// The costs of a grey image (row-major, values 0..maxval): 0 is a wall, v >= 1 costs maxval / v
  /// (white 1, mid-grey about 2, the darkest grey maxval).
  static CostMap fromGrey(int width, int height, const std::vector<std::uint16_t>& grey, unsigned maxval);

  friend bool operator==(const CostMap& a, const CostMap& b) {
    return a.width_ == b.width_ && a.height_ == b.height_ && a.raw_ == b.raw_;
  }

  /// Memory of one cost layer [bytes per cell].
  static constexpr std::size_t bytesPerCell() { return sizeof(std::uint16_t); }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint16_t> raw_;
  std::uint64_t revision_ = 0;
  mutable std::uint64_t minRevision_ = ~std::uint64_t(0);
  mutable std::uint16_t minRaw_ = 0;
};

/// Round `cost` to the stored fixed point (see CostMap).
std::uint16_t quantizeCost(double cost);

/// The nav2 inflation layer's cost at distance d from the nearest obstacle surface [cells]:
/// 1 + (maxCost - 1) * exp(-scaling * (d - radius)) for d < inflationRadius, clamped to maxCost
/// (so a cell within the robot radius costs maxCost, never more); 1 at d >= inflationRadius.
/// Larger `scaling` never raises it.
double inflationCost(double d, const CostParams& params, double robotRadius);

/// The cost layer the searches use: the larger of the terrain cost (nullptr: 1 everywhere) and
/// the inflation cost from `distance` (rho: cell centre to obstacle surface). Cells blocked in
/// `grid` keep raw 0. Throws std::invalid_argument when the sizes differ.
CostMap combineCosts(const CostMap* terrain, const OccupancyGrid& grid, const DistanceField* distance,
                     const CostParams& params, double robotRadius);

/// Marks every wall of `costs` blocked in `grid` (same size, else std::invalid_argument).
void blockWalls(OccupancyGrid& grid, const CostMap& costs);

/// The line integral of the cell costs along the polyline (cell (x, y) is the unit square around
/// (x, y)); without costs, its length [cost x cells]. Walls and cells outside count as cost 1
/// (a valid path never enters them).
double pathCost(const std::vector<Vec2>& path, const CostMap* costs);
/// pathCost of the one segment a-b [cost x cells].
double segmentCost(const Vec2& a, const Vec2& b, const CostMap* costs);

}  // namespace fieldstar
