// Simulation: disc motion (ping-pong), the dynamic-obstacle hooks (field and planning grid),
// collision detection, the replan rule (docs/algorithm.md, "Moving obstacles") and the scenario
// reader's "robot" and "moving" fields.
#include "helpers.hpp"

#include "fieldstar/io/scenario.hpp"

#include <cmath>
#include <string>

using namespace fieldstar;
using namespace fstest;

namespace {

int replanEvents(const Simulation& sim, ReplanReason reason) {
  int n = 0;
  for (const SimulationEvent& e : sim.events())
    if (e.event.type == EventType::Replan && ReplanReason(int(e.event.value)) == reason) ++n;
  return n;
}

int replanEvents(const Simulation& sim) {
  int n = 0;
  for (const SimulationEvent& e : sim.events()) n += e.event.type == EventType::Replan;
  return n;
}

}  // namespace

TEST_CASE("a moving disc follows its polyline and turns back at both ends", "[simulation]") {
  const MovingDisc line = disc(1.0, {Vec2(0, 0), Vec2(10, 0)}, 2.0);
  CHECK(movingDiscPosition(line, 0.0).isApprox(Vec2(0, 0)));
  CHECK(movingDiscPosition(line, 2.5).isApprox(Vec2(5, 0)));
  CHECK(movingDiscPosition(line, 5.0).isApprox(Vec2(10, 0)));
  CHECK(movingDiscPosition(line, 7.5).isApprox(Vec2(5, 0)));   // on its way back
  CHECK(movingDiscPosition(line, 10.0).norm() < 1e-9);         // back at the start
  CHECK(movingDiscPosition(line, 12.5).isApprox(Vec2(5, 0)));  // and out again
  CHECK(movingDiscPosition(line, 1000.0 + 2.5).isApprox(Vec2(5, 0)));
  const MovingDisc bend = disc(1.0, {Vec2(0, 0), Vec2(4, 0), Vec2(4, 3)}, 1.0);  // 7 cells long
  CHECK(movingDiscPathLength(bend) == Approx(7.0));
  CHECK(movingDiscPosition(bend, 2.0).isApprox(Vec2(2, 0)));
  CHECK(movingDiscPosition(bend, 5.0).isApprox(Vec2(4, 1)));
  CHECK(movingDiscPosition(bend, 7.0).isApprox(Vec2(4, 3)));
  CHECK(movingDiscPosition(bend, 8.0).isApprox(Vec2(4, 2)));   // back along the second leg
  CHECK(movingDiscPosition(bend, 12.0).isApprox(Vec2(2, 0)));  // and the first
  // One point, or speed 0: a still disc.
  CHECK(movingDiscPosition(disc(1.0, {Vec2(3, 4)}, 5.0), 9.0) == Vec2(3, 4));
  CHECK(movingDiscPosition(disc(1.0, {Vec2(3, 4), Vec2(9, 4)}, 0.0), 9.0) == Vec2(3, 4));
}

TEST_CASE("discs repel through the distance field without a rebuild", "[simulation][field]") {
  OccupancyGrid g(40, 40);
  DistanceField field(g, false);
  const Vec2 p(20, 20);
  const double before = field.rho(p);
  REQUIRE(before > 1e6);  // no obstacle at all
  const std::vector<Disc> discs = {Disc{Vec2(23, 20), 1.0}};
  field.setDiscs(&discs);
  double rho;
  Vec2 gradient;
  field.sample(p, rho, gradient);
  CHECK(rho == Approx(2.0));                   // 3 cells to the centre, minus the radius
  CHECK(gradient.isApprox(Vec2(-1, 0)));       // rho grows away from the disc
  CHECK(field.rhoAt(21, 20) == Approx(1.0f));  // the cell view sees it too
  const PotentialField potential(field, FieldParams{}, Vec2(0, 20));
  CHECK(potential.repulsiveForce(p).x() < 0.0);  // pushed away from the disc
  field.setDiscs(nullptr);
  CHECK(field.rho(p) == Approx(before));
}

