// A* (Hart, Nilsson, Raphael 1968) and Theta*: optimality against Moving AI and Dijkstra.
#include "helpers.hpp"

#include <sstream>

using namespace fstest;

namespace {
struct ScenRun {
  int checked = 0;
  int offOptimum = 0;
  std::string firstProblem;
};

/// Every query of maps/MAP.map.scen through `planner`: reached, valid, and the .scen optimum.
ScenRun runScen(const std::string& map, Algorithm algo) {
  const OccupancyGrid grid = io::parseMovingAiMap(*assets::find("maps/" + map + ".map"), map);
  const auto queries = io::parseMovingAiScen(*assets::find("maps/" + map + ".map.scen"), map + ".scen");
  AStarPlanner astar(grid);
  JpsPlanner jps(grid);
  Planner& planner = algo == Algorithm::Jps ? static_cast<Planner&>(jps) : static_cast<Planner&>(astar);
  ScenRun run;
  for (const auto& q : queries) {
    const Query query{centreOf(q.start), centreOf(q.goal)};
    const PlanResult& r = planner.plan(query);
    ++run.checked;
    if (r.status != Status::Reached || std::abs(r.length - q.optimalLength) > 1e-3) {
      if (run.offOptimum++ == 0) {
        std::ostringstream out;
        out << "line " << q.line << ": status " << statusName(r.status) << " length " << r.length << " optimal "
            << q.optimalLength;
        run.firstProblem = out.str();
      }
    } else {
      const PathCheck c = validatePath(grid, r.path, query.start, query.goal);
      if (!c.valid && run.offOptimum++ == 0) run.firstProblem = "line " + std::to_string(q.line) + ": " + c.problem;
    }
  }
  return run;
}
}  // namespace

TEST_CASE("A* and JPS 8-connected equal the .scen optimum on every query of every Moving AI .scen", "[astar][jps][movingai]") {
  for (const char* map : {"arena", "lak304d", "64room_000"}) {
    for (Algorithm algo : {Algorithm::AStar, Algorithm::Jps}) {
      const auto run = runScen(map, algo);
      INFO(map << " " << algorithmName(algo) << ": " << run.firstProblem);
      REQUIRE(run.checked >= 160);
      REQUIRE(run.offOptimum == 0);
    }
  }
}

TEST_CASE("A* equals a reference Dijkstra on random maps, 4- and 8-connected", "[astar]") {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const OccupancyGrid g = randomClutter(40, 30, 0.3, seed);
    SplitMix64 rng(seed * 77);
    for (int k = 0; k < 5; ++k) {
      Cell s{int(rng.below(40)), int(rng.below(30))}, t{int(rng.below(40)), int(rng.below(30))};
      if (g.blocked(s) || g.blocked(t)) continue;
      for (int conn : {4, 8}) {
        AStarParams p;
        p.connectivity = conn;
        p.heuristic = conn == 4 ? Heuristic::Manhattan : Heuristic::Octile;
        AStarPlanner a(g, p);
        const Query q{centreOf(s), centreOf(t)};
        const PlanResult& r = a.plan(q);
        const double ref = dijkstra(g, s, t, conn);
        if (std::isinf(ref)) {
          REQUIRE(r.status == Status::NoPath);
        } else {
          REQUIRE(r.status == Status::Reached);
          REQUIRE(r.length == Approx(ref).margin(1e-9));
          requireValid(g, r, q);
        }
      }
    }
  }
}

TEST_CASE("A* never cuts a corner", "[astar]") {
  OccupancyGrid g(3, 3);
  g.setBlocked(1, 0);
  g.setBlocked(0, 1);
  AStarPlanner a(g);
  // (0,0) is boxed in by two blocked orthogonal neighbours: the diagonal to (1,1) is not allowed.
  REQUIRE(a.plan(Query{Vec2(0, 0), Vec2(2, 2)}).status == Status::NoPath);
  OccupancyGrid h(3, 2);
  h.setBlocked(1, 0);
  AStarPlanner around(h);
  const PlanResult& r = around.plan(Query{Vec2(0, 0), Vec2(2, 1)});
  REQUIRE(r.status == Status::Reached);
  // The diagonal (0,0)-(1,1) would pass the blocked (1,0): refused, so the path goes round: 3 steps.
  REQUIRE(r.length == Approx(3.0));
}

