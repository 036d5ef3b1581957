// fieldstar: seeded map generators (deterministic on every platform: own PRNG, no std
// distributions, whose output differs between standard libraries).
#pragma once

#include "fieldstar/grid.hpp"
#include "fieldstar/simulation.hpp"

#include <cstdint>
#include <vector>

namespace fieldstar {

/// SplitMix64: small, fast, identical everywhere.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  /// Uniform in [0, 1).
  double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }
  /// Uniform in [0, n).
  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : next() % n; }

 private:
  std::uint64_t state_;
};

/// Each cell blocked with probability `density` (0..1).
OccupancyGrid randomClutter(int width, int height, double density, std::uint64_t seed);

/// The size in cells of maze(cols, rows, corridor, wall), computed without overflow, so a reader
/// can check it against its limits before anything is allocated.
struct MazeSize {
  long long width = 0, height = 0;
};
MazeSize mazeSize(int cols, int rows, int corridor, int wall);

/// A perfect maze (recursive backtracker) of `cols` x `rows` rooms, each `corridor` cells wide,
/// separated by walls `wall` cells thick; the outer wall included. Size:
/// (cols * (corridor + wall) + wall) x (rows * (corridor + wall) + wall).
OccupancyGrid maze(int cols, int rows, int corridor, int wall, std::uint64_t seed);

/// A world that moves: a map, a query, a robot and the moving discs (Simulation's inputs).
struct DynamicScene {
  OccupancyGrid grid;
  Vec2 start = Vec2::Zero(), goal = Vec2::Zero();
  RobotParams robot;
  std::vector<MovingDisc> moving;
};

/// A hard dynamic scene (the benchmark's and the property test's; docs/algorithm.md, "Moving
/// obstacles"): a corridor 64-80 cells long between walls, 13-17 cells clear between them, with
/// 3-6 blocks in it that always leave a way round; the robot (radius 0.8, speed 4) goes from one
/// end to the other; 6-10 discs (radius 0.5-1.5) cross it, come head on or run along it at
/// 0.3-0.85x the robot's speed, on tracks that keep off the walls and blocks and at least 3 cells
/// beyond contact from the start and the goal (room to dodge there). The same scene for a seed
/// on every platform.
DynamicScene corridorDynamicScene(std::uint64_t seed);

}  // namespace fieldstar
