// The robust hybrid's machinery: basin labels, the escape that stops at the basin border, the A*
// hedge (work bound), the length certificate and the line-of-sight shortening.
#include "helpers.hpp"

#include <algorithm>
#include <set>

using namespace fstest;

namespace {

struct Recorder : EventSink {
  std::vector<Event> events;
  bool highVolume = true;
  void onEvent(const Event& e) override { events.push_back(e); }
  bool wantsHighVolume() const override { return highVolume; }
};

// The first escape of a run: the cells its modified A* expanded, up to the border event.
std::vector<Vec2> firstEscapeCells(const std::vector<Event>& events) {
  std::vector<Vec2> cells;
  bool inEscape = false;
  for (const Event& e : events) {
    if (e.type == EventType::HandoffToAStar) inEscape = true;
    else if (inEscape && e.type == EventType::NodeExpanded && e.algorithm == Algorithm::ModifiedAStar) cells.push_back(e.at);
    else if (inEscape && e.type == EventType::BorderPoint) break;
  }
  return cells;
}

}  // namespace

TEST_CASE("basin labels: every free cell drains down to one sink, memoised", "[basins]") {
  const auto s = scenario("utrap");
  World w(s.grid, s.config.field);
  const PotentialField field(w.distance(), s.config.field, centreOf(s.goal));
  BasinMap basins(w.grid());
  basins.reset(field);
  const OccupancyGrid& g = w.grid();
  std::set<std::uint32_t> sinks;
  for (int y = 0; y < g.height(); y += 3)
    for (int x = 0; x < g.width(); x += 3) {
      const Cell c{x, y};
      if (g.blocked(c)) {
        CHECK(basins.sinkOf(c) == BasinMap::kNone);
        continue;
      }
      const std::uint32_t sink = basins.sinkOf(c);
      REQUIRE(sink != BasinMap::kNone);
      sinks.insert(sink);
      // The descent ends in that sink, goes strictly down and moves between free 8-neighbours.
      const std::vector<Cell> walk = basins.descent(c);
      REQUIRE_FALSE(walk.empty());
      CHECK(basins.index(walk.back()) == sink);
      for (std::size_t i = 1; i < walk.size(); ++i) {
        CHECK(basins.potentialAt(basins.index(walk[i])) < basins.potentialAt(basins.index(walk[i - 1])));
        CHECK(std::max(std::abs(walk[i].x - walk[i - 1].x), std::abs(walk[i].y - walk[i - 1].y)) == 1);
        CHECK(g.segmentIsFree(centreOf(walk[i - 1]), centreOf(walk[i])));
      }
      CHECK(basins.sinkOf(sink) == sink);  // a sink is its own
    }
  // The cup is a basin of its own: its bottom does not drain to the goal's sink.
  const std::uint32_t goalSink = basins.sinkOf(s.goal);
  CHECK(basins.sinkOf(Cell{130, 75}) != goalSink);
  CHECK(basins.sinkOf(Cell{150, 10}) == goalSink);  // the open field past the cup drains to the goal
  CHECK(basins.sinkOf(Cell{170, 140}) == goalSink);
  CHECK(sinks.size() >= 2);
  // Memoised: asking again labels nothing new; a reset forgets.
  const std::size_t labelled = basins.labelledCount();
  basins.sinkOf(Cell{130, 75});
  CHECK(basins.labelledCount() == labelled);
  basins.reset(field.withGoal(Vec2(20, 20)));
  CHECK(basins.labelledCount() == 0);
  CHECK(basins.sinkOf(Cell{20, 21}) == basins.sinkOf(Cell{20, 20}));
  CHECK(basins.sinkOf(Cell{150, 10}) != goalSink);  // a new goal, new basins
}

