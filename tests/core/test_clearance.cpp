// Clearance and the robot radius: the exact distances against brute force over every blocked
// square, the inflated grids against their definitions, and every planner's paths for a disc
// checked geometrically (fieldstar/clearance.hpp, docs/algorithm.md "robot radius").
#include "helpers.hpp"

#include "fieldstar/generate.hpp"

#include <algorithm>
#include <array>
#include <deque>

using namespace fieldstar;

namespace {

// Brute force: the distance from p to every blocked unit square and to the map's edge.
double brutePoint(const OccupancyGrid& g, const Vec2& p) {
  double best = std::min({p.x() + 0.5, g.width() - 0.5 - p.x(), p.y() + 0.5, g.height() - 0.5 - p.y()});
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      if (g.blocked(x, y)) {
        const double dx = std::max(0.0, std::abs(p.x() - x) - 0.5), dy = std::max(0.0, std::abs(p.y() - y) - 0.5);
        best = std::min(best, std::hypot(dx, dy));
      }
  return std::max(best, 0.0);
}

// Dense sampling of a segment (an upper bound on its clearance, within the sample spacing).
double bruteSegment(const OccupancyGrid& g, const Vec2& a, const Vec2& b, int samples) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= samples; ++i) best = std::min(best, brutePoint(g, a + (b - a) * (double(i) / samples)));
  return best;
}

// The brute-force inflated grid: a free cell stays free when its centre (Centres) or every point
// of its square (Cells) is at least `radius` from every blocked square and the map's edge.
OccupancyGrid bruteInflate(const OccupancyGrid& g, double radius, Inflation inflation) {
  const double h = inflation == Inflation::Centres ? 0.5 : 1.0;
  OccupancyGrid out = g;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      if (g.blocked(x, y)) continue;
      double best = std::min({double(x), double(g.width() - 1 - x), double(y), double(g.height() - 1 - y)}) + (1.0 - h);
      for (int by = 0; by < g.height(); ++by)
        for (int bx = 0; bx < g.width(); ++bx)
          if (g.blocked(bx, by))
            best = std::min(best,
                            std::hypot(std::max(0.0, std::abs(double(bx - x)) - h), std::max(0.0, std::abs(double(by - y)) - h)));
      if (best < radius) out.setBlocked(x, y, true);
    }
  return out;
}

bool reachable8(const OccupancyGrid& g, Cell s, Cell t) {
  if (g.blocked(s) || g.blocked(t)) return false;
  std::vector<std::uint8_t> seen(g.cellCount(), 0);
  std::deque<Cell> open{s};
  seen[g.index(s.x, s.y)] = 1;
  while (!open.empty()) {
    const Cell c = open.front();
    open.pop_front();
    if (c.x == t.x && c.y == t.y) return true;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        if ((dx == 0 && dy == 0) || g.blocked(n)) continue;
        if (dx != 0 && dy != 0 && (g.blocked(c.x + dx, c.y) || g.blocked(c.x, c.y + dy))) continue;
        if (seen[g.index(n.x, n.y)]) continue;
        seen[g.index(n.x, n.y)] = 1;
        open.push_back(n);
      }
  }
  return false;
}

Cell randomFreeCell(const OccupancyGrid& g, SplitMix64& rng) {
  for (int i = 0; i < 10000; ++i) {
    const Cell c{int(rng.below(std::uint64_t(g.width()))), int(rng.below(std::uint64_t(g.height())))};
    if (g.free(c)) return c;
  }
  return Cell{-1, -1};
}

}  // namespace

TEST_CASE("pointClearance and segmentClearance are the exact distances to the blocked squares and the edge") {
  SplitMix64 rng(7);
  for (int map = 0; map < 20; ++map) {
    const OccupancyGrid g = randomClutter(12 + int(rng.below(10)), 10 + int(rng.below(10)), 0.15, 100 + map);
    for (int k = 0; k < 40; ++k) {
      const Vec2 p(rng.uniform() * (g.width() - 1), rng.uniform() * (g.height() - 1));
      if (!g.pointIsFree(p)) {
        REQUIRE(pointClearance(g, p) == 0.0);
        continue;
      }
      INFO("map " << map << " point " << p.transpose());
      REQUIRE(pointClearance(g, p) == Approx(brutePoint(g, p)).margin(1e-12));
      // The limit caps the answer and nothing else.
      REQUIRE(pointClearance(g, p, 0.7) == Approx(std::min(0.7, brutePoint(g, p))).margin(1e-12));
      const Vec2 q(rng.uniform() * (g.width() - 1), rng.uniform() * (g.height() - 1));
      if (!g.pointIsFree(q)) continue;
      const double exact = segmentClearance(g, p, q);
      const double sampled = bruteSegment(g, p, q, 400);
      const double spacing = (q - p).norm() / 400.0;
      INFO("segment to " << q.transpose());
      REQUIRE(exact <= sampled + 1e-12);
      REQUIRE(exact >= sampled - spacing - 1e-12);                    // the nearest sample lies within half a spacing
      REQUIRE(segmentClearance(g, p, q) == Approx(exact).margin(0));  // deterministic
    }
  }
  // A segment through a blocked cell, or along its side, has clearance 0.
  OccupancyGrid g(8, 8);
  g.setBlocked(4, 4);
  REQUIRE(segmentClearance(g, Vec2(2, 4), Vec2(6, 4)) == 0.0);
  REQUIRE(segmentClearance(g, Vec2(2, 3.5), Vec2(6, 3.5)) == 0.0);
  REQUIRE(segmentClearance(g, Vec2(2, 3), Vec2(6, 3)) == Approx(0.5));
  REQUIRE(pathClearance(g, {}) == std::numeric_limits<double>::infinity());
}

