// fieldstar: a map with its distance field, and a factory for every planner on it.
#pragma once

#include "fieldstar/clearance.hpp"
#include "fieldstar/config.hpp"
#include "fieldstar/costs.hpp"
#include "fieldstar/field.hpp"
#include "fieldstar/grid.hpp"
#include "fieldstar/memory.hpp"
#include "fieldstar/planner.hpp"
#include "fieldstar/search_space.hpp"

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fieldstar {

/// Owns the grid and the per-map distance field, built on first use (A* and Theta* never need it,
/// which saves 12 bytes per cell) and then reused by every query.
class World {
 public:
  explicit World(OccupancyGrid grid, const FieldParams& field = defaultFieldParams());
  const OccupancyGrid& grid() const { return grid_; }
  /// The distance field; builds it the first time it is asked for.
  const DistanceField& distance() const;
  bool hasDistanceField() const { return built_; }
  /// Replaces the grid and rebuilds the distance field (the demo's paint brush).
  void setGrid(OccupancyGrid grid);
  /// Rebuilds the distance field if the border / minimum-distance settings changed.
  void setFieldParams(const FieldParams& field);
  /// Moving obstacles where they are now (Simulation): the field repels from `discs` analytically
  /// (DistanceField::setDiscs, no rebuild) and planningGrid() marks every cell whose centre lies
  /// within a disc's radius + `inflation` (of its swept segment, Disc::sweep) as blocked, except the `keepFree` cells (a query's
  /// start and goal stay valid). grid() stays the static map. Planners made after the first call search planningGrid(); each call
  /// edits it in place (its revision moves on, so searches refresh).
  void setDynamicObstacles(std::vector<Disc> discs, double inflation, const std::vector<Cell>& keepFree);
  const std::vector<Disc>& dynamicObstacles() const { return discs_; }
  /// The grid the planners search: grid() plus the stamped discs once setDynamicObstacles was called.
  const OccupancyGrid& planningGrid() const { return dynamic_ ? planning_ : grid_; }

  /// Terrain costs (fieldstar/costs.hpp), same size as the grid (else std::invalid_argument): their
  /// walls become blocked cells of grid(); an empty CostMap removes the terrain (its walls stay).
  void setCosts(CostMap terrain);
  const CostMap* terrainCosts() const { return terrain_.empty() ? nullptr : &terrain_; }
  /// The cost layer the planners get from makePlanner: terrain and inflation (config.costs,
  /// config.footprint.radius) combined by combineCosts, built on first use and cached until the
  /// map, the terrain or those parameters change; nullptr when there is neither terrain nor
  /// inflation (the uniform searches run unchanged).
  const CostMap* planningCosts(const PlannerConfig& config) const;
  /// The grid a planner for a robot disc of `radius` searches: planningGrid() inflated for it
  /// (inflateForRadius, clearance.hpp); planningGrid() itself for radius 0. Cached per inflation
  /// kind until the radius or the grid changes.
  const OccupancyGrid& searchGrid(double radius, Inflation inflation) const;

  /// Time the last distance-field build took [ms]; 0 while no field has been needed.
  double fieldBuildMs() const { return fieldBuildMs_; }

  /// Memory budget of a run on this world [MB] (0: none; default kDefaultMemoryLimitMB).
  /// makePlanner() and distance() refuse a run whose estimate (memory.hpp) exceeds it with
  /// MemoryLimitError, before allocating the field or the search.
  void setMemoryLimitMB(double limitMB) { memoryLimitMB_ = limitMB; }
  double memoryLimitMB() const { return memoryLimitMB_; }
  /// Throws MemoryLimitError when `algorithm` with `config` would need more than the budget.
  void requireMemoryFor(Algorithm algorithm, const PlannerConfig& config) const;

  /// The grid searches' arrays of this world (search_space.hpp): the planners makePlanner makes
  /// borrow them, so a planner made per query allocates nothing per cell. Thread-safe.
  SearchWorkspace& workspace() const { return workspace_; }

 private:
  void invalidate() { built_ = false; }
  std::string sizeText() const;  // "WxH"
  OccupancyGrid grid_;
  bool borderIsObstacle_;
  double minimumDistance_;
  double memoryLimitMB_ = kDefaultMemoryLimitMB;
  // Lazily built cache of a pure function of the members above: mutable by design.
  mutable DistanceField distance_;
  mutable bool built_ = false;
  mutable double fieldBuildMs_ = 0.0;
  // Dynamic obstacles: the discs the field sees, the planners' grid and the cells stamped on it.
  bool dynamic_ = false;
  std::vector<Disc> discs_;
  OccupancyGrid planning_;
  std::vector<Cell> stamped_;
  // Costs: the terrain, and the cached combined layer with what it was built from.
  CostMap terrain_;
  mutable CostMap combined_;
  mutable bool combinedReady_ = false;
  mutable CostParams combinedParams_;
  mutable double combinedRadius_ = 0.0;
  mutable std::uint64_t combinedGridRevision_ = 0;
  mutable std::uint64_t combinedTerrainRevision_ = 0;
  // searchGrid()'s cache, one per Inflation: a pure function of planningGrid() and the radius.
  struct Inflated {
    double radius = 0.0;
    std::uint64_t revision = 0;  ///< planningGrid()'s revision it was built from
    bool built = false;
    OccupancyGrid grid;
  };
  mutable Inflated inflated_[2];
  // The searches' graphs of the grids above and the records lent to planners (which must not
  // outlive the world).
  mutable SearchWorkspace workspace_;
};

/// A planner of the given kind on `world` (which must outlive it). Algorithm::ModifiedAStar
/// needs a field: its goal is set on reset from the query. Throws MemoryLimitError (before
/// allocating) when the run would exceed the world's memory budget.
std::unique_ptr<Planner> makePlanner(Algorithm algorithm, const World& world, const PlannerConfig& config);

/// "astar", "apf", "modified-apf", "hybrid", "theta", "jps" (and "modified-astar"); nullopt otherwise.
std::optional<Algorithm> parseAlgorithm(std::string_view name);

}  // namespace fieldstar
