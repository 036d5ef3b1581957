// fieldstar: the memory estimate of a run (see docs/robustness.md, "Memory budget").
#include "fieldstar/memory.hpp"

#include "fieldstar/astar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace fieldstar {

namespace {

constexpr double kGridBytes = 1.0;         // OccupancyGrid: one byte per cell
constexpr double kFieldBytes = 4.0;        // DistanceField: rho as a float (gradients are taken from it)
constexpr double kPointBytes = sizeof(Vec2);
constexpr double kCellBytes = sizeof(Cell);
// A shortest path visits a cell at most once and, with no shortcut through a neighbour, at most
// about every other cell of the map (a serpentine of one-cell corridors and walls).
constexpr double kPathCellsPerCell = 0.5;

// The hybrid's basin labels (BasinMap: sink and stamp per cell, and a walk scratch that can hold
// every cell of one descent).
constexpr double kBasinBytes = 3 * 4.0;

bool needsField(Algorithm a) { return a != Algorithm::AStar && a != Algorithm::ThetaStar && a != Algorithm::Jps; }
bool needsSearch(Algorithm a) { return a != Algorithm::Apf && a != Algorithm::ModifiedApf; }
// The hybrid runs two searches over the grid: the escapes (modified A*) and the A* hedge.
double searchesOf(Algorithm a) { return a == Algorithm::Hybrid ? 2.0 : needsSearch(a) ? 1.0 : 0.0; }
double searchBytesPerCell(Algorithm a) {
  return searchesOf(a) * double(GridSearch::bytesPerCell()) + (a == Algorithm::Hybrid ? kBasinBytes : 0.0);
}

// Bytes kept per route point: A*/Theta*: the cell route and the path; modified A*: also its own
// route copy and border candidates; the hybrid: also the manager's path, the hedge's route (cells
// and points) and the shortened copy.
double bytesPerRoutePoint(Algorithm a) {
  switch (a) {
    case Algorithm::AStar:
    case Algorithm::ThetaStar:
    case Algorithm::Jps: return kCellBytes + kPointBytes;
    case Algorithm::ModifiedAStar: return kCellBytes + 2 * kPointBytes + sizeof(int);
    case Algorithm::Hybrid: return 2 * kCellBytes + 5 * kPointBytes + sizeof(int);
    default: return 0.0;
  }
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
  double b = kGridBytes;
  if (needsField(a)) b += kFieldBytes;
  if (needsSearch(a)) b += searchBytesPerCell(a) + kPathCellsPerCell * bytesPerRoutePoint(a);
  return b;
}

MemoryEstimate estimateMemory(Algorithm a, long long width, long long height, const PlannerConfig& config, bool terrain) {
  const double cells = double(std::max(0LL, width)) * double(std::max(0LL, height));
  MemoryEstimate e;
  // A robot radius adds the inflated grids (centres, cells: 1 byte each), the distance transform
  // they are built from (4 bytes, while building) and the copy made on the way (1 byte).
  const double inflation = config.footprint.radius > 0.0 ? 7.0 : 0.0;
  e.grid = saturate(cells * (kGridBytes + inflation));
  // Shortening (every planner may) reads the distance field's clearance.
  if (needsField(a) || shorteningFor(config, a) != Shortening::Off) e.field = saturate(cells * kFieldBytes);
  const bool inflate = config.costs.inflationRadius > 0.0;
  if (inflate) e.field = saturate(cells * kFieldBytes);  // the inflation cost reads rho
  if (terrain || inflate)
    e.costs = saturate(cells * (double(CostMap::bytesPerCell()) * (terrain ? 2.0 : 1.0) +
                                searchesOf(a) * double(GridSearch::costedBytesPerCell())));
  if (needsSearch(a)) {
    e.search = saturate(cells * searchBytesPerCell(a));
    e.path = saturate(cells * kPathCellsPerCell * bytesPerRoutePoint(a));
  }
  // APF history: one point per step; modified APF also keeps an oscillation event per step.
  const double steps = double(config.apf.maxIterations) + 2.0;
  switch (a) {
    case Algorithm::Apf: e.history = saturate(steps * kPointBytes); break;
    case Algorithm::ModifiedApf: e.history = saturate(steps * (kPointBytes + sizeof(Event))); break;
    case Algorithm::Hybrid:
      // The manager keeps every APF run it accepts (at most one per handoff, plus the first),
      // and the main, stretch and probe planners hold one run each.
      e.history = saturate((double(config.fusion.maxHandoffs) + 4.0) * steps * (kPointBytes + sizeof(Event)));
      break;
    default: break;
  }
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
