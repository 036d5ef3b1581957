// The memory budget (World, makePlanner, the readers) and the APF iteration bound.
#include "alloc_meter.hpp"

#include "fieldstar/assets.hpp"
#include "fieldstar/fieldstar.hpp"
#include "fieldstar/io/movingai.hpp"
#include "fieldstar/io/scenario.hpp"
#include "fieldstar/path.hpp"
#include "fieldstar/search_space.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <utility>

using namespace fieldstar;
using fsrobust::AllocationMeter;

namespace {
constexpr std::size_t kMiB = std::size_t(1) << 20;

io::ReadLimits budgetFor(Algorithm a, double limitMB) {
  io::ReadLimits limits;
  limits.memoryLimitMB = limitMB;
  limits.memoryBytesPerCell = memoryBytesPerCell(a);
  return limits;
}
}  // namespace

TEST_CASE("the estimate counts grid, field, search, path and APF history by algorithm", "[robustness][budget]") {
  const PlannerConfig c = defaultPlannerConfig();
  const long long cells = 1000LL * 500;
  const MemoryEstimate astar = estimateMemory(Algorithm::AStar, 1000, 500, c);
  CHECK(astar.grid == std::uint64_t(cells));
  CHECK(astar.field == 0);  // A* never builds the distance field
  CHECK(astar.search == std::uint64_t(cells) * GridSearch::bytesPerCell() + std::uint64_t(SearchGraph::bitsBytes(1000, 500)));
  // Lazy Theta* also counts its line-of-sight graph: moves, bits and the box sums.
  const MemoryEstimate theta = estimateMemory(Algorithm::ThetaStar, 1000, 500, c);
  CHECK(theta.search == astar.search + std::uint64_t(cells) * SearchGraph::bytesPerCell() +
                            std::uint64_t(SearchGraph::bitsBytes(1000, 500) + SearchGraph::sightBytes(1000, 500)));
  CHECK(astar.path > 0);
  CHECK(astar.history == 0);
  const MemoryEstimate apf = estimateMemory(Algorithm::Apf, 1000, 500, c);
  CHECK(apf.field == std::uint64_t(cells) * 4);  // rho only: gradients are taken from it
  CHECK(apf.search == 0);
  CHECK(apf.history == std::uint64_t(c.apf.maxIterations + 2) * sizeof(Vec2));
  const MemoryEstimate hybrid = estimateMemory(Algorithm::Hybrid, 1000, 500, c);
  CHECK(hybrid.total() > astar.total());
  CHECK(hybrid.history > apf.history);
  // The per-cell part the readers use is the estimate's per-cell part, less the padding of the
  // graph's bit lines (the estimate's is exact for the map's shape).
  const double bitPadding = SearchGraph::bitsBytes(1000, 500) - 0.25 * double(cells);
  CHECK(double(hybrid.grid + hybrid.field + hybrid.search + hybrid.path) -
            memoryBytesPerCell(Algorithm::Hybrid) * double(cells) ==
        Approx(bitPadding).margin(4));
  // No overflow for absurd sizes: saturates.
  CHECK(estimateMemory(Algorithm::Hybrid, 1LL << 40, 1LL << 40, c).total() == UINT64_MAX);
}

TEST_CASE("the estimate covers what a run really allocates", "[robustness][budget]") {
  // Measured through operator new: the grid, the field, the search, the path and the history are
  // all counted, so the estimate must be at least what the run allocated.
  for (const char* name : {"case2", "maze", "utrap"}) {
    for (const PlannerInfo& p : planners()) {
      const Algorithm a = p.algorithm;
      INFO(name << " " << algorithmName(a));
      io::Scenario s = assets::loadScenario(name);
      const MemoryEstimate e = estimateMemory(a, s.grid.width(), s.grid.height(), s.config);
      const AllocationMeter meter;
      {
        World world(s.grid, s.config.field);
        const auto planner = makePlanner(a, world, s.config);
        planner->plan(Query{centreOf(s.start), centreOf(s.goal)});
      }
      CHECK(meter.peakBytes() <= e.total());
    }
  }
}

