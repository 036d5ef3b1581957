// fieldstar: Simulation, a robot driving the plan among moving discs (see simulation.hpp and
// docs/algorithm.md, "Moving obstacles").
#include "fieldstar/simulation.hpp"

#include "fieldstar/clearance.hpp"

#include "fieldstar/field.hpp"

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
    : map_(std::move(grid)), world_(inflateForRobot(map_, robot.radius), config.field), robot_(robot), moving_(std::move(moving)), algorithm_(algorithm),
      config_(config), params_(params), position_(start), goal_(goal) {
  require(std::isfinite(robot_.radius) && robot_.radius >= 0.0, "robot.radius " + num(robot_.radius) + " must be >= 0");
  require(std::isfinite(robot_.speed) && robot_.speed > 0.0, "robot.speed " + num(robot_.speed) + " must be > 0");
  for (const MovingDisc& d : moving_) requireGoodDisc(d);
  require(std::isfinite(params_.dt) && params_.dt > 0.0, "dt " + num(params_.dt) + " must be > 0");
  require(std::isfinite(params_.maxTime) && params_.maxTime > 0.0, "max-time " + num(params_.maxTime) + " must be > 0");
  require(params_.maxTime / params_.dt <= kMaxTicks,
          "max-time / dt = " + num(params_.maxTime / params_.dt) + " ticks, more than " + num(kMaxTicks));
  require(std::isfinite(params_.lookAhead) && params_.lookAhead >= 0.0, "look-ahead must be >= 0");
  require(std::isfinite(params_.safetyMargin) && params_.safetyMargin >= 0.0, "safety margin must be >= 0");
  require(std::isfinite(params_.retryInterval) && params_.retryInterval >= 0.0, "retry interval must be >= 0");
  require(finite(start) && map_.pointIsFree(start), "start is outside the map or on an obstacle");
  require(finite(goal) && map_.pointIsFree(goal), "goal is outside the map or on an obstacle");
  staticallyReachable_ = reachableForRobot(cellOf(start), cellOf(goal));
  // The planner searches the grid with the discs stamped on it (World::planningGrid).
  world_.setDynamicObstacles(discsAt(0.0), robot_.radius + params_.safetyMargin, {cellOf(start), cellOf(goal)});
  world_.setMemoryLimitMB(params_.memoryLimitMB);
  // The world's grid is already the robot's configuration space (inflateForRobot): the planners
  // plan for its centre.
  config_.footprint.radius = 0.0;
  planner_ = makePlanner(algorithm_, world_, config_);
  trajectory_.push_back({0.0, position_});
  minClearance_ = std::numeric_limits<double>::infinity();
  observe(discsAt(0.0));
}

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
}

void Simulation::addMovingDisc(const MovingDisc& disc) {
  requireGoodDisc(disc);  // before it joins: a refused disc leaves the list as it was
  moving_.push_back(disc);
}

double Simulation::staticClearance(const Vec2& p) const {
  // Far enough for every decision here: clearances beyond kClearanceRings cells count as that.
  return pointClearance(map_, p, double(kClearanceRings)) - robot_.radius;
}

double Simulation::discClearance(const Vec2& p, const std::vector<Disc>& discs) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Disc& d : discs) best = std::min(best, (p - d.centre).norm() - d.radius - robot_.radius);
  return best;
}

void Simulation::record(const Event& e) {
  events_.push_back({time_, e});
  if (sink_ != nullptr) sink_->onEvent(e);
}

void Simulation::finish(SimulationStatus s, std::string message) {
  status_ = s;
  message_ = std::move(message);
}

void Simulation::observe(const std::vector<Disc>& discs) {
  const double clearance = std::min(staticClearance(position_), discClearance(position_, discs));
  minClearance_ = std::min(minClearance_, clearance);
  if (clearance < -kOverlapTolerance)
    finish(SimulationStatus::Collision, "the robot overlaps an obstacle at t = " + num(time_) + " s");
}

bool Simulation::replan(const std::vector<Disc>& discs) {
  ++plans_;
  goalMoved_ = false;
  world_.setDynamicObstacles(discs, robot_.radius + params_.safetyMargin, {cellOf(position_), cellOf(goal_)});
  const PlanResult& r = planner_->plan(Query{position_, goal_});
  for (const Event& e : r.events)
    if (!isHighVolume(e.type)) record(e);
  plan_.clear();
  planIndex_ = 1;
  planReachesGoal_ = r.status == Status::Reached;
  const bool usable = r.status == Status::Reached || r.status == Status::LocalMinimum || r.status == Status::IterationLimit;
  if (!usable || r.path.empty()) {
    nextRetry_ = time_ + params_.retryInterval;
    return false;
  }
  plan_.push_back(position_);
  for (const Vec2& p : r.path)
    if ((p - plan_.back()).norm() > 0.0) plan_.push_back(p);
  return planReachesGoal_;
}