TEST_CASE("inflateForRadius blocks exactly the cells a disc of the radius cannot use") {
  SplitMix64 rng(11);
  for (int map = 0; map < 24; ++map) {
    const OccupancyGrid g = randomClutter(14 + int(rng.below(8)), 12 + int(rng.below(8)), 0.08, 300 + map);
    for (const double radius : {0.3, 0.5, 0.70710678, 1.0, 1.5, 2.2}) {
      for (const Inflation inflation : {Inflation::Centres, Inflation::Cells}) {
        INFO("map " << map << " radius " << radius << " cells " << (inflation == Inflation::Cells));
        REQUIRE(inflateForRadius(g, radius, inflation) == bruteInflate(g, radius, inflation));
      }
    }
    REQUIRE(inflateForRadius(g, 0.0, Inflation::Cells) == g);
  }
}

TEST_CASE("every planner keeps a disc of the radius clear of obstacles and the map's edge") {
  SplitMix64 rng(23);
  int reached = 0, runs = 0;
  for (int map = 0; map < 30; ++map) {
    const OccupancyGrid g = randomClutter(24, 20, 0.05, 700 + map);
    const World world(g);
    const double radius = std::array<double, 4>{0.4, 0.75, 1.0, 1.6}[map % 4];
    const OccupancyGrid centres = bruteInflate(g, radius, Inflation::Centres);
    for (int q = 0; q < 3; ++q) {
      const Cell s = randomFreeCell(centres, rng), t = randomFreeCell(centres, rng);
      if (s.x < 0 || t.x < 0) continue;
      for (const PlannerInfo& info : planners()) {
        const Algorithm algo = info.algorithm;
        PlannerConfig config;
        config.footprint.radius = radius;
        const auto planner = makePlanner(algo, world, config);
        const Query query{centreOf(s), centreOf(t)};
        const PlanResult& r = planner->plan(query);
        INFO("map " << map << " radius " << radius << " " << algorithmName(algo) << " " << statusName(r.status) << " "
                    << r.message);
        ++runs;
        if (algo == Algorithm::AStar || algo == Algorithm::Jps || algo == Algorithm::ThetaStar)
          REQUIRE((r.status == Status::Reached) == reachable8(centres, s, t));
        if (r.status == Status::Reached) ++reached;
        // Every point and segment of whatever path came back (partial APF paths too).
        for (std::size_t i = 0; i < r.path.size(); ++i) {
          INFO("point " << i << " " << r.path[i].transpose());
          if (r.status == Status::InvalidStart || r.status == Status::InvalidGoal) break;
          REQUIRE(brutePoint(g, r.path[i]) >= radius - 1e-9);
          if (i > 0) {
            REQUIRE(segmentClearance(g, r.path[i - 1], r.path[i]) >= radius - 1e-9);
            REQUIRE(bruteSegment(g, r.path[i - 1], r.path[i], 40) >= radius - 1e-9);
          }
        }
        if (!r.path.empty() && r.status == Status::Reached) REQUIRE(pathClearance(g, r.path) >= radius - 1e-9);
      }
    }
  }
  INFO(reached << " of " << runs);
  REQUIRE(reached > runs / 2);  // the maps leave room: most runs get there
}

