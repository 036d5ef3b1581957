// D* Lite (dstar_lite.hpp) against A* as cells change and the start moves, and the space-time
// reference (space_time.hpp) among discs whose motion it knows.
#include "helpers.hpp"

#include "fieldstar/dstar_lite.hpp"
#include "fieldstar/generate.hpp"
#include "fieldstar/space_time.hpp"

#include <cmath>

using namespace fieldstar;
using namespace fstest;

namespace {

// A D* Lite route: starts and ends where asked, each step one grid move between free cells, no
// corner cut.
void requireGridRoute(const OccupancyGrid& g, const PlanResult& r, const Query& q) {
  REQUIRE(r.path.front() == centreOf(cellOf(q.start)));
  REQUIRE(r.path.back() == centreOf(cellOf(q.goal)));
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    const Cell a = cellOf(r.path[i - 1]), b = cellOf(r.path[i]);
    REQUIRE(g.free(b));
    REQUIRE(std::max(std::abs(a.x - b.x), std::abs(a.y - b.y)) == 1);
    if (a.x != b.x && a.y != b.y) REQUIRE((g.free(a.x, b.y) && g.free(b.x, a.y)));
  }
}

// A lane 3 cells wide between two walls, `length` cells long.
OccupancyGrid lane(int length) {
  OccupancyGrid g(length, 5);
  g.fillRect(0, 0, length - 1, 0);
  g.fillRect(0, 4, length - 1, 4);
  return g;
}

// The reference for a robot of radius 0.4 keeping `clearance`.
SpaceTimeParams laneParams(double clearance) {
  SpaceTimeParams p;
  p.robotRadius = 0.4;
  p.clearance = clearance;
  return p;
}

}  // namespace

TEST_CASE("D* Lite finds A*'s cost as cells change and the start moves", "[dstar][incremental]") {
  int repaired = 0;
  for (int seed = 1; seed <= 60; ++seed) {
    for (int connectivity : {8, 4}) {
      OccupancyGrid g = randomClutter(40, 30, 0.25, std::uint64_t(seed));
      AStarParams params;
      params.connectivity = connectivity;
      DStarLitePlanner dstar(g, params);
      AStarPlanner astar(g, params);
      SplitMix64 rng(std::uint64_t(seed) * 7 + std::uint64_t(connectivity));
      Query q{Vec2(1, 1), Vec2(38, 28)};
      g.setBlocked(1, 1, false);
      g.setBlocked(38, 28, false);
      for (int round = 0; round < 5; ++round) {
        INFO("seed " << seed << " connectivity " << connectivity << " round " << round);
        const PlanResult& a = astar.plan(q);
        const PlanResult& d = dstar.plan(q);
        REQUIRE(d.status == a.status);
        if (a.status == Status::Reached) {
          CHECK(d.length == Approx(a.length).epsilon(1e-9));
          requireGridRoute(g, d, q);
        }
        CHECK(dstar.repaired() == (round > 0));
        repaired += dstar.repaired();
        // Twenty cells flip anywhere (the goal's stays free); the start moves along the route.
        for (int k = 0; k < 20; ++k) {
          const int x = int(rng.below(40)), y = int(rng.below(30));
          if (Cell{x, y} != cellOf(q.goal)) g.setBlocked(x, y, !g.blocked(x, y));
        }
        if (a.status == Status::Reached && a.path.size() > 4) q.start = a.path[3];
        g.setBlocked(cellOf(q.start).x, cellOf(q.start).y, false);
      }
    }
  }
  CHECK(repaired == 60 * 2 * 4);
}

TEST_CASE("D* Lite repairs changes near the robot for less than a fresh A*", "[dstar][incremental]") {
  // The paper's setting: the robot walks its route and finds a few cells ahead of it blocked.
  OccupancyGrid g = randomClutter(120, 120, 0.2, 11);
  const Vec2 goal(118, 118);
  Vec2 start(1, 1);
  g.setBlocked(1, 1, false);
  g.setBlocked(118, 118, false);
  DStarLitePlanner dstar(g);
  AStarPlanner astar(g);
  REQUIRE(dstar.plan({start, goal}).status == Status::Reached);
  std::int64_t repairs = 0, fresh = 0;
  for (int step = 0; step < 15; ++step) {
    const PlanResult& route = astar.plan({start, goal});
    REQUIRE(route.status == Status::Reached);
    REQUIRE(route.path.size() > 10);
    start = route.path[5];
    const Cell ahead = cellOf(route.path[8]);
    g.setBlocked(ahead.x, ahead.y, true);  // a cell of the route just ahead
    const PlanResult& d = dstar.plan({start, goal});
    const PlanResult& a = astar.plan({start, goal});
    REQUIRE(d.status == a.status);
    CHECK(d.length == Approx(a.length).epsilon(1e-9));
    CHECK(dstar.changedCells() == 1);
    repairs += d.expansions;
    fresh += a.expansions;
  }
  INFO("repairs " << repairs << " expansions, fresh A* " << fresh);
  CHECK(repairs * 4 < fresh);
}

