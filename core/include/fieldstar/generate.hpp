// fieldstar: seeded map generators (deterministic on every platform: own PRNG, no std
// distributions, whose output differs between standard libraries).
#pragma once

#include "fieldstar/grid.hpp"

#include <cstdint>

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

}  // namespace fieldstar
