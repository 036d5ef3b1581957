// fieldstar: clearance, exactly. A blocked cell is the unit square centred on its integer
// coordinates; the map's edge (the outside of [-0.5, width - 0.5] x [-0.5, height - 0.5]) counts as
// an obstacle too. These functions give the true Euclidean distance from points and segments to
// that obstacle set, and the grids the planners search for a robot disc of radius R
// (docs/algorithm.md, "robot radius"):
//
// - centre-inflated: a cell is blocked when its centre is closer than R. A path of cell centres
//   joined by straight and diagonal steps that never cut a corner keeps the whole disc clear: the
//   distance to a unit square is minimal over a cell-centre step, or over the 2x2 block of a
//   diagonal step, at one of its cell centres (the x and y parts of the distance are separate
//   and each is minimal at an integer). A*, JPS and Theta*'s nodes search it.
// - cell-inflated: a cell is blocked when any point of its square is closer than R. Any segment
//   that touches only free cells keeps the disc clear; the field planners (whose points lie
//   anywhere in a cell) and Theta*'s lines of sight use it.
// Radius 0 leaves the grid as it is (its own "touching counts" rule is already exact for a point).
#pragma once

#include "fieldstar/grid.hpp"
#include "fieldstar/types.hpp"

#include <limits>
#include <vector>

namespace fieldstar {

/// Distance from p to the nearest blocked cell or the map's edge, exactly; 0 when p is in a blocked
/// cell or outside the map. Scans no further than `limit`: the result is min(true value, limit)
/// [cells].
double pointClearance(const OccupancyGrid& grid, const Vec2& p, double limit = std::numeric_limits<double>::infinity());
/// The same for every point of the segment a-b (the smallest distance over it) [cells].
double segmentClearance(const OccupancyGrid& grid, const Vec2& a, const Vec2& b,
                        double limit = std::numeric_limits<double>::infinity());
/// The smallest clearance over every point and segment of a path, capped at `limit` (the work
/// grows with the square of the distance scanned); +infinity for an empty path [cells].
double pathClearance(const OccupancyGrid& grid, const std::vector<Vec2>& path,
                     double limit = std::numeric_limits<double>::infinity());
/// The cap of the reported `clearance` (JSON of plan and batch): a path farther than this from
/// every obstacle reports this [cells].
constexpr double kReportedClearanceLimit = 256.0;
/// Above this radius inflateForRadius blocks the cells its distance-transform bounds leave
/// undecided instead of checking each exactly (the check costs the square of the radius per
/// cell): conservative by at most 0.21 cells (centres) or 0.41 cells (cells) [cells].
constexpr double kExactInflationRadius = 16.0;

/// Which points of a cell must keep the disc clear for the cell to stay free.
enum class Inflation : std::uint8_t {
  Centres,  ///< the cell centre (grid searches over centres)
  Cells,    ///< every point of the cell's square (segments anywhere)
};
/// `grid` with every cell blocked that a disc of `radius` could not occupy (see above); the grid
/// itself for radius 0. Built from the exact distance transform, with an exact local check of the
/// cells whose bounds from it do not decide (up to kExactInflationRadius).
OccupancyGrid inflateForRadius(const OccupancyGrid& grid, double radius, Inflation inflation);

}  // namespace fieldstar
