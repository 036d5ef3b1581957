// fieldstar: Simulation, a robot driving the plan among moving discs (see simulation.hpp and
// docs/algorithm.md, "Moving obstacles").
#include "fieldstar/simulation.hpp"

#include "fieldstar/astar.hpp"
#include "fieldstar/clearance.hpp"
#include "fieldstar/dstar_lite.hpp"
#include "fieldstar/field.hpp"
#include "fieldstar/memory.hpp"
#include "fieldstar/space_time.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <stdexcept>
#include <string>

namespace fieldstar {

namespace {
// Overlap below this is rounding, not a collision [cells].
constexpr double kOverlapTolerance = 1e-9;
// The exact static clearance looks this many rings of cells around the robot; further away it
// reports this distance as a lower bound [cells].
constexpr int kClearanceRings = 64;
// Spacing of the samples of the path ahead in the blocked test [cells].
constexpr double kLookAheadSpacing = 0.25;
// Most ticks a run may have (trajectory memory: 24 bytes a tick).
constexpr double kMaxTicks = 2e6;
// The plan may start this many cells from the robot's cell when that one is not free.
constexpr int kPlanStartReach = 3;
// Spacing of the samples of a step-aside ray [cells].
constexpr double kRaySpacing = 0.5;
// The speeds along the plan a tick tries, as fractions of the robot's, fastest first.
constexpr double kPlanSpeeds[] = {1.0, 0.75, 0.5, 0.25};
// Headings of the step-aside moves (each at full and half speed).
constexpr int kAsideHeadings = 16;
// A step aside gains toward the plan's point this far ahead [cells].
constexpr double kAimDistance = 2.0;
// Most sample times of the horizon a tick's motion is checked at.
constexpr int kMaxForecastSamples = 40;
// Planner work per slice of step() (the planners' own bounds end a plan).
constexpr std::int64_t kWholePlan = std::int64_t(1) << 20;

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

// The same checks for the constructor's discs and the ones set or added later (the demo's edits).
void requireGoodDisc(const MovingDisc& d) {
  require(std::isfinite(d.radius) && d.radius >= 0.0, "moving radius " + num(d.radius) + " must be >= 0");
  require(std::isfinite(d.speed) && d.speed >= 0.0, "moving speed " + num(d.speed) + " must be >= 0");
  require(!d.path.empty(), "a moving obstacle needs at least one path point");
  for (const Vec2& p : d.path) require(finite(p), "moving path point is not finite");
}

// 4-connected flood fill: with no corner cutting, 8-connected reachability is the same.
bool reachable(const OccupancyGrid& grid, Cell from, Cell to) {
  if (grid.blocked(from) || grid.blocked(to)) return false;
  std::vector<std::uint8_t> seen(grid.cellCount(), 0);
  std::deque<Cell> open{from};
  seen[grid.index(from.x, from.y)] = 1;
  while (!open.empty()) {  // each cell enters once: bounded by the cell count
    const Cell c = open.front();
    open.pop_front();
    if (c == to) return true;
    const Cell next[4] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
    for (const Cell n : next) {
      if (grid.blocked(n) || seen[grid.index(n.x, n.y)]) continue;
      seen[grid.index(n.x, n.y)] = 1;
      open.push_back(n);
    }
  }
  return false;
}
}  // namespace

OccupancyGrid inflateForRobot(const OccupancyGrid& grid, double radius) {
  if (!(radius > 0.0) || grid.empty()) return grid;
  // Two unit squares whose centres are d apart are at least d - sqrt(2) apart: blocking every cell
  // whose centre is nearer than radius + sqrt(2) to a blocked cell's centre (or to the outside)
  // leaves only cells whose every point is at least `radius` from every blocked square.
  std::vector<float> d2;
  squaredDistanceTransform(grid, d2);
  const double reach = radius + std::sqrt(2.0);
  OccupancyGrid out = grid;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      if (grid.blocked(x, y)) continue;
      const double border = std::min({x + 1, y + 1, grid.width() - x, grid.height() - y});
      const double nearest = std::min(std::sqrt(double(d2[grid.index(x, y)])), border);
      if (nearest < reach) out.setBlocked(x, y, true);
    }
  return out;
}

