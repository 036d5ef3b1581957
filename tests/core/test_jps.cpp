// Jump Point Search (Harabor & Grastien 2011, no corner cutting) and Lazy Theta* (Nash, Koenig,
// Tovey 2010): optimal JPS lengths against the reference Dijkstra and A*, slicing, events and
// drawing of the jump points; Lazy Theta*'s paths and its one line-of-sight test per expansion.
#include "helpers.hpp"

#include <set>

using namespace fstest;

namespace {
struct Recorder : EventSink {
  std::vector<Event> events;
  void onEvent(const Event& e) override { events.push_back(e); }
  bool wantsHighVolume() const override { return true; }
};

struct PointRecorder : DebugDraw {
  std::vector<std::pair<Vec2, Color>> points;
  int lines = 0;
  void line(const Vec2&, const Vec2&, Color, float) override { ++lines; }
  void point(const Vec2& p, float, Color c) override { points.emplace_back(p, c); }
  void cell(Cell, Color) override {}
};

bool sameColor(Color a, Color b) { return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a; }
}  // namespace

TEST_CASE("JPS equals the reference Dijkstra and A* on random maps", "[jps]") {
  int reached = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const int w = 20 + int(seed % 5) * 17, h = 15 + int(seed % 7) * 9;
    const OccupancyGrid g = randomClutter(w, h, 0.05 + 0.05 * double(seed % 6), seed);
    SplitMix64 rng(seed * 31);
    JpsPlanner jps(g);
    AStarPlanner astar(g);
    for (int k = 0; k < 12; ++k) {
      const Cell s{int(rng.below(std::uint64_t(w))), int(rng.below(std::uint64_t(h)))};
      const Cell t{int(rng.below(std::uint64_t(w))), int(rng.below(std::uint64_t(h)))};
      if (g.blocked(s) || g.blocked(t)) continue;
      const Query q{centreOf(s), centreOf(t)};
      INFO("seed " << seed << " from (" << s.x << "," << s.y << ") to (" << t.x << "," << t.y << ")");
      const PlanResult r = jps.plan(q);
      const PlanResult a = astar.plan(q);
      const double ref = dijkstra(g, s, t, 8);
      if (std::isinf(ref)) {
        REQUIRE(r.status == Status::NoPath);
        continue;
      }
      REQUIRE(r.status == Status::Reached);
      REQUIRE(r.length == Approx(ref).margin(1e-9));
      REQUIRE(r.length == Approx(a.length).margin(1e-9));
      requireValid(g, r, q);
      // The path is every cell of the route, one move apart, as A*'s.
      for (std::size_t i = 1; i < r.path.size(); ++i) REQUIRE((r.path[i] - r.path[i - 1]).lpNorm<Eigen::Infinity>() == 1.0);
      ++reached;
    }
  }
  REQUIRE(reached > 300);
}

TEST_CASE("JPS: open map, corridors, no corner cutting, start == goal, invalid queries, the bound", "[jps]") {
  OccupancyGrid open(40, 30);
  JpsPlanner jps(open);
  const PlanResult& diagonal = jps.plan(Query{Vec2(2, 2), Vec2(12, 22)});
  REQUIRE(diagonal.status == Status::Reached);
  REQUIRE(diagonal.length == Approx(10 * std::sqrt(2.0) + 10));
  REQUIRE(diagonal.expansions <= 2);  // the goal is in sight from the start
  // Boxed in by two blocked orthogonal neighbours: no diagonal way out.
  OccupancyGrid boxed(3, 3);
  boxed.setBlocked(1, 0);
  boxed.setBlocked(0, 1);
  REQUIRE(JpsPlanner(boxed).plan(Query{Vec2(0, 0), Vec2(2, 2)}).status == Status::NoPath);
  const PlanResult& same = jps.plan(Query{Vec2(5, 5), Vec2(5, 5)});
  REQUIRE(same.status == Status::Reached);
  REQUIRE(same.length == 0.0);
  REQUIRE(jps.plan(Query{Vec2(-1, 0), Vec2(3, 3)}).status == Status::InvalidStart);
  REQUIRE(jps.plan(Query{Vec2(0, 0), Vec2(40, 3)}).status == Status::InvalidGoal);
  // A wall with one gap far from the straight line: the route squeezes through the gap.
  OccupancyGrid wall(60, 40);
  wall.fillRect(30, 0, 30, 39);
  wall.setBlocked(30, 35, false);
  const Query across{Vec2(5, 5), Vec2(55, 5)};
  const PlanResult r = JpsPlanner(wall).plan(across);
  REQUIRE(r.status == Status::Reached);
  REQUIRE(r.length == Approx(dijkstra(wall, Cell{5, 5}, Cell{55, 5}, 8)).margin(1e-9));
  requireValid(wall, r, across);
  AStarParams tiny;
  tiny.maxExpansions = 2;
  REQUIRE(JpsPlanner(wall, tiny).plan(across).status == Status::IterationLimit);
  // Grids one cell wide or tall.
  OccupancyGrid row(50, 1), column(1, 50);
  REQUIRE(JpsPlanner(row).plan(Query{Vec2(0, 0), Vec2(49, 0)}).length == Approx(49.0));
  REQUIRE(JpsPlanner(column).plan(Query{Vec2(0, 49), Vec2(0, 0)}).length == Approx(49.0));
}

