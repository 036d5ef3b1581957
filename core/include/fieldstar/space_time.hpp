// fieldstar: the space-time reference, a planner that knows where every moving disc will be.
//
// After SIPP (M. Phillips, M. Likhachev, "SIPP: Safe Interval Path Planning for Dynamic
// Environments", ICRA 2011) in what it searches, simpler in how: A* over (cell, tick) states
// instead of safe intervals. The robot waits a tick at a cell centre or moves to one of its 8
// neighbours (no corner cutting) at full speed, which takes the move's length / (speed * dt)
// ticks rounded up; a move or a wait is allowed when the robot's disc keeps `clearance` from every
// disc at every tick of it (the discs where their polylines put them, movingDiscPosition). The
// cost is the arrival tick, so the first state popped at the goal's cell is the earliest arrival
// this discretisation allows; the heuristic (the octile distance in move ticks) is consistent.
// A second search with clearance 0 runs when none keeps `clearance`. It is the reference of
// `simulate --predict exact`: a trajectory it finds is collision-free, so a run that collides
// where it finds one has an avoidable collision (docs/algorithm.md, "Moving obstacles").
//
// Memory: one byte per (cell, tick) for the search, the disc positions per tick it reaches;
// refused (NoPath, saying why) when cells x ticks exceeds `maxStates`.
#pragma once

#include "fieldstar/grid.hpp"
#include "fieldstar/planner.hpp"
#include "fieldstar/simulation.hpp"

#include <cstdint>
#include <vector>

namespace fieldstar {

struct SpaceTimeParams {
  double dt = 0.05;                                  ///< tick [s]
  double speed = 4.0;                                ///< the robot's speed [cells/s]
  double robotRadius = 0.5;                          ///< [cells]
  double clearance = 0.5;                            ///< kept from every disc where a trajectory can [cells]
  std::int64_t startTick = 0;                        ///< the query's start is at time startTick * dt
  std::int64_t endTick = 1200;                       ///< the goal is reached by this tick or not at all
  std::uint64_t maxStates = std::uint64_t(1) << 28;  ///< cells x ticks the search may allocate [bytes]
};

class SpaceTimePlanner : public Planner {
 public:
  /// `grid`: the robot's configuration space (inflateForRobot), its cells' centres safe from the
  /// static obstacles; `discs` (not owned) moves as the simulation's do.
  SpaceTimePlanner(const OccupancyGrid& grid, const std::vector<MovingDisc>& discs);
  /// Taken at the next reset().
  void setParams(const SpaceTimeParams& params) { params_ = params; }
  const SpaceTimeParams& params() const { return params_; }
  /// After Reached: the robot's centre at every tick from startTick (the query's start) to the
  /// arrival at the goal; result().path is the same points.
  const std::vector<Vec2>& timed() const { return result_.path; }
  /// The clearance the found trajectory keeps (params().clearance, or 0 from the second search).
  double keptClearance() const { return kept_; }

 protected:
  void start(const Query& query) override;
  void advance(std::int64_t budget) override;

 private:
  struct Open {
    std::uint64_t f;
    std::uint32_t tick;  ///< relative to the first state's tick
    std::uint32_t cell;
  };
  static bool later(const Open& a, const Open& b);
  void beginSearch(double clearance);
  const std::vector<Vec2>& discsAtTick(std::uint32_t tick);
  bool safe(const Vec2& p, std::uint32_t tick);
  bool tryMove(std::uint32_t cell, std::uint32_t tick, int move);
  std::uint64_t heuristic(std::uint32_t cell) const;
  void reconstruct(std::uint32_t cell, std::uint32_t tick);
  void searchFailed(const std::string& why);

  const std::vector<MovingDisc>* discs_;
  SpaceTimeParams params_;
  int width_ = 0;
  std::uint32_t cells_ = 0, ticks_ = 0;  ///< the state grid: cells x ticks (ticks from the first state)
  std::uint32_t goal_ = 0;
  std::uint32_t moveTicks_[9] = {};  ///< wait, then the 8 moves
  double clearance_ = 0.0, kept_ = 0.0;
  bool second_ = false;             ///< the clearance-0 search is running
  Vec2 origin_ = Vec2::Zero();      ///< the query's start (before its first cell centre)
  std::vector<Vec2> lead_;          ///< the ticks from the start to its cell's centre
  std::vector<std::uint8_t> from_;  ///< per state: 0 unseen, else 1 + the move that reached it
  std::vector<Open> open_;
  std::vector<std::vector<Vec2>> positions_;  ///< the discs' centres per tick, filled on demand
};

}  // namespace fieldstar
