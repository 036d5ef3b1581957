// Grid geometry, the exact distance transform and Khatib's field.
#include "helpers.hpp"

using namespace fstest;

TEST_CASE("grid refuses non-positive sizes and reads blocked outside as blocked", "[grid]") {
  REQUIRE_THROWS_AS(OccupancyGrid(0, 5), std::invalid_argument);
  REQUIRE_THROWS_AS(OccupancyGrid(5, -1), std::invalid_argument);
  OccupancyGrid g(4, 3);
  REQUIRE(g.free(0, 0));
  REQUIRE(g.blocked(-1, 0));
  REQUIRE(g.blocked(4, 0));
  REQUIRE(g.blocked(0, 3));
  g.fillRect(1, 1, 2, 1);
  REQUIRE(g.blockedCount() == 2);
  REQUIRE(g.blocked(1, 1));
  REQUIRE(g.blocked(2, 1));
  g.fillCircle(0, 0, 0.5, true);
  REQUIRE(g.blocked(0, 0));
}

TEST_CASE("segmentIsFree follows the no-corner-cutting rule", "[grid]") {
  OccupancyGrid g(5, 5);
  REQUIRE(g.segmentIsFree(Vec2(0, 0), Vec2(4, 4)));
  g.setBlocked(1, 0);
  // A diagonal step past one blocked orthogonal neighbour is refused...
  REQUIRE_FALSE(g.segmentIsFree(Vec2(0, 0), Vec2(1, 1)));
  // ...a straight one next to it is fine.
  REQUIRE(g.segmentIsFree(Vec2(0, 1), Vec2(4, 1)));
  REQUIRE_FALSE(g.segmentIsFree(Vec2(0, 0), Vec2(4, 0)));
  REQUIRE_FALSE(g.segmentIsFree(Vec2(0, 0), Vec2(-3, 0)));  // leaves the map
  REQUIRE_FALSE(g.segmentIsFree(Vec2(0, 0), Vec2(std::nan(""), 0)));
  // A shallow line crossing a blocked cell.
  g.setBlocked(2, 3);
  REQUIRE_FALSE(g.segmentIsFree(Vec2(0, 3), Vec2(4, 2)));
}

TEST_CASE("Felzenszwalb-Huttenlocher transform equals brute force", "[field]") {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    OccupancyGrid g = randomClutter(37, 23, 0.08, seed);
    std::vector<float> d2;
    squaredDistanceTransform(g, d2);
    for (int y = 0; y < g.height(); ++y)
      for (int x = 0; x < g.width(); ++x) {
        double best = std::numeric_limits<double>::infinity();
        for (int v = 0; v < g.height(); ++v)
          for (int u = 0; u < g.width(); ++u)
            if (g.blocked(u, v)) best = std::min(best, double((u - x) * (u - x) + (v - y) * (v - y)));
        REQUIRE(d2[g.index(x, y)] == Approx(best));
      }
  }
  OccupancyGrid empty(8, 8);
  std::vector<float> d2;
  squaredDistanceTransform(empty, d2);
  REQUIRE(std::isinf(d2[0]));
}

TEST_CASE("distance field: rho is the distance to the obstacle surface, the border repels", "[field]") {
  OccupancyGrid g(21, 21);
  g.setBlocked(10, 10);
  const DistanceField withBorder(g, true), noBorder(g, false);
  REQUIRE(noBorder.rhoAt(13, 10) == Approx(2.5f));
  REQUIRE(noBorder.rhoAt(10, 10) == Approx(-0.5f));
  REQUIRE(withBorder.rhoAt(0, 5) == Approx(0.5f));  // the virtual wall just outside the map
  REQUIRE(noBorder.rhoAt(0, 5) > 5.0f);
  // The gradient points away from the obstacle.
  const Vec2 grad = noBorder.rhoGradient(Vec2(14, 10));
  REQUIRE(grad.x() > 0.9);
  REQUIRE(std::abs(grad.y()) < 1e-6);
}

