// Property tests over seeded dynamic scenes (fixed seeds: the same verdict on every machine).
//
// Rooms: a 48x48 room with a few static blocks, 3..6 discs slower than the robot whose tracks keep
// away from the start and the goal (room to dodge). For each scene and the hybrid:
//   - the robot never moves more than speed * dt in a tick (read off the trajectory);
//   - every `reached` run has min_clearance >= 0, and no run reports `reached` after a collision;
//   - the hybrid reaches the goal in at least 95% of the scenes.
//
// Hard scenes (corridorDynamicScene: a corridor with blocks, 6-10 discs at up to 0.85x the
// robot's speed, robot radius 0.8; the robot sees the discs' positions and velocities only):
//   - the same speed and clearance rules;
//   - no collision in a scene where the space-time reference (predict exact, which knows the
//     polylines) finds a collision-free trajectory; the reference's own runs never collide;
//   - the hybrid reaches the goal in at least 95% of the scenes, and keeps the safety margin from
//     the discs for the whole run in at least 95% of them.
#include "fieldstar/fieldstar.hpp"
#include "fieldstar/generate.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace fieldstar;

namespace {

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

DynamicScene makeScene(std::uint64_t seed, const RobotParams& robot) {
  SplitMix64 rng(seed * 0x9E3779B97F4A7C15ull + 12345);
  DynamicScene s;
  s.robot = robot;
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

// The rules every run keeps: one trajectory point per tick from the start, no tick longer than
// speed * dt, a reached run clear of every obstacle and at the goal, a collision below 0 (a run that
// finds no path before it moves has the start alone). Returns the largest step / (speed * dt).
double checkRun(const Simulation& sim, const DynamicScene& scene) {
  const auto& tr = sim.trajectory();
  REQUIRE(tr.size() >= (sim.status() == SimulationStatus::NoPath ? 1u : 2u));
  REQUIRE(tr.front().t == 0.0);
  REQUIRE(tr.front().p == scene.start);
  double worst = 0.0;
  for (std::size_t k = 1; k < tr.size(); ++k) {
    const double dt = tr[k].t - tr[k - 1].t;
    const double step = (tr[k].p - tr[k - 1].p).norm();
    worst = std::max(worst, step / (scene.robot.speed * dt));
    REQUIRE(step <= scene.robot.speed * dt + 1e-9);
  }
  if (sim.status() == SimulationStatus::Reached) {
    REQUIRE(sim.minClearance() >= 0.0);
    REQUIRE((tr.back().p - scene.goal).norm() < 1e-9);
  }
  if (sim.status() == SimulationStatus::Collision) REQUIRE(sim.minClearance() < 0.0);
  REQUIRE(sim.status() != SimulationStatus::Running);
  return worst;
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
    worstStep = std::max(worstStep, checkRun(sim, scene));
    reached += sim.status() == SimulationStatus::Reached;
    collisions += sim.status() == SimulationStatus::Collision;
    timeouts += sim.status() == SimulationStatus::Timeout;
    noPath += sim.status() == SimulationStatus::NoPath;
    replans += sim.replans();
  }
  std::printf(
      "dynamic scenes: %d of %d reached (%.1f%%), %d collisions, %d timeouts, %d no path; %.2f replans per run; "
      "largest step / (speed * dt) %.4f\n",
      reached, kScenes, 100.0 * reached / kScenes, collisions, timeouts, noPath, double(replans) / kScenes, worstStep);
  CHECK(reached >= (kScenes * 95 + 99) / 100);
}

TEST_CASE("hard dynamic scenes: no avoidable collision, the margin kept, hybrid reach rate", "[property][simulation]") {
  constexpr int kScenes = 200;
  // Every 10th scene's reference run is checked as well (it is the yardstick of the others).
  constexpr int kReferenceEvery = 10;
  const PlannerConfig tracked = defaultPlannerConfig();  // predict velocity: positions and velocities only
  PlannerConfig exact = tracked;
  exact.prediction.mode = Prediction::Exact;
  const double margin = tracked.prediction.safetyMargin;
  int reached = 0, collisions = 0, avoidable = 0, keptMargin = 0, referenceRuns = 0, referenceFound = 0;
  double belowMargin = 0.0, smallest = 1e9;
  for (int seed = 1; seed <= kScenes; ++seed) {
    const DynamicScene scene = corridorDynamicScene(std::uint64_t(seed));
    REQUIRE(scene.moving.size() >= 6);
    Simulation sim(scene.grid, scene.start, scene.goal, scene.robot, scene.moving, Algorithm::Hybrid, tracked);
    sim.run();
    INFO("seed " << seed << ": " << simulationStatusName(sim.status()) << " " << sim.message());
    checkRun(sim, scene);
    const bool hit = sim.status() == SimulationStatus::Collision;
    reached += sim.status() == SimulationStatus::Reached;
    collisions += hit;
    keptMargin += sim.minDiscClearance() >= margin - 1e-6;
    belowMargin += sim.timeBelowMargin();
    smallest = std::min(smallest, sim.minClearance());
    if (sim.status() == SimulationStatus::Reached && seed % kReferenceEvery != 0) continue;
    // The reference: a collision is avoidable when it finds a trajectory.
    Simulation reference(scene.grid, scene.start, scene.goal, scene.robot, scene.moving, Algorithm::AStar, exact);
    reference.run();
    ++referenceRuns;
    INFO("reference: " << simulationStatusName(reference.status()) << " " << reference.message());
    checkRun(reference, scene);
    REQUIRE(reference.status() != SimulationStatus::Collision);
    const bool found = reference.status() == SimulationStatus::Reached;
    referenceFound += found;
    if (hit && found) ++avoidable;
    CHECK_FALSE((hit && found));
  }
  std::printf(
      "hard dynamic scenes: hybrid reached %d of %d (%.1f%%), %d collisions (%d avoidable: the reference reached), "
      "margin %.2f kept in %d runs, %.3f%% of ticks within it, smallest clearance %.3f; reference reached %d of "
      "%d runs\n",
      reached, kScenes, 100.0 * reached / kScenes, collisions, avoidable, margin, keptMargin, 100.0 * belowMargin / kScenes,
      smallest, referenceFound, referenceRuns);
  CHECK(reached >= (kScenes * 95 + 99) / 100);
  CHECK(keptMargin >= (kScenes * 95 + 99) / 100);
}
