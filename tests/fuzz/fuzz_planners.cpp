// Planner fuzzer. Input bytes -> a small map (<= 32 x 32), a start and a goal:
//   [0] width-1 (mod 32), [1] height-1 (mod 32), [2..5] start x, y, goal x, y (mod size),
//   [6] flags: bit 0 keeps a blocked start/goal blocked (else they are cleared), bit 1 = 4-connected
//   A*, bits 2-3 sub-cell offsets of start and goal; the rest: one bit per cell, row-major
//   (missing bytes are free cells).
// Checks: no crash; every Reached path valid; A* length == reference Dijkstra; A* Reached iff
// Dijkstra finite; robust hybrid Reached whenever A* Reached (and never when A* has no path);
// Theta* Reached iff A* Reached; with a robot radius (flags bits 4-5) every path keeps it and A*
// reaches iff Dijkstra does on the inflated grid.
#include "fuzz_common.hpp"
#include "reference.hpp"

#include "fieldstar/fieldstar.hpp"
#include "fieldstar/path.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>

using namespace fieldstar;

namespace {

// Grid planners answer for the containing cells (Query: "grid planners use the containing
// cell"); the hybrid may end its A* segments on cell centres too, so with sub-cell endpoints the
// ends are checked to within the cell (sqrt(2)/2).
double gTolerance = 1e-6;

void requireValid(const OccupancyGrid& g, const PlanResult& r, const Query& q, const char* who) {
  if (r.status != Status::Reached) return;
  const PathCheck c = validatePath(g, r.path, q.start, q.goal, gTolerance);
  if (!c.valid) {
    std::fprintf(stderr, "%s returned an invalid Reached path: %s (index %d)\n", who, c.problem.c_str(), c.index);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 7) return 0;
  const int w = 1 + data[0] % 32, h = 1 + data[1] % 32;
  const Cell s{data[2] % w, data[3] % h}, t{data[4] % w, data[5] % h};
  const std::uint8_t flags = data[6];
  OccupancyGrid grid(w, h);
  for (int i = 0; i < w * h; ++i) {
    const std::size_t byte = 7 + std::size_t(i / 8);
    if (byte < size && (data[byte] >> (i % 8)) & 1) grid.setBlocked(i % w, i / w);
  }
  if (!(flags & 1)) {
    grid.setBlocked(s.x, s.y, false);
    grid.setBlocked(t.x, t.y, false);
  }
  // Sub-cell offsets (still inside the cell) exercise the continuous planners.
  const Vec2 start = centreOf(s) + ((flags & 4) ? Vec2(0.3, -0.2) : Vec2::Zero());
  const Vec2 goal = centreOf(t) + ((flags & 8) ? Vec2(-0.25, 0.4) : Vec2::Zero());
  const Query q{start, goal};
  const Query centred{centreOf(s), centreOf(t)};
  gTolerance = (flags & 12) ? 0.7072 : 1e-6;

  PlannerConfig config = defaultPlannerConfig();
  if (flags & 2) {
    config.astar.connectivity = 4;
    config.astar.heuristic = Heuristic::Manhattan;
  }
  World world(grid, config.field);
  const OccupancyGrid& g = world.grid();

  AStarPlanner astar(g, config.astar);
  const PlanResult a = astar.plan(q);
  requireValid(g, a, centred, "A*");
  const double d = fsref::dijkstra(g, s, t, config.astar.connectivity);
  if (std::isfinite(d) != (a.status == Status::Reached)) fsfuzz::fail("A* reachability differs from Dijkstra");
  if (a.status == Status::Reached) {
    // A* works on the containing cells, so its length is Dijkstra's whatever the offsets.
    if (std::fabs(a.length - d) > 1e-6) {
      std::fprintf(stderr, "A* length %.9f != Dijkstra %.9f\n", a.length, d);
      std::abort();
    }
  }
  if (g.free(s) && g.free(t) && std::isinf(d) && a.status != Status::NoPath) fsfuzz::fail("A* did not say NoPath");

  ThetaStarPlanner theta(g, config.astar);
  const PlanResult& th = theta.plan(q);
  requireValid(g, th, centred, "Theta*");
  if ((th.status == Status::Reached) != (a.status == Status::Reached)) fsfuzz::fail("Theta* and A* disagree on reachability");

  TraditionalApfPlanner apf(g, world.distance(), config.field, config.apf);
  requireValid(g, apf.plan(q), q, "APF");
  ModifiedApfPlanner mapf(g, world.distance(), config.field, config.apf, config.modifiedApf);
  requireValid(g, mapf.plan(q), q, "modified APF");

  FusionPlanner robust(g, world.distance(), config);
  const PlanResult& hy = robust.plan(q);
  requireValid(g, hy, q, "robust hybrid");
  if (a.status == Status::Reached && hy.status != Status::Reached) {
    std::fprintf(stderr, "robust hybrid ended %s (%s) where A* reached\n", std::string(statusName(hy.status)).c_str(),
                 hy.message.c_str());
    std::abort();
  }
  if (a.status != Status::Reached && hy.status == Status::Reached) fsfuzz::fail("robust hybrid reached where A* did not");

  PlannerConfig paper = paperPlannerConfig();
  // Paper mode has no stall test: in a limit cycle it runs to the APF bound (20000 steps, ~0.1 s
  // natively, seconds under ASan). A lower bound keeps the fuzzer fast; termination is what counts.
  paper.apf.maxIterations = 2000;
  FusionPlanner paperHybrid(g, world.distance(), paper);
  const PlanResult& p = paperHybrid.plan(q);
  requireValid(g, p, q, "paper hybrid");
  if (!isFinished(p.status)) fsfuzz::fail("paper hybrid did not finish");

  // A robot disc (flags bits 4-5): every path keeps the radius from every obstacle and the edge,
  // and A* reaches exactly when Dijkstra on the centre-inflated grid does.
  if (const int pick = (flags >> 4) & 3; pick != 0) {
    PlannerConfig disc = defaultPlannerConfig();
    disc.footprint.radius = pick == 1 ? 0.5 : pick == 2 ? 0.9 : 1.4;
    const double radius = disc.footprint.radius;
    const OccupancyGrid inflated = inflateForRadius(g, radius, Inflation::Centres);
    for (const Algorithm algo : {Algorithm::AStar, Algorithm::Jps, Algorithm::ThetaStar, Algorithm::Hybrid}) {
      const auto planner = makePlanner(algo, world, disc);
      const PlanResult& r = planner->plan(q);
      if (r.status == Status::InvalidStart || r.status == Status::InvalidGoal) continue;
      if (r.status == Status::Reached && pathClearance(g, r.path) < radius - 1e-9) {
        std::fprintf(stderr, "%s with radius %g: path clearance %.9f\n", std::string(algorithmName(algo)).c_str(), radius,
                     pathClearance(g, r.path));
        std::abort();
      }
      if (algo == Algorithm::AStar && (r.status == Status::Reached) != std::isfinite(fsref::dijkstra(inflated, s, t, 8)))
        fsfuzz::fail("A* with a radius disagrees with Dijkstra on the inflated grid");
    }
  }
  return 0;
}
