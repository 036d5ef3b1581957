// Shared helpers for the core tests.
#pragma once

#include "fieldstar/assets.hpp"
#include "fieldstar/fieldstar.hpp"
#include "fieldstar/io/movingai.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <queue>
#include <string>
#include <vector>

namespace fstest {
using namespace fieldstar;

inline Query queryOf(const io::Scenario& s) { return Query{centreOf(s.start), centreOf(s.goal)}; }

/// Reference Dijkstra (plain, no tricks) with the same move rules as A*.
inline double dijkstra(const OccupancyGrid& g, Cell s, Cell t, int connectivity) {
  const int w = g.width(), h = g.height();
  std::vector<double> dist(std::size_t(w) * h, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  dist[g.index(s.x, s.y)] = 0;
  pq.push({0.0, int(g.index(s.x, s.y))});
  while (!pq.empty()) {
    auto [d, i] = pq.top();
    pq.pop();
    if (d > dist[std::size_t(i)]) continue;
    const int x = i % w, y = i / w;
    if (x == t.x && y == t.y) return d;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const bool diagonal = dx != 0 && dy != 0;
        if (diagonal && connectivity == 4) continue;
        const int nx = x + dx, ny = y + dy;
        if (g.blocked(nx, ny)) continue;
        if (diagonal && (g.blocked(x + dx, y) || g.blocked(x, y + dy))) continue;
        const double nd = d + (diagonal ? std::sqrt(2.0) : 1.0);
        const std::size_t ni = g.index(nx, ny);
        if (nd < dist[ni]) {
          dist[ni] = nd;
          pq.push({nd, int(ni)});
        }
      }
  }
  return std::numeric_limits<double>::infinity();
}

inline void requireValid(const OccupancyGrid& g, const PlanResult& r, const Query& q) {
  const PathCheck c = validatePath(g, r.path, q.start, q.goal);
  INFO(c.problem);
  REQUIRE(c.valid);
}

/// The path points up to and including index `last`, and every segment is consistent.
inline void requireSegmentsCover(const PlanResult& r) {
  REQUIRE_FALSE(r.segments.empty());
  REQUIRE(r.segments.front().first == 0);
  REQUIRE(r.segments.back().last == int(r.path.size()) - 1);
  for (std::size_t i = 1; i < r.segments.size(); ++i) REQUIRE(r.segments[i].first == r.segments[i - 1].last);
}

inline io::Scenario scenario(const std::string& name) { return assets::loadScenario(name); }

}  // namespace fstest
