// fieldstar: exact distances between points, segments and the unit squares of grid cells,
// shared by clearance.cpp and the search graph's clearance tests. Internal to the core.
#pragma once

#include "fieldstar/types.hpp"

#include <algorithm>
#include <cmath>

namespace fieldstar::geometry {

/// Distance from p to the closed unit square centred on (cx, cy) [cells].
inline double pointToSquare(const Vec2& p, int cx, int cy) {
  const double dx = std::max(0.0, std::abs(p.x() - double(cx)) - 0.5);
  const double dy = std::max(0.0, std::abs(p.y() - double(cy)) - 0.5);
  return std::hypot(dx, dy);
}

inline double pointToSegment(const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - q).norm();
}

/// Slab test: does the closed segment a-b meet the closed square centred on (cx, cy)?
inline bool segmentMeetsSquare(const Vec2& a, const Vec2& b, int cx, int cy) {
  double t0 = 0.0, t1 = 1.0;
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = double(axis == 0 ? cx : cy) - 0.5, hi = lo + 1.0;
    const double s = a[axis], d = b[axis] - a[axis];
    if (d == 0.0) {
      if (s < lo || s > hi) return false;
      continue;
    }
    double tNear = (lo - s) / d, tFar = (hi - s) / d;
    if (tNear > tFar) std::swap(tNear, tFar);
    t0 = std::max(t0, tNear);
    t1 = std::min(t1, tFar);
    if (t0 > t1) return false;
  }
  return true;
}

/// Distance from the segment a-b to the closed unit square centred on (cx, cy) [cells].
inline double segmentToSquare(const Vec2& a, const Vec2& b, int cx, int cy) {
  if (segmentMeetsSquare(a, b, cx, cy)) return 0.0;
  // Two disjoint convex sets in the plane are nearest at a vertex of one of them.
  double d = std::min(pointToSquare(a, cx, cy), pointToSquare(b, cx, cy));
  for (int k = 0; k < 4; ++k) {
    const Vec2 corner(double(cx) + ((k & 1) ? 0.5 : -0.5), double(cy) + ((k & 2) ? 0.5 : -0.5));
    d = std::min(d, pointToSegment(corner, a, b));
  }
  return d;
}

}  // namespace fieldstar::geometry