TEST_CASE("D* Lite: no path, a goal that moves, a blocked start", "[dstar][incremental]") {
  OccupancyGrid g(20, 10);
  DStarLitePlanner d(g);
  REQUIRE(d.plan({Vec2(2, 5), Vec2(17, 5)}).status == Status::Reached);
  g.fillRect(10, 0, 10, 9);  // a wall across
  CHECK(d.plan({Vec2(2, 5), Vec2(17, 5)}).status == Status::NoPath);
  CHECK(d.repaired());
  g.fillRect(10, 4, 10, 5, false);  // a door
  const PlanResult& r = d.plan({Vec2(3, 5), Vec2(17, 5)});
  REQUIRE(r.status == Status::Reached);
  requireGridRoute(g, r, {Vec2(3, 5), Vec2(17, 5)});
  CHECK(d.plan({Vec2(3, 5), Vec2(17, 2)}).status == Status::Reached);
  CHECK_FALSE(d.repaired());  // another goal: a fresh search
  CHECK(d.plan({Vec2(10, 1), Vec2(17, 2)}).status == Status::InvalidStart);
}

TEST_CASE("the space-time reference waits for a disc to clear a lane and keeps clear of it", "[spacetime][simulation]") {
  // A lane 3 cells wide; a disc sweeps across it at x = 20, so a robot driving at full speed would
  // meet it there; the reference times its way past.
  const OccupancyGrid g = lane(40);
  const std::vector<MovingDisc> discs = {disc(0.8, {Vec2(20, 1), Vec2(20, 3)}, 1.0)};
  SpaceTimePlanner reference(g, discs);
  const SpaceTimeParams p = laneParams(0.3);
  reference.setParams(p);
  const PlanResult& r = reference.plan({Vec2(2, 2), Vec2(37, 2)});
  REQUIRE(r.status == Status::Reached);
  CHECK(reference.keptClearance() == 0.3);
  REQUIRE(r.path.front() == Vec2(2, 2));
  CHECK(r.path.back() == Vec2(37, 2));
  // One point per tick, at most speed * dt apart, clear of the disc where it is at that tick.
  for (std::size_t k = 0; k < r.path.size(); ++k) {
    if (k > 0) CHECK((r.path[k] - r.path[k - 1]).norm() <= p.speed * p.dt + 1e-9);
    const Vec2 at = movingDiscPosition(discs[0], double(k) * p.dt);
    CHECK((r.path[k] - at).norm() - 0.8 - 0.4 >= 0.3 - 1e-9);
    CHECK(g.free(cellOf(r.path[k])));
  }
  // A disc parked in the lane for ever: no trajectory, and it says so.
  const std::vector<MovingDisc> parked = {disc(1.2, {Vec2(20, 2)}, 0.0)};
  SpaceTimePlanner blocked(g, parked);
  blocked.setParams(p);
  const PlanResult& b = blocked.plan({Vec2(2, 2), Vec2(37, 2)});
  CHECK(b.status == Status::NoPath);
  CHECK(b.message.find("no collision-free trajectory") != std::string::npos);
  // Too many states for its budget: refused before it allocates, naming the count.
  SpaceTimeParams tiny = p;
  tiny.maxStates = 1000;
  blocked.setParams(tiny);
  CHECK_THAT(blocked.plan({Vec2(2, 2), Vec2(37, 2)}).message, Catch::Contains("states (cells x ticks)"));
}

TEST_CASE("the space-time reference keeps 0 when no trajectory keeps the clearance", "[spacetime][simulation]") {
  // The disc fills the lane but for a gap too narrow for the clearance asked.
  const OccupancyGrid g = lane(30);
  const std::vector<MovingDisc> discs = {disc(0.45, {Vec2(15, 2)}, 0.0)};
  SpaceTimePlanner reference(g, discs);
  reference.setParams(laneParams(1.0));
  const PlanResult& r = reference.plan({Vec2(2, 2), Vec2(27, 2)});
  REQUIRE(r.status == Status::Reached);
  CHECK(reference.keptClearance() == 0.0);
  CHECK(r.message.find("keeps 0") != std::string::npos);
}
