// fieldstar Google Benchmark targets. Build with -DFIELDSTAR_BUILD_BENCH=ON, run
//   build-bench/bench/fieldstar_bench
// Counters: ns_per_cell / ns_per_exp / ns_per_query are seconds per item (kInvert), shown with an
// SI prefix ("12.3n" = 12.3 ns).
#include "fieldstar/assets.hpp"
#include "fieldstar/astar.hpp"
#include "fieldstar/field.hpp"
#include "fieldstar/fusion.hpp"
#include "fieldstar/generate.hpp"
#include "fieldstar/io/movingai.hpp"
#include "fieldstar/jps.hpp"
#include "fieldstar/world.hpp"

#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace {
using namespace fieldstar;

const benchmark::Counter::Flags kPerItem = benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert;

io::Scenario scenario(const std::string& name) { return assets::loadScenario(name); }

Query queryOf(const io::Scenario& s) { return Query{centreOf(s.start), centreOf(s.goal)}; }

// ---- field build -------------------------------------------------------------------------------

void BM_FieldBuild(benchmark::State& state) {
  const int n = int(state.range(0));
  const OccupancyGrid grid = randomClutter(n, n, 0.2, 42);
  for (auto _ : state) {
    DistanceField field(grid);
    benchmark::DoNotOptimize(field.rhoAt(n / 2, n / 2));
  }
  state.counters["ns_per_cell"] = benchmark::Counter(double(grid.cellCount()), kPerItem);
}
BENCHMARK(BM_FieldBuild)->RangeMultiplier(2)->Range(256, 1024)->Unit(benchmark::kMillisecond);

// The same build into existing buffers (World::setGrid after an edit, or a new map of the same
// size): no allocation, no first-touch page faults, which a fresh DistanceField pays.
void BM_FieldRebuild(benchmark::State& state) {
  const int n = int(state.range(0));
  const OccupancyGrid grid = randomClutter(n, n, 0.2, 42);
  DistanceField field(grid);
  for (auto _ : state) {
    field.build(grid);
    benchmark::DoNotOptimize(field.rhoAt(n / 2, n / 2));
  }
  state.counters["ns_per_cell"] = benchmark::Counter(double(grid.cellCount()), kPerItem);
}
BENCHMARK(BM_FieldRebuild)->RangeMultiplier(2)->Range(256, 1024)->Unit(benchmark::kMillisecond);

