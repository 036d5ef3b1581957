// Terrain costs on seeded random trap maps: A* (4- and 8-connected) under costs finds the cost of
// a reference Dijkstra in doubles (relative 1e-9: the costed search adds the exact cell costs in
// doubles), and reports it as PlanResult::cost; JPS and Theta* run the costed A*; the hybrid's A*
// parts use the costs. Grey images (cost 255 / g) against a Dijkstra written here from the grey
// values alone. Inflation: monotone in cost-scaling.
#include "reference.hpp"

#include "fieldstar/fieldstar.hpp"
#include "fieldstar/path.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <string>
#include <utility>
#include <vector>

using namespace fieldstar;

namespace {

// Patches of cost 1..40 over a cost-1 ground, and per-cell noise in a quarter of the cells.
CostMap randomCosts(const OccupancyGrid& g, std::uint64_t seed) {
  SplitMix64 rng(seed ^ 0xC057C057ull);
  CostMap c(g.width(), g.height());
  const int patches = int(rng.below(8));
  for (int k = 0; k < patches; ++k) {
    const int x0 = int(rng.below(std::uint64_t(g.width()))), y0 = int(rng.below(std::uint64_t(g.height())));
    const int x1 = x0 + int(rng.below(20)), y1 = y0 + int(rng.below(20));
    c.fillRect(x0, y0, x1, y1, 1.0 + 39.0 * rng.uniform());
  }
  for (std::size_t i = 0; i < c.cellCount(); ++i)
    if (rng.below(4) == 0) c.setCost(i, 1.0 + 9.0 * rng.uniform());
  return c;
}

bool close(double a, double b) {
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

}  // namespace

TEST_CASE("costs: A*, JPS and Theta* under random terrain costs equal a reference Dijkstra", "[property][costs]") {
  constexpr int kMaps = 300;
  int reached = 0;
  for (int seed = 0; seed < kMaps; ++seed) {
    const fsref::TrapMap m = fsref::trapMap(std::uint64_t(seed) + 7000, 20, 50);
    const CostMap costs = randomCosts(m.grid, std::uint64_t(seed));
    const Query q{centreOf(m.start), centreOf(m.goal)};
    for (int connectivity : {4, 8}) {
      AStarParams p;
      p.connectivity = connectivity;
      p.heuristic = connectivity == 4 ? Heuristic::Manhattan : Heuristic::Octile;
      const double expected = fsref::costedDijkstra(m.grid, costs, m.start, m.goal, connectivity);
      AStarPlanner astar(m.grid, p);
      astar.setCosts(&costs);
      const PlanResult& r = astar.plan(q);
      INFO("seed " << seed << ", " << connectivity << "-connected, expected " << expected);
      REQUIRE((r.status == Status::Reached) == std::isfinite(expected));
      if (r.status != Status::Reached) continue;
      ++reached;
      REQUIRE(astar.search().costed());
      REQUIRE(close(astar.search().routeCost(), expected));
      REQUIRE(close(r.cost, expected));  // pathCost of the route: the line integral
      REQUIRE(validatePath(m.grid, r.path, q.start, q.goal).valid);
      if (connectivity == 8) {
        JpsPlanner jps(m.grid, p);
        jps.setCosts(&costs);
        REQUIRE(jps.plan(q).status == Status::Reached);
        REQUIRE(jps.search().kind() == SearchKind::AStar);  // JPS runs the costed A*
        REQUIRE(close(jps.result().cost, expected));
        ThetaStarPlanner theta(m.grid, p);
        theta.setCosts(&costs);
        REQUIRE(theta.plan(q).status == Status::Reached);
        REQUIRE(close(theta.result().cost, expected));
      }
    }
  }
  REQUIRE(reached > kMaps);  // most maps connect start and goal
}

namespace {

// A random grey image over the map: grey 0 (a wall) on its blocked cells and on a few free ones,
// else 1..255 (cost 255 / g: 1 to 255), mostly light with dark patches.
std::vector<std::uint16_t> randomGrey(const OccupancyGrid& g, std::uint64_t seed) {
  SplitMix64 rng(seed ^ 0x62E762E7ull);
  std::vector<std::uint16_t> grey(g.cellCount());
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      const std::uint64_t kind = rng.below(10);
      const std::uint16_t v = kind == 0 ? 0 : kind < 3 ? std::uint16_t(1 + rng.below(255)) : std::uint16_t(200 + rng.below(56));
      grey[g.index(x, y)] = g.blocked(x, y) ? 0 : v;
    }
  return grey;
}

// The optimum of 8-connected moves (no corner cutting, as A*), a move costing its length times
// the mean of its two cells' costs 255 / g, computed from the grey values alone; grey 0 and
// blocked cells are walls (infinite cost). Infinity when the goal is cut off.
double greyDijkstra(const OccupancyGrid& g, const std::vector<std::uint16_t>& grey, Cell s, Cell t) {
  const int w = g.width(), h = g.height();
  auto open = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && grey[g.index(x, y)] != 0; };
  auto cost = [&](int x, int y) { return 255.0 / double(grey[g.index(x, y)]); };
  std::vector<double> dist(g.cellCount(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[g.index(s.x, s.y)] = 0.0;
  queue.push({0.0, g.index(s.x, s.y)});
  while (!queue.empty()) {
    const auto [d, i] = queue.top();
    queue.pop();
    if (d > dist[i]) continue;
    const int x = int(i % std::size_t(w)), y = int(i / std::size_t(w));
    if (x == t.x && y == t.y) return d;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !open(x + dx, y + dy)) continue;
        if (dx != 0 && dy != 0 && (!open(x + dx, y) || !open(x, y + dy))) continue;
        const double step = (dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0;
        const double nd = d + step * 0.5 * (cost(x, y) + cost(x + dx, y + dy));
        const std::size_t j = g.index(x + dx, y + dy);
        if (nd < dist[j]) dist[j] = nd, queue.push({nd, j});
      }
  }
  return std::numeric_limits<double>::infinity();
}

// The cost of a route of neighbouring cell centres, move by move, from the grey values.
double greyRouteCost(const std::vector<Vec2>& path, const OccupancyGrid& g, const std::vector<std::uint16_t>& grey) {
  double total = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Vec2 a = path[k - 1], b = path[k];
    const double ca = 255.0 / grey[g.index(int(a.x()), int(a.y()))], cb = 255.0 / grey[g.index(int(b.x()), int(b.y()))];
    total += (b - a).norm() * 0.5 * (ca + cb);
  }
  return total;
}