TEST_CASE("a grid graph's bits and sums are what the estimate counts, for any map shape", "[robustness][budget]") {
  // Bit lines are padded to whole words with a guard word each side: on a thin map that is most
  // of them (a 1 x 40000 map's rows take 24 bytes a cell, not 2 bits).
  for (const auto& [w, h] : {std::pair{1, 40000}, {40000, 1}, {3, 7}, {300, 200}}) {
    INFO(w << "x" << h);
    const OccupancyGrid g(w, h);
    const double cells = double(w) * double(h);
    const double expected =
        cells * double(SearchGraph::bytesPerCell()) + SearchGraph::bitsBytes(w, h) + SearchGraph::sightBytes(w, h);
    const AllocationMeter meter;
    {
      SearchGraph graph(g);
      graph.buildSight();
      REQUIRE(graph.lineOfSight(0, 0, w - 1, h - 1));
    }
    CHECK(double(meter.peakBytes()) >= expected);
    CHECK(double(meter.peakBytes()) <= expected + 4096);  // vector rounding, nothing per cell more
    // And a whole Theta* run stays within its estimate there (on maps of some size: a few fixed
    // kilobytes, such as the open list's first 1024 items, are not in the estimate).
    if (cells < 10000) continue;
    const PlannerConfig config = defaultPlannerConfig();
    const MemoryEstimate e = estimateMemory(Algorithm::ThetaStar, w, h, config);
    const AllocationMeter run;
    {
      World world(g, config.field);
      REQUIRE(makePlanner(Algorithm::ThetaStar, world, config)->plan(Query{Vec2(0, 0), Vec2(w - 1, h - 1)}).status ==
              Status::Reached);
    }
    CHECK(run.peakBytes() <= e.total());
  }
}

TEST_CASE("a planner made again on the same world allocates nothing per cell", "[robustness][budget]") {
  // The first planner sizes the world's search arrays; the next one borrows them (search_space.hpp).
  const OccupancyGrid grid = io::parseMovingAiMap(*assets::find("maps/64room_000.map"), "64room_000.map");
  const std::size_t cells = grid.cellCount();
  const Query q{Vec2(202, 124), Vec2(394, 432)};  // across the map, 410 cells
  for (const PlannerInfo& p : planners()) {
    if (!(p.memory.searches > 0.0)) continue;  // the planners with search arrays to borrow
    const Algorithm a = p.algorithm;
    INFO(algorithmName(a));
    const PlannerConfig config = defaultPlannerConfig();
    World world(grid, config.field);
    world.distance();  // the field is the world's, built once: not the planners'
    std::size_t first = 0;
    {
      const AllocationMeter meter;
      makePlanner(a, world, config)->plan(q);
      first = meter.peakBytes();
    }
    const AllocationMeter meter;
    const auto again = makePlanner(a, world, config);
    REQUIRE(again->plan(q).status == Status::Reached);
    CHECK(first > cells * SearchRecords::bytesPerCell());  // the first one did allocate them
    CHECK(meter.peakBytes() < cells / 4);                  // the path, events and messages only
  }
}

TEST_CASE("a 16384x16384 run over the budget is refused before the grid is allocated", "[robustness][budget]") {
  // 7.6 GB for a hybrid run of this size, and no guard, before.
  const std::string header = "type octile\nheight 16384\nwidth 16384\nmap\n";
  const AllocationMeter meter;
  REQUIRE_THROWS_WITH(io::parseMovingAiMap(header, "big.map", budgetFor(Algorithm::Hybrid, 2048)),
                      Catch::Contains("big.map: map of 16384x16384 cells needs") && Catch::Contains("MB, limit 2048 MB"));
  CHECK(meter.peakBytes() < kMiB);
  // A budget that allows it leads to the next check: the rows are not there.
  REQUIRE_THROWS_WITH(io::parseMovingAiMap(header, "big.map", budgetFor(Algorithm::AStar, 1e6)),
                      Catch::Contains("expected 16384 map rows, found 0"));
  CHECK(meter.peakBytes() < kMiB);
  // Scenario maps (inline, generators) go through the same check.
  const std::string inline16k = R"({"map":{"width":16384,"height":16384},"start":[0,0],"goal":[1,1]})";
  REQUIRE_THROWS_WITH(io::parseScenario(inline16k, "s.json", nullptr, budgetFor(Algorithm::Hybrid, 2048)),
                      Catch::Contains("s.json:1: map of 16384x16384 cells needs") && Catch::Contains("limit 2048 MB"));
  CHECK(meter.peakBytes() < kMiB);
}

TEST_CASE("World and makePlanner refuse a run over the budget with needs N MB, limit M MB", "[robustness][budget]") {
  io::Scenario s = assets::loadScenario("case2");
  World world(s.grid, s.config.field);
  REQUIRE(world.memoryLimitMB() == kDefaultMemoryLimitMB);
  world.setMemoryLimitMB(1.0);
  const MemoryEstimate need = estimateMemory(Algorithm::Hybrid, s.grid.width(), s.grid.height(), s.config);
  const std::string expected = "hybrid on a " + std::to_string(s.grid.width()) + "x" + std::to_string(s.grid.height()) +
                               " map needs " + std::to_string(megabytesRoundedUp(need.total())) + " MB, limit 1 MB";
  REQUIRE_THROWS_WITH(makePlanner(Algorithm::Hybrid, world, s.config), Catch::StartsWith(expected));
  REQUIRE_THROWS_AS(makePlanner(Algorithm::Hybrid, world, s.config), MemoryLimitError);
  REQUIRE_FALSE(world.hasDistanceField());  // refused before the field was built
  // The distance field alone is checked too when it is asked for directly.
  world.setMemoryLimitMB(1e-3);
  REQUIRE_THROWS_WITH(world.distance(), Catch::Contains("the distance field of a") && Catch::Contains("limit 0.001 MB"));
  world.setMemoryLimitMB(0);  // no limit
  REQUIRE(makePlanner(Algorithm::Hybrid, world, s.config)->plan(Query{centreOf(s.start), centreOf(s.goal)}).status ==
          Status::Reached);
}

