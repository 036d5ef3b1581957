// The fusion manager (paper section 2.3) on the scenario library, slicing, bounds and events.
#include "helpers.hpp"

#include <algorithm>

using namespace fstest;

namespace {
PlanResult runHybrid(const io::Scenario& s, const PlannerConfig& config) {
  World w(s.grid, config.field);
  FusionPlanner hybrid(w.grid(), w.distance(), config);
  return hybrid.plan(queryOf(s));
}

struct Recorder : EventSink {
  std::vector<Event> events;
  bool highVolume = false;
  void onEvent(const Event& e) override { events.push_back(e); }
  bool wantsHighVolume() const override { return highVolume; }
};
}  // namespace

TEST_CASE("Case I: APF and the hybrid reach the goal on the same path", "[fusion][case1]") {
  const auto s = scenario("case1");
  World w(s.grid, s.config.field);
  PlannerConfig paper = s.config;
  applyPaperMode(paper);
  const PlanResult apf = TraditionalApfPlanner(w.grid(), w.distance(), paper.field, paper.apf).plan(queryOf(s));
  REQUIRE(apf.status == Status::Reached);
  // Robust mode's modified APF takes long steps (the field proves them free): fewer, same goal.
  const PlanResult longSteps = makePlanner(Algorithm::ModifiedApf, w, s.config)->plan(queryOf(s));
  REQUIRE(longSteps.status == Status::Reached);
  CHECK(longSteps.iterations * 2 < apf.iterations);
  requireValid(s.grid, longSteps, queryOf(s));
  // Paper mode is exactly APF's path; robust mode without shortening exactly modified APF's.
  PlannerConfig unshortened = s.config;
  unshortened.shorten.mode = Shortening::Off;
  for (const auto& [c, descent] : {std::pair{paper, apf}, std::pair{unshortened, longSteps}}) {
    const PlanResult hybrid = runHybrid(s, c);
    REQUIRE(hybrid.status == Status::Reached);
    REQUIRE(hybrid.localMinimumCount() == 0);
    REQUIRE(hybrid.path == descent.path);
    REQUIRE(hybrid.length == Approx(descent.length));
    REQUIRE(hybrid.rawLength == hybrid.length);
    REQUIRE(hybrid.segments.size() == 1);
    requireValid(s.grid, hybrid, queryOf(s));
  }
  // Robust default: the same path shortened; raw_length is modified APF's length.
  const PlanResult hybrid = runHybrid(s, s.config);
  REQUIRE(hybrid.status == Status::Reached);
  REQUIRE(hybrid.rawLength == Approx(longSteps.length));
  REQUIRE(hybrid.length < longSteps.length);
  REQUIRE(hybrid.countEvents(EventType::Shortened) == 1);
  REQUIRE(hybrid.segments.size() == 1);
  requireValid(s.grid, hybrid, queryOf(s));
}

TEST_CASE("Case II: APF stops in a local minimum, the hybrid meets two and reaches the goal", "[fusion][case2]") {
  const auto s = scenario("case2");
  World w(s.grid, s.config.field);
  const PlanResult apf = TraditionalApfPlanner(w.grid(), w.distance(), s.config.field, s.config.apf).plan(queryOf(s));
  REQUIRE(apf.status == Status::LocalMinimum);
  const PlanResult hybrid = runHybrid(s, s.config);
  REQUIRE(hybrid.status == Status::Reached);
  REQUIRE(hybrid.localMinimumCount() >= 2);
  requireValid(s.grid, hybrid, queryOf(s));
  requireSegmentsCover(hybrid);
  // The first A* stretch ends at a border point, the last one reaches the goal (the paper's story).
  std::vector<int> handoffs;
  int firstBorder = -1, firstMinimum = -1;
  for (int i = 0; i < int(hybrid.events.size()); ++i) {
    const EventType t = hybrid.events[std::size_t(i)].type;
    if (t == EventType::HandoffToAStar) handoffs.push_back(i);
    if (t == EventType::BorderPoint && firstBorder < 0) firstBorder = i;
    if (t == EventType::LocalMinimum && firstMinimum < 0) firstMinimum = i;
  }
  REQUIRE(handoffs.size() >= 2);
  const int firstHandoff = handoffs[0], secondHandoff = handoffs[1];
  REQUIRE(firstMinimum >= 0);
  REQUIRE(firstHandoff > firstMinimum);  // A* takes over at a minimum APF met
  REQUIRE(firstBorder > firstHandoff);
  REQUIRE(secondHandoff > firstBorder);
  REQUIRE(hybrid.segments.back().algorithm == Algorithm::AStar);
  REQUIRE(hybrid.countEvents(EventType::RepulsiveGainChanged) >= 2);
  // Shorter than the paper's A* (4-connected, Manhattan).
  const PlanResult astar4 = AStarPlanner(s.grid, paperAStarParams()).plan(queryOf(s));
  REQUIRE(astar4.status == Status::Reached);
  REQUIRE(hybrid.length < astar4.length);
}