TEST_CASE("attractive potential is quadratic within d*, conic beyond, and its force is minus its gradient", "[field]") {
  OccupancyGrid g(200, 200);
  const DistanceField d(g, false);
  FieldParams p;
  p.attractiveGain = 2.0;
  p.attractiveDistance = 10.0;
  const PotentialField f(d, p, Vec2(100, 100));
  REQUIRE(f.attractivePotential(Vec2(105, 100)) == Approx(0.5 * 2.0 * 25.0));
  REQUIRE(f.attractivePotential(Vec2(130, 100)) == Approx(10.0 * 2.0 * 30.0 - 0.5 * 2.0 * 100.0));
  // Continuous at d*.
  REQUIRE(f.attractivePotential(Vec2(110 - 1e-9, 100)) == Approx(f.attractivePotential(Vec2(110 + 1e-9, 100))));
  for (const Vec2& p0 : {Vec2(103, 97), Vec2(140, 160), Vec2(100.5, 99.2)}) {
    const double h = 1e-5;
    const Vec2 numeric(-(f.attractivePotential(p0 + Vec2(h, 0)) - f.attractivePotential(p0 - Vec2(h, 0))) / (2 * h),
                       -(f.attractivePotential(p0 + Vec2(0, h)) - f.attractivePotential(p0 - Vec2(0, h))) / (2 * h));
    REQUIRE((numeric - f.attractiveForce(p0)).norm() < 1e-4);
  }
  REQUIRE(f.attractiveForce(Vec2(300, 100)).norm() == Approx(20.0));  // conic: constant magnitude xi*d*
}

TEST_CASE("repulsive potential follows Khatib's formula, vanishes beyond rho0 and pushes away", "[field]") {
  OccupancyGrid g(60, 30);
  g.fillRect(30, 0, 30, 29);  // a wall at x = 30
  const DistanceField d(g, false);
  FieldParams p;
  p.repulsiveGain = 100.0;
  p.influenceDistance = 6.0;
  const PotentialField f(d, p, Vec2(0, 15));
  const double rho = 33.0 - 30.0 - 0.5;
  REQUIRE(f.repulsivePotential(Vec2(33, 15)) == Approx(0.5 * 100.0 * std::pow(1.0 / rho - 1.0 / 6.0, 2)));
  REQUIRE(f.repulsivePotential(Vec2(40, 15)) == 0.0);
  REQUIRE(f.repulsiveForce(Vec2(40, 15)).norm() == 0.0);
  const Vec2 push = f.repulsiveForce(Vec2(33, 15));
  REQUIRE(push.x() > 0.0);
  REQUIRE(std::abs(push.y()) < 1e-9);
  // Closer means stronger.
  REQUIRE(f.repulsiveForce(Vec2(32, 15)).norm() > push.norm());
  // Linear in the gain: the fusion manager scales it for free.
  REQUIRE(f.withRepulsiveScale(0.5).repulsivePotential(Vec2(33, 15)) == Approx(0.5 * f.repulsivePotential(Vec2(33, 15))));
}

TEST_CASE("field parameters are validated with the parameter's name", "[field]") {
  FieldParams p;
  p.repulsiveGain = std::nan("");
  REQUIRE_THROWS_WITH(validate(p), Catch::Contains("repulsive-gain"));
  p = FieldParams{};
  p.influenceDistance = -1;
  REQUIRE_THROWS_WITH(validate(p), Catch::Contains("influence"));
  p = FieldParams{};
  p.attractiveGain = std::numeric_limits<double>::infinity();
  REQUIRE_THROWS_WITH(validate(p), Catch::Contains("attractive-gain"));
  REQUIRE_NOTHROW(validate(defaultFieldParams()));
}

TEST_CASE("parameter table: every name is found, bad values are refused with name and value", "[params]") {
  PlannerConfig c;
  for (const ParameterInfo& info : parameterTable()) {
    REQUIRE(findParameter(info.name) == &info);
    REQUIRE_NOTHROW(setParameter(c, info.name, info.get(c)));  // defaults are in range
  }
  REQUIRE(findParameter("repulsive_gain") != nullptr);
  REQUIRE_THROWS_WITH(setParameter(c, "step", std::nan("")), Catch::Contains("step") && Catch::Contains("finite"));
  REQUIRE_THROWS_WITH(setParameter(c, "step", -1.0), Catch::Contains("step: -1"));
  REQUIRE_THROWS_WITH(setParameter(c, "max-handoffs", 2.5), Catch::Contains("integer"));
  REQUIRE_THROWS_WITH(setParameter(c, "no-such-thing", 1.0), Catch::Contains("unknown parameter"));
  setParameter(c, "oscillation-angle", 20.0);
  REQUIRE(c.modifiedApf.oscillationAngleDeg == 20.0);
}

