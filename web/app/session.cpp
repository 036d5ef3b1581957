// fieldstar demo: the session (scene, world, planner, event clock).
#include "session.hpp"

#include "algorithms.hpp"
#include "timing.hpp"

#include <algorithm>

namespace fieldstar::app {

namespace {

bool sameField(const FieldParams& a, const FieldParams& b) {
  return a.attractiveGain == b.attractiveGain && a.attractiveDistance == b.attractiveDistance &&
         a.repulsiveGain == b.repulsiveGain && a.influenceDistance == b.influenceDistance &&
         a.minimumDistance == b.minimumDistance && a.borderIsObstacle == b.borderIsObstacle && a.costGain == b.costGain;
}
}  // namespace

Session::Session(Notices& notices, Scene scene, Algorithm algorithm) : notices_(notices), algorithm_(algorithm) {
  setScene(std::move(scene));
}

Session::~Session() = default;

void Session::notifyProblem(ProblemChange change) {
  for (SessionObserver* o : observers_) o->problemChanged(change);
}

void Session::notifyField() {
  for (SessionObserver* o : observers_) o->fieldChanged();
}

std::string Session::algorithmId() const {
  if (algorithm_ == Algorithm::Hybrid && scene_.config.fusion.mode == FusionMode::Paper) return "hybrid-paper";
  return std::string(algorithmName(algorithm_));
}

void Session::setScene(Scene scene, Algorithm algorithm) {
  algorithm_ = algorithm;
  setScene(std::move(scene));
}

void Session::setScene(Scene scene) {
  planner_.reset();
  // The old world stays until the observers have let go of planners made on it (compare rows).
  const std::unique_ptr<World> previous = std::move(world_);
  scene_ = std::move(scene);
  baseConfig_ = scene_.config;
  world_ = std::make_unique<World>(scene_.grid, scene_.config.field);
  world_->setMemoryLimitMB(kPageMemoryLimitMB);  // a run past the page's budget is refused (restart())
  if (!scene_.costs.empty()) world_->setCosts(scene_.costs);
  endsMoved_ = gridEdited_ = false;
  edits_ = 0;
  restart();
  notifyField();
  notifyProblem(ProblemChange::NewScene);
}

void Session::loadScene(const std::string& id) {
  try {
    const bool keepPaper = algorithm_ == Algorithm::Hybrid && scene_.config.fusion.mode == FusionMode::Paper;
    Scene s = app::loadScene(id);
    if (keepPaper) setParameterText(s.config, "mode", "paper");
    setScene(std::move(s));
    playing_ = true;
  } catch (const std::exception& e) {
    notices_.add("could not load " + id + ": " + e.what());
  }
}

void Session::selectAlgorithm(const std::string& id) {
  const AlgorithmEntry* a = findAlgorithm(id);
  if (a == nullptr) return;
  algorithm_ = a->algorithm;
  if (a->paperMode) {
    setParameterText(scene_.config, "mode", "paper");
  } else if (algorithm_ == Algorithm::Hybrid && scene_.config.fusion.mode == FusionMode::Paper) {
    // Back to robust: the robust additions the paper mode switched off come back.
    scene_.config.fusion.mode = FusionMode::Robust;
    scene_.config.modifiedApf.stallIterations = baseConfig_.modifiedApf.stallIterations > 0
                                                    ? baseConfig_.modifiedApf.stallIterations
                                                    : defaultModifiedApfParams().stallIterations;
  }
  restart();
  playing_ = true;
}

void Session::setQuery(Cell start, Cell goal, const PlannerConfig& config, Algorithm algorithm) {
  algorithm_ = algorithm;
  scene_.start = start;
  scene_.goal = goal;
  scene_.config = config;
  world_->setFieldParams(scene_.config.field);
  restart();
  notifyField();  // the goal or the gains may have changed
  notifyProblem(ProblemChange::Parameters);
}

void Session::setQuery(Cell start, Cell goal, const PlannerConfig& config, Algorithm algorithm, const OccupancyGrid& grid,
                       const CostMap& costs) {
  planner_.reset();  // it refers to the map and the cost layer being replaced
  if (!(grid == world_->grid())) {
    scene_.grid = grid;
    world_->setGrid(grid);
  }
  if (!(costs == scene_.costs)) {
    scene_.costs = costs;
    world_->setCosts(costs);
    ++edits_;
  }
  gridEdited_ = false;
  setQuery(start, goal, config, algorithm);
}

void Session::setConfig(const PlannerConfig& config) {
  const bool fieldChanged = !sameField(config.field, scene_.config.field);
  scene_.config = config;
  world_->setFieldParams(scene_.config.field);
  restart();
  playing_ = true;
  if (fieldChanged) notifyField();
  notifyProblem(ProblemChange::Parameters);
}

void Session::moveStart(Cell c) {
  scene_.start = c;
  endsMoved_ = true;
}

void Session::moveGoal(Cell c) {
  scene_.goal = c;
  endsMoved_ = true;
  notifyField();  // the attractive part is centred on the goal
}

void Session::setGrid(const OccupancyGrid& grid) {
  if (grid == world_->grid()) return;
  planner_.reset();  // it refers to the grid being replaced; applyEdits() makes the next one
  scene_.grid = grid;
  world_->setGrid(grid);
  ++edits_;
  gridEdited_ = true;
  notifyField();
}

void Session::setCosts(const CostMap& painted) {
  CostMap costs = terrainOrNone(painted);
  if (costs == scene_.costs) return;
  planner_.reset();  // it may refer to the cost layer being replaced
  scene_.costs = costs;
  world_->setCosts(std::move(costs));
  ++edits_;
  gridEdited_ = true;
}

void Session::applyEdits() {
  if (!endsMoved_ && !gridEdited_) return;
  const ProblemChange change = gridEdited_ ? ProblemChange::Grid : ProblemChange::Ends;
  endsMoved_ = gridEdited_ = false;
  restart();
  playing_ = true;  // live re-planning
  notifyProblem(change);
}

void Session::restart() {
  planner_.reset();
  try {
    validate(scene_.config);
    planner_ = makePlanner(algorithm_, *world_, scene_.config);
  } catch (const std::exception& e) {
    notices_.add(std::string("bad parameters, back to the scenario's: ") + e.what());
    scene_.config = baseConfig_;
    try {
      planner_ = makePlanner(algorithm_, *world_, scene_.config);
    } catch (const MemoryLimitError& tooBig) {  // the scenario's own run does not fit the page: A* does
      notices_.add(std::string(tooBig.what()) + "; showing A*");
      algorithm_ = Algorithm::AStar;
      planner_ = makePlanner(algorithm_, *world_, scene_.config);
    }
  }
  planner_->setEventSink(this);
  eventTimesMs_.clear();
  runPlannerMs_ = 0.0;
  for (SessionObserver* o : observers_) o->runRestarted();
  planner_->reset(query());
}

void Session::step(std::int64_t budget) {
  stepStart_ = Clock::now();
  inStep_ = true;
  planner_->step(std::max<std::int64_t>(budget, 1));
  inStep_ = false;
  runPlannerMs_ += msSince(stepStart_);
}

bool Session::aStarPhase() const { return planner_ != nullptr && planner_->inSearchPhase(); }

std::string Session::phaseName() const { return planner_ != nullptr ? std::string(planner_->phaseName()) : std::string(); }

void Session::onEvent(const Event& e) {
  for (SessionObserver* o : observers_) o->runEvent(e);
  if (isHighVolume(e.type)) return;
  eventTimesMs_.push_back(runPlannerMs_ + (inStep_ ? msSince(stepStart_) : 0.0));
}

std::string Session::firstAStarEnd() const { return std::string(fieldstar::firstAStarEnd(result())); }

}  // namespace fieldstar::app