TEST_CASE("a start or goal within the radius of an obstacle is invalid, and the message says so") {
  OccupancyGrid g(20, 14);  // a wall from the top to row 7: the way round is rows 8 to 13
  g.fillRect(8, 0, 8, 7);
  const World world(g);
  PlannerConfig config;
  config.footprint.radius = 2.0;
  for (const Algorithm algo : {Algorithm::AStar, Algorithm::Jps, Algorithm::Hybrid}) {
    const auto planner = makePlanner(algo, world, config);
    const PlanResult& near = planner->plan(Query{Vec2(6, 5), Vec2(15, 6)});  // 1.5 from the wall
    INFO(algorithmName(algo) << ": " << near.message);
    REQUIRE(near.status == Status::InvalidStart);
    REQUIRE(near.message.find("start (6, 5) is 1.5 from an obstacle or the map's edge, closer than the robot radius 2") !=
            std::string::npos);
    const PlanResult& edge = planner->plan(Query{Vec2(4, 6), Vec2(15, 1)});  // 1.5 from the edge
    REQUIRE(edge.status == Status::InvalidGoal);
    REQUIRE(edge.message.find("goal (15, 1) is 1.5 from") != std::string::npos);
    const PlanResult& fine = planner->plan(Query{Vec2(4, 6), Vec2(15, 6)});
    REQUIRE(fine.status == Status::Reached);
    REQUIRE(pathClearance(g, fine.path) >= 2.0 - 1e-9);
  }
  // Radius 0 is the point robot of before: the same path as a planner made without it.
  PlannerConfig point;
  const auto a = makePlanner(Algorithm::AStar, world, point);
  const World other(g);
  const auto b = makePlanner(Algorithm::AStar, other, defaultPlannerConfig());
  REQUIRE(a->plan(Query{Vec2(6, 5), Vec2(15, 6)}).path == b->plan(Query{Vec2(6, 5), Vec2(15, 6)}).path);
}

TEST_CASE("the field measures rho from the disc's edge") {
  OccupancyGrid g(30, 20);
  g.fillRect(15, 0, 15, 19);
  const DistanceField distance(g);
  FieldParams plain;
  FieldParams disc = plain;
  disc.footprintRadius = 1.5;
  const Vec2 p(10, 10);  // rho 4.5
  const PotentialField a(distance, plain, Vec2(2, 10)), b(distance, disc, Vec2(2, 10));
  REQUIRE(b.repulsivePotential(p) == Approx(a.repulsiveForRho(3.0)));
  REQUIRE(b.repulsiveForce(p).norm() > a.repulsiveForce(p).norm());
  PlannerConfig config;
  config.footprint.radius = 1.5;
  REQUIRE(fieldParamsFor(config).footprintRadius == 1.5);
}

namespace {
struct FootprintCounter : DebugDraw {
  int bands = 0, discs = 0;
  float width = 0.0f, radius = 0.0f;
  static bool isFootprint(Color c) {
    return c.r == palette::footprint.r && c.g == palette::footprint.g && c.b == palette::footprint.b &&
           c.a == palette::footprint.a;
  }
  void line(const Vec2&, const Vec2&, Color color, float w) override {
    if (isFootprint(color)) ++bands, width = w;
  }
  void point(const Vec2&, float r, Color color) override {
    if (isFootprint(color)) ++discs, radius = r;
  }
  void cell(Cell, Color) override {}
};
}  // namespace

TEST_CASE("a planner for a disc draws the band the disc sweeps and the disc itself") {
  const auto s = fstest::scenario("case2");
  const World world(s.grid, s.config.field);
  PlannerConfig config = s.config;
  config.footprint.radius = 1.5;
  const auto planner = makePlanner(Algorithm::AStar, world, config);
  const PlanResult& r = planner->plan(fstest::queryOf(s));
  REQUIRE(r.status == Status::Reached);
  FootprintCounter drawn;
  planner->debugDraw(drawn);
  CHECK(drawn.bands == int(r.path.size()) - 1);
  CHECK(drawn.width == 3.0f);
  CHECK(drawn.discs == 1);
  CHECK(drawn.radius == 1.5f);
  const auto point = makePlanner(Algorithm::AStar, world, s.config);
  point->plan(fstest::queryOf(s));
  FootprintCounter none;
  point->debugDraw(none);
  CHECK(none.bands + none.discs == 0);
}

TEST_CASE("clearance stays bounded work: the reported value is capped, large radii inflate conservatively") {
  // A path far from everything on an open map reports the cap instead of scanning the whole map
  // for each piece.
  const OccupancyGrid open(1200, 1200);
  CHECK(pathClearance(open, {Vec2(400, 400), Vec2(800, 800)}, kReportedClearanceLimit) == kReportedClearanceLimit);
  CHECK(pathClearance(open, {Vec2(5, 400), Vec2(800, 800)}, kReportedClearanceLimit) == Approx(5.5));
  // Beyond kExactInflationRadius the undecided band is blocked: a superset of the exact answer.
  OccupancyGrid g = randomClutter(90, 80, 0.002, 5);
  const double radius = kExactInflationRadius + 3.3;
  for (const Inflation inflation : {Inflation::Centres, Inflation::Cells}) {
    const OccupancyGrid fast = inflateForRadius(g, radius, inflation), exact = bruteInflate(g, radius, inflation);
    int extra = 0;
    for (int y = 0; y < g.height(); ++y)
      for (int x = 0; x < g.width(); ++x) {
        if (exact.blocked(x, y)) REQUIRE(fast.blocked(x, y));
        extra += fast.blocked(x, y) && !exact.blocked(x, y) ? 1 : 0;
      }
    CHECK(extra < int(g.cellCount()) / 20);  // a thin band
  }
}