// The line integral of the grey costs along a polyline (cell (x, y) is the unit square around
// (x, y); walls and cells outside count 1): every edge crossing of a segment collected and
// sorted, each piece at the cost of the cell holding its midpoint.
double greyLineIntegral(const std::vector<Vec2>& path, const OccupancyGrid& g, const std::vector<std::uint16_t>& grey) {
  auto costAt = [&](double px, double py) {
    const int x = int(std::floor(px + 0.5)), y = int(std::floor(py + 0.5));
    if (x < 0 || y < 0 || x >= g.width() || y >= g.height() || grey[g.index(x, y)] == 0) return 1.0;
    return 255.0 / grey[g.index(x, y)];
  };
  double total = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Vec2 a = path[k - 1], b = path[k];
    std::vector<double> ts = {0.0, 1.0};
    for (int axis = 0; axis < 2; ++axis) {
      const double from = a[axis], to = b[axis];
      if (from == to) continue;
      for (double e = std::floor(std::min(from, to) - 0.5) + 0.5; e <= std::max(from, to); e += 1.0) {
        const double t = (e - from) / (to - from);
        if (t > 0.0 && t < 1.0) ts.push_back(t);
      }
    }
    std::sort(ts.begin(), ts.end());
    const double len = (b - a).norm();
    for (std::size_t i = 1; i < ts.size(); ++i) {
      const double tm = 0.5 * (ts[i - 1] + ts[i]);
      total += (ts[i] - ts[i - 1]) * len * costAt(a.x() + tm * (b.x() - a.x()), a.y() + tm * (b.y() - a.y()));
    }
  }
  return total;
}

double relative(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

}  // namespace