TEST_CASE("the stretch re-plan lowers the repulsive gain and restores it", "[fusion]") {
  const auto s = scenario("case2");
  const PlanResult r = runHybrid(s, s.config);
  std::vector<double> gains;
  for (const Event& e : r.events)
    if (e.type == EventType::RepulsiveGainChanged) gains.push_back(e.value);
  REQUIRE(gains.size() % 2 == 0);
  REQUIRE(gains.size() >= 2);
  REQUIRE(gains[0] == Approx(s.config.field.repulsiveGain * s.config.fusion.repulsiveGainFactor));
  REQUIRE(gains[1] == Approx(s.config.field.repulsiveGain));
}

TEST_CASE("every built-in scenario meets its stated expectations", "[fusion][scenarios]") {
  for (const std::string& name : assets::scenarioNames()) {
    const auto s = scenario(name);
    World w(s.grid, s.config.field);
    for (const auto& [algoName, statusText] : s.expected.status) {
      const auto algo = parseAlgorithm(algoName);
      INFO(name << " / " << algoName);
      REQUIRE(algo.has_value());
      auto planner = makePlanner(*algo, w, s.config);
      const PlanResult& r = planner->plan(queryOf(s));
      CHECK(statusName(r.status) == statusText);
      if (r.status == Status::Reached) requireValid(s.grid, r, queryOf(s));
      if (*algo == Algorithm::Hybrid && s.expected.hybridMinLocalMinima >= 0)
        CHECK(r.localMinimumCount() >= s.expected.hybridMinLocalMinima);
      if (*algo == Algorithm::Hybrid && !s.expected.hybridFirstAStarEndsAt.empty())
        CHECK(firstAStarEnd(r) == s.expected.hybridFirstAStarEndsAt);
    }
  }
}

TEST_CASE("every planner returns a valid path whenever it says Reached, on every scenario", "[fusion][validity]") {
  for (const std::string& name : assets::scenarioNames()) {
    const auto s = scenario(name);
    World w(s.grid, s.config.field);
    for (const PlannerInfo& p : planners()) {
      // Modified A* alone (not listed: the hybrid's escape) says Reached at the border it finds.
      if (!p.listed) continue;
      const Algorithm a = p.algorithm;
      for (FusionMode mode : {FusionMode::Robust, FusionMode::Paper}) {
        PlannerConfig c = s.config;
        c.fusion.mode = mode;
        auto planner = makePlanner(a, w, c);
        const PlanResult& r = planner->plan(queryOf(s));
        INFO(name << " / " << algorithmName(a) << " / " << fusionModeName(mode));
        REQUIRE(isFinished(r.status));
        REQUIRE(r.length == Approx(pathLength(r.path)));
        if (r.status == Status::Reached) {
          requireValid(s.grid, r, queryOf(s));
          requireSegmentsCover(r);
        } else if (!r.path.empty()) {
          REQUIRE(r.path.front() == queryOf(s).start);
          for (std::size_t i = 1; i < r.path.size(); ++i) REQUIRE(s.grid.segmentIsFree(r.path[i - 1], r.path[i]));
        }
      }
    }
  }
}

TEST_CASE("robust hybrid reaches the goal whenever A* does on random traps", "[fusion][property]") {
  int reachedByAStar = 0, reachedByHybrid = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    OccupancyGrid g = randomClutter(60, 45, 0.12, seed);
    SplitMix64 rng(seed);
    // A few U-traps facing the start.
    for (int k = 0; k < 3; ++k) {
      const int x = 15 + int(rng.below(35)), y = 8 + int(rng.below(28));
      g.fillRect(x, y - 6, x + 1, y + 6);
      g.fillRect(x - 6, y - 6, x, y - 5);
      g.fillRect(x - 6, y + 5, x, y + 6);
    }
    g.fillCircle(3, 22, 2.5, false);
    g.fillCircle(56, 22, 2.5, false);
    const Query q{Vec2(3, 22), Vec2(56, 22)};
    World w(g);
    const PlanResult a = AStarPlanner(w.grid()).plan(q);
    FusionPlanner hybrid(w.grid(), w.distance());
    const PlanResult& h = hybrid.plan(q);
    INFO("seed " << seed);
    REQUIRE((a.status == Status::Reached) == (h.status == Status::Reached));
    if (h.status == Status::Reached) requireValid(g, h, q);
    else REQUIRE(h.status == Status::NoPath);
    reachedByAStar += a.status == Status::Reached;
    reachedByHybrid += h.status == Status::Reached;
  }
  REQUIRE(reachedByAStar == reachedByHybrid);
  REQUIRE(reachedByAStar > 20);
}

