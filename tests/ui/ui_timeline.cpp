// fieldstar UI tests: the timeline and the replay.
#include "ui_harness.hpp"

TEST_CASE("timeline: clicking an event centres the view on it", "[ui][timeline]") {
  Harness h("scenario=case2&algo=hybrid&speed=max");
  REQUIRE(h.runToEnd());
  const auto& events = h.app().result().events;
  REQUIRE(events.size() > 3);
  h.frames(1);
  h.click("event:3");
  const Vec2 at = events[3].at;
  const ImVec2 s = h.app().view().toScreen(at);
  const App::Rect* map = h.app().itemRect("timeline-strip");
  REQUIRE(map != nullptr);
  // The map area is right of the controls and above the timeline; its centre is where `at` is now.
  CHECK(s.y < map->y0);
  CHECK(h.state()["result"]["events"].size() == events.size());
  // Centred: the event is at the middle of the map area (x between the panel and the window edge).
  int w = 0, hgt = 0;
  SDL_GetWindowSize(h.window(), &w, &hgt);
  CHECK(std::abs(s.x - 0.5f * (map->x0 + float(w))) < 40.0f);
}

// ---- replay ------------------------------------------------------------------------------------

namespace {
/// The core's planner for the App's query, stepped to exactly `k` units of counted work.
std::unique_ptr<fieldstar::Planner> plannerAt(const App& app, std::int64_t k) {
  auto p = fieldstar::makePlanner(app.algorithm(), app.world(), app.scene().config);
  p->reset({fieldstar::centreOf(app.scene().start), fieldstar::centreOf(app.scene().goal)});
  for (int guard = 0; guard < 1000000 && !p->finished() && workOf(p->result()) < k; ++guard) p->step(k - workOf(p->result()));
  return p;
}
}  // namespace

TEST_CASE("replay: scrubbing shows the run at an iteration, the final figures and the event's row", "[ui][replay]") {
  Harness h("scenario=case2&algo=hybrid&speed=max");
  REQUIRE(h.runToEnd());
  const fieldstar::PlanResult final = h.app().result();
  const nlohmann::json end = h.state();
  const std::int64_t total = workOf(final);
  REQUIRE(end["replay"]["active"] == false);
  REQUIRE(end["replay"]["iterations"] == total);
  const std::size_t finalSearched = end["searched_cells"];
  REQUIRE(finalSearched > 0);

  // At the first hand-off to A*: the path ends there, nothing searched yet; the row is that event's.
  const auto& events = final.events;
  const auto handoff = std::find_if(events.begin(), events.end(),
                                    [](const fieldstar::Event& e) { return e.type == fieldstar::EventType::HandoffToAStar; });
  REQUIRE(handoff != events.end());
  const std::int64_t k = handoff->iteration;
  nlohmann::json s = nlohmann::json::parse(h.app().replayJson(k));
  CHECK(s["replay"]["active"] == true);
  CHECK(s["replay"]["iteration"] == k);
  CHECK(s["replay"]["reached"] == k);
  int row = -1;
  for (std::size_t i = 0; i < events.size(); ++i)
    if (events[i].iteration <= k) row = int(i);
  CHECK(s["replay"]["event"] == row);
  CHECK(events[std::size_t(row)].iteration == k);
  const auto at = plannerAt(h.app(), k);
  CHECK(s["replay"]["path_points"] == at->result().path.size());
  CHECK(s["replay"]["path_points"] != final.path.size());
  const std::vector<double> pathEnd = s["replay"]["path_end"];
  CHECK(std::hypot(pathEnd[0] - handoff->at.x(), pathEnd[1] - handoff->at.y()) < 1.5);
  const std::size_t searchedAtHandoff = s["searched_cells"];
  CHECK(searchedAtHandoff < finalSearched);
  // The final figures at once: status, length, expansions of the whole run.
  CHECK(s["status"] == "reached");
  CHECK(s["result"]["length"] == end["result"]["length"]);
  CHECK(s["result"]["expansions"] == final.expansions);

  // Later in the A* search: more cells searched, the same planner state as the core's run to k.
  const std::int64_t k2 = k + std::min<std::int64_t>(1000, final.expansions / 2);
  s = nlohmann::json::parse(h.app().replayJson(k2));
  const auto at2 = plannerAt(h.app(), k2);
  CHECK(s["replay"]["reached"] == workOf(at2->result()));
  CHECK(s["replay"]["path_points"] == at2->result().path.size());
  CHECK(s["searched_cells"] > searchedAtHandoff);
  CHECK(s["searched_cells"] < finalSearched);

  // The slider: a click three quarters along scrubs there, bounded work per frame.
  h.frames(2);
  const App::Rect* slider = h.app().itemRect("replay");
  REQUIRE(slider != nullptr);
  h.clickAt(slider->x0 + 0.75f * slider->width(), slider->cy());
  h.frames(3);
  s = h.state();
  INFO(s["replay"].dump());
  CHECK(s["replay"]["active"] == true);
  const std::int64_t scrubbed = s["replay"]["iteration"];
  CHECK(scrubbed > total / 2);
  CHECK(scrubbed < total);
  // The first state at or after the iteration: the hybrid counts a hedge search's expansions when
  // it takes them, so its work can jump past an iteration.
  CHECK(s["replay"]["reached"] == workOf(plannerAt(h.app(), scrubbed)->result()));
  CHECK(s["replay"]["reached"] >= scrubbed);
  // Back to the end: the live run, its whole search area.
  s = nlohmann::json::parse(h.app().replayJson(-1));
  CHECK(s["replay"]["active"] == false);
  CHECK(s["searched_cells"] == finalSearched);
  // A new run ends the replay.
  h.app().replayJson(k);
  h.click("reset");
  CHECK(h.state()["replay"]["active"] == false);
}

