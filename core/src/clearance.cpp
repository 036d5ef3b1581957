// fieldstar: exact clearance and the grids inflated for a robot disc (see clearance.hpp).
#include "fieldstar/clearance.hpp"

#include "fieldstar/field.hpp"

#include "geometry.hpp"

#include <algorithm>
#include <cmath>

namespace fieldstar {

namespace {

using geometry::pointToSquare;
using geometry::segmentToSquare;

double edgeDistance(const OccupancyGrid& grid, const Vec2& p) {
  return std::min({p.x() + 0.5, double(grid.width()) - 0.5 - p.x(), p.y() + 0.5, double(grid.height()) - 0.5 - p.y()});
}

int cellIndexOf(double v) { return int(std::floor(v + 0.5)); }

// The smallest distance `measure(x, y)` over the blocked cells in rings around the cell box
// [x0, x1] x [y0, y1], stopping once a ring lies farther than the best found (a cell of ring k is
// at least k - 1 away from every point of the box's cells). Starts from `best`.
template <class Measure>
double scanRings(const OccupancyGrid& grid, int x0, int y0, int x1, int y1, double best, Measure measure) {
  const int reach = std::max(grid.width(), grid.height()) + 1;  // beyond it every ring lies outside
  for (int k = 0; k <= reach; ++k) {
    if (double(k) - 1.0 >= best) break;
    const int ry0 = y0 - k, ry1 = y1 + k, rx0 = x0 - k, rx1 = x1 + k;
    for (int y = std::max(ry0, 0); y <= std::min(ry1, grid.height() - 1); ++y) {
      const bool edgeRow = k == 0 || y == ry0 || y == ry1;  // ring 0 is the whole box
      // On an inner row of the ring only its two end cells are new.
      for (int x = std::max(rx0, 0); x <= std::min(rx1, grid.width() - 1);) {
        if (grid.blocked(x, y)) best = std::min(best, measure(x, y));
        if (edgeRow || x == rx1) ++x;
        else x = rx1;
      }
    }
  }
  return best;
}

}  // namespace

double pointClearance(const OccupancyGrid& grid, const Vec2& p, double limit) {
  if (!p.allFinite() || !grid.pointIsFree(p)) return 0.0;
  const int cx = cellIndexOf(p.x()), cy = cellIndexOf(p.y());
  const double best = std::min(limit, edgeDistance(grid, p));
  return scanRings(grid, cx, cy, cx, cy, best, [&](int x, int y) { return pointToSquare(p, x, y); });
}

double segmentClearance(const OccupancyGrid& grid, const Vec2& a, const Vec2& b, double limit) {
  if (!a.allFinite() || !b.allFinite() || !grid.pointIsFree(a) || !grid.pointIsFree(b)) return 0.0;
  // The edge distance is linear along the segment: smallest at an end.
  double best = std::min({limit, edgeDistance(grid, a), edgeDistance(grid, b)});
  // Pieces of at most 2 cells keep each ring scan's box small.
  const double length = (b - a).norm();
  const int pieces = std::max(1, int(std::ceil(std::min(length, 1e7) / 2.0)));
  for (int i = 0; i < pieces && best > 0.0; ++i) {
    const Vec2 p = a + (b - a) * (double(i) / pieces), q = a + (b - a) * (double(i + 1) / pieces);
    const int x0 = cellIndexOf(std::min(p.x(), q.x())), x1 = cellIndexOf(std::max(p.x(), q.x()));
    const int y0 = cellIndexOf(std::min(p.y(), q.y())), y1 = cellIndexOf(std::max(p.y(), q.y()));
    best = scanRings(grid, x0, y0, x1, y1, best, [&](int x, int y) { return segmentToSquare(p, q, x, y); });
  }
  return best;
}

double pathClearance(const OccupancyGrid& grid, const std::vector<Vec2>& path, double limit) {
  if (path.empty()) return std::numeric_limits<double>::infinity();
  double best = pointClearance(grid, path.front(), limit);
  for (std::size_t i = 1; i < path.size() && best > 0.0; ++i) best = segmentClearance(grid, path[i - 1], path[i], best);
  return best;
}

OccupancyGrid inflateForRadius(const OccupancyGrid& grid, double radius, Inflation inflation) {
  if (!(radius > 0.0) || grid.empty()) return grid;
  // h: the half size of what must stay clear around a cell centre (a point, or the unit square).
  const double h = inflation == Inflation::Centres ? 0.5 : 1.0;
  const double edgeOffset = inflation == Inflation::Centres ? 0.5 : 0.0;
  std::vector<float> squared;
  squaredDistanceTransform(grid, squared);
  OccupancyGrid out = grid;
  const int w = grid.width(), hgt = grid.height();
  const int window = int(std::ceil(radius + h + 1.0));
  // Exact distance from the cell (x, y) [its centre or its square] to the blocked square at offset (dx, dy).
  auto distanceTo = [h](int dx, int dy) {
    return std::hypot(std::max(0.0, std::abs(double(dx)) - h), std::max(0.0, std::abs(double(dy)) - h));
  };
  for (int y = 0; y < hgt; ++y)
    for (int x = 0; x < w; ++x) {
      if (grid.blocked(x, y)) continue;
      const double edge = std::min({double(x), double(w - 1 - x), double(y), double(hgt - 1 - y)}) + edgeOffset;
      bool block = edge < radius;
      if (!block) {
        // The nearest blocked centre at distance d: the true distance lies in [d - h sqrt 2, d - h]
        // (the square holds the disc of radius h and lies in the one of radius h sqrt 2).
        const double d = std::sqrt(double(squared[grid.index(x, y)]));
        if (d - h < radius) block = true;
        else if (d - h * std::sqrt(2.0) < radius && radius > kExactInflationRadius) block = true;
        else if (d - h * std::sqrt(2.0) < radius) {
          for (int dy = -window; dy <= window && !block; ++dy)
            for (int dx = -window; dx <= window && !block; ++dx)
              if (grid.inBounds(x + dx, y + dy) && grid.blocked(x + dx, y + dy) && distanceTo(dx, dy) < radius) block = true;
        }
      }
      if (block) out.setBlocked(x, y, true);
    }
  return out;
}

}  // namespace fieldstar