TEST_CASE("sliced runs give exactly the one-shot result for every planner", "[fusion][slicing]") {
  for (const char* name : {"case2", "two_traps", "maze"}) {
    const auto s = scenario(name);
    World w(s.grid, s.config.field);
    for (const PlannerInfo& info : planners()) {
      const Algorithm a = info.algorithm;
      INFO(name << " / " << info.id);
      auto one = makePlanner(a, w, s.config);
      const PlanResult full = one->plan(queryOf(s));
      for (long budget : {1L, 7L, 500L}) {
        auto sliced = makePlanner(a, w, s.config);
        sliced->reset(queryOf(s));
        long guard = 0;
        while (!isFinished(sliced->step(budget)) && ++guard < 10'000'000) {
        }
        const PlanResult& r = sliced->result();
        INFO(name << " / " << algorithmName(a) << " / budget " << budget);
        REQUIRE(r.status == full.status);
        REQUIRE(r.path == full.path);
        REQUIRE(r.iterations == full.iterations);
        REQUIRE(r.expansions == full.expansions);
        REQUIRE(r.events.size() == full.events.size());
      }
    }
  }
}

TEST_CASE("paper mode follows the first border point and is bounded by maxHandoffs", "[fusion][paper]") {
  const auto s = scenario("utrap");
  PlannerConfig paper = paperPlannerConfig();
  paper.field = s.config.field;
  paper.fusion.maxHandoffs = 3;
  const PlanResult r = runHybrid(s, paper);
  REQUIRE(isFinished(r.status));
  REQUIRE(r.countEvents(EventType::HandoffToAStar) <= 3);
  REQUIRE(r.countEvents(EventType::BorderRejected) == 0);  // paper mode never probes
  if (r.status == Status::Reached) requireValid(s.grid, r, queryOf(s));
  else REQUIRE(r.status == Status::IterationLimit);
}

TEST_CASE("unreachable goal: every planner ends, A* and the hybrid with no_path", "[fusion][bounds]") {
  const auto s = scenario("unreachable");
  World w(s.grid, s.config.field);
  for (const PlannerInfo& p : planners()) {
    if (!p.searches && !p.hasPhases) continue;  // the APF planners end without knowing
    for (FusionMode mode : {FusionMode::Robust, FusionMode::Paper}) {
      PlannerConfig c = s.config;
      c.fusion.mode = mode;
      INFO(p.id);
      REQUIRE(makePlanner(p.algorithm, w, c)->plan(queryOf(s)).status == Status::NoPath);
    }
  }
  REQUIRE(makePlanner(Algorithm::Apf, w, s.config)->plan(queryOf(s)).status == Status::LocalMinimum);
}

TEST_CASE("cancel callback and deadline stop every planner", "[fusion][bounds]") {
  const auto s = scenario("case2");
  World w(s.grid, s.config.field);
  for (const PlannerInfo& info : planners()) {
    const Algorithm a = info.algorithm;
    INFO(info.id);
    auto p = makePlanner(a, w, s.config);
    Termination cancel;
    cancel.cancel = [] { return true; };
    p->setTermination(cancel);
    REQUIRE(p->plan(queryOf(s)).status == Status::Cancelled);
    auto q = makePlanner(a, w, s.config);
    q->setTermination(Termination::after(-1.0));
    REQUIRE(q->plan(queryOf(s)).status == Status::Timeout);
  }
}

TEST_CASE("event sinks get high-volume events only on request, results keep the rest", "[events]") {
  const auto s = scenario("case2");
  World w(s.grid, s.config.field);
  Recorder quiet, loud;
  loud.highVolume = true;
  FusionPlanner a(w.grid(), w.distance(), s.config), b(w.grid(), w.distance(), s.config);
  a.setEventSink(&quiet);
  b.setEventSink(&loud);
  const PlanResult ra = a.plan(queryOf(s));
  const PlanResult rb = b.plan(queryOf(s));
  for (const Event& e : quiet.events) REQUIRE_FALSE(isHighVolume(e.type));
  for (const Event& e : ra.events) REQUIRE_FALSE(isHighVolume(e.type));
  long steps = 0, expanded = 0;
  for (const Event& e : loud.events) {
    steps += e.type == EventType::ApfStep;
    expanded += e.type == EventType::NodeExpanded;
  }
  REQUIRE(steps > 100);
  REQUIRE(expanded > 0);
  REQUIRE(expanded == rb.expansions);  // every expansion of every search, the hedge's too
  REQUIRE(quiet.events.back().type == EventType::Finished);
  REQUIRE(quiet.events.back().algorithm == Algorithm::Hybrid);
  // The sink saw what the result recorded, in the same order.
  std::vector<EventType> seen;
  for (const Event& e : quiet.events) seen.push_back(e.type);
  std::vector<EventType> kept;
  for (const Event& e : ra.events) kept.push_back(e.type);
  REQUIRE(seen == kept);
}

