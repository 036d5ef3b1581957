// Property tests on >= 1000 seeded random maps with traps (U-cups, walls with gaps, clutter;
// 30..80 cells a side). For each map, with start and goal on free cells:
//   - robust hybrid (default config) reaches the goal exactly when A* does, else ends NoPath; it
//     expands at most 1.5x the cells of one plain A* from the start (the hedge, docs/algorithm.md
//     "work bound"), and its path is at most length-bound (1.15) times A*'s;
//   - every path returned as Reached is valid (validatePath);
//   - A* 8- and 4-connected lengths and JPS lengths equal a reference Dijkstra's, JPS reaches the
//     goal exactly when A* does, and a JPS run in slices gives the one-shot path;
//   - Theta* length <= A* length;
//   - paper-mode hybrid, APF and modified APF always end; no run hits its deadline.
// Set FIELDSTAR_PROPERTY_MAPS to change the number of maps (default 1000).
#include "reference.hpp"

#include "fieldstar/fieldstar.hpp"
#include "fieldstar/path.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>

using namespace fieldstar;

namespace {

int mapCount() {
  if (const char* s = std::getenv("FIELDSTAR_PROPERTY_MAPS")) return std::max(1, std::atoi(s));
  return 1000;
}

// A run that hangs would show up as Timeout instead of hanging the suite.
constexpr double kDeadlineMs = 20000.0;

const PlanResult& run(Planner& p, const Query& q) {
  p.setTermination(Termination::after(kDeadlineMs));
  return p.plan(q);
}

std::string describe(std::uint64_t seed, const fsref::TrapMap& m) {
  std::ostringstream o;
  o << "seed " << seed << ": " << m.grid.width() << "x" << m.grid.height() << " start (" << m.start.x << "," << m.start.y
    << ") goal (" << m.goal.x << "," << m.goal.y << ") cups " << m.cups << " walls " << m.walls;
  return o.str();
}

void checkReachedValid(const OccupancyGrid& g, const PlanResult& r, const Query& q, const char* who) {
  if (r.status != Status::Reached) return;
  const PathCheck c = validatePath(g, r.path, q.start, q.goal);
  INFO(who << ": " << c.problem << " at index " << c.index);
  CHECK(c.valid);
}

}  // namespace