double movingDiscPathLength(const MovingDisc& disc) {
  double length = 0.0;
  for (std::size_t i = 1; i < disc.path.size(); ++i) length += (disc.path[i] - disc.path[i - 1]).norm();
  return length;
}

Vec2 movingDiscPosition(const MovingDisc& disc, double t) {
  if (disc.path.empty()) return Vec2::Zero();
  const double length = movingDiscPathLength(disc);
  if (disc.path.size() == 1 || !(length > 0.0) || !(disc.speed > 0.0) || !(t > 0.0)) return disc.path.front();
  // Ping-pong: one period is there and back, 2 * length cells.
  double s = std::fmod(disc.speed * t, 2.0 * length);
  if (!std::isfinite(s)) return disc.path.front();
  if (s > length) s = 2.0 * length - s;
  for (std::size_t i = 1; i < disc.path.size(); ++i) {
    const Vec2 d = disc.path[i] - disc.path[i - 1];
    const double l = d.norm();
    if (s <= l) return l > 0.0 ? Vec2(disc.path[i - 1] + d * (s / l)) : disc.path[i - 1];
    s -= l;
  }
  return disc.path.back();
}

std::string_view simulationStatusName(SimulationStatus s) {
  switch (s) {
    case SimulationStatus::Running: return "running";
    case SimulationStatus::Reached: return "reached";
    case SimulationStatus::Collision: return "collision";
    case SimulationStatus::Timeout: return "timeout";
    case SimulationStatus::NoPath: return "no_path";
  }
  return "unknown";
}

std::string_view replanReasonName(ReplanReason r) {
  switch (r) {
    case ReplanReason::Blocked: return "blocked";
    case ReplanReason::LocalMinimum: return "local_minimum";
    case ReplanReason::GoalMoved: return "goal_moved";
    case ReplanReason::Retry: return "retry";
  }
  return "unknown";
}

Simulation::Simulation(OccupancyGrid grid, const Vec2& start, const Vec2& goal, const RobotParams& robot,
                       std::vector<MovingDisc> moving, Algorithm algorithm, const PlannerConfig& config,
                       const SimulationParams& params)
    : map_(std::move(grid)),
      world_(inflateForRobot(map_, robot.radius), config.field),
      robot_(robot),
      moving_(std::move(moving)),
      algorithm_(algorithm),
      config_(config),
      params_(params),
      position_(start),
      goal_(goal) {
  require(std::isfinite(robot_.radius) && robot_.radius >= 0.0, "robot.radius " + num(robot_.radius) + " must be >= 0");
  require(std::isfinite(robot_.speed) && robot_.speed > 0.0, "robot.speed " + num(robot_.speed) + " must be > 0");
  for (const MovingDisc& d : moving_) requireGoodDisc(d);
  require(std::isfinite(params_.dt) && params_.dt > 0.0, "dt " + num(params_.dt) + " must be > 0");
  require(std::isfinite(params_.maxTime) && params_.maxTime > 0.0, "max-time " + num(params_.maxTime) + " must be > 0");
  require(params_.maxTime / params_.dt <= kMaxTicks,
          "max-time / dt = " + num(params_.maxTime / params_.dt) + " ticks, more than " + num(kMaxTicks));
  require(std::isfinite(params_.lookAhead) && params_.lookAhead >= 0.0, "look-ahead must be >= 0");
  require(std::isfinite(params_.retryInterval) && params_.retryInterval >= 0.0, "retry interval must be >= 0");
  validate(config_.prediction);  // "parameter safety-margin: ..." as the other rows
  require(finite(start) && map_.pointIsFree(start), "start is outside the map or on an obstacle");
  require(finite(goal) && map_.pointIsFree(goal), "goal is outside the map or on an obstacle");
  staticallyReachable_ = reachableForRobot(cellOf(start), cellOf(goal));
  // The planner searches the grid with the discs stamped on it (World::planningGrid).
  world_.setDynamicObstacles(discsAt(0.0), robot_.radius + margin(), {cellOf(start), cellOf(goal)});
  world_.setMemoryLimitMB(params_.memoryLimitMB);
  // The world's grid is already the robot's configuration space (inflateForRobot): the planners
  // plan for its centre.
  config_.footprint.radius = 0.0;
  makePlanner();
  trajectory_.push_back({0.0, position_});
  minClearance_ = minDiscClearance_ = minStaticClearance_ = std::numeric_limits<double>::infinity();
  observe(discsAt(0.0), false);
}

