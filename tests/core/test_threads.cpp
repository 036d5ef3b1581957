// Planning on several threads, as `fieldstar batch --jobs N` and a multi-threaded library user do:
// one World shared by planners made before the threads start (each thread owns its planner), and
// simulations with their own worlds on their own threads. Each thread must give the results one
// thread gives. The ThreadSanitizer build (scripts/test --tsan) runs these: a data race there is a
// report and a failed run, not a rare wrong answer.
#include "helpers.hpp"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

using namespace fieldstar;
using namespace fstest;

namespace {

struct Outcome {
  Status status = Status::Running;
  double length = 0.0;
  std::int64_t expansions = 0, iterations = 0;
  std::size_t points = 0;
  bool operator==(const Outcome& o) const {
    return status == o.status && length == o.length && expansions == o.expansions && iterations == o.iterations &&
           points == o.points;
  }
};

Outcome outcomeOf(const PlanResult& r) { return Outcome{r.status, r.length, r.expansions, r.iterations, r.path.size()}; }

/// Queries between free cells of `grid`, spread over the map by a fixed stride (no randomness).
std::vector<Query> queriesOn(const OccupancyGrid& grid, std::size_t count) {
  std::vector<Cell> free;
  for (int y = 0; y < grid.height(); y += 7)
    for (int x = 0; x < grid.width(); x += 11)
      if (!grid.blocked(x, y)) free.push_back(Cell{x, y});
  std::vector<Query> queries;
  for (std::size_t k = 0; k < count && free.size() > 1; ++k) {
    const Cell a = free[(k * 37) % free.size()], b = free[(k * 101 + free.size() / 2) % free.size()];
    queries.push_back(Query{centreOf(a), centreOf(b)});
  }
  return queries;
}

}  // namespace

TEST_CASE("planners on four threads sharing one World give the one-thread results", "[threads]") {
  const io::Scenario s = scenario("case2");
  World world(s.grid, s.config.field);
  const std::vector<Query> queries = queriesOn(world.grid(), 24);
  REQUIRE(queries.size() == 24);
  const Algorithm kinds[] = {Algorithm::AStar, Algorithm::Hybrid, Algorithm::ThetaStar, Algorithm::ModifiedApf};
  // One thread first: the reference.
  std::vector<Outcome> reference(queries.size());
  for (std::size_t k = 0; k < queries.size(); ++k)
    reference[k] = outcomeOf(makePlanner(kinds[k % 4], world, s.config)->plan(queries[k]));
  // Then four threads, each with its own planner of each kind, made here (as batch does: the
  // distance field exists before any thread), taking every fourth query.
  constexpr std::size_t kThreads = 4;
  std::vector<std::vector<std::unique_ptr<Planner>>> planners(kThreads);
  for (auto& own : planners)
    for (Algorithm a : kinds) own.push_back(makePlanner(a, world, s.config));
  std::vector<Outcome> threaded(queries.size());
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t k = t; k < queries.size(); k += kThreads) threaded[k] = outcomeOf(planners[t][k % 4]->plan(queries[k]));
    });
  for (std::thread& th : threads) th.join();
  for (std::size_t k = 0; k < queries.size(); ++k) {
    INFO("query " << k << ", " << algorithmName(kinds[k % 4]));
    CHECK(threaded[k] == reference[k]);
  }
  CHECK(std::count_if(reference.begin(), reference.end(), [](const Outcome& o) { return o.status == Status::Reached; }) >= 12);
}

TEST_CASE("simulations on three threads, each with its own world, give the one-thread results", "[threads][simulation]") {
  const char* names[] = {"moving_corridor", "moving_door", "moving_corridor"};
  const Algorithm algos[] = {Algorithm::Hybrid, Algorithm::Hybrid, Algorithm::AStar};
  auto simulate = [&](std::size_t i) {
    const io::Scenario s = scenario(names[i]);
    Simulation sim(s.grid, centreOf(s.start), centreOf(s.goal), s.robot, s.moving, algos[i], s.config);
    sim.run();
    return std::vector<double>{double(int(sim.status())), sim.time(),   double(sim.replans()),
                               double(sim.plans()),       sim.length(), sim.position().x(),
                               sim.position().y()};
  };
  std::vector<std::vector<double>> reference, threaded(3);
  for (std::size_t i = 0; i < 3; ++i) reference.push_back(simulate(i));
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < 3; ++i) threads.emplace_back([&, i] { threaded[i] = simulate(i); });
  for (std::thread& th : threads) th.join();
  for (std::size_t i = 0; i < 3; ++i) {
    INFO(names[i] << " " << algorithmName(algos[i]));
    CHECK(threaded[i] == reference[i]);
    CHECK(SimulationStatus(int(reference[i][0])) == SimulationStatus::Reached);
  }
}
