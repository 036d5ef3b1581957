// bench/first_query.cpp: a first query against its repeats. One planner is made for the map (its
// records fitted, pages touched) and plans the same query N times; each plan's time is printed.
// Under callgrind, with a profile dump before and after each plan, the counts of each plan are
// in their own dump file (deterministic): when the first query retires about a repeat's
// instructions but takes longer, its extra time is cold caches and predictors, not one-time work
// (docs/performance.md, "What the first query's extra time is").
//
//   fieldstar_first_query [--algo ID] [--repeats N] MAP SX SY GX GY
//   valgrind --tool=callgrind --cache-sim=yes --dump-before='fieldstar::Planner::plan(fieldstar::Query const&)'
//            --dump-after='fieldstar::Planner::plan(fieldstar::Query const&)' fieldstar_first_query --repeats 3 MAP ...
//
// Prints one line per plan (index, time [us], status), then first / median of the rest.
#include "fieldstar/io/files.hpp"
#include "fieldstar/registry.hpp"
#include "fieldstar/world.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

namespace {

double medianOfRest(std::vector<double> v) {
  v.erase(v.begin());
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fieldstar;
  std::string algo = "jps";
  int repeats = 6;
  std::vector<const char*> rest;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--algo") == 0 && i + 1 < argc) algo = argv[++i];
    else if (std::strcmp(argv[i], "--repeats") == 0 && i + 1 < argc) repeats = std::max(0, std::atoi(argv[++i]));
    else rest.push_back(argv[i]);
  }
  const PlannerInfo* row = findPlanner(algo);
  if (rest.size() != 5 || row == nullptr) {
    std::fprintf(stderr, "usage: fieldstar_first_query [--algo %s] [--repeats N] MAP SX SY GX GY\n",
                 plannerIdList(true, "|").c_str());
    return 2;
  }
  std::unique_ptr<World> world;
  std::unique_ptr<Planner> planner;
  try {
    world = std::make_unique<World>(io::loadMap(rest[0]));
    planner = makePlanner(row->algorithm, *world, PlannerConfig{});
  } catch (const std::exception& e) {  // io's errors name the file and line
    std::fprintf(stderr, "fieldstar_first_query: %s\n", e.what());
    return 2;
  }
  const Query query{centreOf(Cell{std::atoi(rest[1]), std::atoi(rest[2])}),
                    centreOf(Cell{std::atoi(rest[3]), std::atoi(rest[4])})};
  std::vector<double> times;
  std::vector<Status> statuses;
  for (int k = 0; k < repeats; ++k) {  // printed afterwards: nothing but the plans in the loop
    const auto t0 = std::chrono::steady_clock::now();
    statuses.push_back(planner->plan(query).status);
    times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  for (std::size_t k = 0; k < times.size(); ++k)
    std::printf("%-3zu %10.2f us  %s\n", k, times[k], std::string(statusName(statuses[k])).c_str());
  if (times.size() >= 2) std::printf("first / median of the rest: %.2f\n", times[0] / std::max(1e-9, medianOfRest(times)));
  return 0;
}
