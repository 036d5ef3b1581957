// fieldstar: a world that moves. A robot disc drives the plan of one planner (made by
// makePlanner, the same code `plan` runs) toward the goal while disc obstacles move along
// ping-pong polylines; it replans only when needed (docs/algorithm.md, "Moving obstacles").
//
// Each tick of dt seconds: the discs are placed where they are at time t; the plan is checked
// (the path ahead within the look-ahead blocked by a disc, the end of a plan that stopped short of
// the goal, or a goal that moved: replan, with a Replan event naming the reason); the robot moves
// at most speed * dt along the plan; t advances, and the robot's disc is checked against the
// static cells and the discs at the new time (an overlap ends the run with Collision).
#pragma once

#include "fieldstar/config.hpp"
#include "fieldstar/events.hpp"
#include "fieldstar/field.hpp"
#include "fieldstar/planner.hpp"
#include "fieldstar/world.hpp"

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

namespace fieldstar {

/// The robot: a disc that moves at most `speed` [cells/s]; `radius` [cells].
struct RobotParams {
  double radius = 0.5;
  double speed = 4.0;
};

/// A moving obstacle: a disc whose centre starts at path[0] at t = 0 and moves along the polyline
/// at `speed` [cells/s], turns back at the last point and again at the first (ping-pong), for
/// ever. One point (or speed 0): a still disc. Units: cells.
struct MovingDisc {
  double radius = 1.0;
  std::vector<Vec2> path;
  double speed = 1.0;
};

/// Where the centre of `disc` is at time `t` [s] (t < 0 counts as 0).
Vec2 movingDiscPosition(const MovingDisc& disc, double t);
/// The length of the polyline of `disc` [cells].
double movingDiscPathLength(const MovingDisc& disc);

/// `grid` as the planners of a robot of `radius` see it: every cell whose centre is nearer than
/// radius + sqrt(2) to a blocked cell's centre or to the outside is blocked too, so every point
/// of a free cell keeps the robot's disc off the blocked cells (the configuration space,
/// conservatively; radius 0 changes nothing).
OccupancyGrid inflateForRobot(const OccupancyGrid& grid, double radius);

/// The simulation's settings (units: seconds and cells).
struct SimulationParams {
  double dt = 0.05;       ///< tick length of run() [s]
  double maxTime = 60.0;  ///< the run ends with Timeout at this time [s]
  /// Replan when the plan within this distance ahead of the robot comes within a disc's radius +
  /// robot radius + safetyMargin of a disc [cells].
  double lookAhead = 6.0;
  /// Extra room kept from the discs: they are stamped on the planners' grid with radius +
  /// robot radius + this, and the robot does not step closer than this to a disc [cells].
  double safetyMargin = 0.5;
  /// After a replan that found no path (discs in the way), the next try waits this long [s].
  double retryInterval = 0.2;
  /// The planners' memory budget (World::setMemoryLimitMB) [MB].
  double memoryLimitMB = kDefaultMemoryLimitMB;
};

enum class SimulationStatus : std::uint8_t { Running, Reached, Collision, Timeout, NoPath };
/// "running", "reached", "collision", "timeout", "no_path" (the CLI JSON names).
std::string_view simulationStatusName(SimulationStatus s);

/// Why the simulation planned again (the value of a Replan event).
enum class ReplanReason : std::uint8_t {
  Blocked,       ///< a disc is on the path within the look-ahead
  LocalMinimum,  ///< the plan stopped short of the goal and the robot reached its end
  GoalMoved,     ///< setGoal() moved the goal
  Retry,         ///< the last plan found no way past the discs; trying again
};
/// "blocked", "local_minimum", "goal_moved", "retry".
std::string_view replanReasonName(ReplanReason r);

/// An event of the run with the simulated time it happened at [s]: the planner's low-volume
/// events of every plan, the Replan events and the final Finished (value = SimulationStatus).
struct SimulationEvent {
  double time = 0.0;
  Event event;
};

/// One trajectory point: time [s] and the robot's centre [cells].
struct TrajectoryPoint {
  double t = 0.0;
  Vec2 p = Vec2::Zero();
};

class Simulation {
 public:
  /// Throws std::invalid_argument for a bad robot, disc or parameter (naming it) and
  /// MemoryLimitError as makePlanner does. `start` and `goal` are points of the map.
  Simulation(OccupancyGrid grid, const Vec2& start, const Vec2& goal, const RobotParams& robot,
             std::vector<MovingDisc> moving, Algorithm algorithm, const PlannerConfig& config,
             const SimulationParams& params = {});
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// One tick of `dt` seconds (> 0; a tick never runs past maxTime). Returns the status.
  SimulationStatus step(double dt);
  /// Ticks of params().dt until the run ends (at most ceil(maxTime / dt) + 1 ticks).
  SimulationStatus run();

