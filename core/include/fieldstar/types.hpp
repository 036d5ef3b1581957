// fieldstar: basic types shared by every planner.
//
// Coordinates follow the paper's image convention: x is the column, y is the row, the origin is
// the top-left cell, and one unit is one cell. The centre of cell (x, y) is the point (x, y); the
// cell covers [x-0.5, x+0.5] x [y-0.5, y+0.5].
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string_view>

namespace fieldstar {

/// A point in the plane, in cells (sub-cell precision).
using Vec2 = Eigen::Vector2d;

/// An integer grid cell: x = column, y = row.
struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(Cell a, Cell b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(Cell a, Cell b) { return !(a == b); }
};

/// The cell whose square contains p (ties at .5 go up, as std::floor(v + 0.5)).
Cell cellOf(const Vec2& p);
inline Vec2 centreOf(Cell c) { return Vec2(c.x, c.y); }

/// Outcome of a planning run. `Running` is only seen while a run is sliced with step().
enum class Status : std::uint8_t {
  Running,
  Reached,         ///< a collision-free path from start to goal
  LocalMinimum,    ///< a potential-field planner stopped in a local minimum (path ends there)
  NoPath,          ///< the goal is not reachable from the start
  InvalidStart,    ///< start outside the map or on an obstacle
  InvalidGoal,     ///< goal outside the map or on an obstacle
  IterationLimit,  ///< the iteration / expansion / handoff bound was hit first
  Cancelled,       ///< the cancel callback asked to stop
  Timeout,         ///< the deadline passed first
};

/// snake_case name used by the CLI JSON ("reached", "local_minimum", ...).
std::string_view statusName(Status s);
/// True for every status but Running.
inline bool isFinished(Status s) { return s != Status::Running; }

/// Which algorithm produced a piece of path (and which planner a result belongs to).
enum class Algorithm : std::uint8_t { AStar, Apf, ModifiedApf, ModifiedAStar, Hybrid, ThetaStar, Jps };

/// "astar", "apf", "modified-apf", "modified-astar", "hybrid", "theta", "jps": the CLI's --algo
/// names and the "algo" of results and events.
std::string_view algorithmName(Algorithm a);
/// The name of a path segment made by `a`: "apf" (traditional or modified APF), "astar" (A* or
/// modified A*), "theta", "jps"; the "algo" of the JSON's segments.
std::string_view segmentName(Algorithm a);

}  // namespace fieldstar