TEST_CASE("the planners' grid carries the discs, the static map does not", "[simulation][world]") {
  World w(OccupancyGrid(20, 20));
  const auto r0 = w.planningGrid().revision();
  w.setDynamicObstacles({Disc{Vec2(10, 10), 1.0}}, 0.5, {Cell{11, 10}});
  const OccupancyGrid& planning = w.planningGrid();
  CHECK(planning.blocked(10, 10));
  CHECK(planning.blocked(9, 10));
  CHECK(planning.free(11, 10));  // kept free (a query's start)
  CHECK(planning.free(12, 10));  // 2 cells away: outside radius + inflation
  CHECK(w.grid().blockedCount() == 0);
  const auto r1 = planning.revision();
  CHECK(r1 > r0);
  w.setDynamicObstacles({Disc{Vec2(3, 3), 1.0}}, 0.5, {});
  CHECK(&w.planningGrid() == &planning);  // edited in place: planners keep pointing at it
  CHECK(planning.free(10, 10));
  CHECK(planning.blocked(3, 3));
  CHECK(planning.revision() > r1);
}

TEST_CASE("a still world never replans and reaches the goal", "[simulation][replan]") {
  OccupancyGrid g(30, 20);
  g.fillRect(14, 0, 15, 12);
  for (Algorithm a : {Algorithm::Hybrid, Algorithm::AStar}) {
    Simulation sim(g, Vec2(3, 5), Vec2(26, 5), RobotParams{}, {}, a, defaultPlannerConfig());
    REQUIRE(sim.run() == SimulationStatus::Reached);
    CHECK(sim.replans() == 0);
    CHECK(sim.plans() == 1);
    CHECK(sim.minClearance() >= 0.0);
    CHECK(sim.position() == Vec2(26, 5));
    CHECK(sim.length() >= (Vec2(26, 5) - Vec2(3, 5)).norm());
    // The trajectory: one point per tick from t = 0, at most speed * dt apart.
    const auto& tr = sim.trajectory();
    REQUIRE(tr.front().t == 0.0);
    CHECK(tr.back().t == Approx(sim.time()));
    for (std::size_t k = 1; k < tr.size(); ++k) CHECK((tr[k].p - tr[k - 1].p).norm() <= 4.0 * 0.05 + 1e-9);
    // A disc far from the route is never a reason to replan.
    Simulation far(g, Vec2(3, 5), Vec2(26, 5), RobotParams{}, {disc(1.0, {Vec2(5, 17), Vec2(25, 17)}, 1.5)}, a,
                   defaultPlannerConfig());
    REQUIRE(far.run() == SimulationStatus::Reached);
    CHECK(far.replans() == 0);
  }
}

TEST_CASE("a disc that crosses the path ahead causes a replan, and the robot gets by", "[simulation][replan]") {
  OccupancyGrid g(40, 21);
  // Sweeps up and down across the straight route y = 10 at x = 20.
  const MovingDisc crossing = disc(1.5, {Vec2(20, 2), Vec2(20, 18)}, 2.0);
  Simulation sim(g, Vec2(2, 10), Vec2(37, 10), RobotParams{}, {crossing}, Algorithm::Hybrid, defaultPlannerConfig());
  REQUIRE(sim.run() == SimulationStatus::Reached);
  CHECK(sim.replans() >= 1);
  CHECK(replanEvents(sim, ReplanReason::Blocked) >= 1);
  CHECK(replanEvents(sim) == sim.replans());
  CHECK(replanEvents(sim, ReplanReason::LocalMinimum) == 0);
  CHECK(sim.minClearance() >= 0.0);
  // Each replan event says where the robot was and when.
  for (const SimulationEvent& e : sim.events())
    if (e.event.type == EventType::Replan) {
      CHECK(e.time >= 0.0);
      CHECK(e.time <= sim.time());
    }
}

TEST_CASE("a goal that moves is a reason to replan", "[simulation][replan]") {
  OccupancyGrid g(30, 30);
  Simulation sim(g, Vec2(3, 3), Vec2(26, 3), RobotParams{}, {}, Algorithm::Hybrid, defaultPlannerConfig());
  for (int k = 0; k < 20; ++k) sim.step(0.05);
  REQUIRE(sim.status() == SimulationStatus::Running);
  CHECK(sim.replans() == 0);
  sim.setGoal(Vec2(26, 26));
  sim.step(0.05);
  CHECK(replanEvents(sim, ReplanReason::GoalMoved) == 1);
  REQUIRE(sim.run() == SimulationStatus::Reached);
  CHECK(sim.position() == Vec2(26, 26));
  CHECK(sim.replans() == 1);
}

