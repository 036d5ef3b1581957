// Property test over 200 seeded dynamic scenes (fixed seeds: the same verdict on every machine):
// a 48x48 room with a few static blocks, 3..6 discs slower than the robot whose tracks keep away
// from the start and the goal (room to dodge). For each scene and the hybrid:
//   - the robot never moves more than speed * dt in a tick (read off the trajectory);
//   - every `reached` run has min_clearance >= 0, and no run reports `reached` after a collision;
//   - the hybrid reaches the goal in at least 95% of the scenes.
#include "fieldstar/fieldstar.hpp"
#include "fieldstar/generate.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace fieldstar;

namespace {

struct DynamicScene {
  OccupancyGrid grid;
  Vec2 start, goal;
  std::vector<MovingDisc> moving;
};

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

DynamicScene makeScene(std::uint64_t seed, const RobotParams& robot) {
  SplitMix64 rng(seed * 0x9E3779B97F4A7C15ull + 12345);
  DynamicScene s;
  const int n = 48;
  s.grid = OccupancyGrid(n, n);
  // A few static blocks away from the corners.
  const int blocks = 2 + int(rng.below(4));
  for (int b = 0; b < blocks; ++b) {
    const int x = 10 + int(rng.below(26)), y = 10 + int(rng.below(26));
    s.grid.fillRect(x, y, x + 1 + int(rng.below(4)), y + 1 + int(rng.below(4)));
  }
  // Start and goal in opposite corner areas.
  const bool flip = rng.uniform() < 0.5;
  s.start = Vec2(3 + int(rng.below(4)), flip ? 41 + int(rng.below(4)) : 3 + int(rng.below(4)));
  s.goal = Vec2(41 + int(rng.below(4)), flip ? 3 + int(rng.below(4)) : 41 + int(rng.below(4)));
  const int discs = 3 + int(rng.below(4));
  for (int attempts = 0; int(s.moving.size()) < discs && attempts < 1000; ++attempts) {
    MovingDisc d;
    d.radius = 0.5 + 0.7 * rng.uniform();
    d.speed = 0.5 + 1.5 * rng.uniform();  // at most 2 cells/s, half the robot's 4
    const int points = 2 + int(rng.below(2));
    for (int k = 0; k < points; ++k) d.path.emplace_back(6 + 36 * rng.uniform(), 6 + 36 * rng.uniform());
    // Room to dodge: the track keeps clear of the start and the goal.
    bool clear = true;
    for (std::size_t k = 1; k < d.path.size(); ++k)
      for (const Vec2& p : {s.start, s.goal})
        clear = clear && segmentDistance(p, d.path[k - 1], d.path[k]) > d.radius + robot.radius + 3.0;
    if (clear) s.moving.push_back(std::move(d));
  }
  return s;
}

}  // namespace

TEST_CASE("dynamic scenes: speed bound, clearance of reached runs, hybrid reach rate", "[property][simulation]") {
  constexpr int kScenes = 200;
  const RobotParams robot;  // radius 0.5, speed 4
  int reached = 0, collisions = 0, timeouts = 0, noPath = 0;
  long replans = 0;
  double worstStep = 0.0;
  for (int seed = 1; seed <= kScenes; ++seed) {
    DynamicScene scene = makeScene(std::uint64_t(seed), robot);
    Simulation sim(scene.grid, scene.start, scene.goal, robot, scene.moving, Algorithm::Hybrid, defaultPlannerConfig());
    sim.run();
    INFO("seed " << seed << ": " << simulationStatusName(sim.status()) << " " << sim.message());
    const auto& tr = sim.trajectory();
    REQUIRE(tr.size() >= 2);
    REQUIRE(tr.front().t == 0.0);
    REQUIRE(tr.front().p == scene.start);
    for (std::size_t k = 1; k < tr.size(); ++k) {
      const double dt = tr[k].t - tr[k - 1].t;
      const double step = (tr[k].p - tr[k - 1].p).norm();
      worstStep = std::max(worstStep, step / (robot.speed * dt));
      REQUIRE(step <= robot.speed * dt + 1e-9);
    }
    switch (sim.status()) {
      case SimulationStatus::Reached:
        ++reached;
        REQUIRE(sim.minClearance() >= 0.0);
        REQUIRE((tr.back().p - scene.goal).norm() < 1e-9);
        break;
      case SimulationStatus::Collision: ++collisions; REQUIRE(sim.minClearance() < 0.0); break;
      case SimulationStatus::Timeout: ++timeouts; break;
      case SimulationStatus::NoPath: ++noPath; break;
      case SimulationStatus::Running: FAIL("a finished run reports running"); break;
    }
    replans += sim.replans();
  }
  std::printf("dynamic scenes: %d of %d reached (%.1f%%), %d collisions, %d timeouts, %d no path; %.2f replans per run; "
              "largest step / (speed * dt) %.4f\n",
              reached, kScenes, 100.0 * reached / kScenes, collisions, timeouts, noPath, double(replans) / kScenes, worstStep);
  CHECK(reached >= (kScenes * 95 + 99) / 100);
}