TEST_CASE("JPS in slices equals JPS in one go, and reuses its buffers", "[jps][slicing]") {
  for (const char* name : {"case2", "maze", "two_traps", "random_clutter", "arena"}) {
    const auto s = scenario(name);
    INFO(name);
    JpsPlanner one(s.grid);
    const PlanResult full = one.plan(queryOf(s));
    for (std::int64_t budget : {1, 2, 7}) {
      JpsPlanner sliced(s.grid);
      sliced.reset(queryOf(s));
      for (int guard = 0; guard < 1000000 && !isFinished(sliced.step(budget)); ++guard) {
      }
      REQUIRE(sliced.result().status == full.status);
      REQUIRE(sliced.result().path == full.path);
      REQUIRE(sliced.result().expansions == full.expansions);
    }
  }
  requireReuseGivesFresh<JpsPlanner>(9);
}

TEST_CASE("JPS reports each expanded jump point as an event and draws the jump points", "[jps][events]") {
  const auto s = scenario("case2");
  JpsPlanner jps(s.grid);
  Recorder sink;
  jps.setEventSink(&sink);
  const PlanResult& r = jps.plan(queryOf(s));
  REQUIRE(r.status == Status::Reached);
  std::set<std::pair<int, int>> expanded;
  for (const Event& e : sink.events)
    if (e.type == EventType::NodeExpanded) {
      REQUIRE(e.algorithm == Algorithm::Jps);
      expanded.insert({int(e.at.x()), int(e.at.y())});
    }
  REQUIRE(std::int64_t(expanded.size()) == r.expansions);
  REQUIRE(r.expansions > 1);
  // Far fewer nodes than A*'s on the same query.
  REQUIRE(r.expansions * 10 < AStarPlanner(s.grid).plan(queryOf(s)).expansions);
  // The route's jump points: the path's turning points are among them, each one an expanded
  // node (or the start / goal), and they are drawn in the jump-point colour.
  const std::vector<Cell> jumps = jps.jumpPoints();
  REQUIRE(jumps.size() >= 2);
  REQUIRE(centreOf(jumps.front()) == r.path.front());
  REQUIRE(centreOf(jumps.back()) == r.path.back());
  for (std::size_t i = 1; i + 1 < jumps.size(); ++i) REQUIRE(expanded.count({jumps[i].x, jumps[i].y}) == 1);
  PointRecorder draw;
  jps.debugDraw(draw);
  REQUIRE(draw.lines > 0);
  std::set<std::pair<int, int>> drawn;
  for (const auto& [p, c] : draw.points)
    if (sameColor(c, palette::jumpPoint)) drawn.insert({int(p.x()), int(p.y())});
  for (const Cell& c : jumps) REQUIRE(drawn.count({c.x, c.y}) == 1);
  for (const auto& e : expanded) REQUIRE(drawn.count(e) == 1);
}

TEST_CASE("Lazy Theta*: valid any-angle paths no longer than A*, one line-of-sight test per expansion at most", "[theta]") {
  int reached = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const OccupancyGrid g = randomClutter(48, 36, 0.05 * double(1 + seed % 5), seed);
    SplitMix64 rng(seed * 7);
    ThetaStarPlanner theta(g);
    AStarPlanner astar(g);
    for (int k = 0; k < 8; ++k) {
      const Cell s{int(rng.below(48)), int(rng.below(36))}, t{int(rng.below(48)), int(rng.below(36))};
      if (g.blocked(s) || g.blocked(t)) continue;
      const Query q{centreOf(s), centreOf(t)};
      INFO("seed " << seed << " from (" << s.x << "," << s.y << ") to (" << t.x << "," << t.y << ")");
      const PlanResult& a = astar.plan(q);
      const PlanResult& r = theta.plan(q);
      REQUIRE(r.status == a.status);
      if (r.status != Status::Reached) continue;
      ++reached;
      requireValid(g, r, q);
      REQUIRE(r.length <= a.length + 1e-9);
      REQUIRE(r.length >= (q.goal - q.start).norm() - 1e-9);
      // Every segment is a line of sight (requireValid), and the lazy check is made at most once
      // per expanded node (the final string pulling adds a few over the turning points).
      const GridSearch& search = theta.search();
      REQUIRE(search.lineOfSightChecks() - search.stringPullingChecks() <= r.expansions);
    }
  }
  REQUIRE(reached > 150);
  // On an open map the path is the straight line.
  OccupancyGrid open(50, 50);
  ThetaStarPlanner theta(open);
  const PlanResult& line = theta.plan(Query{Vec2(3, 4), Vec2(41, 17)});
  REQUIRE(line.path.size() == 2);
  REQUIRE(line.length == Approx((Vec2(41, 17) - Vec2(3, 4)).norm()));
}

TEST_CASE("Lazy Theta* in slices equals one go", "[theta][slicing]") {
  const auto s = scenario("case2");
  ThetaStarPlanner one(s.grid);
  const PlanResult full = one.plan(queryOf(s));
  for (std::int64_t budget : {1, 13, 1000}) {
    ThetaStarPlanner sliced(s.grid);
    sliced.reset(queryOf(s));
    for (int guard = 0; guard < 10000000 && !isFinished(sliced.step(budget)); ++guard) {
    }
    REQUIRE(sliced.result().path == full.path);
    REQUIRE(sliced.result().expansions == full.expansions);
    REQUIRE(sliced.search().lineOfSightChecks() == one.search().lineOfSightChecks());
  }
}
