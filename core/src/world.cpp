// fieldstar: World and the planner factory.
#include "fieldstar/world.hpp"

#include "fieldstar/apf.hpp"
#include "fieldstar/astar.hpp"
#include "fieldstar/fusion.hpp"
#include "fieldstar/jps.hpp"
#include "fieldstar/modified_astar.hpp"

#include <chrono>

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
}

void World::setFieldParams(const FieldParams& field) {
  if (field.borderIsObstacle == borderIsObstacle_ && field.minimumDistance == minimumDistance_) return;
  borderIsObstacle_ = field.borderIsObstacle;
  minimumDistance_ = field.minimumDistance;
  invalidate();
}

std::string World::sizeText() const { return std::to_string(grid_.width()) + "x" + std::to_string(grid_.height()); }

void World::requireMemoryFor(Algorithm algorithm, const PlannerConfig& config) const {
  requireMemory(estimateMemory(algorithm, grid_.width(), grid_.height(), config), memoryLimitMB_,
                std::string(algorithmName(algorithm)) + " on a " + sizeText() + " map");
}

std::unique_ptr<Planner> makePlanner(Algorithm algorithm, const World& world, const PlannerConfig& config) {
  world.requireMemoryFor(algorithm, config);
  switch (algorithm) {
    case Algorithm::AStar: return std::make_unique<AStarPlanner>(world.grid(), config.astar);
    case Algorithm::ThetaStar: return std::make_unique<ThetaStarPlanner>(world.grid(), config.astar);
    case Algorithm::Jps: return std::make_unique<JpsPlanner>(world.grid(), config.astar);
    case Algorithm::Apf: return std::make_unique<TraditionalApfPlanner>(world.grid(), world.distance(), config.field, config.apf);
    case Algorithm::ModifiedApf:
      return std::make_unique<ModifiedApfPlanner>(world.grid(), world.distance(), config.field, config.apf,
                                                  config.modifiedApf);
    case Algorithm::ModifiedAStar:
      return std::make_unique<ModifiedAStarPlanner>(world.grid(), world.distance(), config.field, config.astar,
                                                    config.modifiedAStar);
    case Algorithm::Hybrid: return std::make_unique<FusionPlanner>(world.grid(), world.distance(), config);
  }
  return nullptr;
}

std::optional<Algorithm> parseAlgorithm(std::string_view name) {
  for (Algorithm a : {Algorithm::AStar, Algorithm::Apf, Algorithm::ModifiedApf, Algorithm::ModifiedAStar,
                      Algorithm::Hybrid, Algorithm::ThetaStar, Algorithm::Jps})
    if (algorithmName(a) == name) return a;
  return std::nullopt;
}

}  // namespace fieldstar
