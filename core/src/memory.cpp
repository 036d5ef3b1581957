// fieldstar: the memory estimate of a run (see docs/robustness.md, "Memory budget").
#include "fieldstar/memory.hpp"

#include "fieldstar/astar.hpp"
#include "fieldstar/registry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace fieldstar {

namespace {

constexpr double kGridBytes = 1.0;   // OccupancyGrid: one byte per cell
constexpr double kFieldBytes = 4.0;  // DistanceField: rho as a float (gradients are taken from it)
// A shortest path visits a cell at most once and, with no shortcut through a neighbour, at most
// about every other cell of the map (a serpentine of one-cell corridors and walls).
constexpr double kPathCellsPerCell = 0.5;

// The registry row's terms (fieldstar/registry.hpp); an unregistered planner adds nothing.
PlannerMemory memoryOf(Algorithm a) {
  const PlannerInfo* p = findPlanner(a);
  return p != nullptr ? p->memory : PlannerMemory{false, 0.0, 0.0, 0.0, 0.0, 0.0, false};
}

// The graphs' bit rows and columns: about 2 bits a cell (SearchGraph::bitsBytes is exact).
constexpr double kBitsBytesPerCell = 0.25;
// A line-of-sight graph beside the search's (Lazy Theta*): its moves, bits and box sums.
constexpr double kSightGraphBytesPerCell =
    double(SearchGraph::bytesPerCell()) + kBitsBytesPerCell + double(SearchGraph::sightBytesPerCell());

double searchBytesPerCell(const PlannerMemory& m) {
  return m.searches * double(GridSearch::bytesPerCell()) + m.extraBytesPerCell + kBitsBytesPerCell +
         (m.lineOfSight ? kSightGraphBytesPerCell : 0.0);
}

// The graphs' per-cell terms made exact for the map's shape: each line of bits is padded to whole
// words and a guard word each side, and the sums have a row and a column more than the map [bytes].
double graphShapeBytes(const PlannerMemory& m, double width, double height) {
  const double cells = width * height;
  const double bits = SearchGraph::bitsBytes(width, height) - kBitsBytesPerCell * cells;
  if (!m.lineOfSight) return bits;
  return 2.0 * bits + SearchGraph::sightBytes(width, height) - double(SearchGraph::sightBytesPerCell()) * cells;
}

std::uint64_t saturate(double bytes) {
  if (!(bytes < 1.8e19)) return std::numeric_limits<std::uint64_t>::max();
  return std::uint64_t(std::ceil(bytes));
}

// A part in MB for the message: "<1" for the small ones (rounding those up would overstate them).
std::string mb(std::uint64_t bytes) { return bytes < (1u << 20) ? std::string("<1") : std::to_string(megabytesRoundedUp(bytes)); }

}  // namespace

std::uint64_t megabytesRoundedUp(std::uint64_t bytes) {
  constexpr std::uint64_t kMiB = 1u << 20;
  return bytes / kMiB + (bytes % kMiB != 0 ? 1 : 0);
}

double memoryBytesPerCell(Algorithm a) {
  const PlannerMemory m = memoryOf(a);
  double b = kGridBytes;
  if (m.field) b += kFieldBytes;
  if (m.searches > 0.0) b += searchBytesPerCell(m) + kPathCellsPerCell * m.bytesPerRoutePoint;
  return b;
}

MemoryEstimate estimateMemory(Algorithm a, long long width, long long height, const PlannerConfig& config, bool terrain) {
  const PlannerMemory m = memoryOf(a);
  const double cells = double(std::max(0LL, width)) * double(std::max(0LL, height));
  MemoryEstimate e;
  // A robot radius adds the inflated grids (centres, cells: 1 byte each), the distance transform
  // they are built from (4 bytes, while building) and the copy made on the way (1 byte).
  const double inflation = config.footprint.radius > 0.0 ? 7.0 : 0.0;
  e.grid = saturate(cells * (kGridBytes + inflation));
  if (m.field) e.field = saturate(cells * kFieldBytes);
  const bool inflate = config.costs.inflationRadius > 0.0;
  if (inflate) e.field = saturate(cells * kFieldBytes);  // the inflation cost reads rho
  if (terrain || inflate)
    e.costs = saturate(cells * (double(CostMap::bytesPerCell()) * (terrain ? 2.0 : 1.0) +
                                m.searches * double(GridSearch::costedBytesPerCell())));
  if (m.searches > 0.0) {
    e.search =
        saturate(cells * searchBytesPerCell(m) + graphShapeBytes(m, double(std::max(0LL, width)), double(std::max(0LL, height))));
    e.path = saturate(cells * kPathCellsPerCell * m.bytesPerRoutePoint);
  }
  // The APF history at the iteration bound: the row's runs (one per handoff more for the hybrid).
  const double steps = double(config.apf.maxIterations) + 2.0;
  const double runs = m.historyPerHandoff ? double(config.fusion.maxHandoffs) + m.historyRuns : m.historyRuns;
  if (m.historyBytesPerStep > 0.0) e.history = saturate(runs * steps * m.historyBytesPerStep);
  return e;
}

std::uint64_t MemoryEstimate::total() const {
  std::uint64_t sum = 0;
  for (std::uint64_t part : {grid, field, search, path, history, costs})
    sum = part > std::numeric_limits<std::uint64_t>::max() - sum ? std::numeric_limits<std::uint64_t>::max() : sum + part;
  return sum;
}

std::string MemoryEstimate::describe(double limitMB) const {
  char limit[32];
  std::snprintf(limit, sizeof limit, "%g", limitMB);
  std::string s = "needs " + std::to_string(megabytesRoundedUp(total())) + " MB, limit " + limit + " MB (grid " + mb(grid);
  if (field) s += ", distance field " + mb(field);
  if (search) s += ", search " + mb(search);
  if (path) s += ", path " + mb(path);
  if (history) s += ", APF history " + mb(history);
  if (costs) s += ", costs " + mb(costs);
  return s + ")";
}

void requireMemory(const MemoryEstimate& estimate, double limitMB, const std::string& what) {
  if (!(limitMB > 0.0)) return;
  const double limitBytes = limitMB * double(1u << 20);
  if (double(estimate.total()) <= limitBytes) return;
  throw MemoryLimitError(estimate.total(), limitMB, what + " " + estimate.describe(limitMB));
}

}  // namespace fieldstar