TEST_CASE("the robust escape stops at the first expanded cell outside the basin, paper mode walks to the goal",
          "[fusion][escape]") {
  const auto s = scenario("utrap");
  World w(s.grid, s.config.field);
  PlannerConfig robust = s.config;
  robust.fusion.hedgeRatio = 0.0;              // the escape alone
  robust.fusion.search = HybridSearch::AStar;  // every cell it expands is asked (JPS: the next test)
  FusionPlanner hybrid(w.grid(), w.distance(), robust);
  Recorder rec;
  hybrid.setEventSink(&rec);
  const PlanResult& r = hybrid.plan(queryOf(s));
  REQUIRE(r.status == Status::Reached);
  requireValid(s.grid, r, queryOf(s));
  REQUIRE(r.countEvents(EventType::BorderPoint) >= 1);
  const std::vector<Vec2> escape = firstEscapeCells(rec.events);
  REQUIRE(escape.size() >= 2);
  // The labels the escape used: all but the last expanded cell drain back into the cup.
  const Vec2 minimum = r.events[std::size_t(std::find_if(r.events.begin(), r.events.end(),
                                                         [](const Event& e) { return e.type == EventType::HandoffToAStar; }) -
                                            r.events.begin())]
                           .at;
  BasinMap basins(w.grid());
  basins.reset(PotentialField(w.distance(), robust.field, centreOf(s.goal)));
  const std::uint32_t cup = basins.sinkOf(cellOf(minimum));
  const Vec2 border =
      std::find_if(r.events.begin(), r.events.end(), [](const Event& e) { return e.type == EventType::BorderPoint; })->at;
  CHECK((escape.back() - border).norm() < 1e-9);
  CHECK(basins.sinkOf(cellOf(border)) != cup);
  for (std::size_t i = 0; i + 1 < escape.size(); ++i) {
    const std::uint32_t sink = basins.sinkOf(cellOf(escape[i]));
    const bool farEnough = (escape[i] - minimum).norm() >= robust.modifiedAStar.minBorderDistance;
    const bool progress = sink == basins.sinkOf(s.goal) ||
                          (minimum - centreOf(s.goal)).norm() - (centreOf(basins.cellAt(sink)) - centreOf(s.goal)).norm() >=
                              robust.fusion.minimumProgress;
    const bool directed = directionScore(PotentialField(w.distance(), robust.field, centreOf(s.goal)).force(escape[i]),
                                         centreOf(s.goal) - escape[i]) >= robust.modifiedAStar.borderMinScore;
    // Every cell before the border failed one of the stop rule's tests.
    CHECK_FALSE((farEnough && sink != cup && progress && directed));
  }
  // Paper mode's modified A* searches from the minimum all the way to the goal first.
  PlannerConfig paper = s.config;
  applyPaperMode(paper);
  ModifiedAStarPlanner walk(w.grid(), w.distance(), paper.field, paper.astar, paper.modifiedAStar);
  const PlanResult& full = walk.plan(Query{minimum, centreOf(s.goal)});
  REQUIRE(full.status == Status::Reached);
  AStarPlanner astar(w.grid());
  CHECK(full.expansions == astar.plan(Query{centreOf(cellOf(minimum)), centreOf(s.goal)}).expansions);
  CHECK(escape.size() < std::size_t(full.expansions));
}

TEST_CASE("a JPS escape borders at the first route cell outside the basin that passes the tests", "[fusion][escape]") {
  // Jump Point Search asks only its jump points: the route between them is walked afterwards, as
  // Algorithm 2 walks a route, so the border is still the first route cell the rule accepts.
  for (const char* name : {"utrap", "case2"}) {
    INFO(name);
    const auto s = scenario(name);
    World w(s.grid, s.config.field);
    PlannerConfig robust = s.config;
    robust.fusion.hedgeRatio = 0.0;
    robust.fusion.search = HybridSearch::Jps;
    const auto hybrid = makePlanner(Algorithm::Hybrid, w, robust);
    const PlanResult& r = hybrid->plan(queryOf(s));
    REQUIRE(r.status == Status::Reached);
    requireValid(s.grid, r, queryOf(s));
    // The first escape: from its minimum to its border, along the route it appended.
    const auto handoff =
        std::find_if(r.events.begin(), r.events.end(), [](const Event& e) { return e.type == EventType::HandoffToAStar; });
    const auto borderAt = std::find_if(handoff, r.events.end(), [](const Event& e) { return e.type == EventType::BorderPoint; });
    REQUIRE(handoff != r.events.end());
    REQUIRE(borderAt != r.events.end());
    const Vec2 minimum = handoff->at, border = borderAt->at;
    BasinMap basins(w.grid());
    const PotentialField field(w.distance(), robust.field, centreOf(s.goal));
    basins.reset(field);
    const std::uint32_t cup = basins.sinkOf(cellOf(minimum));
    CHECK(basins.sinkOf(cellOf(border)) != cup);
    CHECK(directionScore(field.force(border), centreOf(s.goal) - border) >= robust.modifiedAStar.borderMinScore);
    // The escape's route is the A* segment after the minimum: every cell of it before the border
    // is either in the cup, too close to the minimum, or fails the direction test.
    ModifiedAStarPlanner escape(w.grid(), w.distance(), robust.field, robust.astar, robust.modifiedAStar);
    AStarParams greedy = robust.astar;
    greedy.heuristicWeight *= robust.fusion.escapeWeight;
    escape.setAStarParams(greedy);
    escape.setSearchKind(SearchKind::JumpPoint);
    REQUIRE(escape.plan(Query{minimum, centreOf(s.goal)}).status == Status::Reached);
    const std::vector<Vec2>& route = escape.route();
    const auto at = std::find_if(route.begin(), route.end(), [&](const Vec2& p) { return (p - border).norm() < 1e-9; });
    REQUIRE(at != route.end());
    for (auto p = route.begin() + 1; p != at; ++p) {
      const bool inCup = basins.sinkOf(cellOf(*p)) == cup;
      const bool near = (*p - minimum).norm() < robust.modifiedAStar.minBorderDistance;
      const bool directed = directionScore(field.force(*p), centreOf(s.goal) - *p) >= robust.modifiedAStar.borderMinScore;
      const std::uint32_t sink = basins.sinkOf(cellOf(*p));
      const bool progress = sink == basins.sinkOf(cellOf(centreOf(s.goal))) ||
                            (minimum - centreOf(s.goal)).norm() - (centreOf(basins.cellAt(sink)) - centreOf(s.goal)).norm() >=
                                robust.fusion.minimumProgress;
      CHECK((inCup || near || !directed || !progress));
    }
  }
}

