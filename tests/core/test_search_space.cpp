// The grid searches' shared arrays (fieldstar/search_space.hpp): the exact line-of-sight walk
// against OccupancyGrid::segmentIsFree, graphs that follow grid edits, and records lent by a
// World's workspace to the planners made on it.
#include "helpers.hpp"

#include <random>

using namespace fstest;

namespace {

OccupancyGrid randomGrid(int w, int h, double density, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution wall(density);
  OccupancyGrid g(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (wall(rng)) g.setBlocked(x, y);
  return g;
}

// The exact answer for the segment between two cell centres: no blocked closed cell meets it.
// Doubled coordinates make every corner an integer; a cell meets the segment when their bounding
// boxes overlap and the cell's corners are not all strictly on one side of the segment's line.
bool exactSight(const OccupancyGrid& g, int x0, int y0, int x1, int y1) {
  const long long ax = 2LL * x0, ay = 2LL * y0, bx = 2LL * x1, by = 2LL * y1;
  for (int y = std::min(y0, y1) - 1; y <= std::max(y0, y1) + 1; ++y)
    for (int x = std::min(x0, x1) - 1; x <= std::max(x0, x1) + 1; ++x) {
      if (!g.inBounds(x, y) || g.free(x, y)) continue;
      const long long lx = 2LL * x - 1, hx = 2LL * x + 1, ly = 2LL * y - 1, hy = 2LL * y + 1;
      if (std::max(ax, bx) < lx || std::min(ax, bx) > hx || std::max(ay, by) < ly || std::min(ay, by) > hy) continue;
      int above = 0, below = 0;
      for (const long long cx : {lx, hx})
        for (const long long cy : {ly, hy}) {
          const long long side = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
          above += side > 0, below += side < 0;
        }
      if (above < 4 && below < 4) return false;
    }
  return true;
}

SearchGraph graphWith(const OccupancyGrid& g, GraphParts parts) {
  SearchGraph graph(g);
  if (parts == GraphParts::Sight) graph.buildSight();
  else graph.buildBits();
  return graph;
}

// Every pair of free cells: the integer walk (and, with `parts` Sight, the free-box answer before
// it) gives the exact answer, and segmentIsFree (floating point) never sees a blocked cell the walk
// misses (it may miss an exact corner touch itself). Returns the pairs seen.
std::size_t requireSameSightEverywhere(const OccupancyGrid& g, GraphParts parts) {
  const SearchGraph graph = graphWith(g, parts);
  std::size_t pairs = 0;
  for (int y0 = 0; y0 < g.height(); ++y0)
    for (int x0 = 0; x0 < g.width(); ++x0) {
      if (g.blocked(x0, y0)) continue;
      for (int y1 = 0; y1 < g.height(); ++y1)
        for (int x1 = 0; x1 < g.width(); ++x1) {
          if (g.blocked(x1, y1)) continue;
          const bool expected = exactSight(g, x0, y0, x1, y1);
          const bool walked = graph.lineOfSight(x0, y0, x1, y1);
          if (walked != expected || (walked && !g.segmentIsFree(Vec2(x0, y0), Vec2(x1, y1)))) {
            INFO("(" << x0 << "," << y0 << ") -> (" << x1 << "," << y1 << ") exact " << expected);
            REQUIRE(walked == expected);
            REQUIRE(g.segmentIsFree(Vec2(x0, y0), Vec2(x1, y1)));
          }
          ++pairs;
        }
    }
  return pairs;
}

}  // namespace

TEST_CASE("SearchGraph::lineOfSight is exact for every pair of cells of small grids", "[search][los]") {
  std::size_t pairs = 0, visible = 0;
  for (std::uint32_t seed = 1; seed <= 12; ++seed) {
    const OccupancyGrid g = randomGrid(9 + int(seed % 5), 7 + int(seed % 4), 0.08 * double(seed % 5), seed);
    pairs += requireSameSightEverywhere(g, GraphParts::Bits);
    pairs += requireSameSightEverywhere(g, GraphParts::Sight);
    SearchGraph graph(g);
    graph.buildBits();
    for (int y0 = 0; y0 < g.height(); ++y0)
      for (int x0 = 0; x0 < g.width(); ++x0)
        if (g.free(x0, y0) && g.free(g.width() - 1 - x0, g.height() - 1 - y0))
          visible += graph.lineOfSight(x0, y0, g.width() - 1 - x0, g.height() - 1 - y0) ? 1 : 0;
  }
  // Both answers occur: the comparison is not all "free" or all "blocked".
  CHECK(pairs > 100000);
  CHECK(visible > 20);
}

namespace {
struct SightCounts {
  int checked = 0, free = 0;
};

// `lines` random segments between free cells inside [x0, x1) x [y0, y1): lineOfSight's answer,
// with `parts` built, is the exact one.
SightCounts requireExactOnRandomLines(const OccupancyGrid& g, GraphParts parts, int lines, std::uint32_t seed, int xLo, int xHi) {
  const SearchGraph graph = graphWith(g, parts);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> px(xLo, xHi - 1), py(0, g.height() - 1);
  SightCounts counts;
  for (int k = 0; k < lines; ++k) {
    const int x0 = px(rng), y0 = py(rng), x1 = px(rng), y1 = py(rng);
    if (g.blocked(x0, y0) || g.blocked(x1, y1)) continue;
    const bool expected = exactSight(g, x0, y0, x1, y1);
    if (graph.lineOfSight(x0, y0, x1, y1) != expected) {
      INFO("(" << x0 << "," << y0 << ") -> (" << x1 << "," << y1 << ") exact " << expected);
      REQUIRE(graph.lineOfSight(x0, y0, x1, y1) == expected);
    }
    if (expected) REQUIRE(g.segmentIsFree(Vec2(x0, y0), Vec2(x1, y1)));
    ++counts.checked;
    counts.free += expected ? 1 : 0;
  }
  return counts;
}
}  // namespace

TEST_CASE("SearchGraph::lineOfSight is exact on long lines of a wide map", "[search][los]") {
  // Wider than 64 cells so that the runs cross words of the bit rows; lines of every slope.
  const OccupancyGrid g = randomGrid(203, 141, 0.01, 77);
  for (const GraphParts parts : {GraphParts::Bits, GraphParts::Sight}) {
    INFO("parts " << int(parts));
    const SightCounts counts = requireExactOnRandomLines(g, parts, 200000, 5, 0, g.width());
    CHECK(counts.checked > 150000);
    CHECK(counts.free > 1000);
    CHECK(counts.checked - counts.free > 1000);
  }
}

TEST_CASE("lineOfSight's free-box answer stays exact where its 16-bit sums wrap", "[search][los]") {
  // 300 x 400 cells: the left third 90 % walls (about 36,000 cells, so the sums pass 2^16 within
  // the map), the rest 0.2 %, where most boxes are free; boxes of 2^16 cells or more are walked.
  OccupancyGrid g = randomGrid(300, 400, 0.002, 91);
  std::mt19937 rng(92);
  std::bernoulli_distribution wall(0.9);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < 100; ++x)
      if (wall(rng)) g.setBlocked(x, y);
  const SightCounts right = requireExactOnRandomLines(g, GraphParts::Sight, 100000, 93, 100, 300);
  CHECK(right.free > 10000);
  CHECK(right.checked - right.free > 1000);
  requireExactOnRandomLines(g, GraphParts::Sight, 20000, 94, 0, 300);
  // A box holding exactly 2^16 walls sums to 0 modulo 2^16: it must be walked, not taken as free.
  // 257 x 256 cells, free only (0, 0), (256, 255) and 254 cells of row 0.
  OccupancyGrid full(257, 256);
  for (int y = 0; y < full.height(); ++y)
    for (int x = 0; x < full.width(); ++x)
      if (!(y == 0 && x < 255) && !(x == 256 && y == 255)) full.setBlocked(x, y);
  REQUIRE(full.cellCount() - 256 == 65536);
  CHECK_FALSE(graphWith(full, GraphParts::Sight).lineOfSight(0, 0, 256, 255));
  CHECK(graphWith(full, GraphParts::Sight).lineOfSight(0, 0, 254, 0));
}