void Simulation::makePlanner() {
  throughPlanner_.reset();
  fullStamped_.reset();
  fullStatic_.reset();
  // A* replans repair the last search (D* Lite) where its uniform grid moves are A*'s.
  const bool incremental = algorithm_ == Algorithm::AStar && config_.prediction.incremental &&
                           world_.planningCosts(config_) == nullptr && config_.astar.heuristicWeight == 1.0;
  if (config_.prediction.mode == Prediction::Exact) {
    world_.requireMemoryFor(Algorithm::AStar, config_);
    planner_ = std::make_unique<SpaceTimePlanner>(world_.grid(), moving_);
  } else if (incremental) {
    world_.requireMemoryFor(Algorithm::AStar, config_);
    MemoryEstimate need;
    need.search = 2 * std::uint64_t(world_.grid().cellCount()) * DStarLitePlanner::bytesPerCell();  // two searches
    requireMemory(need, params_.memoryLimitMB,
                  "D* Lite on a " + std::to_string(map_.width()) + "x" + std::to_string(map_.height()) + " map");
    planner_ = std::make_unique<DStarLitePlanner>(world_.planningGrid(), config_.astar);
    // The routes on the static map (planThrough) repair their own search: that grid stays.
    throughPlanner_ = std::make_unique<DStarLitePlanner>(world_.grid(), config_.astar);
  } else {
    planner_ = fieldstar::makePlanner(algorithm_, world_, config_);
  }
}

// The discs' predicted centres at the sample times of one tick's check: the tick's end, then
// evenly up to the horizon (docs/algorithm.md, "Driving").
class Simulation::Forecast {
 public:
  Forecast(const Simulation& sim, double dt) {
    const double horizon = std::max(sim.config_.prediction.horizon, dt);
    const int samples = std::clamp(int(std::ceil(horizon / dt - 1e-9)), 1, kMaxForecastSamples);
    times_.push_back(dt);
    for (int j = 1; j <= samples; ++j)
      if (const double t = horizon * j / samples; t > dt + 1e-12) times_.push_back(t);
    centres_.resize(times_.size());
    for (std::size_t j = 0; j < times_.size(); ++j) sim.predictedCentres(times_[j], centres_[j]);
    // A tracker does not know where a disc turns: one that turns back within the coming tick ends
    // it up to 2 |v| dt from where its velocity puts it, so the tick's end keeps that much more.
    for (std::size_t i = 0; i < sim.now_.size(); ++i) {
      reach_.push_back(sim.now_[i].radius + sim.robot_.radius);
      turn_.push_back(2.0 * sim.velocity_[i].norm() * dt);
    }
  }
  /// The smallest clearance from the discs of a motion whose position at time t is at(t), and
  /// into *overlapAt the first sample time it is below 0 (infinity: never) [cells, s].
  template <class At>
  double worst(const At& at, double* overlapAt = nullptr) const {
    double w = std::numeric_limits<double>::infinity();
    if (overlapAt != nullptr) *overlapAt = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < times_.size(); ++j) {
      const Vec2 p = at(times_[j]);
      for (std::size_t i = 0; i < reach_.size(); ++i)
        w = std::min(w, (p - centres_[j][i]).norm() - reach_[i] - (j == 0 ? turn_[i] : 0.0));
      if (overlapAt != nullptr && w < 0.0 && !std::isfinite(*overlapAt)) *overlapAt = times_[j];
    }
    return w;
  }

 private:
  std::vector<double> times_;
  std::vector<std::vector<Vec2>> centres_;
  std::vector<double> reach_;  ///< each disc's radius + the robot's
  std::vector<double> turn_;   ///< each disc's extra room at the tick's end (a turn within it)
};