TEST_CASE("costs: under grey-image costs A* is optimal in doubles and reports its path's exact cost", "[property][costs]") {
  constexpr int kMaps = 200;
  int reached = 0;
  double worstOptimum = 0.0, worstCost = 0.0;
  for (int seed = 0; seed < kMaps; ++seed) {
    const fsref::TrapMap m = fsref::trapMap(std::uint64_t(seed) + 7700, 20, 50);
    const std::vector<std::uint16_t> grey = randomGrey(m.grid, std::uint64_t(seed));
    const CostMap costs = CostMap::fromGrey(m.grid.width(), m.grid.height(), grey, 255);
    OccupancyGrid grid = m.grid;
    blockWalls(grid, costs);
    grid.setBlocked(m.start.x, m.start.y, false);
    grid.setBlocked(m.goal.x, m.goal.y, false);
    if (costs.wall(costs.index(m.start.x, m.start.y)) || costs.wall(costs.index(m.goal.x, m.goal.y))) continue;
    const double expected = greyDijkstra(grid, grey, m.start, m.goal);
    const Query q{centreOf(m.start), centreOf(m.goal)};
    AStarPlanner astar(grid);
    astar.setCosts(&costs);
    const PlanResult& r = astar.plan(q);
    INFO("seed " << seed << ", expected " << expected);
    REQUIRE((r.status == Status::Reached) == std::isfinite(expected));
    if (r.status != Status::Reached) continue;
    ++reached;
    REQUIRE(validatePath(grid, r.path, q.start, q.goal).valid);
    const double actual = greyRouteCost(r.path, grid, grey);  // the returned path's own cost
    worstOptimum = std::max(worstOptimum, relative(actual, expected));
    worstCost = std::max(worstCost, relative(r.cost, actual));
    REQUIRE(actual <= expected * (1.0 + 1e-6));  // optimal to 1e-6
    REQUIRE(relative(r.cost, actual) <= 1e-9);   // cost is the path's cost
    REQUIRE(relative(astar.search().routeCost(), actual) <= 1e-9);
    ThetaStarPlanner theta(grid);  // Theta* runs the costed A*: the same exact cost
    theta.setCosts(&costs);
    REQUIRE(theta.plan(q).status == Status::Reached);
    REQUIRE(relative(theta.result().cost, greyRouteCost(theta.result().path, grid, grey)) <= 1e-9);
  }
  WARN("grey costs: " << reached << " routes; worst relative excess over the optimum " << worstOptimum
                      << ", worst relative error of cost " << worstCost);
  REQUIRE(reached > kMaps / 2);
}

TEST_CASE("costs: every planner's cost under grey-image costs is its path's exact line integral", "[property][costs]") {
  int checked = 0;
  for (int seed = 0; seed < 60; ++seed) {
    const fsref::TrapMap m = fsref::trapMap(std::uint64_t(seed) + 7900, 20, 50);
    const std::vector<std::uint16_t> grey = randomGrey(m.grid, std::uint64_t(seed) + 11);
    if (grey[m.grid.index(m.start.x, m.start.y)] == 0 || grey[m.grid.index(m.goal.x, m.goal.y)] == 0) continue;
    World world(m.grid);
    world.setCosts(CostMap::fromGrey(m.grid.width(), m.grid.height(), grey, 255));
    const PlannerConfig config = defaultPlannerConfig();
    const Query q{centreOf(m.start), centreOf(m.goal)};
    for (const PlannerInfo& info : planners()) {
      const Algorithm a = info.algorithm;
      const auto planner = makePlanner(a, world, config);
      const PlanResult& r = planner->plan(q);
      if (r.path.size() < 2) continue;
      INFO("seed " << seed << ", " << algorithmName(a) << ", cost " << r.cost);
      REQUIRE(relative(r.cost, greyLineIntegral(r.path, world.grid(), grey)) <= 1e-9);
      ++checked;
    }
  }
  REQUIRE(checked > 100);
}

TEST_CASE("costs: uniform cost 1 gives the uncosted A*'s lengths, the uniform Dijkstra's optimum", "[property][costs]") {
  for (int seed = 0; seed < 100; ++seed) {
    const fsref::TrapMap m = fsref::trapMap(std::uint64_t(seed) + 9100, 20, 50);
    const CostMap ones(m.grid.width(), m.grid.height());
    const Query q{centreOf(m.start), centreOf(m.goal)};
    AStarPlanner plain(m.grid);
    AStarPlanner costed(m.grid);
    costed.setCosts(&ones);
    const PlanResult& a = plain.plan(q);
    const PlanResult& b = costed.plan(q);
    INFO("seed " << seed);
    REQUIRE(a.status == b.status);
    if (a.status != Status::Reached) continue;
    REQUIRE(close(plain.search().routeCost(), costed.search().routeCost()));
    REQUIRE(close(costed.search().routeCost(), fsref::dijkstra(m.grid, m.start, m.goal, 8)));
    REQUIRE(close(a.cost, a.length));  // without costs the cost is the length
    REQUIRE(close(b.cost, a.length));
  }
}