TEST_CASE("a disc moved onto the path mid-run is a reason to replan, a bad disc changes nothing", "[simulation][replan]") {
  // The demo drags and adds discs while the run goes on (setMovingDisc, addMovingDisc).
  OccupancyGrid g(40, 21);
  Simulation sim(g, Vec2(2, 10), Vec2(37, 10), RobotParams{}, {disc(1.5, {Vec2(20, 2)}, 0.0)}, Algorithm::Hybrid,
                 defaultPlannerConfig());
  for (int k = 0; k < 10; ++k) sim.step(0.05);
  REQUIRE(sim.status() == SimulationStatus::Running);
  REQUIRE(sim.replans() == 0);
  // Into the straight route, 4 cells ahead of the robot (at about x = 4): inside the look-ahead.
  sim.setMovingDisc(0, disc(1.5, {Vec2(8, 10)}, 0.0));
  CHECK(sim.discsAt(sim.time())[0].centre == Vec2(8, 10));
  sim.step(0.05);
  CHECK(replanEvents(sim, ReplanReason::Blocked) == 1);
  // Refused: nothing changes.
  CHECK_THROWS_WITH(sim.addMovingDisc(disc(-1.0, {Vec2(30, 10)}, 0.0)), Catch::Contains("moving radius"));
  CHECK_THROWS_WITH(sim.addMovingDisc(disc(1.0, {}, 0.0)), Catch::Contains("at least one path point"));
  CHECK_THROWS_WITH(sim.setMovingDisc(0, disc(1.0, {Vec2(std::nan(""), 1)}, 0.0)), Catch::Contains("not finite"));
  CHECK_THROWS_WITH(sim.setMovingDisc(3, disc(1.0, {Vec2(30, 10)}, 0.0)), Catch::Contains("no moving obstacle 3"));
  REQUIRE(sim.moving().size() == 1);
  CHECK(sim.moving()[0].path.front() == Vec2(8, 10));
  // Added: a second disc, moving, taken into account from the next tick on.
  sim.addMovingDisc(disc(1.0, {Vec2(30, 4), Vec2(30, 16)}, 2.0));
  REQUIRE(sim.moving().size() == 2);
  CHECK(sim.discsAt(sim.time()).size() == 2);
  REQUIRE(sim.run() == SimulationStatus::Reached);
  CHECK(sim.minClearance() >= 0.0);
}

TEST_CASE("traditional APF stuck in a trap replans for its local minimum and times out", "[simulation][replan]") {
  const io::Scenario s = scenario("utrap");
  SimulationParams p;
  p.maxTime = 60.0;  // the APF path into the trap is about 172 cells: 43 s at 4 cells/s
  Simulation sim(s.grid, centreOf(s.start), centreOf(s.goal), RobotParams{0.0, 4.0}, {}, Algorithm::Apf, s.config, p);
  CHECK(sim.run() == SimulationStatus::Timeout);
  CHECK(replanEvents(sim, ReplanReason::LocalMinimum) >= 1);
  CHECK(sim.time() == Approx(60.0));
  // The retry interval bounds the replans: at most one per 0.2 s.
  CHECK(sim.replans() <= int(60.0 / 0.2) + 1);
}

TEST_CASE("a disc that rams the robot in a dead end is a collision, and the run stays a collision", "[simulation][collision]") {
  // A corridor one cell wide: the robot (radius 0) cannot step aside; a faster disc comes at it.
  OccupancyGrid g(30, 3);
  g.fillRect(0, 0, 29, 0);
  g.fillRect(0, 2, 29, 2);
  Simulation sim(g, Vec2(3, 1), Vec2(28, 1), RobotParams{0.0, 4.0}, {disc(0.75, {Vec2(27, 1), Vec2(0, 1)}, 10.0)},
                 Algorithm::AStar, defaultPlannerConfig());
  REQUIRE(sim.run() == SimulationStatus::Collision);
  CHECK(sim.minClearance() < 0.0);
  const std::size_t ticks = sim.trajectory().size();
  const double t = sim.time();
  CHECK(sim.step(0.05) == SimulationStatus::Collision);  // finished: never reached afterwards
  CHECK(sim.trajectory().size() == ticks);
  CHECK(sim.time() == t);
  // Overlap at t = 0 is a collision at once.
  Simulation overlap(g, Vec2(5, 1), Vec2(28, 1), RobotParams{0.5, 4.0}, {disc(1.0, {Vec2(5.5, 1)}, 0.0)}, Algorithm::AStar,
                     defaultPlannerConfig());
  CHECK(overlap.status() == SimulationStatus::Collision);
  CHECK(overlap.trajectory().size() == 1);
}