std::vector<Disc> Simulation::discsAt(double t) const {
  std::vector<Disc> out;
  out.reserve(moving_.size());
  for (const MovingDisc& d : moving_) out.push_back(Disc{movingDiscPosition(d, t), d.radius});
  return out;
}

bool Simulation::reachableForRobot(Cell from, Cell to) const {
  // On the inflated map, with the two end cells open as the planners' queries keep them.
  OccupancyGrid g = world_.grid();
  if (map_.free(from)) g.setBlocked(from.x, from.y, false);
  if (map_.free(to)) g.setBlocked(to.x, to.y, false);
  return reachable(g, from, to);
}

void Simulation::setGoal(const Vec2& goal) {
  require(finite(goal) && map_.pointIsFree(goal), "goal is outside the map or on an obstacle");
  goal_ = goal;
  goalMoved_ = true;
  staticallyReachable_ = reachableForRobot(cellOf(position_), cellOf(goal));
}

void Simulation::setMovingDisc(std::size_t index, const MovingDisc& disc) {
  require(index < moving_.size(), "no moving obstacle " + std::to_string(index));
  requireGoodDisc(disc);
  moving_[index] = disc;
  // The tracker takes the moved disc up where it is: its velocity is its own motion, not the jump.
  if (index < previous_.size()) previous_[index] = Disc{movingDiscPosition(disc, previousTime_), disc.radius};
  discsEdited_ = true;
}

void Simulation::addMovingDisc(const MovingDisc& disc) {
  requireGoodDisc(disc);  // before it joins: a refused disc leaves the list as it was
  moving_.push_back(disc);
  if (previousTime_ >= 0.0 && previous_.size() + 1 == moving_.size())
    previous_.push_back(Disc{movingDiscPosition(disc, previousTime_), disc.radius});
  discsEdited_ = true;
}

double Simulation::staticClearance(const Vec2& p) const {
  // Far enough for every decision here: clearances beyond kClearanceRings cells count as that.
  return pointClearance(map_, p, double(kClearanceRings)) - robot_.radius;
}

double Simulation::discClearance(const Vec2& p, const std::vector<Disc>& discs) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Disc& d : discs) best = std::min(best, surfaceDistance(d, p) - robot_.radius);
  return best;
}

double Simulation::timeBelowMargin() const {
  return ticksObserved_ > 0 ? double(ticksBelowMargin_) / double(ticksObserved_) : 0.0;
}

void Simulation::record(const Event& e) {
  events_.push_back({time_, e});
  if (sink_ != nullptr) sink_->onEvent(e);
}

void Simulation::finish(SimulationStatus s, std::string message) {
  status_ = s;
  message_ = std::move(message);
}

void Simulation::observe(const std::vector<Disc>& discs, bool tickEnd) {
  const double still = staticClearance(position_), moving = discClearance(position_, discs);
  minStaticClearance_ = std::min(minStaticClearance_, still);
  minDiscClearance_ = std::min(minDiscClearance_, moving);
  minClearance_ = std::min({minClearance_, still, moving});
  if (tickEnd) {
    ++ticksObserved_;
    if (moving < margin()) ++ticksBelowMargin_;
  }
  if (std::min(still, moving) < -kOverlapTolerance)
    finish(SimulationStatus::Collision, "the robot overlaps an obstacle at t = " + num(time_) + " s");
}

void Simulation::predict() {
  now_ = discsAt(time_);
  velocity_.assign(now_.size(), Vec2::Zero());
  // What a tracker sees: each disc's displacement over the last tick (none at t = 0).
  const double seen = time_ - previousTime_;
  if (config_.prediction.mode == Prediction::Velocity && previousTime_ >= 0.0 && seen > 0.0 && previous_.size() == now_.size())
    for (std::size_t i = 0; i < now_.size(); ++i) velocity_[i] = (now_[i].centre - previous_[i].centre) / seen;
  predicted_ = now_;
  for (std::size_t i = 0; i < now_.size(); ++i) predicted_[i].sweep = velocity_[i] * config_.prediction.horizon;
}