TEST_CASE("costs: the hybrid's A* parts use the costs and its cost is reported", "[property][costs]") {
  int compared = 0;
  for (int seed = 0; seed < 60; ++seed) {
    const fsref::TrapMap m = fsref::trapMap(std::uint64_t(seed) + 9300, 20, 50);
    CostMap costs = randomCosts(m.grid, std::uint64_t(seed) + 1);
    World world(m.grid);
    world.setCosts(costs);
    PlannerConfig config = defaultPlannerConfig();
    const auto hybrid = makePlanner(Algorithm::Hybrid, world, config);
    REQUIRE(hybrid->costs() != nullptr);
    const Query q{centreOf(m.start), centreOf(m.goal)};
    const PlanResult& r = hybrid->plan(q);
    const double best = fsref::costedDijkstra(m.grid, *world.planningCosts(config), m.start, m.goal, 8);
    INFO("seed " << seed);
    REQUIRE((r.status == Status::Reached) == std::isfinite(best));
    if (r.status != Status::Reached) continue;
    REQUIRE(close(r.cost, pathCost(r.path, world.planningCosts(config))));
    // Any-angle segments may cut a grid route's cost a little; never far below the optimum.
    REQUIRE(r.cost >= 0.7 * best);
    ++compared;
  }
  REQUIRE(compared > 30);
}

TEST_CASE("costs: inflation never rises with a larger cost-scaling and is maxCost within the radius", "[property][costs]") {
  for (int seed = 0; seed < 40; ++seed) {
    const fsref::TrapMap m = fsref::trapMap(std::uint64_t(seed) + 9500, 20, 50);
    const DistanceField field(m.grid);
    CostParams p;
    p.inflationRadius = 6.0;
    p.maxCost = 30.0;
    const double radius = 0.25 * double(seed % 5);
    CostMap previous;
    for (double k : {0.0, 0.1, 0.5, 1.0, 2.0, 5.0, 20.0, 1000.0}) {
      p.costScaling = k;
      const CostMap c = combineCosts(nullptr, m.grid, &field, p, radius);
      for (int y = 0; y < m.grid.height(); ++y)
        for (int x = 0; x < m.grid.width(); ++x) {
          const std::size_t i = c.index(x, y);
          INFO("seed " << seed << ", K " << k << ", cell " << x << "," << y);
          if (m.grid.blocked(x, y)) {
            REQUIRE(c.wall(i));
            continue;
          }
          const double d = field.rhoAt(x, y);
          REQUIRE(c.cost(i) >= 1.0);
          REQUIRE(c.cost(i) <= p.maxCost);
          if (d >= p.inflationRadius) REQUIRE(c.cost(i) == 1.0);
          if (d < p.inflationRadius && d <= radius) REQUIRE(c.cost(i) == p.maxCost);
          if (!previous.empty()) REQUIRE(c.raw(i) <= previous.raw(i));
        }
      previous = c;
    }
  }
}

TEST_CASE("costs: shortcuts under costs never make a path dearer (the cost-blind ones do)", "[property][costs]") {
  int shortened = 0, dearerWhenBlind = 0, routes = 0;
  for (int seed = 0; seed < 200; ++seed) {
    const fsref::TrapMap m = fsref::trapMap(std::uint64_t(seed) + 9700, 20, 50);
    const CostMap costs = randomCosts(m.grid, std::uint64_t(seed) + 3);
    const Query q{centreOf(m.start), centreOf(m.goal)};
    // A cost-blind grid route through the terrain: its corners are what a shortcut may cut.
    AStarPlanner astar(m.grid);
    const PlanResult& r = astar.plan(q);
    if (r.status != Status::Reached || r.path.size() < 3) continue;
    ++routes;
    SearchGraph graph(m.grid);
    graph.buildBits();
    auto costOf = [&](const std::vector<int>& kept) {
      std::vector<Vec2> path;
      for (int i : kept) path.push_back(r.path[std::size_t(i)]);
      REQUIRE(validatePath(m.grid, path, q.start, q.goal).valid);
      return pathCost(path, &costs);
    };
    const double before = pathCost(r.path, &costs);
    const std::vector<int> aware = shortcutPath(graph, r.path, 0.0, &costs);
    const std::vector<int> blind = shortcutPath(graph, r.path, 0.0);
    INFO("seed " << seed);
    REQUIRE(costOf(aware) <= before * (1.0 + 1e-9));
    if (aware.size() < r.path.size()) ++shortened;
    if (costOf(blind) > before * (1.0 + 1e-9)) ++dearerWhenBlind;
  }
  REQUIRE(routes > 120);
  CHECK(shortened > routes / 2);  // the rule still shortens most paths
  CHECK(dearerWhenBlind > 0);     // and it matters: length-only shortcuts raise some costs
  WARN("shortcuts: " << routes << " routes, " << shortened << " shortened under costs, " << dearerWhenBlind
                     << " made dearer by cost-blind shortcuts");
}