TEST_CASE("the A* hedge bounds the work and the certificate bounds the length", "[fusion][hedge]") {
  // A maze: APF is lost in it, so the escapes cost more than half an A* and the hedge wins.
  const OccupancyGrid m = maze(12, 12, 3, 1, 11);
  World w(m);
  const Query q{Vec2(1, 1), Vec2(m.width() - 2, m.height() - 2)};
  AStarPlanner astar(w.grid());
  const PlanResult a = astar.plan(q);
  REQUIRE(a.status == Status::Reached);
  FusionPlanner hybrid(w.grid(), w.distance());
  const PlanResult& h = hybrid.plan(q);
  REQUIRE(h.status == Status::Reached);
  requireValid(m, h, q);
  CHECK(h.countEvents(EventType::HedgeWon) == 1);
  CHECK(double(h.expansions) <= 1.5 * double(a.expansions));
  CHECK(h.length <= a.length + 1e-9);  // the hedge's optimum, shortened
  CHECK(hybrid.hedgeExpansions() <= a.expansions);
  // Without the hedge the escapes go on alone (and may cost more than A*), still reaching.
  PlannerConfig alone;
  alone.fusion.hedgeRatio = 0.0;
  FusionPlanner unbounded(w.grid(), w.distance(), alone);
  const PlanResult& u = unbounded.plan(q);
  CHECK(u.status == Status::Reached);
  CHECK(u.countEvents(EventType::HedgeWon) == 0);

  // The certificate: every reached robust run is within length-bound of A*'s optimum.
  for (const char* name : {"case2", "utrap", "two_traps", "narrow_passage", "random_clutter"}) {
    INFO(name);
    const auto s = scenario(name);
    World ws(s.grid, s.config.field);
    const PlanResult opt = AStarPlanner(ws.grid(), s.config.astar).plan(queryOf(s));
    FusionPlanner f(ws.grid(), ws.distance(), s.config);
    const PlanResult& r = f.plan(queryOf(s));
    if (opt.status != Status::Reached) continue;
    REQUIRE(r.status == Status::Reached);
    CHECK(r.length <= s.config.fusion.lengthBound * opt.length + 1e-9);
    CHECK(r.rawLength >= r.length);
  }
}

