// fieldstar: World and the planner factory.
#include "fieldstar/world.hpp"

#include "fieldstar/planner.hpp"
#include "fieldstar/registry.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fieldstar {

World::World(OccupancyGrid grid, const FieldParams& field)
    : grid_(std::move(grid)), borderIsObstacle_(field.borderIsObstacle), minimumDistance_(field.minimumDistance) {}

const DistanceField& World::distance() const {
  if (!built_) {
    // The grid and the field alone (makePlanner checks the whole run first).
    MemoryEstimate need = estimateMemory(Algorithm::Apf, grid_.width(), grid_.height(), PlannerConfig{});
    need.history = 0;
    requireMemory(need, memoryLimitMB_, "the distance field of a " + sizeText() + " map");
    const auto t0 = std::chrono::steady_clock::now();
    distance_.build(grid_, borderIsObstacle_, minimumDistance_);  // reuses the buffers after an edit
    fieldBuildMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    built_ = true;
  }
  return distance_;
}

void World::setGrid(OccupancyGrid grid) {
  grid_ = std::move(grid);
  invalidate();
  // The stamps belong to the old map; a new map starts without dynamic obstacles.
  dynamic_ = false;
  discs_.clear();
  stamped_.clear();
  distance_.setDiscs(nullptr);
}

void World::setDynamicObstacles(std::vector<Disc> discs, double inflation, const std::vector<Cell>& keepFree) {
  if (!dynamic_) {
    planning_ = grid_;
    dynamic_ = true;
  }
  for (const Cell c : stamped_) planning_.setBlocked(c.x, c.y, grid_.blocked(c));
  stamped_.clear();
  discs_ = std::move(discs);
  distance_.setDiscs(discs_.empty() ? nullptr : &discs_);
  auto kept = [&](int x, int y) {
    for (const Cell c : keepFree)
      if (c.x == x && c.y == y) return true;
    return false;
  };
  for (const Disc& d : discs_) {
    const double reach = d.radius + std::max(inflation, 0.0);
    if (!(reach >= 0.0) || !std::isfinite(reach) || !d.centre.allFinite()) continue;
    if (!d.sweep.allFinite()) continue;
    const Vec2 lo = d.centre.cwiseMin(d.centre + d.sweep), hi = d.centre.cwiseMax(d.centre + d.sweep);  // a swept disc
    const int x0 = std::max(0, int(std::floor(std::max(lo.x() - reach, -1.0))));
    const int y0 = std::max(0, int(std::floor(std::max(lo.y() - reach, -1.0))));
    const int x1 = std::min(grid_.width() - 1, int(std::ceil(std::min(hi.x() + reach, double(grid_.width())))));
    const int y1 = std::min(grid_.height() - 1, int(std::ceil(std::min(hi.y() + reach, double(grid_.height())))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        if (planning_.blocked(x, y) || kept(x, y)) continue;
        if ((Vec2(x, y) - nearestCentre(d, Vec2(x, y))).squaredNorm() >= reach * reach) continue;
        planning_.setBlocked(x, y, true);
        stamped_.push_back(Cell{x, y});
      }
  }
}

void World::setFieldParams(const FieldParams& field) {
  if (field.borderIsObstacle == borderIsObstacle_ && field.minimumDistance == minimumDistance_) return;
  borderIsObstacle_ = field.borderIsObstacle;
  minimumDistance_ = field.minimumDistance;
  invalidate();
}

const OccupancyGrid& World::searchGrid(double radius, Inflation inflation) const {
  const OccupancyGrid& base = planningGrid();
  if (!(radius > 0.0)) return base;
  Inflated& cache = inflated_[inflation == Inflation::Centres ? 0 : 1];
  // A grid that is another object (setGrid) or was edited has another revision.
  if (!cache.built || cache.radius != radius || cache.revision != base.revision() || cache.grid.width() != base.width() ||
      cache.grid.height() != base.height()) {
    cache.grid.assign(inflateForRadius(base, radius, inflation));
    cache.radius = radius;
    cache.revision = base.revision();
    cache.built = true;
  }
  return cache.grid;
}

std::string World::sizeText() const { return std::to_string(grid_.width()) + "x" + std::to_string(grid_.height()); }

void World::requireMemoryFor(Algorithm algorithm, const PlannerConfig& config) const {
  requireMemory(estimateMemory(algorithm, grid_.width(), grid_.height(), config, !terrain_.empty()), memoryLimitMB_,
                std::string(algorithmName(algorithm)) + " on a " + sizeText() + " map");
}

void World::setCosts(CostMap terrain) {
  if (!terrain.empty()) {
    OccupancyGrid grid = grid_;
    blockWalls(grid, terrain);  // checks the size
    if (!(grid == grid_)) setGrid(std::move(grid));
  }
  terrain_ = std::move(terrain);
  combinedReady_ = false;
}

const CostMap* World::planningCosts(const PlannerConfig& config) const {
  const bool inflate = config.costs.inflationRadius > 0.0;
  if (terrain_.empty() && !inflate) return nullptr;
  const OccupancyGrid& grid = planningGrid();
  const CostParams& p = config.costs;
  const bool same = combinedReady_ && combinedGridRevision_ == grid.revision() &&
                    combinedTerrainRevision_ == terrain_.revision() && combinedRadius_ == config.footprint.radius &&
                    combinedParams_.inflationRadius == p.inflationRadius && combinedParams_.costScaling == p.costScaling &&
                    combinedParams_.maxCost == p.maxCost;
  if (!same) {
    combined_ = combineCosts(terrainCosts(), grid, inflate ? &distance() : nullptr, p, config.footprint.radius);
    combinedReady_ = true;
    combinedGridRevision_ = grid.revision();
    combinedTerrainRevision_ = terrain_.revision();
    combinedRadius_ = config.footprint.radius;
    combinedParams_ = p;
  }
  return &combined_;
}

std::unique_ptr<Planner> makePlanner(Algorithm algorithm, const World& world, const PlannerConfig& config) {
  const PlannerInfo* row = findPlanner(algorithm);
  if (row == nullptr)
    throw std::invalid_argument("makePlanner: no planner is registered for Algorithm value " + std::to_string(int(algorithm)));
  world.requireMemoryFor(algorithm, config);
  validate(config.footprint);
  const double radius = config.footprint.radius;
  // The row's factory takes the static map unless discs are stamped on it, inflated for the robot.
  PlannerConfig c = config;
  c.field = fieldParamsFor(config);
  std::unique_ptr<Planner> planner = row->make(world, c);
  auto cells = [&]() -> const OccupancyGrid& { return world.searchGrid(radius, Inflation::Cells); };
  if (planner != nullptr && radius > 0.0) planner->setFootprint(world.planningGrid(), radius);
  if (planner != nullptr) planner->setCosts(world.planningCosts(config));  // nullptr: uniform
  // The post-process of `shorten` (the hybrid shortens inside its run): its segments keep off
  // the whole cells a robot disc needs clear, as Theta*'s lines of sight do.
  const Shortening shortening = shorteningFor(config, algorithm);
  if (planner != nullptr && algorithm != Algorithm::Hybrid && shortening != Shortening::Off)
    planner->setShortening(shortening, ShortenContext{&world.workspace().graph(cells(), GraphParts::Bits), planner->costs(),
                                                      config.shorten.clearance});
  return planner;
}

std::optional<Algorithm> parseAlgorithm(std::string_view name) {
  if (const PlannerInfo* p = findPlanner(name)) return p->algorithm;
  return std::nullopt;
}

}  // namespace fieldstar
