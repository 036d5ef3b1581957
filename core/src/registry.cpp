// fieldstar: the planner registry's table (fieldstar/registry.hpp).
#include "fieldstar/registry.hpp"

#include "fieldstar/apf.hpp"
#include "fieldstar/astar.hpp"
#include "fieldstar/fusion.hpp"
#include "fieldstar/jps.hpp"
#include "fieldstar/modified_astar.hpp"
#include "fieldstar/world.hpp"

#include <stdexcept>
#include <string>

namespace fieldstar {

namespace {

// The memory terms [bytes]: a route cell, a route point, an APF step's event.
constexpr double kCellBytes = sizeof(Cell);
constexpr double kPointBytes = sizeof(Vec2);
constexpr double kEventBytes = sizeof(Event);
// The hybrid's basin labels (BasinMap: sink and stamp per cell, and a walk scratch that can hold
// every cell of one descent).
constexpr double kBasinBytes = 3 * 4.0;

// The grids of a planner on `world`: over cell centres for the searches along centres, over
// whole cells for the planners whose points lie anywhere (makePlanner's config has the field set).
const OccupancyGrid& centres(const World& world, const PlannerConfig& c) {
  return world.searchGrid(c.footprint.radius, Inflation::Centres);
}
const OccupancyGrid& cells(const World& world, const PlannerConfig& c) {
  return world.searchGrid(c.footprint.radius, Inflation::Cells);
}

std::unique_ptr<Planner> makeAStar(const World& w, const PlannerConfig& c) {
  return std::make_unique<AStarPlanner>(centres(w, c), c.astar, &w.workspace());
}
std::unique_ptr<Planner> makeJps(const World& w, const PlannerConfig& c) {
  return std::make_unique<JpsPlanner>(centres(w, c), c.astar, &w.workspace());
}
std::unique_ptr<Planner> makeTheta(const World& w, const PlannerConfig& c) {
  auto theta = std::make_unique<ThetaStarPlanner>(centres(w, c), c.astar, &w.workspace());
  theta->setLineOfSightGrid(cells(w, c));  // a line between two clear centres may pass nearer a corner
  return theta;
}
std::unique_ptr<Planner> makeApf(const World& w, const PlannerConfig& c) {
  return std::make_unique<TraditionalApfPlanner>(cells(w, c), w.distance(), c.field, c.apf);
}
std::unique_ptr<Planner> makeModifiedApf(const World& w, const PlannerConfig& c) {
  return std::make_unique<ModifiedApfPlanner>(cells(w, c), w.distance(), c.field, c.apf, c.modifiedApf);
}
std::unique_ptr<Planner> makeModifiedAStar(const World& w, const PlannerConfig& c) {
  // On its own it plans to the goal and marks the border; the fusion's stretch stops there.
  auto planner =
      std::make_unique<ModifiedAStarPlanner>(cells(w, c), w.distance(), c.field, c.astar, c.modifiedAStar, &w.workspace());
  planner->setStopAtBorder(false);
  return planner;
}
std::unique_ptr<Planner> makeHybrid(const World& w, const PlannerConfig& c) {
  // The field parts on whole cells, the hedge A* on centres (it then reaches where A* does).
  const OccupancyGrid* hedge = c.footprint.radius > 0.0 ? &centres(w, c) : nullptr;
  return std::make_unique<FusionPlanner>(cells(w, c), w.distance(), c, hedge, &w.workspace());
}

// Bytes kept per route point: A*/JPS/Theta*: the cell route and the path; modified A*: also its
// own route copy and border candidates; the hybrid: also the manager's path, the hedge's route
// (cells and points) and the shortened copy. APF history: one point per step; modified APF also
// keeps an oscillation event per step; the hybrid keeps every APF run it accepts (at most one per
// handoff, plus the first), and its main, stretch and probe planners hold one run each.
constexpr PlannerMemory kSearchMemory{false, 1.0, 0.0, kCellBytes + kPointBytes, 0.0, 1.0, false};
// Lazy Theta* also keeps a line-of-sight graph (the grid of whole cells when a robot radius is set).
constexpr PlannerMemory kThetaMemory{false, 1.0, 0.0, kCellBytes + kPointBytes, 0.0, 1.0, false, true};
constexpr PlannerMemory kApfMemory{true, 0.0, 0.0, 0.0, kPointBytes, 1.0, false};
constexpr PlannerMemory kModifiedApfMemory{true, 0.0, 0.0, 0.0, kPointBytes + kEventBytes, 1.0, false};
constexpr PlannerMemory kModifiedAStarMemory{true, 1.0, 0.0, kCellBytes + 2 * kPointBytes + sizeof(int), 0.0, 1.0, false};
constexpr PlannerMemory kHybridMemory{
    true, 2.0, kBasinBytes, 2 * kCellBytes + 5 * kPointBytes + sizeof(int), kPointBytes + kEventBytes, 4.0, true};

// The built-in planners, in the order users see them (fieldstar.algorithms() in Python).
std::vector<PlannerInfo>& table() {
  // algorithm, id, label, segment, colour, searches, has phases, listed, memory, factory
  static std::vector<PlannerInfo> rows = {
      {Algorithm::AStar, "astar", "A*", "astar", palette::astarPath, true, false, true, kSearchMemory, &makeAStar},
      {Algorithm::Jps, "jps", "JPS", "jps", palette::astarPath, true, false, true, kSearchMemory, &makeJps},
      {Algorithm::ThetaStar, "theta", "Theta*", "theta", palette::thetaPath, true, false, true, kThetaMemory, &makeTheta},
      {Algorithm::Apf, "apf", "traditional APF", "apf", palette::apfPath, false, false, true, kApfMemory, &makeApf},
      {Algorithm::ModifiedApf, "modified-apf", "modified APF", "apf", palette::apfPath, false, false, true, kModifiedApfMemory,
       &makeModifiedApf},
      // The hybrid's escape search on its own: accepted by --algo and the API, not offered in lists.
      {Algorithm::ModifiedAStar, "modified-astar", "modified A*", "astar", palette::astarPath, true, false, false,
       kModifiedAStarMemory, &makeModifiedAStar},
      {Algorithm::Hybrid, "hybrid", "hybrid", "hybrid", palette::apfPath, false, true, true, kHybridMemory, &makeHybrid},
  };
  return rows;
}

}  // namespace

const std::vector<PlannerInfo>& planners() { return table(); }

const PlannerInfo* findPlanner(Algorithm a) {
  for (const PlannerInfo& p : table())
    if (p.algorithm == a) return &p;
  return nullptr;
}

const PlannerInfo* findPlanner(std::string_view id) {
  for (const PlannerInfo& p : table())
    if (p.id == id) return &p;
  return nullptr;
}

void registerPlanner(const PlannerInfo& row) {
  if (row.id.empty()) throw std::invalid_argument("registerPlanner: the planner has no id");
  if (row.make == nullptr) throw std::invalid_argument("registerPlanner: planner '" + std::string(row.id) + "' has no factory");
  if (findPlanner(row.id) != nullptr)
    throw std::invalid_argument("registerPlanner: the id '" + std::string(row.id) + "' is taken");
  if (findPlanner(row.algorithm) != nullptr)
    throw std::invalid_argument("registerPlanner: Algorithm value " + std::to_string(int(row.algorithm)) + " is taken");
  table().push_back(row);
}

std::string plannerIdList(bool all, std::string_view separator) {
  std::string out;
  for (const PlannerInfo& p : table()) {
    if (!p.listed && !all) continue;
    if (!out.empty()) out += separator;
    out += p.id;
  }
  return out;
}

}  // namespace fieldstar