TEST_CASE("A* straight-line lengths for each heuristic and connectivity", "[astar]") {
  OccupancyGrid g(30, 30);
  for (Heuristic h : {Heuristic::Manhattan, Heuristic::Octile, Heuristic::Euclidean}) {
    AStarParams p;
    p.heuristic = h;
    p.connectivity = 8;
    REQUIRE(AStarPlanner(g, p).plan(Query{Vec2(2, 2), Vec2(12, 22)}).length == Approx(10 * std::sqrt(2.0) + 10));
    p.connectivity = 4;
    REQUIRE(AStarPlanner(g, p).plan(Query{Vec2(2, 2), Vec2(12, 22)}).length == Approx(30));
  }
}

TEST_CASE("A* reports invalid queries, start == goal and the expansion bound", "[astar]") {
  OccupancyGrid g(10, 10);
  g.setBlocked(5, 5);
  AStarPlanner a(g);
  REQUIRE(a.plan(Query{Vec2(-1, 0), Vec2(3, 3)}).status == Status::InvalidStart);
  REQUIRE(a.plan(Query{Vec2(5, 5), Vec2(3, 3)}).status == Status::InvalidStart);
  REQUIRE(a.plan(Query{Vec2(0, 0), Vec2(5, 5)}).status == Status::InvalidGoal);
  REQUIRE(a.plan(Query{Vec2(0, 0), Vec2(10, 3)}).status == Status::InvalidGoal);
  REQUIRE(a.plan(Query{Vec2(0, 0), Vec2(std::nan(""), 3)}).status == Status::InvalidGoal);
  const PlanResult& same = a.plan(Query{Vec2(2, 2), Vec2(2, 2)});
  REQUIRE(same.status == Status::Reached);
  REQUIRE(same.length == 0.0);
  AStarParams tiny;
  tiny.maxExpansions = 3;
  REQUIRE(AStarPlanner(g, tiny).plan(Query{Vec2(0, 0), Vec2(9, 9)}).status == Status::IterationLimit);
}

TEST_CASE("A* reuses its buffers: repeated and interleaved queries give the fresh results", "[astar]") {
  requireReuseGivesFresh<AStarPlanner>(5);
}

TEST_CASE("A* in slices equals A* in one go", "[astar][slicing]") {
  const auto s = scenario("case2");
  for (long budget : {1L, 13L, 1000L}) {
    AStarPlanner one(s.grid), sliced(s.grid);
    const PlanResult full = one.plan(queryOf(s));
    sliced.reset(queryOf(s));
    long calls = 0;
    while (!isFinished(sliced.step(budget))) ++calls;
    REQUIRE(sliced.result().path == full.path);
    REQUIRE(sliced.result().expansions == full.expansions);
    REQUIRE(calls >= full.expansions / budget - 1);
  }
}

TEST_CASE("Theta* is any-angle: no longer than A*, no shorter than the straight line, valid", "[theta]") {
  for (const char* name : {"case1", "case2", "utrap", "random_clutter", "arena"}) {
    const auto s = scenario(name);
    const Query q = queryOf(s);
    const PlanResult a = AStarPlanner(s.grid).plan(q);
    const PlanResult t = ThetaStarPlanner(s.grid).plan(q);
    INFO(name);
    REQUIRE(t.status == Status::Reached);
    REQUIRE(t.length <= a.length + 1e-9);
    REQUIRE(t.length >= (q.goal - q.start).norm() - 1e-9);
    requireValid(s.grid, t, q);
  }
}