  /// Terrain costs for the planners (World::setCosts: same size as the map, else
  /// std::invalid_argument; its walls become planning obstacles). Replaces the planner, so call it
  /// before the first tick.
  void setCosts(CostMap terrain);
  /// Moves the goal (the next tick replans with GoalMoved).
  void setGoal(const Vec2& goal);
  /// Replaces moving obstacle `index` or appends one (the demo drags and adds them); takes effect
  /// at the next tick, which replans if the disc is now in the way. A bad disc or index throws
  /// std::invalid_argument (as the constructor's checks) and changes nothing.
  void setMovingDisc(std::size_t index, const MovingDisc& disc);
  void addMovingDisc(const MovingDisc& disc);

  SimulationStatus status() const { return status_; }
  bool finished() const { return status_ != SimulationStatus::Running; }
  double time() const { return time_; }
  const Vec2& position() const { return position_; }
  const Vec2& goal() const { return goal_; }
  const RobotParams& robot() const { return robot_; }
  const std::vector<MovingDisc>& moving() const { return moving_; }
  /// The discs where they are at time t.
  std::vector<Disc> discsAt(double t) const;
  const SimulationParams& params() const { return params_; }
  Algorithm algorithm() const { return algorithm_; }
  /// The planners' world: the map inflated for the robot (inflateForRobot) with the discs on top.
  const World& world() const { return world_; }
  /// The static map (what collisions and clearances are measured against).
  const OccupancyGrid& grid() const { return map_; }

  /// One point per tick from t = 0.
  const std::vector<TrajectoryPoint>& trajectory() const { return trajectory_; }
  /// Plans after the first one (the number of Replan events).
  int replans() const { return replans_; }
  /// Plans in all (the first one included).
  int plans() const { return plans_; }
  /// Smallest distance over the run from the robot's disc to any static cell or moving disc
  /// (negative: overlap) [cells].
  double minClearance() const { return minClearance_; }
  /// Distance driven [cells].
  double length() const { return length_; }
  const std::vector<SimulationEvent>& events() const { return events_; }
  /// The plan being driven (empty while there is none) and the last planner result.
  const std::vector<Vec2>& plan() const { return plan_; }
  const PlanResult& lastPlan() const { return planner_->result(); }
  /// Why the run ended, for people.
  const std::string& message() const { return message_; }

  /// The robot disc's clearance at p [cells]: to the nearest blocked cell (or the map's outside),
  /// and to the nearest disc of `discs` (negative: overlap).
  double staticClearance(const Vec2& p) const;
  double discClearance(const Vec2& p, const std::vector<Disc>& discs) const;

  /// Receives the same events as events() as they happen (not owned; nullptr: none).
  void setEventSink(EventSink* sink) { sink_ = sink; }

 private:
  void record(const Event& e);
  void finish(SimulationStatus s, std::string message);
  /// Plans from the robot's position with the discs where they are now; true when a path exists.
  bool replan(const std::vector<Disc>& discs);
  /// The reason to replan now, if any.
  bool needsReplan(const std::vector<Disc>& discs, ReplanReason& reason) const;
  /// The robot's position after moving at most `distance` along the plan, and the plan index it is on.
  Vec2 advanceAlongPlan(double distance, std::size_t& index) const;
  void observe(const std::vector<Disc>& discs);
  /// The discs one tick of `dt` on, from their motion over the last tick.
  std::vector<Disc> predictedDiscs(const std::vector<Disc>& discs, double dt) const;
  /// Moves the robot at most speed * dt where it keeps the most clearance from `ahead`.
  void evade(const std::vector<Disc>& ahead, double dt);

  bool reachableForRobot(Cell from, Cell to) const;

  OccupancyGrid map_;
  World world_;
  RobotParams robot_;
  std::vector<MovingDisc> moving_;
  Algorithm algorithm_;
  PlannerConfig config_;
  SimulationParams params_;
  std::unique_ptr<Planner> planner_;
  EventSink* sink_ = nullptr;

  Vec2 position_;
  Vec2 goal_;
  double time_ = 0.0;
  SimulationStatus status_ = SimulationStatus::Running;
  std::string message_;
  bool goalMoved_ = false;
  bool staticallyReachable_ = true;
  std::vector<Vec2> plan_;
  std::size_t planIndex_ = 0;      // the robot is on plan_[planIndex_] -> plan_[planIndex_ + 1]
  bool planReachesGoal_ = false;
  double nextRetry_ = 0.0;         // no replan after a failed one before this time [s]
  std::vector<TrajectoryPoint> trajectory_;
  std::vector<SimulationEvent> events_;
  int replans_ = 0;
  int plans_ = 0;
  double minClearance_ = 0.0;
  double length_ = 0.0;
};

}  // namespace fieldstar
