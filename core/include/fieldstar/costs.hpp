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

/// Costs per cell, exact in double (a grey g of maxval costs exactly maxval / g), so that
/// pathCost and the costed searches use the documented formula itself. Beside each cost the map
/// keeps it rounded to 1 / kScale in 16 bits ("raw"): the page's permalink and drawing encode
/// costs that way. raw 0 (and cost 0) marks a wall (grey 0).
class CostMap {
 public:
  static constexpr std::uint32_t kScale = 256;          ///< raw units per unit of cost
  static constexpr double kMinCost = 1.0;               ///< the cost of open ground (white)
  static constexpr double kMaxCost = 65535.0 / kScale;  ///< the largest cost (about 256; raw fits 16 bits)

  CostMap() = default;
  /// A width x height map with every cell at cost 1. Throws std::invalid_argument for
  /// non-positive sizes.
  CostMap(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t cellCount() const { return cost_.size(); }
  bool empty() const { return cost_.empty(); }
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width_) + std::size_t(x); }

  /// The exact cost of cell i; 0 for a wall.
  double cost(std::size_t i) const { return cost_[i]; }
  double cost(int x, int y) const { return cost(index(x, y)); }
  const std::vector<double>& costCells() const { return cost_; }
  bool wall(std::size_t i) const { return raw_[i] == 0; }
  /// The cost of cell i rounded to the nearest 1 / kScale (the permalink's encoding).
  std::uint16_t raw(std::size_t i) const { return raw_[i]; }
  const std::vector<std::uint16_t>& rawCells() const { return raw_; }
  /// Sets cell i to exactly `cost`. Throws std::invalid_argument unless kMinCost <= cost <= kMaxCost.
  void setCost(std::size_t i, double cost);
  void setWall(std::size_t i);
  /// Every cell with its centre in the inclusive rectangle gets `cost` (parts outside are ignored).
  void fillRect(int x0, int y0, int x1, int y1, double cost);
  /// Every cell with its centre within `halfWidth` of the segment a-b [cells] gets `cost` (the
  /// demo's cost brush; the same cells as OccupancyGrid::fillSegment). Range as setCost.
  void fillSegment(const Vec2& a, const Vec2& b, double halfWidth, double cost);
  /// The smallest exact cost of a non-wall cell (1 when every cell is a wall): the costed
  /// heuristic's factor, which keeps it admissible.
  double minCost() const;
  /// Changes with every edit (searches and caches compare it).
  std::uint64_t revision() const { return revision_; }

  /// The costs of a grey image (row-major, values 0..maxval): 0 is a wall, v >= 1 costs maxval / v
  /// (white 1, mid-grey about 2, the darkest grey maxval).
  static CostMap fromGrey(int width, int height, const std::vector<std::uint16_t>& grey, unsigned maxval);

  friend bool operator==(const CostMap& a, const CostMap& b) {
    return a.width_ == b.width_ && a.height_ == b.height_ && a.cost_ == b.cost_;
  }

  /// Memory of one cost layer [bytes per cell]: the exact cost and its 16-bit rounding.
  static constexpr std::size_t bytesPerCell() { return sizeof(double) + sizeof(std::uint16_t); }

 private:
  int width_ = 0;
  int height_ = 0;
  void put(std::size_t i, double cost);  // cost and raw together (cost 0: a wall)
  std::vector<double> cost_;
  std::vector<std::uint16_t> raw_;
  std::uint64_t revision_ = 0;
  mutable std::uint64_t minRevision_ = ~std::uint64_t(0);
  mutable double minCost_ = 1.0;
};

/// `cost` rounded to the nearest 1 / CostMap::kScale (CostMap::raw); throws std::invalid_argument
/// unless kMinCost <= cost <= kMaxCost.
std::uint16_t quantizeCost(double cost);

/// The nav2 inflation layer's cost at distance d from the nearest obstacle surface [cells]:
/// 1 + (maxCost - 1) * exp(-scaling * (d - radius)) for d < inflationRadius, clamped to maxCost
/// (so a cell within the robot radius costs maxCost, never more); 1 at d >= inflationRadius.
/// Larger `scaling` never raises it.
double inflationCost(double d, const CostParams& params, double robotRadius);

/// The cost layer the searches use: the larger of the terrain cost (nullptr: 1 everywhere) and
/// the inflation cost from `distance` (rho: cell centre to obstacle surface). Cells blocked in
/// `grid` keep raw 0. Throws std::invalid_argument when the sizes differ.
CostMap combineCosts(const CostMap* terrain, const OccupancyGrid& grid, const DistanceField* distance, const CostParams& params,
                     double robotRadius);

/// Marks every wall of `costs` blocked in `grid` (same size, else std::invalid_argument).
void blockWalls(OccupancyGrid& grid, const CostMap& costs);

/// The line integral of the cell costs along the polyline (cell (x, y) is the unit square around
/// (x, y)); without costs, its length [cost x cells]. Walls and cells outside count as cost 1
/// (a valid path never enters them).
double pathCost(const std::vector<Vec2>& path, const CostMap* costs);
/// pathCost of the one segment a-b [cost x cells].
double segmentCost(const Vec2& a, const Vec2& b, const CostMap* costs);

}  // namespace fieldstar