TEST_CASE("line-of-sight shortening keeps the path valid and the clearance rule", "[path][shorten]") {
  std::size_t shortcuts = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const fsref::TrapMap t = fsref::trapMap(seed);
    World w(t.grid);
    SearchGraph graph(w.grid());
    graph.buildBits();
    const Query q{centreOf(t.start), centreOf(t.goal)};
    AStarPlanner astar(w.grid());
    const PlanResult& a = astar.plan(q);
    if (a.status != Status::Reached) continue;
    INFO("seed " << seed);
    for (double clearance : {0.0, 0.5, 2.0}) {
      const std::vector<int> kept = shortcutPath(graph, a.path, clearance);
      REQUIRE(kept.front() == 0);
      REQUIRE(kept.back() == int(a.path.size()) - 1);
      std::vector<Vec2> shortened;
      for (std::size_t k = 0; k < kept.size(); ++k) {
        if (k > 0) REQUIRE(kept[k] > kept[k - 1]);
        shortened.push_back(a.path[std::size_t(kept[k])]);
      }
      const PathCheck c = validatePath(w.grid(), shortened, q.start, q.goal);
      INFO(c.problem);
      CHECK(c.valid);
      CHECK(pathLength(shortened) <= a.length + 1e-9);
      for (std::size_t k = 1; k < kept.size(); ++k) {
        if (kept[k] == kept[k - 1] + 1) continue;  // an edge of the original path
        double replaced = std::numeric_limits<double>::infinity();
        for (int i = kept[k - 1]; i <= kept[k]; ++i)
          replaced = std::min(replaced, pointClearance(w.grid(), a.path[std::size_t(i)]));
        // Exact distances on both sides (clearance.hpp): no slack.
        CHECK(segmentClearance(w.grid(), shortened[k - 1], shortened[k]) >= std::min(replaced, clearance) - 1e-9);
        ++shortcuts;
      }
    }
  }
  CHECK(shortcuts > 100);
}

TEST_CASE("SearchGraph's clearance tests are the exact distances of clearance.hpp", "[path][shorten]") {
  std::uint64_t state = 99;
  auto next = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) / double(1ull << 53);
  };
  const fsref::TrapMap t = fsref::trapMap(3);
  SearchGraph graph(t.grid);
  graph.buildBits();
  const double w = t.grid.width(), h = t.grid.height();
  int near = 0, far = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec2 a(next() * w - 0.5, next() * h - 0.5);
    const Vec2 b = k % 2 ? Vec2(next() * w - 0.5, next() * h - 0.5) : Vec2(a + Vec2(next() * 6 - 3, next() * 6 - 3));
    const double c = k % 3 == 0 ? 0.0 : next() * 1.5;
    const double limit = 1.0 + next();
    INFO("(" << a.x() << "," << a.y() << ") -> (" << b.x() << "," << b.y() << ") clearance " << c);
    CHECK(graph.pointClearance(a, limit) == Approx(pointClearance(t.grid, a, limit)).margin(1e-12));
    if (!t.grid.pointIsFree(a) || !t.grid.pointIsFree(b)) continue;
    const bool expected = c == 0.0 ? t.grid.segmentIsFree(a, b) : segmentClearance(t.grid, a, b) >= c;
    // At the boundary itself the two may round differently.
    const double exact = segmentClearance(t.grid, a, b);
    if (c > 0.0 && std::abs(exact - c) < 1e-9) continue;
    CHECK(graph.segmentClear(a, b, c) == expected);
    (expected ? far : near) += 1;
  }
  CHECK(near > 1000);
  CHECK(far > 1000);
}

TEST_CASE("robust results: raw_length before shortening, shortened and certified events", "[fusion][shorten]") {
  const auto s = scenario("case2");
  World w(s.grid, s.config.field);
  FusionPlanner hybrid(w.grid(), w.distance(), s.config);
  const PlanResult& r = hybrid.plan(queryOf(s));
  REQUIRE(r.status == Status::Reached);
  CHECK(r.countEvents(EventType::Shortened) == 1);
  CHECK(r.rawLength > r.length);
  requireSegmentsCover(r);
  requireValid(s.grid, r, queryOf(s));
  PlannerConfig off = s.config;
  off.shorten.mode = Shortening::Off;
  off.fusion.lengthBound = 1e6;  // no certificate: the hedge could replace the long raw path
  FusionPlanner plain(w.grid(), w.distance(), off);
  const PlanResult& p = plain.plan(queryOf(s));
  CHECK(p.countEvents(EventType::Shortened) == 0);
  CHECK(p.rawLength == p.length);
  CHECK(p.length == Approx(r.rawLength));
}