TEST_CASE("parameter table: kinds parse their text forms and print them back", "[params]") {
  PlannerConfig c;
  for (const ParameterInfo& info : parameterTable()) {
    INFO(info.name);
    CHECK(info.defaultValue() == info.get(defaultPlannerConfig()));
    PlannerConfig copy = c;
    REQUIRE_NOTHROW(setParameterText(copy, info.name, info.text(c)));  // text() round-trips
    CHECK(info.get(copy) == info.get(c));
    CHECK(info.summary().find("default " + info.text(defaultPlannerConfig())) != std::string::npos);
    if (info.kind == ParameterKind::Choice) CHECK(info.choices.size() == std::size_t(info.maximum) + 1);
  }
  setParameterText(c, "connectivity", "4");
  CHECK(c.astar.connectivity == 4);
  setParameterText(c, "heuristic", "manhattan");
  CHECK(c.astar.heuristic == Heuristic::Manhattan);
  setParameterText(c, "replan_stretch", "false");
  CHECK_FALSE(c.fusion.replanStretch);
  setParameterText(c, "border-is-obstacle", "0");
  CHECK_FALSE(c.field.borderIsObstacle);
  setParameterText(c, "max-expansions", "4000000000");  // beyond 32 bits: counters are 64-bit
  CHECK(c.astar.maxExpansions == 4000000000LL);
  REQUIRE_THROWS_WITH(setParameterText(c, "connectivity", "6"), Catch::Contains("connectivity: '6' must be 4 or 8"));
  REQUIRE_THROWS_WITH(setParameterText(c, "mode", "fast"), Catch::Contains("must be robust or paper"));
  REQUIRE_THROWS_WITH(setParameterText(c, "replan-stretch", "yes"), Catch::Contains("true or false"));
  REQUIRE_THROWS_WITH(setParameterText(c, "step", "1cell"), Catch::Contains("step: 1cell is not a number"));
  REQUIRE_THROWS_WITH(setParameterText(c, "step", ""), Catch::Contains("not a number"));
}

TEST_CASE("parameter table: mode is applied first, so a later setting overrides what paper mode sets", "[params]") {
  PlannerConfig c;
  setParametersText(c, {{"modified-stall-iterations", "25"}, {"mode", "paper"}});
  CHECK(c.fusion.mode == FusionMode::Paper);
  CHECK(c.modifiedApf.stallIterations == 25);
  PlannerConfig d;
  setParametersText(d, {{"mode", "paper"}});
  CHECK(d.modifiedApf.stallIterations == 0);  // paper mode: no stall test
  REQUIRE_THROWS_WITH(setParametersText(d, {{"step", "2"}, {"bogus", "1"}}), Catch::Contains("unknown parameter 'bogus'"));
}

TEST_CASE("validate() checks every definition struct against the table's ranges", "[params]") {
  ApfParams apf;
  apf.stepLength = 0.0;
  REQUIRE_THROWS_WITH(validate(apf), Catch::Contains("parameter step: 0"));
  AStarParams astar;
  astar.connectivity = 6;
  REQUIRE_THROWS_WITH(validate(astar), Catch::Contains("connectivity: 6 must be 4 or 8"));
  astar = AStarParams{};
  astar.heuristicWeight = 0.5;
  REQUIRE_THROWS_WITH(validate(astar), Catch::Contains("heuristic-weight"));
  FusionParams fusion;
  fusion.maxHandoffs = 0;
  REQUIRE_THROWS_WITH(validate(fusion), Catch::Contains("max-handoffs"));
  ModifiedAStarParams border;
  border.borderMinScore = 1;
  REQUIRE_THROWS_WITH(validate(border), Catch::Contains("border-score"));
  FieldParams field;
  field.minimumDistance = field.influenceDistance;
  REQUIRE_THROWS_WITH(validate(field), Catch::Contains("must be below influence"));
  REQUIRE_NOTHROW(validate(defaultPlannerConfig()));
  REQUIRE_NOTHROW(validate(paperPlannerConfig()));
}

TEST_CASE("generators are deterministic and mazes are connected", "[generate]") {
  REQUIRE(randomClutter(50, 40, 0.3, 9) == randomClutter(50, 40, 0.3, 9));
  REQUIRE_FALSE(randomClutter(50, 40, 0.3, 9) == randomClutter(50, 40, 0.3, 10));
  const OccupancyGrid m = maze(8, 6, 3, 1, 5);
  REQUIRE(m.width() == 8 * 4 + 1);
  REQUIRE(m.height() == 6 * 4 + 1);
  // A perfect maze connects every room: the far corner is reachable.
  REQUIRE(std::isfinite(dijkstra(m, Cell{1, 1}, Cell{m.width() - 2, m.height() - 2}, 4)));
  REQUIRE_THROWS(maze(0, 3, 3, 1, 1));
  REQUIRE_THROWS(randomClutter(5, 5, 1.5, 1));
}