void BM_DistanceTransformOnly(benchmark::State& state) {
  const int n = int(state.range(0));
  const OccupancyGrid grid = randomClutter(n, n, 0.2, 42);
  std::vector<float> out;
  for (auto _ : state) {
    squaredDistanceTransform(grid, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["ns_per_cell"] = benchmark::Counter(double(grid.cellCount()), kPerItem);
}
BENCHMARK(BM_DistanceTransformOnly)->RangeMultiplier(2)->Range(256, 1024)->Unit(benchmark::kMillisecond);

// ---- A*, JPS and Lazy Theta* over the Moving AI queries --------------------------------------

// Every query of maps/MAP.map.scen through one planner of kind `algo` (buffers reused, as a batch).
// Counters: ns per query and per expansion; for Theta*, line-of-sight tests per query.
void BM_MovingAi(benchmark::State& state, const std::string& map, Algorithm algo) {
  const auto mapText = assets::find("maps/" + map + ".map");
  const auto scenText = assets::find("maps/" + map + ".map.scen");
  if (!mapText || !scenText) {
    state.SkipWithError(("no embedded " + map).c_str());
    return;
  }
  const OccupancyGrid grid = io::parseMovingAiMap(*mapText, map);
  const auto scen = io::parseMovingAiScen(*scenText, map);
  std::vector<Query> queries;
  for (const auto& q : scen) queries.push_back(Query{centreOf(q.start), centreOf(q.goal)});
  AStarPlanner astar(grid, defaultAStarParams());
  JpsPlanner jps(grid, defaultAStarParams());
  ThetaStarPlanner theta(grid, defaultAStarParams());
  AStarPlanner& planner = algo == Algorithm::Jps         ? static_cast<AStarPlanner&>(jps)
                          : algo == Algorithm::ThetaStar ? static_cast<AStarPlanner&>(theta)
                                                         : astar;
  std::int64_t expansions = 0, sightTests = 0;
  for (const auto& q : queries) {
    expansions += planner.plan(q).expansions;
    sightTests += planner.search().lineOfSightChecks();
  }
  for (auto _ : state) {
    for (const auto& q : queries) benchmark::DoNotOptimize(planner.plan(q).length);
  }
  state.counters["queries"] = double(queries.size());
  state.counters["ns_per_query"] = benchmark::Counter(double(queries.size()), kPerItem);
  state.counters["ns_per_exp"] = benchmark::Counter(double(expansions), kPerItem);
  if (algo == Algorithm::ThetaStar) state.counters["los_per_query"] = double(sightTests) / double(queries.size());
}
void BM_AStarMovingAi(benchmark::State& state, const std::string& map) { BM_MovingAi(state, map, Algorithm::AStar); }
void BM_JpsMovingAi(benchmark::State& state, const std::string& map) { BM_MovingAi(state, map, Algorithm::Jps); }
void BM_ThetaMovingAi(benchmark::State& state, const std::string& map) { BM_MovingAi(state, map, Algorithm::ThetaStar); }
BENCHMARK_CAPTURE(BM_AStarMovingAi, arena, std::string("arena"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AStarMovingAi, 64room_000, std::string("64room_000"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AStarMovingAi, lak304d, std::string("lak304d"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_JpsMovingAi, arena, std::string("arena"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_JpsMovingAi, 64room_000, std::string("64room_000"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_JpsMovingAi, lak304d, std::string("lak304d"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ThetaMovingAi, arena, std::string("arena"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ThetaMovingAi, lak304d, std::string("lak304d"))->Unit(benchmark::kMillisecond);

// ---- APF descent on Case I --------------------------------------------------------------------

template <class P>
void runApf(benchmark::State& state) {
  const io::Scenario s = scenario("case1");
  const World world(s.grid, s.config.field);
  P planner(world.grid(), world.distance(), s.config.field, s.config.apf);
  const Query q = queryOf(s);
  long iterations = planner.plan(q).iterations;
  if (planner.result().status != Status::Reached) state.SkipWithError("APF did not reach the goal on case1");
  for (auto _ : state) benchmark::DoNotOptimize(planner.plan(q).length);
  state.counters["steps"] = double(iterations);
  state.counters["ns_per_step"] = benchmark::Counter(double(iterations), kPerItem);
}
void BM_ApfCase1(benchmark::State& state) { runApf<TraditionalApfPlanner>(state); }
BENCHMARK(BM_ApfCase1)->Unit(benchmark::kMicrosecond);

void BM_ModifiedApfCase1(benchmark::State& state) {
  const io::Scenario s = scenario("case1");
  const World world(s.grid, s.config.field);
  ModifiedApfPlanner planner(world.grid(), world.distance(), s.config.field, s.config.apf, s.config.modifiedApf);
  const Query q = queryOf(s);
  const long iterations = planner.plan(q).iterations;
  for (auto _ : state) benchmark::DoNotOptimize(planner.plan(q).length);
  state.counters["steps"] = double(iterations);
  state.counters["ns_per_step"] = benchmark::Counter(double(iterations), kPerItem);
}
BENCHMARK(BM_ModifiedApfCase1)->Unit(benchmark::kMicrosecond);

// ---- the hybrid on Case II --------------------------------------------------------------------

// Field built inside the timed region: World construction + planner + plan, as a one-shot run.
void BM_HybridCase2_WithFieldBuild(benchmark::State& state) {
  const io::Scenario s = scenario("case2");
  const Query q = queryOf(s);
  Status status = Status::Running;
  for (auto _ : state) {
    const World world(s.grid, s.config.field);
    auto planner = makePlanner(Algorithm::Hybrid, world, s.config);
    status = planner->plan(q).status;
    benchmark::DoNotOptimize(planner->result().length);
  }
  if (status != Status::Reached) state.SkipWithError("hybrid did not reach the goal on case2");
}
BENCHMARK(BM_HybridCase2_WithFieldBuild)->Unit(benchmark::kMillisecond);

// Field built once per map (outside the timed region); the planner is reused across runs.
void BM_HybridCase2_FieldReused(benchmark::State& state) {
  const io::Scenario s = scenario("case2");
  const World world(s.grid, s.config.field);
  auto planner = makePlanner(Algorithm::Hybrid, world, s.config);
  const Query q = queryOf(s);
  const PlanResult& r = planner->plan(q);
  if (r.status != Status::Reached) state.SkipWithError("hybrid did not reach the goal on case2");
  const long expansions = r.expansions, iterations = r.iterations;
  for (auto _ : state) benchmark::DoNotOptimize(planner->plan(q).length);
  state.counters["expansions"] = double(expansions);
  state.counters["apf_steps"] = double(iterations);
}
BENCHMARK(BM_HybridCase2_FieldReused)->Unit(benchmark::kMicrosecond);

// Case II field build alone (460 x 360).
void BM_FieldBuildCase2(benchmark::State& state) {
  const io::Scenario s = scenario("case2");
  for (auto _ : state) {
    DistanceField field(s.grid, s.config.field.borderIsObstacle, s.config.field.minimumDistance);
    benchmark::DoNotOptimize(field.rhoAt(0, 0));
  }
  state.counters["ns_per_cell"] = benchmark::Counter(double(s.grid.cellCount()), kPerItem);
}
BENCHMARK(BM_FieldBuildCase2)->Unit(benchmark::kMillisecond);

// ---- A* 4- and 8-connected on Case II (the paper's A* is 4-connected Manhattan) ----------------

void BM_AStarCase2(benchmark::State& state) {
  const io::Scenario s = scenario("case2");
  AStarParams p = state.range(0) == 4 ? paperAStarParams() : defaultAStarParams();
  AStarPlanner planner(s.grid, p);
  const Query q = queryOf(s);
  const PlanResult& r = planner.plan(q);
  if (r.status != Status::Reached) state.SkipWithError("A* did not reach the goal on case2");
  const long expansions = r.expansions;
  const double length = r.length;
  for (auto _ : state) benchmark::DoNotOptimize(planner.plan(q).length);
  state.counters["expansions"] = double(expansions);
  state.counters["length"] = length;
  state.counters["ns_per_exp"] = benchmark::Counter(double(expansions), kPerItem);
}
BENCHMARK(BM_AStarCase2)->Arg(4)->Arg(8)->ArgName("connectivity")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