TEST_CASE("random trap maps: planners agree with Dijkstra and with each other", "[property]") {
  const int maps = mapCount();
  int astarReached = 0, jpsReached = 0, hybridReached = 0, paperReached = 0, apfReached = 0, mapfReached = 0;
  long hybridMinima = 0;
  int maxHandoffs = 0, maxPaperHandoffs = 0;
  double maxThetaRatio = 0.0, maxWorkRatio = 0.0, maxLengthRatio = 0.0, lengthRatioSum = 0.0;
  int hedgeWins = 0;
  const PlannerConfig robust = defaultPlannerConfig();
  const PlannerConfig paper = paperPlannerConfig();
  AStarParams four = defaultAStarParams();
  four.connectivity = 4;
  four.heuristic = Heuristic::Manhattan;

  for (int i = 0; i < maps; ++i) {
    const std::uint64_t seed = std::uint64_t(i);
    const fsref::TrapMap m = fsref::trapMap(seed);
    INFO(describe(seed, m));
    World world(m.grid, robust.field);
    const OccupancyGrid& g = world.grid();
    const Query q{centreOf(m.start), centreOf(m.goal)};

    AStarPlanner astar(g);
    const PlanResult a8 = run(astar, q);
    const double d8 = fsref::dijkstra(g, m.start, m.goal, 8);
    if (std::isfinite(d8)) {
      REQUIRE(a8.status == Status::Reached);
      CHECK(a8.length == Approx(d8).margin(1e-6));
      ++astarReached;
    } else {
      REQUIRE(a8.status == Status::NoPath);
    }
    checkReachedValid(g, a8, q, "A* 8");

    JpsPlanner jps(g);
    const PlanResult j = run(jps, q);
    REQUIRE(j.status == a8.status);
    if (j.status == Status::Reached) {
      CHECK(j.length == Approx(d8).margin(1e-6));
      ++jpsReached;
    }
    checkReachedValid(g, j, q, "JPS");
    if (i % 10 == 0) {  // sliced: three expansions a step
      JpsPlanner sliced(g);
      sliced.reset(q);
      for (int guard = 0; guard < 1000000 && !isFinished(sliced.step(3)); ++guard) {
      }
      CHECK(sliced.result().status == j.status);
      CHECK(sliced.result().path == j.path);
      CHECK(sliced.result().expansions == j.expansions);
    }

    AStarPlanner astar4(g, four);
    const PlanResult a4 = run(astar4, q);
    const double d4 = fsref::dijkstra(g, m.start, m.goal, 4);
    CHECK(std::isfinite(d4) == std::isfinite(d8));  // no corner cutting: same reachability
    if (std::isfinite(d4)) {
      REQUIRE(a4.status == Status::Reached);
      CHECK(a4.length == Approx(d4).margin(1e-6));
    } else {
      CHECK(a4.status == Status::NoPath);
    }
    checkReachedValid(g, a4, q, "A* 4");

    ThetaStarPlanner theta(g);
    const PlanResult& t = run(theta, q);
    CHECK(t.status == a8.status);
    checkReachedValid(g, t, q, "Theta*");
    if (t.status == Status::Reached && a8.status == Status::Reached) {
      CHECK(t.length <= a8.length + 1e-9);
      if (a8.length > 0) maxThetaRatio = std::max(maxThetaRatio, t.length / a8.length);
    }

    FusionPlanner hybrid(g, world.distance(), robust);
    const PlanResult& h = run(hybrid, q);
    {
      INFO("robust hybrid: " << statusName(h.status) << ": " << h.message);
      if (a8.status == Status::Reached) CHECK(h.status == Status::Reached);
      else CHECK(h.status == Status::NoPath);
    }
    checkReachedValid(g, h, q, "robust hybrid");
    {
      // The work bound: every expansion of every search the hybrid ran (on JPS, the default
      // engine), against one run of that engine alone.
      INFO("robust hybrid expansions " << h.expansions << ", JPS " << j.expansions);
      CHECK(double(h.expansions) <= 1.5 * double(j.expansions));
      if (j.expansions > 0) maxWorkRatio = std::max(maxWorkRatio, double(h.expansions) / double(j.expansions));
    }
    if (i % 4 == 0) {
      // The same bound on the A* engine, against one A*.
      PlannerConfig onAStar = robust;
      onAStar.fusion.search = HybridSearch::AStar;
      FusionPlanner hybridAStar(g, world.distance(), onAStar);
      const PlanResult& ha = run(hybridAStar, q);
      INFO("robust hybrid on A*: expansions " << ha.expansions << ", A* " << a8.expansions);
      if (a8.status == Status::Reached) CHECK(ha.status == Status::Reached);
      CHECK(double(ha.expansions) <= 1.5 * double(a8.expansions));
      checkReachedValid(g, ha, q, "robust hybrid on A*");
    }
    if (h.status == Status::Reached && a8.status == Status::Reached && a8.length > 0) {
      INFO("robust hybrid length " << h.length << ", A* " << a8.length);
      CHECK(h.length <= robust.fusion.lengthBound * a8.length + 1e-9);
      maxLengthRatio = std::max(maxLengthRatio, h.length / a8.length);
      lengthRatioSum += h.length / a8.length;
    }
    hedgeWins += h.countEvents(EventType::HedgeWon);
    if (h.status == Status::Reached) ++hybridReached;
    hybridMinima += h.localMinimumCount();
    maxHandoffs = std::max(maxHandoffs, h.countEvents(EventType::HandoffToAStar));

    FusionPlanner paperHybrid(g, world.distance(), paper);
    const PlanResult& p = run(paperHybrid, q);
    CHECK(isFinished(p.status));
    CHECK(p.status != Status::Timeout);
    CHECK(p.status != Status::Cancelled);
    checkReachedValid(g, p, q, "paper hybrid");
    if (p.status == Status::Reached) ++paperReached;
    if (a8.status != Status::Reached) CHECK(p.status != Status::Reached);
    maxPaperHandoffs = std::max(maxPaperHandoffs, p.countEvents(EventType::HandoffToAStar));

    TraditionalApfPlanner apf(g, world.distance());
    const PlanResult& ap = run(apf, q);
    CHECK(isFinished(ap.status));
    CHECK(ap.status != Status::Timeout);
    checkReachedValid(g, ap, q, "APF");
    if (ap.status == Status::Reached) ++apfReached;

    ModifiedApfPlanner mapf(g, world.distance());
    const PlanResult& mp = run(mapf, q);
    CHECK(isFinished(mp.status));
    CHECK(mp.status != Status::Timeout);
    checkReachedValid(g, mp, q, "modified APF");
    if (mp.status == Status::Reached) ++mapfReached;
  }

  std::ostringstream o;
  o << "property figures: maps " << maps << ", A* reached " << astarReached << ", JPS reached " << jpsReached
    << ", robust hybrid reached " << hybridReached << ", paper hybrid reached " << paperReached << ", APF reached " << apfReached
    << ", modified APF reached " << mapfReached << ", robust hybrid mean local minima " << double(hybridMinima) / maps
    << ", max handoffs robust " << maxHandoffs << " / paper " << maxPaperHandoffs << ", max Theta*/A* length ratio "
    << maxThetaRatio << "; robust hybrid: expansions / JPS's at most " << maxWorkRatio << ", length mean "
    << lengthRatioSum / std::max(1, astarReached) << " max " << maxLengthRatio << ", A* hedge won " << hedgeWins << " runs";
  WARN(o.str());
  CHECK(hybridReached == astarReached);
  CHECK(jpsReached == astarReached);
}

