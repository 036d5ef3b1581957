// Traditional APF (Khatib 1986) and the fusion paper's modified APF (section 2.1).
#include "helpers.hpp"

using namespace fstest;

TEST_CASE("Algorithm 1: the angle at the middle point, with the law of cosines done right", "[apf][oscillation]") {
  REQUIRE(oscillationAngleDeg(Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)) == Approx(180.0));
  REQUIRE(oscillationAngleDeg(Vec2(0, 0), Vec2(1, 0), Vec2(0, 0)) == Approx(0.0));
  REQUIRE(oscillationAngleDeg(Vec2(0, 0), Vec2(1, 0), Vec2(1, 1)) == Approx(90.0));
  REQUIRE(oscillationAngleDeg(Vec2(0, 0), Vec2(2, 0), Vec2(2 - std::cos(0.5), std::sin(0.5))) == Approx(0.5 * 180 / M_PI));
  // The printed formula (denominator 2 + b^2) would give a different, wrong value here.
  REQUIRE(oscillationAngleDeg(Vec2(0, 0), Vec2(3, 0), Vec2(3, 4)) == Approx(90.0));
  REQUIRE(oscillationAngleDeg(Vec2(1, 1), Vec2(1, 1), Vec2(2, 2)) == 180.0);  // degenerate: no oscillation
}

TEST_CASE("local-minimum tests: forces cancel and nothing is lower only at an equilibrium", "[apf][minimum]") {
  OccupancyGrid g(100, 60);
  g.fillRect(60, 0, 62, 59);  // wall between start side and goal
  const DistanceField d(g, false);
  const PotentialField f(d, defaultFieldParams(), Vec2(90, 30));
  REQUIRE(forceCancellationRatio(f, Vec2(20, 30), 1.0) > 0.99);  // open field: all forces parallel
  REQUIRE_FALSE(isDiscreteMinimum(f, Vec2(20, 30), 1.0));
  // Find the equilibrium in front of the wall by descending the potential along y = 30.
  double bestU = 1e300, bestX = 0;
  for (double x = 40; x < 59; x += 0.01)
    if (f.potential(Vec2(x, 30)) < bestU) bestU = f.potential(Vec2(x, 30)), bestX = x;
  REQUIRE(isDiscreteMinimum(f, Vec2(bestX, 30), 1.0));
}

TEST_CASE("Algorithm 2 direction matrix", "[astar][border]") {
  const Vec2 upRight(1, -1), right(1, 0), down(0, 1), left(-1, 0);
  REQUIRE(directionScore(upRight, upRight) == 3);
  REQUIRE(directionScore(Vec2(1, -0.1), upRight) == 2);  // the x-axis cell leading to the goal
  REQUIRE(directionScore(Vec2(0.1, -1), upRight) == 2);  // the y-axis cell
  REQUIRE(directionScore(down, upRight) == 0);
  REQUIRE(directionScore(left, upRight) == 0);
  REQUIRE(directionScore(right, right) == 3);
  REQUIRE(directionScore(upRight, right) == 0);       // axis goal: only its own cell agrees
  REQUIRE(directionScore(Vec2::Zero(), right) == 1);  // no field direction: the centre
}

TEST_CASE("traditional APF on an empty map walks the straight line to the goal", "[apf]") {
  OccupancyGrid g(120, 80);
  World w(g);
  TraditionalApfPlanner apf(w.grid(), w.distance());
  const Query q{Vec2(20, 40), Vec2(100, 40)};
  const PlanResult& r = apf.plan(q);
  REQUIRE(r.status == Status::Reached);
  REQUIRE(r.length == Approx(80.0).margin(1e-6));
  REQUIRE(r.iterations == Approx(80).margin(1));
  requireValid(g, r, q);
}

TEST_CASE("traditional APF stops in the U-trap's local minimum and respects its iteration bound", "[apf]") {
  const auto s = scenario("utrap");
  World w(s.grid, s.config.field);
  TraditionalApfPlanner apf(w.grid(), w.distance(), s.config.field, s.config.apf);
  const PlanResult& r = apf.plan(queryOf(s));
  REQUIRE(r.status == Status::LocalMinimum);
  REQUIRE(r.localMinimumCount() == 1);
  const Vec2 end = r.path.back();
  REQUIRE(end.x() > 100);  // inside the cup
  REQUIRE(end.x() < 135);
  ApfParams tight = s.config.apf;
  tight.maxIterations = 10;
  TraditionalApfPlanner bounded(w.grid(), w.distance(), s.config.field, tight);
  REQUIRE(bounded.plan(queryOf(s)).status == Status::IterationLimit);
  REQUIRE(bounded.result().iterations == 10);
}

TEST_CASE("modified APF: oscillation replaces the newest point by the mean of the last two", "[apf][oscillation]") {
  // A dead-end corridor pointing at the goal: the robot bounces at its end.
  const auto s = scenario("utrap");
  World w(s.grid, s.config.field);
  ModifiedApfParams m = s.config.modifiedApf;
  m.localMinimumRatio = 0.0;  // only the oscillation check and the discrete test
  m.discreteMinimumTest = false;
  m.stallIterations = 30;
  ModifiedApfPlanner apf(w.grid(), w.distance(), s.config.field, s.config.apf, m);
  const PlanResult& r = apf.plan(queryOf(s));
  REQUIRE(r.countEvents(EventType::Oscillation) > 0);
  for (const Event& e : r.events)
    if (e.type == EventType::Oscillation) REQUIRE(e.value < m.oscillationAngleDeg);
  requireSegmentsCover(r);
}

TEST_CASE("modified APF returns the local minimum and the path to it", "[apf][minimum]") {
  for (const char* name : {"utrap", "case2"}) {
    const auto s = scenario(name);
    World w(s.grid, s.config.field);
    ModifiedApfPlanner apf(w.grid(), w.distance(), s.config.field, s.config.apf, s.config.modifiedApf);
    const PlanResult& r = apf.plan(queryOf(s));
    INFO(name);
    REQUIRE(r.status == Status::LocalMinimum);
    REQUIRE(r.localMinimumCount() == 1);
    REQUIRE((apf.localMinimum() - r.path.back()).norm() == 0.0);
    REQUIRE(r.path.front() == queryOf(s).start);
    for (std::size_t i = 1; i < r.path.size(); ++i) REQUIRE(s.grid.segmentIsFree(r.path[i - 1], r.path[i]));
  }
}

TEST_CASE("APF planners validate their parameters and queries", "[apf]") {
  OccupancyGrid g(20, 20);
  World w(g);
  ApfParams bad;
  bad.stepLength = 0.0;
  REQUIRE_THROWS_WITH(TraditionalApfPlanner(w.grid(), w.distance(), defaultFieldParams(), bad), Catch::Contains("step"));
  ModifiedApfParams badM;
  badM.oscillationAngleDeg = 200;
  REQUIRE_THROWS_WITH(ModifiedApfPlanner(w.grid(), w.distance(), defaultFieldParams(), defaultApfParams(), badM),
                      Catch::Contains("oscillation-angle"));
  TraditionalApfPlanner apf(w.grid(), w.distance());
  REQUIRE(apf.plan(Query{Vec2(-5, 1), Vec2(3, 3)}).status == Status::InvalidStart);
  REQUIRE(apf.plan(Query{Vec2(1, 1), Vec2(30, 3)}).status == Status::InvalidGoal);
  REQUIRE(apf.plan(Query{Vec2(3, 3), Vec2(3, 3)}).status == Status::Reached);
}