TEST_CASE("collision and clearance measure the robot's disc against cells and discs", "[simulation][collision]") {
  OccupancyGrid g(20, 20);
  g.setBlocked(10, 10);
  Simulation sim(g, Vec2(3, 3), Vec2(16, 16), RobotParams{0.5, 4.0}, {disc(1.0, {Vec2(3, 15)}, 0.0)}, Algorithm::AStar,
                 defaultPlannerConfig());
  CHECK(sim.staticClearance(Vec2(12, 10)) == Approx(1.5 - 0.5));                 // cell (10,10) spans 9.5..10.5
  CHECK(sim.staticClearance(Vec2(11.5, 11.5)) == Approx(std::sqrt(2.0) - 0.5));  // to its corner
  CHECK(sim.staticClearance(Vec2(10.8, 10)) < 0.0);                              // overlap
  CHECK(sim.staticClearance(Vec2(0.5, 5)) == Approx(0.5));                       // the map's outside is blocked
  const std::vector<Disc> discs = sim.discsAt(0.0);
  CHECK(sim.discClearance(Vec2(3, 12), discs) == Approx(3.0 - 1.0 - 0.5));
  CHECK(sim.discClearance(Vec2(3, 14), discs) < 0.0);
}

TEST_CASE("no way for the robot on the static map ends no_path", "[simulation]") {
  OccupancyGrid g(20, 10);
  g.fillRect(10, 0, 10, 9);
  Simulation sim(g, Vec2(3, 5), Vec2(16, 5), RobotParams{}, {}, Algorithm::Hybrid, defaultPlannerConfig());
  CHECK(sim.run() == SimulationStatus::NoPath);
  // A gap of one cell is too narrow for a robot of radius 0.5 (the planners see the map inflated).
  g.setBlocked(10, 5, false);
  Simulation narrow(g, Vec2(3, 5), Vec2(16, 5), RobotParams{}, {}, Algorithm::Hybrid, defaultPlannerConfig());
  CHECK(narrow.run() == SimulationStatus::NoPath);
  Simulation point(g, Vec2(3, 5), Vec2(16, 5), RobotParams{0.0, 4.0}, {}, Algorithm::Hybrid, defaultPlannerConfig());
  CHECK(point.run() == SimulationStatus::Reached);
}

TEST_CASE("bad robots, discs and settings are refused with their name", "[simulation]") {
  OccupancyGrid g(10, 10);
  auto make = [&](RobotParams r, std::vector<MovingDisc> m, SimulationParams p) {
    Simulation sim(g, Vec2(1, 1), Vec2(8, 8), r, std::move(m), Algorithm::AStar, defaultPlannerConfig(), p);
  };
  REQUIRE_THROWS_WITH(make(RobotParams{-1.0, 4.0}, {}, {}), Catch::Contains("robot.radius"));
  REQUIRE_THROWS_WITH(make(RobotParams{0.5, 0.0}, {}, {}), Catch::Contains("robot.speed"));
  REQUIRE_THROWS_WITH(make(RobotParams{}, {disc(1.0, {}, 1.0)}, {}), Catch::Contains("at least one path point"));
  REQUIRE_THROWS_WITH(make(RobotParams{}, {disc(-1.0, {Vec2(1, 1)}, 1.0)}, {}), Catch::Contains("moving radius"));
  SimulationParams p;
  p.dt = 0.0;
  REQUIRE_THROWS_WITH(make(RobotParams{}, {}, p), Catch::Contains("dt"));
  p.dt = 1e-9;
  REQUIRE_THROWS_WITH(make(RobotParams{}, {}, p), Catch::Contains("ticks"));
}

