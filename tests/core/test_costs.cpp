// Terrain costs: the CostMap, pathCost, the world's cost layers and the cost-map readers (PGM and
// PNG) with their errors.
#include "fieldstar/assets.hpp"
#include "fieldstar/colormap.hpp"
#include "fieldstar/fieldstar.hpp"
#include "fieldstar/io/costmap.hpp"
#include "fieldstar/io/pgm.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace fieldstar;
using fieldstar::io::ReadError;

std::string pngOf(int w, int h, int channels, const std::vector<unsigned char>& pixels);
std::string zlibOf(const std::string& bytes);

namespace {

std::string errorOf(const std::string& bytes, const io::ReadLimits& limits = {}) {
  try {
    io::parseCostMap(bytes, "terrain.pgm", limits);
  } catch (const ReadError& e) {
    return e.what();
  }
  return "no error";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("cost map: exact costs and their 16-bit rounding, walls, the grey rule and the cheapest cell", "[costs]") {
  CostMap c(4, 3);
  CHECK(c.cost(0) == 1.0);
  CHECK(c.minCost() == 1.0);
  CHECK(c.raw(0) == CostMap::kScale);
  c.setCost(5, 2.5);
  CHECK(c.cost(5) == 2.5);
  c.setCost(6, 1.0 + 1.0 / 3.0);  // kept exactly; raw is rounded to 1/256
  CHECK(c.cost(6) == 1.0 + 1.0 / 3.0);
  CHECK(c.raw(6) == 341);
  CHECK_THROWS_AS(c.setCost(1, 0.5), std::invalid_argument);
  CHECK_THROWS_AS(c.setCost(1, std::nan("")), std::invalid_argument);
  CHECK_THROWS_AS(c.setCost(1, 300.0), std::invalid_argument);
  for (std::size_t i = 0; i < c.cellCount(); ++i)
    if (i != 5) c.setCost(i, 3.0);
  CHECK(c.minCost() == 2.5);
  const CostMap g = CostMap::fromGrey(3, 1, {0, 255, 128}, 255);
  CHECK(g.wall(0));
  CHECK(g.cost(1) == 1.0);
  CHECK(g.cost(2) == 255.0 / 128.0);  // exactly maxval / v
  CHECK(g.raw(2) == 510);
  CHECK(CostMap::fromGrey(1, 1, {1}, 255).cost(0) == 255.0);
}

TEST_CASE("pathCost integrates the cell costs along a polyline", "[costs]") {
  CostMap c(5, 5);
  c.setCost(c.index(1, 0), 3.0);
  // A straight move: half in each cell.
  CHECK(pathCost({Vec2(0, 0), Vec2(1, 0)}, &c) == Approx(2.0));
  CHECK(pathCost({Vec2(0, 0), Vec2(2, 0)}, &c) == Approx(0.5 + 3.0 + 0.5));
  // A diagonal move through the corner point: half of sqrt 2 in each end cell.
  CHECK(pathCost({Vec2(0, 1), Vec2(1, 0)}, &c) == Approx(std::sqrt(2.0) * 2.0));
  CHECK(pathCost({Vec2(0, 0), Vec2(1, 0)}, nullptr) == Approx(1.0));
  // Outside the map: cost 1; NaN points add nothing.
  CHECK(pathCost({Vec2(-10, 0), Vec2(-5, 0)}, &c) == Approx(5.0));
  CHECK(pathCost({Vec2(0, 0), Vec2(std::nan(""), 0)}, &c) == 0.0);
}

TEST_CASE("world: terrain walls block cells, the combined layer is cached and refused on size", "[costs]") {
  World world(OccupancyGrid(6, 4));
  CHECK(world.planningCosts(defaultPlannerConfig()) == nullptr);  // no costs: uniform searches
  CostMap t(6, 4);
  t.setWall(t.index(2, 1));
  t.setCost(t.index(3, 1), 7.0);
  world.setCosts(t);
  CHECK(world.grid().blocked(2, 1));
  const CostMap* layer = world.planningCosts(defaultPlannerConfig());
  REQUIRE(layer != nullptr);
  CHECK(layer->cost(3, 1) == 7.0);
  CHECK(layer == world.planningCosts(defaultPlannerConfig()));
  CHECK_THROWS_AS(world.setCosts(CostMap(5, 4)), std::invalid_argument);
  const auto astar = makePlanner(Algorithm::AStar, world, defaultPlannerConfig());
  CHECK(astar->costs() == layer);
  // The memory estimate counts the cost layers and the costed g.
  const MemoryEstimate plain = estimateMemory(Algorithm::AStar, 100, 100, defaultPlannerConfig());
  const MemoryEstimate costed = estimateMemory(Algorithm::AStar, 100, 100, defaultPlannerConfig(), true);
  CHECK(plain.costs == 0);
  CHECK(costed.costs == 100 * 100 * (2 * CostMap::bytesPerCell() + 8));
  CHECK(CostMap::bytesPerCell() == 10);  // the exact double and its 16-bit rounding
}

TEST_CASE("inflation keeps a path off the walls but lets it through a one-cell door", "[costs]") {
  // A wall across the map with a door of one cell at x = 10.
  OccupancyGrid g(21, 21);
  g.fillRect(0, 10, 20, 10);
  g.setBlocked(10, 10, false);
  World world(g);
  PlannerConfig config = defaultPlannerConfig();
  config.costs.inflationRadius = 4.0;
  config.costs.costScaling = 1.0;
  config.costs.maxCost = 20.0;
  const auto astar = makePlanner(Algorithm::AStar, world, config);
  const PlanResult& r = astar->plan(Query{Vec2(2, 2), Vec2(18, 18)});
  REQUIRE(r.status == Status::Reached);
  bool throughDoor = false;
  for (const Vec2& p : r.path) throughDoor = throughDoor || (p.x() == 10 && p.y() == 10);
  CHECK(throughDoor);
  CHECK(r.cost > r.length);
  // Without inflation the route hugs the wall; with it, the points before the door stay farther.
  const auto plain = makePlanner(Algorithm::AStar, world, defaultPlannerConfig());  // no layer: uniform
  const PlanResult& u = plain->plan(Query{Vec2(2, 2), Vec2(18, 18)});
  REQUIRE(u.status == Status::Reached);
  CHECK(u.cost == Approx(u.length));
  auto clearance = [&](const std::vector<Vec2>& path) {
    double sum = 0.0;
    for (const Vec2& p : path) sum += world.distance().rhoAt(int(p.x()), int(p.y()));
    return sum / double(path.size());
  };
  CHECK(clearance(r.path) > clearance(u.path));
}

TEST_CASE("cost map readers: PGM P2 and P5, PNG grey and colour", "[costs][io]") {
  const CostMap p2 = io::parseCostMap("P2\n3 1\n255\n0 255 51\n", "a.pgm");
  CHECK(p2.width() == 3);
  CHECK(p2.wall(0));
  CHECK(p2.cost(1) == 1.0);
  CHECK(p2.cost(2) == 5.0);
  const CostMap p5 = io::parseCostMap(std::string("P5\n2 1\n255\n") + char(255) + char(85), "b.pgm");
  CHECK(p5.cost(1) == 3.0);
  const CostMap png = io::parseCostMap(pngOf(3, 2, 1, {255, 0, 51, 255, 255, 85}), "c.png");
  CHECK(png.width() == 3);
  CHECK(png.height() == 2);
  CHECK(png.wall(1));
  CHECK(png.cost(2) == 5.0);
  CHECK(png.cost(5) == 3.0);
  const CostMap rgb = io::parseCostMap(pngOf(1, 1, 3, {51, 51, 51}), "d.png");
  CHECK(rgb.cost(0) == 5.0);
  // The writer's round trip.
  CHECK(io::parseCostMap(io::formatCostPgm(p2), "e.pgm") == p2);
}

TEST_CASE("cost map readers: errors name the file, the line or offset and the value", "[costs][io]") {
  CHECK(contains(errorOf(""), "terrain.pgm: empty file"));
  CHECK(contains(errorOf("hello"), "neither PNG nor PGM"));
  CHECK(contains(errorOf("P2\n2 x\n255\n"), "terrain.pgm:2: height 'x' is not a number"));
  CHECK(contains(errorOf("P2\n2 1\n255\n1 300\n"), "pixel value '300' is not in [0, 255]"));
  CHECK(contains(errorOf("P2\n2 2\n255\n1 3\n"), "truncated pixel data: 2 of 4 pixels"));
  CHECK(contains(errorOf(std::string("P5\n2 1\n100\n") + char(5) + char(200)),
                 "pixel 1 (x 1, y 0, byte offset 12) value 200 exceeds maxval 100"));
  CHECK(contains(errorOf("P5\n100000 1\n255\n"), "width '100000' exceeds the limit"));
  io::ReadLimits small;
  small.maxCells = 4;
  CHECK(contains(errorOf("P2\n3 3\n255\n", small), "exceeds the limit of 4 cells"));
  // PNG: a broken signature tail, a truncated file, a header asking for too much.
  std::string png = pngOf(3, 2, 1, {255, 0, 51, 255, 255, 85});
  CHECK(contains(errorOf(png.substr(0, 20)), "PNG chunk 'IHDR' at byte 8 claims 13 bytes, but only 0 follow"));
  CHECK(contains(errorOf(png.substr(0, png.size() - 20)), "PNG chunk 'IDAT' at byte 33 claims"));
  CHECK(contains(errorOf(png.substr(0, png.size() - 12)), "no IEND chunk"));
  std::string badData = png;
  badData[33 + 8 + 2] ^= 0x55;  // inside the deflate stream
  CHECK(contains(errorOf(badData), "bad PNG data"));
  std::string huge = png;
  huge[16] = 0, huge[17] = 0, huge[18] = 0x7f, huge[19] = 0;  // IHDR width 32512
  huge[20] = 0, huge[21] = 0, huge[22] = 0x7f, huge[23] = 0;  // and height
  CHECK(contains(errorOf(huge, small), "exceeds the limit of 4 cells"));
  CHECK(contains(errorOf(huge), "cells"));  // 1.03 G cells: over the default limit too
}

namespace {
// A PNG of hand-made chunks (stb_image does not check the CRCs, which stay 0).
std::string chunk(const std::string& type, const std::string& body, std::uint32_t claimed) {
  std::string out;
  for (int shift : {24, 16, 8, 0}) out += char((claimed >> shift) & 0xff);
  return out + type + body + std::string(4, '\0');
}
std::string chunk(const std::string& type, const std::string& body) { return chunk(type, body, std::uint32_t(body.size())); }
std::string greyPng(int w, int h, const std::string& idat, std::uint32_t idatClaim) {
  std::string ihdr;
  for (int v : {w, h})
    for (int shift : {24, 16, 8, 0}) ihdr += char((v >> shift) & 0xff);
  ihdr += std::string("\x08\x00\x00\x00\x00", 5);  // 8-bit grey, not interlaced
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", idat, idatClaim) + chunk("IEND", "");
}
}  // namespace

TEST_CASE("cost map readers: a PNG cannot make the reader reserve more than its size needs", "[costs][io]") {
  // 4 x 3 grey: 3 rows of a filter byte and 4 pixels.
  const std::string rows = std::string(1, '\0') + std::string(4, char(255));
  const std::string pixels = rows + rows + rows;
  const std::string good = greyPng(4, 3, zlibOf(pixels), std::uint32_t(zlibOf(pixels).size()));
  const CostMap map = io::parseCostMap(good, "t.png");
  CHECK(map.width() == 4);
  CHECK(map.cost(11) == 1.0);
  // An image-data chunk that claims 2.7 GB in a file of under 100 bytes (stb_image would reserve
  // the claim before reading; the fuzzer's reproducer had exactly this shape).
  const std::string claims = greyPng(4, 3, zlibOf(pixels), 0x9ff12034u);
  CHECK(contains(errorOf(claims), "PNG chunk 'IDAT' at byte 33 claims 2683379764 bytes, but only"));
  // Image data that inflates to a megabyte for a 12-pixel image (stb_image would grow its buffer
  // to hold it all).
  const std::string inflated = zlibOf(pixels + std::string(1 << 20, '\0'));
  CHECK(inflated.size() < 20000);  // 100 times smaller than it inflates
  CHECK(contains(errorOf(greyPng(4, 3, inflated, std::uint32_t(inflated.size()))),
                 "PNG image data inflates to more than the 15 bytes its header's size needs"));
  // One byte too many is refused too; exactly the size is read.
  const std::string oneMore = greyPng(4, 3, zlibOf(pixels + "x"), std::uint32_t(zlibOf(pixels + "x").size()));
  CHECK(contains(errorOf(oneMore), "inflates to more than the 15 bytes"));
}

TEST_CASE("the cost potential: k_c (c - 1) between cell centres, its force, walls without a slope", "[costs][field]") {
  // Cost 1 for x <= 4, cost 5 for x >= 5, a wall cell at (8, 2) inside the dear half.
  OccupancyGrid g(12, 6);
  CostMap costs(12, 6);
  costs.fillRect(5, 0, 11, 5, 5.0);
  costs.setWall(costs.index(8, 2));
  g.setBlocked(8, 2);
  const DistanceField distance(g);
  FieldParams params;
  params.costGain = 3.0;
  const PotentialField plain(distance, params, Vec2(0, 3));
  const PotentialField field = plain.withCosts(&costs);
  CHECK(plain.costPotential(Vec2(7, 3)) == 0.0);
  CHECK(plain.costForce(Vec2(4.5, 3)) == Vec2::Zero());
  CHECK(field.costPotential(Vec2(2, 3)) == Approx(0.0));
  CHECK(field.costPotential(Vec2(7, 3)) == Approx(3.0 * 4.0));
  CHECK(field.costPotential(Vec2(4.5, 3)) == Approx(3.0 * 2.0));  // halfway between cost 1 and 5
  CHECK(field.costPotentialAtCell(7, 3) == Approx(12.0));
  CHECK(field.costPotentialAtCell(8, 2) == 0.0);  // a wall has no cost potential of its own
  // Across the edge the force pushes back toward the cheap side, -k_c grad c = -3 (4, 0).
  const Vec2 f = field.costForce(Vec2(4.5, 3.2));
  CHECK(f.x() == Approx(-12.0));
  CHECK(f.y() == Approx(0.0).margin(1e-12));
  // Next to the wall, in uniformly dear terrain, the wall corner takes the dearest free cost: no slope.
  CHECK(field.costForce(Vec2(8.4, 2.6)).norm() == Approx(0.0).margin(1e-12));
  // The force is minus the gradient of the potential within a cell patch (central differences).
  for (const Vec2& p : {Vec2(4.3, 1.7), Vec2(4.8, 4.2), Vec2(6.5, 2.5)}) {
    const double h = 1e-5;
    const Vec2 numeric(-(field.costPotential(p + Vec2(h, 0)) - field.costPotential(p - Vec2(h, 0))) / (2 * h),
                       -(field.costPotential(p + Vec2(0, h)) - field.costPotential(p - Vec2(0, h))) / (2 * h));
    INFO("at " << p.x() << ", " << p.y());
    CHECK(field.costForce(p).x() == Approx(numeric.x()).margin(1e-6));
    CHECK(field.costForce(p).y() == Approx(numeric.y()).margin(1e-6));
  }
  // The total potential and force include the term; gain 0 switches it off.
  CHECK(field.potential(Vec2(7, 3)) == Approx(plain.potential(Vec2(7, 3)) + 12.0));
  params.costGain = 0.0;
  CHECK(PotentialField(distance, params, Vec2(0, 3)).withCosts(&costs).costPotential(Vec2(7, 3)) == 0.0);
  const CostMap small(3, 3);
  CHECK_THROWS_WITH(plain.withCosts(&small), Catch::Contains("the cost layer is 3x3, the field 12x6"));
}

TEST_CASE("cost gain: the modified APF turns back at a dear swamp instead of wading through", "[costs][field]") {
  const io::Scenario s = assets::loadScenario("swamp");
  World world(s.grid);
  world.setCosts(s.costs);
  const Query q{centreOf(s.start), centreOf(s.goal)};
  PlannerConfig blind = defaultPlannerConfig();
  blind.field.costGain = 0.0;
  const PlanResult wading = makePlanner(Algorithm::ModifiedApf, world, blind)->plan(q);
  const PlanResult careful = makePlanner(Algorithm::ModifiedApf, world, defaultPlannerConfig())->plan(q);
  // Cost-blind, the descent walks the straight line through the swamp (cost 8 a cell).
  REQUIRE(wading.status == Status::Reached);
  CHECK(wading.cost > 3.0 * wading.length);
  // With the default gain it stops at the swamp's edge: a local minimum the hybrid hands to A*.
  REQUIRE(careful.status == Status::LocalMinimum);
  CHECK(careful.path.back().x() < 50.0);
  CHECK(careful.cost == Approx(careful.length));
  // Paper mode keeps the paper's cost-blind field.
  CHECK(paperPlannerConfig().field.costGain == 0.0);
  // The hybrid and A* both go round; the hybrid's shortened path costs no more than A*'s.
  const PlanResult astar = makePlanner(Algorithm::AStar, world, defaultPlannerConfig())->plan(q);
  const PlanResult hybrid = makePlanner(Algorithm::Hybrid, world, defaultPlannerConfig())->plan(q);
  REQUIRE(astar.status == Status::Reached);
  REQUIRE(hybrid.status == Status::Reached);
  CHECK(astar.cost < 1.1 * astar.length);
  CHECK(hybrid.cost <= astar.cost + 1e-9);
}

TEST_CASE("terrain tint: none at cost 1, stronger with the cost on a log scale, capped", "[costs]") {
  const Color under{200, 100, 50, 255};
  CHECK(terrainTintAlpha(1.0) == 0.0);
  CHECK(terrainTintAlpha(0.5) == 0.0);
  const Color same = tintForTerrain(under, 1.0);
  CHECK((same.r == under.r && same.g == under.g && same.b == under.b));
  CHECK(terrainTintAlpha(2.0) == Approx(kTerrainTintMaxAlpha * std::log(2.0) / std::log(kTerrainTintFullCost)));
  CHECK(terrainTintAlpha(kTerrainTintFullCost) == Approx(kTerrainTintMaxAlpha));
  CHECK(terrainTintAlpha(250.0) == kTerrainTintMaxAlpha);
  double previous = 0.0;
  for (double c = 1.0; c <= 255.0; c *= 1.1) {
    CHECK(terrainTintAlpha(c) >= previous);
    previous = terrainTintAlpha(c);
  }
  // At full strength the colour moves 170/255 of the way to the terrain colour.
  const Color full = tintForTerrain(under, 100.0);
  CHECK(int(full.r) == (200 * 85 + palette::terrain.r * 170) / 255);
  CHECK(int(full.g) == (100 * 85 + palette::terrain.g * 170) / 255);
  CHECK(int(full.a) == 255);
}