void Simulation::predictedCentres(double tau, std::vector<Vec2>& out) const {
  out.resize(now_.size());
  for (std::size_t i = 0; i < now_.size(); ++i) out[i] = now_[i].centre + velocity_[i] * tau;
}

Vec2 Simulation::planStart() const {
  const OccupancyGrid& grid = world_.grid();
  const Cell c = cellOf(position_);
  if (grid.free(c)) return position_;
  // Evading may leave the robot on a cell the configuration space blocks (its disc still clear of
  // the static cells): the plan starts from the nearest free centre it reaches without touching them.
  Vec2 best = position_;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int dy = -kPlanStartReach; dy <= kPlanStartReach; ++dy)
    for (int dx = -kPlanStartReach; dx <= kPlanStartReach; ++dx) {
      const Cell n{c.x + dx, c.y + dy};
      if (!grid.free(n)) continue;
      const Vec2 p = centreOf(n);
      const double d = (p - position_).norm();
      if (d >= bestDistance || segmentClearance(map_, position_, p, robot_.radius + 1.0) < robot_.radius) continue;
      best = p;
      bestDistance = d;
    }
  return best;
}

void Simulation::startPlan() {
  ++plans_;
  goalMoved_ = false;
  discsEdited_ = false;
  planQuery_ = Query{planStart(), goal_};
  if (auto* reference = dynamic_cast<SpaceTimePlanner*>(planner_.get())) {
    SpaceTimeParams p;
    p.dt = params_.dt;
    p.speed = robot_.speed;
    p.robotRadius = robot_.radius;
    p.clearance = margin();
    p.startTick = std::llround(time_ / params_.dt);
    p.endTick = std::int64_t(std::floor(params_.maxTime / params_.dt + 1e-9));
    p.maxStates = std::uint64_t(std::max(0.0, params_.memoryLimitMB) * 0.5 * 1048576.0);  // half the budget
    reference->setParams(p);
    planQuery_.start = position_;  // the reference's moves keep the robot on free cells: its cell is free
  } else {
    // The discs within reach of the next stretch: one further away will have moved on by the time
    // the robot gets there (and its stamp would send the route round where it was).
    const double range = params_.lookAhead + robot_.speed * config_.prediction.horizon;
    std::vector<Disc> near;
    for (const Disc& d : predicted_)
      if (surfaceDistance(d, position_) - robot_.radius <= range) near.push_back(d);
    stamped_ = !near.empty();
    world_.setDynamicObstacles(std::move(near), robot_.radius + margin(), {cellOf(planQuery_.start), cellOf(goal_)});
  }
  through_ = false;
  planner_->reset(planQuery_);
  planning_ = true;
}

void Simulation::measureFullPlan(PlanCost& cost) {
  // A fresh A* on the grid the stage just searched, from the same point: what a replan costs
  // without the repair (benchmarks; Simulation's own choices do not depend on it).
  if (dynamic_cast<const DStarLitePlanner*>(&active()) == nullptr) return;
  std::unique_ptr<AStarPlanner>& full = through_ ? fullStatic_ : fullStamped_;
  if (full == nullptr) full = std::make_unique<AStarPlanner>(through_ ? world_.grid() : world_.planningGrid(), config_.astar);
  const PlanResult& f = full->plan(planQuery_);
  cost.fullExpansions += f.expansions;
  cost.fullMs += f.elapsedMs;
}

void Simulation::planThrough() {
  // No way round the discs as they are: a route on the static map, which the motion check drives
  // only as fast as the discs let it (it waits, or backs off, while one is in the way).
  through_ = true;
  if (throughPlanner_ == nullptr) world_.setDynamicObstacles({}, 0.0, {});
  active().reset(planQuery_);
  planning_ = true;
}

