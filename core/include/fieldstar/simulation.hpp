// fieldstar: a world that moves. A robot disc drives the plan of one planner (made by
// makePlanner, the same code `plan` runs) toward the goal while disc obstacles move along
// ping-pong polylines; it replans only when needed (docs/algorithm.md, "Moving obstacles").
//
// What the robot knows of the discs (PlannerConfig::prediction, parameter `predict`): by default
// each disc's position and its velocity over the last tick, as a tracker would, never the
// polyline ahead; each disc is predicted to sweep a capsule over `prediction-horizon` seconds.
// Each tick of dt seconds: the discs are placed where they are at time t and their velocities
// estimated; the plan is checked (the path ahead within the look-ahead comes within the margin of
// a predicted capsule, the end of a plan that stopped short of the goal, or a goal that moved:
// replan, with a Replan event naming the reason); the planners see the capsules (field and grid);
// the robot's motion for the tick is chosen among following the plan at full or reduced speed,
// stopping and stepping aside, by its clearance from the discs' predicted positions over the
// horizon; t advances, and the robot's disc is checked against the static cells and the discs at
// the new time (an overlap ends the run with Collision). With `predict exact` the space-time
// reference (space_time.hpp) plans a timed trajectory from the polylines and the robot drives it.
//
// A tick's plan can run in slices (stepSlice): the tick finishes, and time moves on, only when
// its plan is done, so a sliced run ends exactly as a whole one.
#pragma once

#include "fieldstar/astar.hpp"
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
  /// robot radius + the safety margin (parameter `safety-margin`) of a predicted disc [cells].
  double lookAhead = 6.0;
  /// After a replan that found no path (discs in the way), the next try waits this long [s].
  double retryInterval = 0.2;
  /// The planners' memory budget (World::setMemoryLimitMB) [MB].
  double memoryLimitMB = kDefaultMemoryLimitMB;
  /// Benchmarks: each plan that repairs its last search (D* Lite) is also made from scratch by A*
  /// on the same grid, to report what the repair saved (PlanCost::fullExpansions); the run does
  /// not change.
  bool compareFullPlans = false;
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

/// What the plans of a run cost: the first plan, or the replans together.
struct PlanCost {
  int plans = 0;
  double ms = 0.0;              ///< planner time [ms]
  std::int64_t expansions = 0;  ///< node expansions
  std::int64_t iterations = 0;  ///< APF steps
  int repaired = 0;             ///< plans that repaired the last search (D* Lite) instead of starting over
  /// With SimulationParams::compareFullPlans: what fresh A* searches on the same grids from the
  /// same points cost (0 without, or for planners that do not repair).
  std::int64_t fullExpansions = 0;
  double fullMs = 0.0;
};