namespace {
// Counts what a planner draws, by kind and colour.
struct DrawCounter : DebugDraw {
  bool basinWanted = true, rawWanted = true;
  std::size_t basinCells = 0, rawLines = 0, otherLines = 0;
  bool wants(DebugLayer layer) const override {
    return layer == DebugLayer::Basin ? basinWanted : layer == DebugLayer::RawPath ? rawWanted : true;
  }
  static bool same(Color a, Color b) { return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a; }
  void line(const Vec2&, const Vec2&, Color c, float) override { ++(same(c, palette::rawPath) ? rawLines : otherLines); }
  void point(const Vec2&, float, Color) override {}
  void cell(Cell, Color c) override { basinCells += same(c, palette::basin) ? 1 : 0; }
};
}  // namespace

TEST_CASE("the demo's basin and raw-path layers: the escape's basin cells and the path before shortening", "[fusion][draw]") {
  const auto s = scenario("utrap");
  World w(s.grid, s.config.field);
  PlannerConfig robust = s.config;
  robust.fusion.hedgeRatio = 0.0;  // the escape alone: it ends at the border
  FusionPlanner hybrid(w.grid(), w.distance(), robust);
  const PlanResult& r = hybrid.plan(queryOf(s));
  REQUIRE(r.status == Status::Reached);
  REQUIRE(r.countEvents(EventType::BorderPoint) >= 1);
  // Every cell of the basin layer drains into the last minimum escaped from, and is distinct.
  const std::vector<std::uint32_t>& cells = hybrid.escapeBasin();
  REQUIRE(!cells.empty());
  Vec2 lastMinimum = Vec2::Zero();
  for (const Event& e : r.events)
    if (e.type == EventType::HandoffToAStar) lastMinimum = e.at;
  BasinMap basins(w.grid());
  basins.reset(PotentialField(w.distance(), robust.field, centreOf(s.goal)));
  const std::uint32_t cup = basins.sinkOf(cellOf(lastMinimum));
  for (std::uint32_t c : cells) CHECK(basins.sinkOf(c) == cup);
  CHECK(std::set<std::uint32_t>(cells.begin(), cells.end()).size() == cells.size());
  // The raw path is the path before shortening: its length is raw_length.
  if (r.rawLength > r.length) {
    REQUIRE(hybrid.rawPath().size() >= 2);
    CHECK(pathLength(hybrid.rawPath()) == Approx(r.rawLength));
  } else {
    CHECK(hybrid.rawPath().empty());
  }
  DrawCounter all;
  hybrid.debugDraw(all);
  CHECK(all.basinCells == cells.size());
  CHECK(all.rawLines == (hybrid.rawPath().empty() ? 0 : hybrid.rawPath().size() - 1));
  CHECK(all.otherLines > 0);
  DrawCounter none;
  none.basinWanted = none.rawWanted = false;
  hybrid.debugDraw(none);
  CHECK(none.basinCells == 0);
  CHECK(none.rawLines == 0);
  CHECK(none.otherLines == all.otherLines);
  // A new run starts with empty layers.
  hybrid.reset(queryOf(s));
  CHECK(hybrid.escapeBasin().empty());
  CHECK(hybrid.rawPath().empty());
}

TEST_CASE("modified A* on its own reaches the goal and marks the border where the fusion's stretch stops", "[fusion][escape]") {
  // The fusion's stretch ends at the first border candidate; the registry's planner (the CLI's
  // --algo modified-astar) must not call that "reached": it goes on to the goal.
  const auto s = scenario("case2");
  World w(s.grid, s.config.field);
  const Query q = queryOf(s);
  ModifiedAStarPlanner stretch(w.grid(), w.distance(), s.config.field, s.config.astar, s.config.modifiedAStar);
  const PlanResult cut = stretch.plan(q);
  REQUIRE(cut.status == Status::Reached);
  REQUIRE(stretch.endsAtBorder());
  CHECK(cut.message == "local-minimum border reached");
  const auto alone = makePlanner(Algorithm::ModifiedAStar, w, s.config);
  const PlanResult& r = alone->plan(q);
  REQUIRE(r.status == Status::Reached);
  requireValid(s.grid, r, q);
  requireSegmentsCover(r);
  // The same route, on past the border: the stretch is its beginning.
  REQUIRE(cut.path.size() < r.path.size());
  CHECK(std::equal(cut.path.begin(), cut.path.end(), r.path.begin()));
  CHECK(r.message.find("local-minimum border") != std::string::npos);
  CHECK(r.expansions == cut.expansions);
}