void Simulation::adoptPlan() {
  planning_ = false;
  const PlanResult& r = active().result();
  for (const Event& e : r.events)
    if (!isHighVolume(e.type)) record(e);
  PlanCost& cost = plans_ == 1 ? firstCost_ : replanCost_;
  if (!through_) ++cost.plans;  // the route on the static map belongs to the same plan
  cost.ms += r.elapsedMs;
  cost.expansions += r.expansions;
  cost.iterations += r.iterations;
  if (const auto* d = dynamic_cast<const DStarLitePlanner*>(&active()); d != nullptr && d->repaired() && !through_)
    ++cost.repaired;
  if (params_.compareFullPlans) measureFullPlan(cost);
  plan_.clear();
  planIndex_ = 1;
  planReachesGoal_ = r.status == Status::Reached;
  if (config_.prediction.mode == Prediction::Exact) {
    if (!planReachesGoal_) return finish(SimulationStatus::NoPath, "predict exact: " + r.message);
    timed_ = r.path;
    timedStart_ = time_;
    plan_ = r.path;
    return;
  }
  const bool usable = r.status == Status::Reached || r.status == Status::LocalMinimum || r.status == Status::IterationLimit;
  if ((!usable || r.path.empty()) && !through_ && stamped_) return planThrough();
  if (!usable || r.path.empty()) {
    nextRetry_ = time_ + params_.retryInterval;
    return;
  }
  plan_.push_back(position_);
  if (planQuery_.start != position_) plan_.push_back(planQuery_.start);
  for (const Vec2& p : r.path)
    if ((p - plan_.back()).norm() > 0.0) plan_.push_back(p);
  // A plan that is still blocked ahead (the discs leave no way round yet) waits before the next try.
  ReplanReason again;
  if (needsReplan(again)) nextRetry_ = time_ + params_.retryInterval;
}

bool Simulation::needsReplan(ReplanReason& reason) const {
  if (goalMoved_) {
    reason = ReplanReason::GoalMoved;
    return true;
  }
  if (config_.prediction.mode == Prediction::Exact) {
    // The reference knows the discs' whole motion: only an edit of them is news.
    reason = ReplanReason::Blocked;
    return discsEdited_;
  }
  if (plan_.empty()) {
    reason = ReplanReason::Retry;
    return true;
  }
  // The path ahead, sampled every kLookAheadSpacing cells up to lookAhead (at most
  // lookAhead / spacing + 1 samples, however long the segments), against the predicted capsules.
  Vec2 p = position_;
  double travelled = 0.0;
  for (std::size_t i = planIndex_; i < plan_.size() && travelled <= params_.lookAhead; ++i) {
    const Vec2 d = plan_[i] - p;
    const double l = d.norm();
    const double reach = std::min(l, params_.lookAhead - travelled);
    for (double u = std::min(kLookAheadSpacing, l); l > 0.0 && u <= reach + 1e-12; u += kLookAheadSpacing)
      if (discClearance(p + d * (u / l), predicted_) < margin()) {
        reason = ReplanReason::Blocked;
        return true;
      }
    travelled += l;
    p = plan_[i];
  }
  if (planIndex_ >= plan_.size() && !planReachesGoal_) {
    reason = ReplanReason::LocalMinimum;
    return true;
  }
  return false;
}

Vec2 Simulation::advanceAlongPlan(double distance, std::size_t& index) const {
  Vec2 p = position_;
  double remaining = distance;
  while (remaining > 0.0 && index < plan_.size()) {
    const Vec2 d = plan_[index] - p;
    const double l = d.norm();
    if (l <= remaining) {
      p = plan_[index];
      remaining -= l;
      ++index;
    } else {
      p += d * (remaining / l);
      remaining = 0.0;
    }
  }
  return p;
}

bool Simulation::beginTick(double dt) {
  require(std::isfinite(dt) && dt > 0.0, "dt " + num(dt) + " must be > 0");
  // The last tick ends exactly at maxTime (sums of dt drift: 10 x 0.1 is not 1.0).
  const double remaining = params_.maxTime - time_, slack = 1e-9 * params_.maxTime;
  if (!(remaining > slack)) {
    finish(SimulationStatus::Timeout, "max-time " + num(params_.maxTime) + " s reached");
    return false;
  }
  lastTick_ = dt >= remaining - slack;
  tickDt_ = lastTick_ ? remaining : dt;
  predict();
  if (plans_ == 0) {
    if (!staticallyReachable_) {
      finish(SimulationStatus::NoPath, "the goal is not reachable from the start on the static map (for a robot of this radius)");
      return false;
    }
    startPlan();
    return true;
  }
  ReplanReason reason;
  if (!needsReplan(reason) || (reason != ReplanReason::GoalMoved && time_ < nextRetry_)) return true;
  if (reason == ReplanReason::GoalMoved && !staticallyReachable_) {
    finish(SimulationStatus::NoPath, "the new goal is not reachable on the static map");
    return false;
  }
  ++replans_;
  Event e;
  e.type = EventType::Replan;
  e.algorithm = algorithm_;
  e.iteration = std::int64_t(trajectory_.size() - 1);  // the tick
  e.at = position_;
  e.value = double(reason);
  e.to = goal_;
  record(e);
  startPlan();
  return true;
}