/// The ApfStep events of the core's own run of the app's query, to `k` units of work (all: the whole run).

TEST_CASE("replay during a run finishes it first: the final figures show at once", "[ui][replay]") {
  Harness h("scenario=case1&algo=astar&speed=1&autoplay=1");
  h.frames(3);
  REQUIRE(!h.app().finished());
  const nlohmann::json s = nlohmann::json::parse(h.app().replayJson(10));
  CHECK(h.app().finished());
  CHECK(s["status"] == "reached");
  CHECK(s["replay"]["iteration"] == 10);
  CHECK(s["replay"]["reached"] == 10);
  CHECK(s["replay"]["iterations"] == workOf(h.app().result()));
}

TEST_CASE("replay and compare: the map shows one of them, the one opened last", "[ui][replay][compare]") {
  Harness h("scenario=case2&algo=hybrid&speed=max");
  REQUIRE(h.runToEnd());
  const std::int64_t total = workOf(h.app().result());
  // Replaying, then opening compare: the replay ends and the compare run's paths show.
  nlohmann::json s = nlohmann::json::parse(h.app().replayJson(total / 3));
  REQUIRE(s["replay"]["active"] == true);
  h.click("compare");
  h.frames(2);
  s = h.state();
  CHECK(s["compare"]["active"] == true);
  CHECK(s["replay"]["active"] == false);
  // Scrubbing while comparing: the comparison closes and the replayed run shows.
  s = nlohmann::json::parse(h.app().replayJson(total / 2));
  CHECK(s["replay"]["active"] == true);
  CHECK(s["compare"]["active"] == false);
  // The same through the slider: compare again, then a click on the slider.
  h.click("compare");
  h.frames(2);
  REQUIRE(h.state()["compare"]["active"] == true);
  REQUIRE(h.state()["replay"]["active"] == false);
  const App::Rect* slider = h.app().itemRect("replay");
  REQUIRE(slider != nullptr);
  h.clickAt(slider->x0 + 0.25f * slider->width(), slider->cy());
  h.frames(3);
  s = h.state();
  CHECK(s["replay"]["active"] == true);
  CHECK(s["compare"]["active"] == false);
  // load({compare: true}) while replaying ends the replay at once.
  s = nlohmann::json::parse(h.app().loadJson(R"({"compare": true})"));
  CHECK(s["compare"]["active"] == true);
  CHECK(s["replay"]["active"] == false);
}