TEST_CASE("APF with a billion iterations and no stall test is refused, a smaller bound ends the run", "[robustness][apf]") {
  // --stall-iterations 1e9 --max-iterations 1e9 grew 70 MB/s before (path history unbounded in practice).
  io::Scenario s = assets::loadScenario("utrap");
  PlannerConfig c = s.config;
  setParameter(c, "stall-iterations", 1e9);
  setParameter(c, "max-iterations", 1e9);
  World world(s.grid, c.field);
  REQUIRE_THROWS_WITH(makePlanner(Algorithm::Apf, world, c),
                      Catch::Contains("apf on a") && Catch::Contains("limit 2048 MB") && Catch::Contains("APF history"));
  for (Algorithm a : {Algorithm::ModifiedApf, Algorithm::Hybrid}) REQUIRE_THROWS_AS(makePlanner(a, world, c), MemoryLimitError);
  // Within the budget the history is bounded by max-iterations: the run ends there.
  setParameter(c, "max-iterations", 5000);
  const auto apf = makePlanner(Algorithm::Apf, world, c);
  const PlanResult& r = apf->plan(Query{centreOf(s.start), centreOf(s.goal)});
  CHECK(r.status == Status::IterationLimit);
  CHECK(r.iterations == 5000);
  CHECK(r.path.size() == 5001);
}

TEST_CASE("robust hybrid reaches where APF creeps up a two-cell corridor for its whole bound", "[robustness][fusion]") {
  // Found by the 10-minute soak of fuzz_planners (corpus: regression-corridor-creep.bin): modified
  // APF oscillates across the corridor, each step a slightly better potential (no stall, no
  // minimum), and used all 20000 iterations; the robust hybrid then ended iteration_limit where
  // A* reached. The stall test (stall margin) now ends the creep earlier as a local minimum;
  // either way APF alone does not reach and the hybrid must.
  const char* rows[] = {"G..@....@..@.@@.", "@..@.@@.@..@.@@.", "@..@.@@.@..@.@@.", "@..@.@@.@..@.@@.",
                        "@..@.@@.@..@.@@.", "@..@.@@.@..@.@@.", "@..@.@@.@..@.@@.", "@..@.@@.@..@.@@.",
                        "@..@.@@.@..@.@@.", "@..@.@@.@..@.@@.", "@..@.@@.@..@.@@.", "@..@.@@.@..@.@@.",
                        "@..@.@@.@..@.@@.", "@..@.@@.@..@.@@.", "@..@.@@.@..@.@@.", "@.S@.@@.@..@.@@."};
  OccupancyGrid grid(16, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) grid.setBlocked(x, y, rows[y][x] == '@');
  const Query q{Vec2(2.3, 14.8), Vec2(-0.25, 0.4)};
  PlannerConfig config = defaultPlannerConfig();
  config.astar.connectivity = 4;
  config.astar.heuristic = Heuristic::Manhattan;
  World world(grid, config.field);
  REQUIRE(makePlanner(Algorithm::AStar, world, config)->plan(q).status == Status::Reached);
  // Fixed steps creep; long steps (the default) stop at once where no step lowers the potential.
  PlannerConfig fixedSteps = config;
  fixedSteps.apf.maxStepLength = fixedSteps.apf.stepLength;
  const PlanResult creep = makePlanner(Algorithm::ModifiedApf, world, fixedSteps)->plan(q);
  CHECK(creep.status != Status::Reached);  // the creep itself: bound or stall
  CHECK(creep.iterations > 1000);
  const PlanResult apf = makePlanner(Algorithm::ModifiedApf, world, config)->plan(q);
  CHECK(apf.status == Status::LocalMinimum);
  CHECK(apf.iterations < 100);
  for (const PlannerConfig& c : {config, fixedSteps}) {
    const auto hybrid = makePlanner(Algorithm::Hybrid, world, c);
    const PlanResult& r = hybrid->plan(q);
    REQUIRE(r.status == Status::Reached);
    const PathCheck check = validatePath(world.grid(), r.path, q.start, q.goal, 0.7072);
    INFO(check.problem);
    CHECK(check.valid);
  }
}