bool Simulation::needsReplan(const std::vector<Disc>& discs, ReplanReason& reason) const {
  if (goalMoved_) {
    reason = ReplanReason::GoalMoved;
    return true;
  }
  if (plan_.empty()) {
    reason = ReplanReason::Retry;
    return true;
  }
  // The path ahead, sampled every kLookAheadSpacing cells up to lookAhead (at most
  // lookAhead / spacing + 1 samples, however long the segments).
  Vec2 p = position_;
  double travelled = 0.0;
  for (std::size_t i = planIndex_; i < plan_.size() && travelled <= params_.lookAhead; ++i) {
    const Vec2 d = plan_[i] - p;
    const double l = d.norm();
    const double reach = std::min(l, params_.lookAhead - travelled);
    for (double u = std::min(kLookAheadSpacing, l); l > 0.0 && u <= reach + 1e-12; u += kLookAheadSpacing)
      if (discClearance(p + d * (u / l), discs) < params_.safetyMargin) {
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

SimulationStatus Simulation::step(double dt) {
  if (finished()) return status_;
  require(std::isfinite(dt) && dt > 0.0, "dt " + num(dt) + " must be > 0");
  // The last tick ends exactly at maxTime (sums of dt drift: 10 x 0.1 is not 1.0).
  const double remaining = params_.maxTime - time_, slack = 1e-9 * params_.maxTime;
  if (!(remaining > slack)) {
    finish(SimulationStatus::Timeout, "max-time " + num(params_.maxTime) + " s reached");
    return status_;
  }
  const bool lastTick = dt >= remaining - slack;
  if (lastTick) dt = remaining;
  const std::vector<Disc> discs = discsAt(time_);
  if (plans_ == 0) {
    if (!staticallyReachable_) {
      finish(SimulationStatus::NoPath, "the goal is not reachable from the start on the static map (for a robot of this radius)");
      return status_;
    }
    replan(discs);
  } else if (ReplanReason reason; needsReplan(discs, reason) &&
                                  (reason == ReplanReason::GoalMoved || time_ >= nextRetry_)) {
    if (reason == ReplanReason::GoalMoved && !staticallyReachable_) {
      finish(SimulationStatus::NoPath, "the new goal is not reachable on the static map");
      return status_;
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
    replan(discs);
    // A plan that is still blocked ahead (the discs leave no way round yet) waits before the next try.
    ReplanReason again;
    if (needsReplan(discs, again)) nextRetry_ = time_ + params_.retryInterval;
  }
  // Drive: at most speed * dt along the plan while that keeps the safety margin from where the
  // discs will be (their motion seen over the last tick, carried on one tick); otherwise evade.
  const std::vector<Disc> ahead = predictedDiscs(discs, dt);
  bool moved = false;
  if (!plan_.empty()) {
    std::size_t index = planIndex_;
    const Vec2 next = advanceAlongPlan(robot_.speed * dt, index);
    const double now = discClearance(position_, ahead), then = discClearance(next, ahead);
    if (then >= params_.safetyMargin || then >= now) {
      length_ += (next - position_).norm();
      moved = next != position_;  // at the end of a plan short of the goal it still may evade
      position_ = next;
      planIndex_ = index;
    }
  }
  // Without a way forward the robot waits, and steps aside only when a disc comes within the margin.
  if (!moved && discClearance(position_, ahead) < params_.safetyMargin) evade(ahead, dt);
  time_ = lastTick ? params_.maxTime : time_ + dt;
  trajectory_.push_back({time_, position_});
  observe(discsAt(time_));
  if (finished()) return status_;
  if (planReachesGoal_ && planIndex_ >= plan_.size() && (position_ - goal_).norm() <= 1e-9)
    finish(SimulationStatus::Reached, "goal reached at t = " + num(time_) + " s");
  else if (time_ >= params_.maxTime)
    finish(SimulationStatus::Timeout, "max-time " + num(params_.maxTime) + " s reached");
  return status_;
}

std::vector<Disc> Simulation::predictedDiscs(const std::vector<Disc>& discs, double dt) const {
  // What a tracker sees: each disc's displacement over the last tick, carried on for one tick.
  std::vector<Disc> out = discs;
  if (time_ <= 0.0) return out;
  const std::vector<Disc> before = discsAt(std::max(0.0, time_ - dt));
  for (std::size_t i = 0; i < out.size() && i < before.size(); ++i) out[i].centre += discs[i].centre - before[i].centre;
  return out;
}

void Simulation::evade(const std::vector<Disc>& ahead, double dt) {
  // The best of staying put and 16 headings at a full and a half step: the largest clearance
  // from the discs' next positions, among the moves that keep off static cells (segment free and
  // the robot's disc clear of every cell) and inside the planners' configuration space (a free
  // cell of the inflated grid, so the next plan can start there). Leaving the plan ends it: the
  // next tick replans.
  constexpr double kPi = 3.14159265358979323846;
  const double step = robot_.speed * dt;
  Vec2 best = position_;
  double bestClearance = discClearance(position_, ahead);
  const double threshold = std::min(0.0, staticClearance(position_));
  for (int k = 0; k < 16; ++k)
    for (double fraction : {1.0, 0.5}) {
      const double a = 2.0 * kPi * k / 16.0;
      const Vec2 q = position_ + fraction * step * Vec2(std::cos(a), std::sin(a));
      if (!map_.pointIsFree(q) || !map_.segmentIsFree(position_, q) || !world_.grid().pointIsFree(q)) continue;
      if (staticClearance(q) < threshold) continue;
      const double c = discClearance(q, ahead);
      if (c > bestClearance + 1e-12) {
        bestClearance = c;
        best = q;
      }
    }
  if (best == position_) return;
  length_ += (best - position_).norm();
  position_ = best;
  if (!plan_.empty()) {
    plan_.clear();
    nextRetry_ = time_;  // replan at once from where the robot is now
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
  world_.setDynamicObstacles(discsAt(time_), robot_.radius + params_.safetyMargin, {cellOf(position_), cellOf(goal_)});
  planner_ = makePlanner(algorithm_, world_, config_);
}

}  // namespace fieldstar