TEST_CASE("random trap maps: start equal to goal, endpoints outside the map or NaN", "[property]") {
  const PlannerConfig robust = defaultPlannerConfig();
  for (int i = 0; i < 100; ++i) {
    const fsref::TrapMap m = fsref::trapMap(std::uint64_t(100000 + i), 30, 40);
    INFO(describe(std::uint64_t(100000 + i), m));
    World world(m.grid, robust.field);
    const OccupancyGrid& g = world.grid();
    for (const PlannerInfo& info : planners()) {
      const Algorithm a = info.algorithm;
      INFO(algorithmName(a));
      auto p = makePlanner(a, world, robust);
      const Query same{centreOf(m.start), centreOf(m.start)};
      const PlanResult& r = run(*p, same);
      CHECK(r.status == Status::Reached);
      checkReachedValid(g, r, same, "start == goal");
      // Outside the map, both ways.
      CHECK(run(*p, Query{Vec2(-3, 2), centreOf(m.goal)}).status == Status::InvalidStart);
      CHECK(run(*p, Query{centreOf(m.start), Vec2(g.width() + 5.0, 1)}).status == Status::InvalidGoal);
      CHECK(run(*p, Query{Vec2(std::nan(""), 2), centreOf(m.goal)}).status == Status::InvalidStart);
    }
  }
}

TEST_CASE("random trap maps with a robot radius: optimal on the inflated grid, clear by the radius", "[property]") {
  // Every fifth map of the main test, radius 0.5 to 1.55 cells.
  const int maps = std::max(1, mapCount() / 5);
  int astarReached = 0, hybridReached = 0, invalid = 0;
  double smallestMargin = std::numeric_limits<double>::infinity();  // clearance - radius over all paths
  for (int i = 0; i < maps; ++i) {
    const std::uint64_t seed = std::uint64_t(i) * 5;
    const fsref::TrapMap m = fsref::trapMap(seed);
    INFO(describe(seed, m));
    PlannerConfig config = defaultPlannerConfig();
    config.footprint.radius = 0.5 + 0.35 * double(i % 4);
    const double radius = config.footprint.radius;
    INFO("radius " << radius);
    World world(m.grid, config.field);
    const Query q{centreOf(m.start), centreOf(m.goal)};
    const OccupancyGrid inflated = inflateForRadius(m.grid, radius, Inflation::Centres);
    const auto astar = makePlanner(Algorithm::AStar, world, config);
    const PlanResult a = run(*astar, q);
    if (inflated.blocked(m.start) || inflated.blocked(m.goal)) {
      CHECK((a.status == Status::InvalidStart || a.status == Status::InvalidGoal));
      ++invalid;
      continue;
    }
    const double optimum = fsref::dijkstra(inflated, m.start, m.goal, 8);
    REQUIRE(a.status == (std::isfinite(optimum) ? Status::Reached : Status::NoPath));
    const auto jps = makePlanner(Algorithm::Jps, world, config);
    const PlanResult j = run(*jps, q);
    CHECK(j.status == a.status);
    if (a.status == Status::Reached) {
      ++astarReached;
      CHECK(a.length == Approx(optimum).margin(1e-6));
      CHECK(j.length == Approx(optimum).margin(1e-6));
      smallestMargin = std::min({smallestMargin, pathClearance(m.grid, a.path) - radius, pathClearance(m.grid, j.path) - radius});
    }
    const auto hybrid = makePlanner(Algorithm::Hybrid, world, config);
    const PlanResult h = run(*hybrid, q);
    // The hybrid takes the start and goal A* takes and reaches where it does: its field parts move
    // on whole cells, its hedge A* over centres (and alone when the whole-cell rule refuses a point).
    CHECK(h.status == a.status);
    if (h.status == Status::Reached) {
      ++hybridReached;
      smallestMargin = std::min(smallestMargin, pathClearance(m.grid, h.path) - radius);
    }
    CHECK(smallestMargin >= -1e-9);
  }
  WARN("radius maps " << maps << ": A* reached " << astarReached << ", hybrid reached " << hybridReached
                      << ", start or goal too near a wall " << invalid << ", smallest clearance - radius " << smallestMargin);
  CHECK(astarReached > maps / 4);
}
