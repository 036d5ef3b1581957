// Shared helpers for the core tests.
#pragma once

#include "fieldstar/assets.hpp"
#include "fieldstar/fieldstar.hpp"
#include "fieldstar/io/movingai.hpp"

#include "../property/reference.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace fstest {
using namespace fieldstar;

inline Query queryOf(const io::Scenario& s) { return Query{centreOf(s.start), centreOf(s.goal)}; }

/// The reference Dijkstra shared with the property tests and the fuzzers (same move rules as A*).
using fsref::dijkstra;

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

/// A planner of type P asked 60 random queries (SplitMix64 `seed`) on a 64x64 clutter map gives
/// what a fresh one gives for each: its reused buffers never leak a previous query.
template <class P>
void requireReuseGivesFresh(std::uint64_t seed) {
  const OccupancyGrid g = randomClutter(64, 64, 0.25, 42);
  P reused(g);
  SplitMix64 rng(seed);
  for (int k = 0; k < 60; ++k) {
    const Cell s{int(rng.below(64)), int(rng.below(64))}, t{int(rng.below(64)), int(rng.below(64))};
    if (g.blocked(s) || g.blocked(t)) continue;
    const Query q{centreOf(s), centreOf(t)};
    const PlanResult expected = P(g).plan(q);
    const PlanResult& got = reused.plan(q);
    REQUIRE(got.status == expected.status);
    REQUIRE(got.path == expected.path);
    REQUIRE(got.expansions == expected.expansions);
  }
}

/// A moving obstacle of the simulation (radius, polyline and speed in cells and cells/s).
inline MovingDisc disc(double radius, std::vector<Vec2> path, double speed) {
  MovingDisc d;
  d.radius = radius;
  d.path = std::move(path);
  d.speed = speed;
  return d;
}

}  // namespace fstest