TEST_CASE("SearchGraph::lineOfSight refuses corners and edges touched, as the Moving AI rule", "[search][los]") {
  OccupancyGrid g(5, 5);
  g.setBlocked(1, 0);
  SearchGraph graph(g);
  graph.buildBits();
  CHECK_FALSE(graph.lineOfSight(0, 0, 2, 0));  // through the blocked cell
  CHECK_FALSE(graph.lineOfSight(0, 1, 2, 0));  // meets (1,0)'s lower edge at (1, 0.5)
  CHECK_FALSE(graph.lineOfSight(0, 0, 2, 2));  // the diagonal touches (1,0)'s corner (0.5, 0.5)
  // A corner touched far along a steep line, which floating point can miss: (47.5, 20.5).
  OccupancyGrid wide(60, 50);
  wide.setBlocked(48, 20);
  SearchGraph wideGraph(wide);
  wideGraph.buildBits();
  CHECK_FALSE(wideGraph.lineOfSight(56, 46, 42, 4));
  CHECK(exactSight(wide, 56, 46, 42, 4) == false);
  CHECK(graph.lineOfSight(0, 1, 4, 1));
  CHECK(graph.lineOfSight(0, 4, 4, 1));
  CHECK(graph.lineOfSight(3, 3, 3, 3));
}