TEST_CASE("scenario files give the robot and the moving discs, with the reader's errors", "[simulation][io]") {
  const std::string head = R"({"map":{"width":20,"height":20},"start":[1,1],"goal":[18,18],)";
  const io::Scenario s = io::parseScenario(
      head + R"("robot":{"radius":0.7,"speed":3},"moving":[{"radius":1.5,"path":[[5,5],[9,5]],"speed":2},{"path":[[3,9]]}]})",
      "s.json", nullptr);
  CHECK(s.robot.radius == 0.7);
  CHECK(s.robot.speed == 3.0);
  REQUIRE(s.moving.size() == 2);
  CHECK(s.moving[0].radius == 1.5);
  CHECK(s.moving[0].path.size() == 2);
  CHECK(s.moving[0].path[1] == Vec2(9, 5));
  CHECK(s.moving[1].path.size() == 1);
  const io::Scenario d = io::parseScenario(head + R"("expected":{}})", "s.json", nullptr);
  CHECK(d.robot.radius == 0.5);  // the defaults
  CHECK(d.robot.speed == 4.0);
  CHECK(d.moving.empty());
  auto fails = [&](const std::string& tail, const std::string& needle) {
    INFO(tail);
    REQUIRE_THROWS_WITH(io::parseScenario(head + "\n" + tail, "s.json", nullptr), Catch::Contains(needle));
  };
  fails(R"("robot":{"radius":-1}})", "s.json:2: robot.radius: -1 must be in [0, 1e7]");
  fails(R"("robot":{"speed":0}})", "s.json:2: robot.speed: 0 must be > 0");
  fails(R"("robot":{"speed":"fast"}})", "robot.speed: \"fast\" is not a number");
  fails(R"("robot":{"size":1}})", "unknown field 'size'");
  fails(R"("moving":[{"radius":1}]})", "moving[0]: missing \"path\"");
  fails(R"("moving":[{"path":[]}]})", "moving[0].path: [] is not a non-empty array");
  fails(R"("moving":[{"path":[[1,2,3]]}]})", "moving[0].path[0]: [1,2,3] is not an [x, y] pair");
  fails(R"("moving":[{"path":[[1,2]],"speed":-2}]})", "s.json:2: moving[0].speed: -2 must be in [0, 1e7]");
  fails(R"("moving":[{"path":[[1e30,2]]}]})", "further than 1e7 cells");
  std::string longPath = R"("moving":[{"path":[)";
  for (int k = 0; k <= 10000; ++k) longPath += std::string(k ? "," : "") + "[1,1]";
  fails(longPath + "]}]}", "10001 points, more than 10000");
}

TEST_CASE("a swept disc repels and is stamped along its capsule", "[simulation][field][world]") {
  OccupancyGrid g(40, 20);
  DistanceField field(g, false);
  const std::vector<Disc> discs = {Disc{Vec2(10, 10), 1.0, Vec2(10, 0)}};  // from (10, 10) to (20, 10)
  field.setDiscs(&discs);
  double rho;
  Vec2 gradient;
  field.sample(Vec2(15, 13), rho, gradient);
  CHECK(rho == Approx(2.0));                      // 3 cells above the segment's middle, minus the radius
  CHECK(gradient.isApprox(Vec2(0, 1)));           // away from the nearest point of the segment
  CHECK(field.rho(Vec2(23, 10)) == Approx(2.0));  // beyond its end: from the end's centre
  CHECK(surfaceDistance(discs[0], Vec2(5, 10)) == Approx(4.0));
  World w(g);
  w.setDynamicObstacles(discs, 0.5, {});
  for (int x = 9; x <= 21; ++x) CHECK(w.planningGrid().blocked(x, 10));  // along the whole sweep
  CHECK(w.planningGrid().blocked(15, 11));
  CHECK(w.planningGrid().free(15, 12));  // 2 cells off the segment: beyond radius + inflation
  CHECK(w.planningGrid().free(22, 10));
}

TEST_CASE("predicting the discs' motion keeps the margin where discs standing still do not", "[simulation][predict]") {
  // A disc sweeps across the straight route at 2 cells/s, half the robot's speed.
  OccupancyGrid g(40, 21);
  const MovingDisc crossing = disc(1.5, {Vec2(20, 2), Vec2(20, 18)}, 2.0);
  PlannerConfig still = defaultPlannerConfig();
  still.prediction.mode = Prediction::None;
  for (Algorithm a : {Algorithm::Hybrid, Algorithm::AStar}) {
    INFO(algorithmName(a));
    Simulation tracked(g, Vec2(2, 10), Vec2(37, 10), RobotParams{}, {crossing}, a, defaultPlannerConfig());
    REQUIRE(tracked.run() == SimulationStatus::Reached);
    CHECK(tracked.prediction().mode == Prediction::Velocity);
    CHECK(tracked.minDiscClearance() >= tracked.prediction().safetyMargin);
    CHECK(tracked.timeBelowMargin() == 0.0);
    // The velocity is the tracker's: what it sees over the last tick, carried on for the horizon.
    Simulation blind(g, Vec2(2, 10), Vec2(37, 10), RobotParams{}, {crossing}, a, still);
    REQUIRE(blind.run() == SimulationStatus::Reached);
    CHECK(blind.minDiscClearance() < blind.prediction().safetyMargin);
    CHECK(blind.timeBelowMargin() > 0.0);
  }
}

