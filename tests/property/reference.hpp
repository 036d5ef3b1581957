// Test-only references shared by tests/property and tests/fuzz: a plain Dijkstra with A*'s move
// rules, and a seeded generator of small maps with traps. No Catch2 here (the fuzzers use it too).
#pragma once

#include "fieldstar/costs.hpp"
#include "fieldstar/generate.hpp"
#include "fieldstar/grid.hpp"

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace fsref {
using namespace fieldstar;

/// Shortest path cost from s to t under terrain costs (fieldstar/costs.hpp), in doubles: a move
/// costs its length (1, or sqrt(2) diagonally, 8-connected only) times the mean of its two cells'
/// costs; no costs (nullptr) = cost 1 everywhere. No corner cutting (both orthogonal neighbours of
/// a diagonal step free). Infinity if unreachable or if s or t is blocked.
inline double costedDijkstra(const OccupancyGrid& g, const CostMap* c, Cell s, Cell t, int connectivity) {
  const double inf = std::numeric_limits<double>::infinity();
  if (g.blocked(s) || g.blocked(t)) return inf;
  const int w = g.width();
  std::vector<double> dist(g.cellCount(), inf);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[g.index(s.x, s.y)] = 0.0;
  open.push({0.0, g.index(s.x, s.y)});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const int x = int(i % std::size_t(w)), y = int(i / std::size_t(w));
    if (x == t.x && y == t.y) return d;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const bool diagonal = dx != 0 && dy != 0;
        if (diagonal && connectivity == 4) continue;
        if (g.blocked(x + dx, y + dy)) continue;
        if (diagonal && (g.blocked(x + dx, y) || g.blocked(x, y + dy))) continue;
        const std::size_t ni = g.index(x + dx, y + dy);
        const double step = diagonal ? std::sqrt(2.0) : 1.0;
        const double nd = d + (c == nullptr ? step : step * 0.5 * (c->cost(i) + c->cost(ni)));
        if (nd < dist[ni]) {
          dist[ni] = nd;
          open.push({nd, ni});
        }
      }
  }
  return inf;
}
inline double costedDijkstra(const OccupancyGrid& g, const CostMap& c, Cell s, Cell t, int connectivity) {
  return costedDijkstra(g, &c, s, t, connectivity);
}

/// The uniform-cost Dijkstra: A*'s optimum without terrain costs.
inline double dijkstra(const OccupancyGrid& g, Cell s, Cell t, int connectivity) {
  return costedDijkstra(g, nullptr, s, t, connectivity);
}

/// A U-shaped cup centred at (cx, cy), `size` cells across, walls `thick` cells, open toward
/// direction `open` (0 = -x, 1 = +x, 2 = -y, 3 = +y).
inline void addCup(OccupancyGrid& g, int cx, int cy, int size, int thick, int open) {
  const int r = size / 2;
  const int x0 = cx - r, x1 = cx + r, y0 = cy - r, y1 = cy + r;
  switch (open) {
    case 0:  // back wall at +x
      g.fillRect(x1 - thick + 1, y0, x1, y1);
      g.fillRect(x0, y0, x1, y0 + thick - 1);
      g.fillRect(x0, y1 - thick + 1, x1, y1);
      break;
    case 1:
      g.fillRect(x0, y0, x0 + thick - 1, y1);
      g.fillRect(x0, y0, x1, y0 + thick - 1);
      g.fillRect(x0, y1 - thick + 1, x1, y1);
      break;
    case 2:
      g.fillRect(x0, y1 - thick + 1, x1, y1);
      g.fillRect(x0, y0, x0 + thick - 1, y1);
      g.fillRect(x1 - thick + 1, y0, x1, y1);
      break;
    default:
      g.fillRect(x0, y0, x1, y0 + thick - 1);
      g.fillRect(x0, y0, x0 + thick - 1, y1);
      g.fillRect(x1 - thick + 1, y0, x1, y1);
      break;
  }
}

struct TrapMap {
  OccupancyGrid grid;
  Cell start, goal;
  int cups = 0, walls = 0;
};

/// A seeded random map with traps: light clutter, 0..3 U-cups (often one between start and
/// goal, opening toward the start), 0..2 full-length walls with 0..2 gaps (0 gaps: the goal may be
/// cut off). Start and goal are free cells.
inline TrapMap trapMap(std::uint64_t seed, int minSize = 30, int maxSize = 80) {
  SplitMix64 rng(seed * 0x9E3779B97F4A7C15ull + 1);
  auto between = [&](int lo, int hi) { return lo + int(rng.below(std::uint64_t(hi - lo + 1))); };
  TrapMap m;
  const int w = between(minSize, maxSize), h = between(minSize, maxSize);
  const double density = rng.uniform() < 0.3 ? 0.0 : 0.2 * rng.uniform();
  m.grid = randomClutter(w, h, density, rng.next());
  m.start = Cell{between(1, w - 2), between(1, h - 2)};
  m.goal = Cell{between(1, w - 2), between(1, h - 2)};
  // The classic trap: a cup between start and goal, opening toward the start.
  if (rng.uniform() < 0.6) {
    const int dx = m.goal.x - m.start.x, dy = m.goal.y - m.start.y;
    const int open = std::abs(dx) >= std::abs(dy) ? (dx > 0 ? 0 : 1) : (dy > 0 ? 2 : 3);
    addCup(m.grid, (m.start.x + m.goal.x) / 2, (m.start.y + m.goal.y) / 2, between(6, 20), between(1, 2), open);
    ++m.cups;
  }
  for (int n = between(0, 2); n > 0; --n, ++m.cups)
    addCup(m.grid, between(0, w - 1), between(0, h - 1), between(6, 20), between(1, 2), between(0, 3));
  for (int n = between(0, 2); n > 0; --n, ++m.walls) {
    const bool vertical = rng.uniform() < 0.5;
    const int thick = between(1, 2);
    const int len = vertical ? h : w;
    const int at = between(2, (vertical ? w : h) - 3);
    if (vertical) m.grid.fillRect(at, 0, at + thick - 1, h - 1);
    else m.grid.fillRect(0, at, w - 1, at + thick - 1);
    for (int gaps = between(0, 2); gaps > 0; --gaps) {
      const int g0 = between(0, len - 1), gw = between(1, 4);
      if (vertical) m.grid.fillRect(at, g0, at + thick - 1, g0 + gw - 1, false);
      else m.grid.fillRect(g0, at, g0 + gw - 1, at + thick - 1, false);
    }
  }
  m.grid.setBlocked(m.start.x, m.start.y, false);
  m.grid.setBlocked(m.goal.x, m.goal.y, false);
  return m;
}

}  // namespace fsref
