// Scale check: 8-connected A* corner to corner on a W x H map with random obstacles.
//
//   fieldstar_scale W H [--density 0.25] [--seed 1] [--world]
//
// The corners (3x3) are cleared. --world also builds the World (distance field), as a
// `fieldstar plan` run does before planning. Prints one line: sizes, status, expansions, path
// length, time of the search and of the field build [ms], and peak resident memory (ru_maxrss).
#include "fieldstar/astar.hpp"
#include "fieldstar/generate.hpp"
#include "fieldstar/world.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

int main(int argc, char** argv) {
  using namespace fieldstar;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s W H [--density D] [--seed S] [--world]\n", argv[0]);
    return 2;
  }
  const int w = std::atoi(argv[1]), h = std::atoi(argv[2]);
  double density = 0.25;
  unsigned long long seed = 1;
  bool withWorld = false;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--density" && i + 1 < argc) density = std::atof(argv[++i]);
    else if (a == "--seed" && i + 1 < argc) seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--world") withWorld = true;
  }
  OccupancyGrid grid = randomClutter(w, h, density, seed);
  grid.fillRect(0, 0, 2, 2, false);
  grid.fillRect(w - 3, h - 3, w - 1, h - 1, false);
  using Clock = std::chrono::steady_clock;
  double fieldMs = 0.0;
  std::unique_ptr<World> world;
  const OccupancyGrid* g = &grid;
  if (withWorld) {
    const auto t0 = Clock::now();
    world = std::make_unique<World>(std::move(grid));
    world->distance();  // the World builds its field lazily: force it, as an APF or hybrid run would
    fieldMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    g = &world->grid();
  }
  const auto t0 = Clock::now();
  AStarPlanner planner(*g, defaultAStarParams());
  const PlanResult& r = planner.plan(Query{Vec2(0, 0), Vec2(w - 1, h - 1)});
  const double searchMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf(
      "w %d h %d cells %lld density %.2f world %d status %s expansions %ld length %.3f "
      "search_ms %.2f field_ms %.2f ns_per_exp %.1f peak_mb %.1f\n",
      w, h, (long long)w * h, density, withWorld ? 1 : 0, r.status == Status::Reached ? "reached" : "not_reached", r.expansions,
      r.length, searchMs, fieldMs, r.expansions > 0 ? searchMs * 1e6 / double(r.expansions) : 0.0, double(ru.ru_maxrss) / 1024.0);
  return r.status == Status::Reached ? 0 : 1;
}