TEST_CASE("SearchGraph follows edits of its grid", "[search]") {
  OccupancyGrid g(6, 3);
  SearchGraph graph(g);
  graph.buildBits();
  SearchGraph sight(g);
  sight.buildSight();
  REQUIRE(graph.lineOfSight(0, 1, 5, 1));
  REQUIRE(sight.lineOfSight(0, 2, 5, 0));             // a free box
  REQUIRE((graph.moves()[g.index(2, 1)] & 2u) != 0);  // east of (2,1) is legal
  g.setBlocked(3, 1);
  CHECK_FALSE(graph.current());
  graph.refresh();
  sight.refresh();
  CHECK(graph.current());
  CHECK((graph.moves()[g.index(2, 1)] & 2u) == 0);
  CHECK_FALSE(graph.lineOfSight(0, 1, 5, 1));  // the bits were rebuilt too
  CHECK_FALSE(sight.lineOfSight(0, 2, 5, 0));  // and the sums
  CHECK(sight.lineOfSight(0, 2, 2, 0));
}

TEST_CASE("A World's planners borrow the same search records query after query", "[search][workspace]") {
  const io::Scenario s = scenario("case2");
  World world(s.grid, s.config.field);
  const SearchRecords* first = nullptr;
  PlanResult firstResult;
  {
    const auto astar = makePlanner(Algorithm::AStar, world, s.config);
    const auto* a = dynamic_cast<const AStarPlanner*>(astar.get());
    REQUIRE(a != nullptr);
    first = a->search().records();
    REQUIRE(first != nullptr);  // prepared when made, before any query
    CHECK(first->cells() == world.grid().cellCount());
    firstResult = astar->plan(queryOf(s));
  }
  CHECK(world.workspace().idleRecords() == 1);
  const auto again = makePlanner(Algorithm::AStar, world, s.config);
  CHECK(dynamic_cast<const AStarPlanner&>(*again).search().records() == first);
  const PlanResult& r = again->plan(queryOf(s));
  CHECK(r.path == firstResult.path);
  CHECK(r.expansions == firstResult.expansions);
  // Two planners at once get two sets; the workspace keeps at most a hybrid's worth when idle.
  {
    std::vector<std::unique_ptr<Planner>> many;
    for (int k = 0; k < 4; ++k) many.push_back(makePlanner(Algorithm::Hybrid, world, s.config));
    for (auto& p : many) CHECK(p->plan(queryOf(s)).status == Status::Reached);
  }
  CHECK(world.workspace().idleRecords() <= SearchWorkspace::kMaxIdleSearch + SearchWorkspace::kMaxIdleBasin);
}

TEST_CASE("Borrowed records give the same result as fresh ones, for every planner that searches", "[search][workspace]") {
  const io::Scenario s = scenario("maze");
  World world(s.grid, s.config.field);
  for (const PlannerInfo& p : planners()) {
    if (!(p.memory.searches > 0.0)) continue;
    const Algorithm a = p.algorithm;
    INFO(algorithmName(a));
    // A query of another kind first, so the borrowed records carry another search's stamps.
    makePlanner(Algorithm::Jps, world, s.config)->plan(Query{centreOf(s.goal), centreOf(s.start)});
    const PlanResult shared = makePlanner(a, world, s.config)->plan(queryOf(s));
    World fresh(s.grid, s.config.field);
    const PlanResult own = makePlanner(a, fresh, s.config)->plan(queryOf(s));
    CHECK(shared.status == own.status);
    CHECK(shared.path == own.path);
    CHECK(shared.expansions == own.expansions);
  }
}