void Simulation::finishTick() {
  if (config_.prediction.mode == Prediction::Exact) driveTimed(tickDt_);
  else drive(tickDt_);
  previous_ = now_;
  previousTime_ = time_;
  time_ = lastTick_ ? params_.maxTime : time_ + tickDt_;
  trajectory_.push_back({time_, position_});
  observe(discsAt(time_), true);
  if (finished()) return;
  if (planReachesGoal_ && planIndex_ >= plan_.size() && (position_ - goal_).norm() <= 1e-9)
    finish(SimulationStatus::Reached, "goal reached at t = " + num(time_) + " s");
  else if (time_ >= params_.maxTime) finish(SimulationStatus::Timeout, "max-time " + num(params_.maxTime) + " s reached");
}

bool Simulation::stepSlice(double dt, std::int64_t budget) {
  if (finished()) return true;
  if (!planning_ && !beginTick(dt)) return true;
  if (planning_) {
    active().step(budget);
    if (!active().finished()) return false;
    adoptPlan();
    if (finished()) return true;
    if (planning_) return false;  // the plan goes on on the static map (planThrough)
  }
  finishTick();
  return true;
}

SimulationStatus Simulation::step(double dt) {
  // Each slice is bounded by its budget; the planners' own iteration bounds end the loop.
  while (!stepSlice(dt, kWholePlan)) {
  }
  return status_;
}

void Simulation::driveTimed(double dt) {
  // The reference's trajectory has a point per tick of params().dt from timedStart_.
  const double k = (time_ + dt - timedStart_) / params_.dt;
  const auto i = std::size_t(std::max(0.0, std::floor(k + 1e-6)));
  Vec2 next = timed_.back();
  if (i + 1 < timed_.size()) next = timed_[i] + (timed_[i + 1] - timed_[i]) * std::clamp(k - double(i), 0.0, 1.0);
  else planIndex_ = plan_.size();
  length_ += (next - position_).norm();
  position_ = next;
}

double Simulation::staticClearanceNear(const Vec2& p, double limit) const {
  return pointClearance(map_, p, robot_.radius + limit) - robot_.radius;
}

double Simulation::rayReach(const Vec2& heading, double distance) const {
  // How far the robot gets along `heading` before its disc would touch a static cell (to
  // kRaySpacing; the prediction's only).
  for (double d = kRaySpacing; d <= distance + 1e-12; d += kRaySpacing)
    if (staticClearanceNear(position_ + heading * d, kRaySpacing) < 0.0) return d - kRaySpacing;
  return distance;
}