TEST_CASE("apf_step events: each step from its start (to) to its end (at), long steps with the radius proved free",
          "[events][apf]") {
  const auto s = scenario("case1");
  World w(s.grid, s.config.field);
  PlannerConfig paper = s.config;
  applyPaperMode(paper);
  for (const PlannerConfig& config : {s.config, paper}) {
    const bool longSteps = config.apf.maxStepLength > config.apf.stepLength;
    INFO((longSteps ? "long steps" : "fixed steps"));
    Recorder r;
    r.highVolume = true;
    auto planner = makePlanner(Algorithm::ModifiedApf, w, config);
    planner->setEventSink(&r);
    const PlanResult result = planner->plan(queryOf(s));
    REQUIRE(result.status == Status::Reached);
    Vec2 start = queryOf(s).start;
    long steps = 0, proved = 0;
    for (const Event& e : r.events) {
      if (e.type != EventType::ApfStep) continue;
      ++steps;
      REQUIRE(e.to == start);  // the steps chain: each starts where the last one ended
      start = e.at;
      if (!longSteps) {
        REQUIRE(e.value == 0.0);
        continue;
      }
      proved += e.value > 0.0;
      // No longer than the proved radius (within [step, max-step]); the oscillation fix only shortens.
      REQUIRE((e.at - e.to).norm() <= std::clamp(e.value, config.apf.stepLength, config.apf.maxStepLength) + 1e-9);
    }
    // Fixed steps: the step that reaches the goal is not reported (its goal check comes before the
    // event, ModifiedApfPlanner::advancePoint); a long step is reported before its goal check.
    REQUIRE(steps == result.iterations - (longSteps ? 0 : 1));
    if (longSteps) REQUIRE(proved * 2 > steps);
  }
}

TEST_CASE("fusion parameters are validated", "[fusion]") {
  const auto s = scenario("case1");
  World w(s.grid);
  PlannerConfig c;
  c.fusion.repulsiveGainFactor = 0.0;
  REQUIRE_THROWS_WITH(FusionPlanner(w.grid(), w.distance(), c), Catch::Contains("repulsive-gain-factor"));
  c = PlannerConfig{};
  c.modifiedAStar.borderMinScore = 1;
  REQUIRE_THROWS_WITH(FusionPlanner(w.grid(), w.distance(), c), Catch::Contains("border-score"));
  FusionPlanner ok(w.grid(), w.distance());
  REQUIRE(ok.plan(Query{Vec2(0, 0), Vec2(1e9, 0)}).status == Status::InvalidGoal);
}

TEST_CASE("every slicing of a hybrid run passes through the same states", "[fusion][step]") {
  // A slice stops at the first state whose work reaches its end (the hedge's work included), so
  // "step until the work reaches k" gives one state whatever the slices: the page's replay shows it.
  const auto s = scenario("case2");
  World w(s.grid, s.config.field);
  for (HybridSearch engine : {HybridSearch::Jps, HybridSearch::AStar}) {
    PlannerConfig c = s.config;
    c.fusion.search = engine;
    INFO(hybridSearchName(engine));
    const auto whole = makePlanner(Algorithm::Hybrid, w, c);
    const PlanResult full = whole->plan(queryOf(s));
    const std::int64_t total = full.iterations + full.expansions;
    REQUIRE(total > 100);
    auto workOf = [](const PlanResult& r) { return r.iterations + r.expansions; };
    int compared = 0;
    for (std::int64_t k = 1; k < total; k += 1 + total / 150) {
      std::vector<PlanResult> states;
      for (std::int64_t cap : {std::int64_t(1) << 40, std::int64_t(7), std::int64_t(1)}) {
        const auto p = makePlanner(Algorithm::Hybrid, w, c);
        p->reset(queryOf(s));
        for (int guard = 0; guard < 1000000 && !p->finished() && workOf(p->result()) < k; ++guard)
          p->step(std::min(cap, k - workOf(p->result())));
        states.push_back(p->result());
      }
      for (std::size_t i = 1; i < states.size(); ++i) {
        INFO("k " << k << " slicing " << i);
        REQUIRE(workOf(states[i]) == workOf(states[0]));
        REQUIRE(states[i].path == states[0].path);
        REQUIRE(states[i].events.size() == states[0].events.size());
      }
      ++compared;
    }
    CHECK(compared > 100);
    // And the final result is the one-shot run's.
    const auto sliced = makePlanner(Algorithm::Hybrid, w, c);
    sliced->reset(queryOf(s));
    for (int guard = 0; guard < 10000000 && !sliced->finished(); ++guard) sliced->step(3);
    CHECK(sliced->result().path == full.path);
    CHECK(workOf(sliced->result()) == total);
  }
}