class Simulation {
 public:
  /// Throws std::invalid_argument for a bad robot, disc or parameter (naming it) and
  /// MemoryLimitError as makePlanner does. `start` and `goal` are points of the map.
  Simulation(OccupancyGrid grid, const Vec2& start, const Vec2& goal, const RobotParams& robot, std::vector<MovingDisc> moving,
             Algorithm algorithm, const PlannerConfig& config, const SimulationParams& params = {});
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// One tick of `dt` seconds (> 0; a tick never runs past maxTime). Returns the status.
  SimulationStatus step(double dt);
  /// The same tick with its plan in slices: does at most `budget` units of planner work (node
  /// expansions or APF steps, Planner::step) and returns true once the tick is done; false while
  /// its plan goes on (the world waits: no time passes; the next call goes on with it, keeping the
  /// tick's dt). Ticks of stepSlice end exactly as ticks of step.
  bool stepSlice(double dt, std::int64_t budget);
  /// True while a tick waits for its plan (stepSlice returned false).
  bool planning() const { return planning_; }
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
  /// The same to the moving discs only, and to the static cells only [cells].
  double minDiscClearance() const { return minDiscClearance_; }
  double minStaticClearance() const { return minStaticClearance_; }
  /// The share of the run's ticks (0..1) that ended with the robot nearer than the safety margin
  /// to a moving disc.
  double timeBelowMargin() const;
  /// The cost of the first plan, and of the replans together.
  const PlanCost& firstPlanCost() const { return firstCost_; }
  const PlanCost& replanCost() const { return replanCost_; }
  /// What the robot knows of the discs (config.prediction).
  const PredictionParams& prediction() const { return config_.prediction; }
  /// The discs as last predicted: where they are, each with the capsule it sweeps over the horizon.
  const std::vector<Disc>& predicted() const { return predicted_; }
  /// The query of the last plan (the point it planned from may be the nearest free cell's centre).
  const Query& planQuery() const { return planQuery_; }
  /// Distance driven [cells].
  double length() const { return length_; }
  const std::vector<SimulationEvent>& events() const { return events_; }
  /// The plan being driven (empty while there is none) and the last planner result.
  const std::vector<Vec2>& plan() const { return plan_; }
  const PlanResult& lastPlan() const { return through_ && throughPlanner_ ? throughPlanner_->result() : planner_->result(); }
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
  /// The first half of a tick: sense, decide whether to replan, start the plan. False when the run ended.
  bool beginTick(double dt);
  /// The second half: drive, advance the time, observe.
  void finishTick();
  /// Starts a plan from the robot's position with the discs as predicted now.
  void startPlan();
  /// Takes the finished plan: the path to drive, its cost, its events.
  void adoptPlan();
  /// Plans again with no disc on the grid (no way round them): the same plan's second part.
  void planThrough();
  /// The planner of the plan in progress (planner_, or throughPlanner_ for planThrough).
  Planner& active() { return through_ && throughPlanner_ ? *throughPlanner_ : *planner_; }
  /// compareFullPlans: a fresh A* beside a D* Lite stage, added to `cost`.
  void measureFullPlan(PlanCost& cost);
  /// The reason to replan now, if any.
  bool needsReplan(ReplanReason& reason) const;
  /// Where the robot's plan starts: its position, or the nearest centre of a free cell of the
  /// planners' static grid it can reach straight when its own cell is not free there.
  Vec2 planStart() const;
  /// The robot's position after moving at most `distance` along the plan, and the plan index it is on.
  Vec2 advanceAlongPlan(double distance, std::size_t& index) const;
  /// Clearances and collision at the robot's position; `tickEnd` counts the tick for timeBelowMargin.
  void observe(const std::vector<Disc>& discs, bool tickEnd);
  /// The discs' velocities over the last tick and their capsules over the horizon.
  void predict();
  /// The disc centres predicted `tau` seconds on.
  void predictedCentres(double tau, std::vector<Vec2>& out) const;
  /// A motion for one tick: where it ends, the plan index there, and how it scores.
  struct Move {
    Vec2 to = Vec2::Zero();
    std::size_t index = 0;
    bool onPlan = false;             ///< along the plan (or staying): the plan stays
    bool keepsStaticMargin = false;  ///< no nearer than the margin to the static cells (or no nearer than now)
    double progress = 0.0;           ///< gain toward the plan ahead [cells]
    double worst = 0.0;              ///< smallest predicted clearance from the discs over the horizon [cells]
    double overlapAt = 0.0;          ///< when the predicted clearance first drops below 0 (infinity: never) [s]
  };
  class Forecast;  // the discs' predicted centres over the horizon (simulation.cpp)
  /// Chooses and makes the robot's motion for a tick of `dt` (docs/algorithm.md, "Driving").
  void drive(double dt);
  /// The step-aside moves: 16 headings at full and half speed that keep the disc off static cells.
  std::vector<Move> asideMoves(const Forecast& forecast, double dt) const;
  void make(const Move& m);
  /// staticClearance, looking no further than `limit` beyond the robot's radius [cells].
  double staticClearanceNear(const Vec2& p, double limit) const;
  /// How far the robot can go along `heading` (a unit vector), at most `distance` [cells].
  double rayReach(const Vec2& heading, double distance) const;
  double margin() const { return config_.prediction.safetyMargin; }
  /// Follows the space-time reference's timed trajectory (predict exact).
  void driveTimed(double dt);
  void makePlanner();

  bool reachableForRobot(Cell from, Cell to) const;

  OccupancyGrid map_;
  World world_;
  RobotParams robot_;
  std::vector<MovingDisc> moving_;
  Algorithm algorithm_;
  PlannerConfig config_;
  SimulationParams params_;
  std::unique_ptr<Planner> planner_;
  std::unique_ptr<Planner> throughPlanner_;                 // D* Lite on the static grid for planThrough (A* only)
  std::unique_ptr<AStarPlanner> fullStamped_, fullStatic_;  // compareFullPlans' fresh searches
  EventSink* sink_ = nullptr;

  Vec2 position_;
  Vec2 goal_;
  double time_ = 0.0;
  SimulationStatus status_ = SimulationStatus::Running;
  std::string message_;
  bool goalMoved_ = false;
  bool discsEdited_ = false;
  bool staticallyReachable_ = true;
  std::vector<Vec2> plan_;
  std::size_t planIndex_ = 0;  // the robot is on plan_[planIndex_] -> plan_[planIndex_ + 1]
  bool planReachesGoal_ = false;
  double nextRetry_ = 0.0;  // no replan after a failed one before this time [s]
  // The tick in progress: its length, whether it is the last, and whether it waits for its plan.
  double tickDt_ = 0.0;
  bool lastTick_ = false;
  bool planning_ = false;
  bool stamped_ = false;  // the plan's grid carries discs
  bool through_ = false;  // the plan is planThrough's
  Query planQuery_;
  // The tracker: the discs now, where they were at the last tick, their velocities and capsules.
  std::vector<Disc> now_;
  std::vector<Disc> previous_;
  double previousTime_ = -1.0;
  std::vector<Vec2> velocity_;
  std::vector<Disc> predicted_;
  // predict exact: the timed trajectory (a point per tick from timedStart_).
  std::vector<Vec2> timed_;
  double timedStart_ = 0.0;
  std::vector<TrajectoryPoint> trajectory_;
  std::vector<SimulationEvent> events_;
  int replans_ = 0;
  int plans_ = 0;
  double minClearance_ = 0.0;
  double minDiscClearance_ = 0.0;
  double minStaticClearance_ = 0.0;
  std::int64_t ticksObserved_ = 0, ticksBelowMargin_ = 0;
  PlanCost firstCost_, replanCost_;
  double length_ = 0.0;
};

}  // namespace fieldstar