TEST_CASE("the predicted discs are capsules of their last-tick velocity over the horizon", "[simulation][predict]") {
  OccupancyGrid g(40, 21);
  Simulation sim(g, Vec2(2, 10), Vec2(37, 10), RobotParams{}, {disc(1.0, {Vec2(30, 2), Vec2(30, 18)}, 2.0)}, Algorithm::AStar,
                 defaultPlannerConfig());
  sim.step(0.05);
  REQUIRE(sim.predicted().size() == 1);
  CHECK(sim.predicted()[0].sweep.norm() == 0.0);  // at t = 0 the tracker has seen no motion yet
  sim.step(0.05);
  const Disc& d = sim.predicted()[0];
  CHECK(d.centre.isApprox(Vec2(30, 2.1)));
  CHECK(d.sweep.isApprox(Vec2(0, 2.0 * sim.prediction().horizon), 1e-9));  // 2 cells/s for 1 s
}

TEST_CASE("a robot that stepped aside onto a cell the planners block plans from the nearest free centre", "[simulation]") {
  // Radius 0.8 next to a wall: the robot's disc is clear of it (0.6 cells), but the configuration
  // space blocks its cell (centre within 0.8 + sqrt 2 of the wall's). It plans from the cell above.
  OccupancyGrid g(30, 12);
  g.fillRect(0, 0, 29, 0);
  const Vec2 start(3, 1.9);
  REQUIRE(g.pointIsFree(start));
  Simulation sim(g, start, Vec2(26, 6), RobotParams{0.8, 4.0}, {}, Algorithm::Hybrid, defaultPlannerConfig());
  REQUIRE(sim.world().grid().blocked(cellOf(start)));
  REQUIRE(sim.run() == SimulationStatus::Reached);
  CHECK(sim.plans() == 1);
  CHECK(sim.replans() == 0);
  CHECK(sim.planQuery().start == Vec2(3, 3));
  CHECK(sim.minStaticClearance() >= 0.0);
}

TEST_CASE("sliced ticks end exactly as whole ones, the world waiting while a plan runs", "[simulation][slicing]") {
  const io::Scenario s = scenario("moving_door");
  for (Algorithm a : {Algorithm::Hybrid, Algorithm::AStar}) {
    INFO(algorithmName(a));
    Simulation whole(s.grid, centreOf(s.start), centreOf(s.goal), s.robot, s.moving, a, s.config);
    whole.run();
    Simulation sliced(s.grid, centreOf(s.start), centreOf(s.goal), s.robot, s.moving, a, s.config);
    int waits = 0;
    // Each call ends a tick or does at most 8 units of planner work: bounded by ticks x work.
    for (int calls = 0; calls < 2000000 && !sliced.finished(); ++calls) {
      const double t = sliced.time();
      const Vec2 p = sliced.position();
      if (!sliced.stepSlice(0.05, 8)) {
        ++waits;
        REQUIRE(sliced.planning());
        REQUIRE(sliced.time() == t);  // no time passes while the plan runs
        REQUIRE(sliced.position() == p);
      }
    }
    CHECK(waits > 0);
    REQUIRE(sliced.status() == whole.status());
    CHECK(sliced.time() == whole.time());
    CHECK(sliced.replans() == whole.replans());
    CHECK(sliced.events().size() == whole.events().size());
    REQUIRE(sliced.trajectory().size() == whole.trajectory().size());
    for (std::size_t k = 0; k < whole.trajectory().size(); ++k) REQUIRE(sliced.trajectory()[k].p == whole.trajectory()[k].p);
    CHECK(sliced.firstPlanCost().expansions == whole.firstPlanCost().expansions);
  }
}

TEST_CASE("the built-in dynamic scenes keep the safety margin from every obstacle", "[simulation][predict]") {
  for (const char* name : {"moving_corridor", "moving_door", "moving_crowd", "moving_hall"}) {
    const io::Scenario s = scenario(name);
    INFO(name);
    Simulation sim(s.grid, centreOf(s.start), centreOf(s.goal), s.robot, s.moving, Algorithm::Hybrid, s.config);
    REQUIRE(sim.run() == SimulationStatus::Reached);
    CHECK(sim.minClearance() >= sim.prediction().safetyMargin);
    CHECK(sim.timeBelowMargin() == 0.0);
  }
}