void Simulation::drive(double dt) {
  const Forecast forecast(*this, dt);
  const double speed = robot_.speed, floor = margin();
  Move best;
  best.to = position_;
  best.index = planIndex_;
  best.worst = -std::numeric_limits<double>::infinity();
  best.overlapAt = -1.0;
  // The fallback: the latest predicted overlap (the most time for the discs to turn and for the
  // next ticks to find a way), then the largest smallest clearance.
  auto keepBest = [&](const Move& m) {
    if (m.overlapAt != best.overlapAt) {
      if (m.overlapAt > best.overlapAt) best = m;
    } else if (m.worst > best.worst + 1e-12) {
      best = m;
    }
  };
  // 1. Along the plan, at the highest speed that keeps the margin over the horizon.
  for (double fraction : kPlanSpeeds) {
    if (plan_.empty()) break;
    Move m;
    m.onPlan = true;
    m.index = planIndex_;
    m.to = advanceAlongPlan(fraction * speed * dt, m.index);
    m.worst = forecast.worst(
        [&](double t) {
          std::size_t i = planIndex_;
          return advanceAlongPlan(fraction * speed * t, i);
        },
        &m.overlapAt);
    if (m.worst >= floor) return make(m);
    keepBest(m);
  }
  // 2. Stop.
  Move stay;
  stay.to = position_;
  stay.index = planIndex_;
  stay.onPlan = true;
  stay.worst = forecast.worst([&](double) { return position_; }, &stay.overlapAt);
  if (stay.worst >= floor) return make(stay);
  keepBest(stay);
  // 3. Aside: of the moves that keep the margin, the one that gains most toward the plan ahead.
  const std::vector<Move> asides = asideMoves(forecast, dt);
  const Move* chosen = nullptr;
  for (const Move& m : asides) {
    if (m.keepsStaticMargin && m.worst >= floor && (chosen == nullptr || m.progress > chosen->progress + 1e-12)) chosen = &m;
    keepBest(m);
  }
  // 4. None keeps the margin: the fallback.
  make(chosen != nullptr ? *chosen : best);
}

std::vector<Simulation::Move> Simulation::asideMoves(const Forecast& forecast, double dt) const {
  constexpr double kPi = 3.14159265358979323846;
  std::size_t ahead = planIndex_;
  const Vec2 aim = plan_.empty() ? goal_ : advanceAlongPlan(kAimDistance, ahead);
  const Vec2 toAim = aim - position_;
  const Vec2 aimDirection = toAim.norm() > 0.0 ? Vec2(toAim / toAim.norm()) : Vec2::Zero();
  const double staticNow = staticClearanceNear(position_, margin() + 1.0);
  const double span = robot_.speed * std::max(config_.prediction.horizon, dt);
  std::vector<Move> out;
  for (int k = 0; k < kAsideHeadings; ++k) {
    const double a = 2.0 * kPi * k / kAsideHeadings;
    const Vec2 u(std::cos(a), std::sin(a));
    const double reach = rayReach(u, span);
    for (double fraction : {1.0, 0.5}) {
      const double v = fraction * robot_.speed;
      Move m;
      m.to = position_ + u * std::min(v * dt, reach);
      if ((m.to - position_).norm() <= 0.0 || !map_.pointIsFree(m.to)) continue;
      // The tick's own step exactly: never onto a static cell; closer than the margin only from closer.
      const double staticThen = segmentClearance(map_, position_, m.to, robot_.radius + margin() + 1.0) - robot_.radius;
      if (staticThen < 0.0) continue;
      m.keepsStaticMargin = staticThen >= std::min(margin(), staticNow) - 1e-9;
      m.progress = (m.to - position_).dot(aimDirection);
      m.worst = forecast.worst([&](double t) { return Vec2(position_ + u * std::min(v * t, reach)); }, &m.overlapAt);
      out.push_back(m);
    }
  }
  return out;
}

void Simulation::make(const Move& m) {
  length_ += (m.to - position_).norm();
  position_ = m.to;
  if (m.onPlan) {
    planIndex_ = m.index;
  } else if (!plan_.empty()) {
    plan_.clear();  // off the plan: the next tick plans from here
    nextRetry_ = time_;
  }
}

SimulationStatus Simulation::run() {
  // Each tick advances time by dt (the last one up to maxTime): bounded by maxTime / dt + 1 ticks.
  const auto ticks = std::int64_t(std::ceil(params_.maxTime / params_.dt)) + 1;
  for (std::int64_t i = 0; i < ticks && !finished(); ++i) step(params_.dt);
  if (!finished()) finish(SimulationStatus::Timeout, "max-time " + num(params_.maxTime) + " s reached");
  return status_;
}

void Simulation::setCosts(CostMap terrain) {
  world_.setCosts(std::move(terrain));  // a new grid when it has walls: the discs are stamped again
  world_.setDynamicObstacles(discsAt(time_), robot_.radius + margin(), {cellOf(position_), cellOf(goal_)});
  makePlanner();
}

}  // namespace fieldstar