TEST_CASE("predict exact drives the space-time reference: no replans, the margin kept", "[simulation][spacetime]") {
  const io::Scenario s = scenario("moving_door");
  PlannerConfig exact = s.config;
  exact.prediction.mode = Prediction::Exact;
  Simulation sim(s.grid, centreOf(s.start), centreOf(s.goal), s.robot, s.moving, Algorithm::Hybrid, exact);
  REQUIRE(sim.run() == SimulationStatus::Reached);
  CHECK(sim.replans() == 0);
  CHECK(sim.plans() == 1);
  CHECK(sim.minDiscClearance() >= exact.prediction.safetyMargin - 1e-9);
  for (std::size_t k = 1; k < sim.trajectory().size(); ++k)
    CHECK((sim.trajectory()[k].p - sim.trajectory()[k - 1].p).norm() <= s.robot.speed * 0.05 + 1e-9);
  // A disc moved mid-run is news to it: it plans again.
  Simulation edited(s.grid, centreOf(s.start), centreOf(s.goal), s.robot, s.moving, Algorithm::Hybrid, exact);
  for (int k = 0; k < 10; ++k) edited.step(0.05);
  MovingDisc moved = s.moving[0];
  for (Vec2& p : moved.path) p.x() += 1.0;
  edited.setMovingDisc(0, moved);
  edited.step(0.05);
  CHECK(edited.replans() == 1);
  CHECK(edited.run() == SimulationStatus::Reached);
}

TEST_CASE("clearances split into discs and static cells, and a margin out of range is refused by name", "[simulation]") {
  OccupancyGrid g(30, 20);
  Simulation none(g, Vec2(3, 5), Vec2(26, 5), RobotParams{}, {}, Algorithm::Hybrid, defaultPlannerConfig());
  REQUIRE(none.run() == SimulationStatus::Reached);
  CHECK(std::isinf(none.minDiscClearance()));  // no disc to be near
  CHECK(none.minClearance() == none.minStaticClearance());
  CHECK(none.timeBelowMargin() == 0.0);
  PlannerConfig bad = defaultPlannerConfig();
  bad.prediction.safetyMargin = -1.0;
  CHECK_THROWS_WITH(Simulation(g, Vec2(3, 5), Vec2(26, 5), RobotParams{}, {}, Algorithm::Hybrid, bad),
                    Catch::Contains("parameter safety-margin"));
  bad = defaultPlannerConfig();
  bad.prediction.horizon = std::nan("");
  CHECK_THROWS_WITH(Simulation(g, Vec2(3, 5), Vec2(26, 5), RobotParams{}, {}, Algorithm::Hybrid, bad),
                    Catch::Contains("parameter prediction-horizon"));
}

TEST_CASE("the hard dynamic scenes are what they say, the same on every machine", "[simulation][generate]") {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    INFO("seed " << seed);
    const DynamicScene s = corridorDynamicScene(seed);
    const DynamicScene again = corridorDynamicScene(seed);
    REQUIRE(s.grid == again.grid);
    REQUIRE(s.moving.size() == again.moving.size());
    CHECK(s.robot.radius == 0.8);
    CHECK(s.robot.speed == 4.0);
    CHECK(s.grid.width() >= 64);
    CHECK(s.moving.size() >= 6);
    CHECK(s.moving.size() <= 10);
    for (const MovingDisc& d : s.moving) {
      CHECK(d.speed <= 0.85 * s.robot.speed + 1e-12);
      CHECK(d.speed >= 0.3 * s.robot.speed - 1e-12);
      for (std::size_t k = 1; k < d.path.size(); ++k) CHECK(segmentClearance(s.grid, d.path[k - 1], d.path[k]) >= d.radius);
      CHECK(again.moving[&d - s.moving.data()].path == d.path);
    }
    // The robot has a way on the static map.
    Simulation sim(s.grid, s.start, s.goal, s.robot, {}, Algorithm::AStar, defaultPlannerConfig());
    CHECK(sim.run() == SimulationStatus::Reached);
  }
  CHECK_FALSE(corridorDynamicScene(1).grid == corridorDynamicScene(2).grid);
}
