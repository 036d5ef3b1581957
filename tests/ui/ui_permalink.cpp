// fieldstar UI tests: permalinks: Copy link, and the links a page opens.
#include "ui_harness.hpp"

namespace {
/// The part of a run a permalink must reproduce: status, length and the events (type, iteration,
/// place; times left out).
nlohmann::json runOutcome(const nlohmann::json& result) {
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : result["events"]) events.push_back({e["type"], e["iteration"], e["at"]});
  return {{"status", result["status"]}, {"length", result["length"]}, {"events", events}};
}
}  // namespace

TEST_CASE("Copy link after a map edit, a moved goal and a parameter change: the link opens the same run", "[ui][permalink]") {
  // One window per process (GuiHost): the first App closes before the link is opened.
  std::string link;
  nlohmann::json before;
  fieldstar::OccupancyGrid grid;
  {
    Harness h("scenario=case2&algo=hybrid&speed=max");
    REQUIRE(h.runToEnd());
    // An edit: a wall across the path a third of the way along it.
    const std::vector<Vec2> path = h.app().result().path;
    const Vec2 p = path[path.size() / 3];
    h.click("tool:paint");
    std::vector<ImVec2> stroke;
    for (int k = -4; k <= 4; ++k) stroke.push_back(h.app().view().toScreen(p + Vec2(2.0 * k, 0.0)));
    h.drag(stroke);
    REQUIRE(h.state()["map"]["edits"].get<int>() >= 1);
    // The goal moved, a parameter and the layers changed (through load(), as a script would).
    const fieldstar::Cell goal{h.app().scene().goal.x - 30, h.app().scene().goal.y - 20};
    REQUIRE(h.app().world().grid().free(goal));
    const auto loaded = nlohmann::json::parse(h.app().loadJson(nlohmann::json{
        {"goal", {goal.x, goal.y}}, {"repulsive-gain", 1234.5}, {"layers", "repulsive,arrows,path"}, {"speed", "max"}}
                                                                   .dump()));
    REQUIRE_FALSE(loaded.contains("error"));
    REQUIRE(h.runToEnd());
    before = h.state();

    h.click("copy-link");
    link = h.app().lastCopy();
    CHECK(h.app().lastCopyKind() == "link");
    CHECK(h.state()["last_copy"]["text"] == link);
    REQUIRE(link.rfind("index.html#s=", 0) == 0);
    CHECK(link.size() < 400);  // compact: a few edits and one parameter, not the whole map
    h.click("copy-embed");
    CHECK(h.app().lastCopyKind() == "embed");
    CHECK(h.app().lastCopy().find("<fieldstar-view src=\"" + link + "\"") != std::string::npos);
    CHECK(h.app().lastCopy().find("fieldstar-embed.js") != std::string::npos);
    grid = h.app().world().grid();
  }

  AppOptions o = fieldstar::app::parseStartup("speed=max", link.substr(link.find('#')));
  CHECK(o.notices.empty());
  Harness again(std::move(o));
  REQUIRE(again.runToEnd());
  const nlohmann::json after = again.state();
  CHECK(after["notices"].empty());
  CHECK(after["scenario"] == "case2");
  CHECK(after["goal"] == before["goal"]);
  CHECK(after["start"] == before["start"]);
  CHECK(after["parameters"] == before["parameters"]);
  CHECK(after["layers"] == "repulsive,arrows,path");
  CHECK(after["map"]["blocked"] == before["map"]["blocked"]);
  CHECK(again.app().world().grid() == grid);
  CHECK(runOutcome(after["result"]) == runOutcome(before["result"]));
  CHECK(after["result"]["events"] == before["result"]["events"]);
}

TEST_CASE("a permalink of a map given to the API (no scenario) opens the same map and run", "[ui][permalink]") {
  std::string link;
  nlohmann::json before;
  fieldstar::OccupancyGrid grid;
  {
    Harness h("scenario=case1&speed=max");
    const auto loaded = nlohmann::json::parse(h.app().loadJson(
        R"({"map": {"width": 40, "height": 30, "obstacles": [{"rect": [18, 0, 21, 22]}]}, "start": [3, 3], "goal": [36, 3], "algo": "astar", "connectivity": 4})"));
    REQUIRE_FALSE(loaded.contains("error"));
    REQUIRE(h.runToEnd());
    link = h.app().permalink();
    before = h.state();
    grid = h.app().world().grid();
  }
  Harness again(fieldstar::app::parseStartup("", link.substr(link.find('#'))));
  REQUIRE(again.runToEnd());
  CHECK(again.app().notices().empty());
  CHECK(again.app().world().grid() == grid);
  CHECK(again.state()["algo"] == "astar");
  CHECK(again.state()["parameters"]["connectivity"] == "4");
  CHECK(again.state()["scenario"] == "custom");
  CHECK(runOutcome(again.state()["result"]) == runOutcome(before["result"]));
}

TEST_CASE("bad permalinks: a notice naming the problem and the defaults, never a crash", "[ui][permalink]") {
  using fieldstar::app::decodePermalink;
  using fieldstar::app::parseStartup;
  // A valid link to start from: case1 with one cell painted.
  fieldstar::app::Scene scene = fieldstar::app::loadScene("case1");
  scene.grid.setBlocked(10, 10, !scene.grid.blocked(10, 10));
  const std::string good = fieldstar::app::encodePermalink(scene, fieldstar::Algorithm::AStar, fieldstar::app::Layers{});
  const auto decoded = decodePermalink(good);
  REQUIRE(decoded.grid.has_value());
  CHECK(decoded.grid->runs.size() == 3);  // unchanged, one flipped, unchanged
  CHECK(decoded.query.find("scenario=case1") != std::string::npos);

  const std::vector<std::pair<std::string, std::string>> bad = {
      {"s=", "empty"},
      {"s=!!!!", "not base64url"},
      {"s=A", "truncated"},
      {"s=" + good.substr(2, good.size() / 2), ""},  // cut in the middle
      {"s=AgAA", "unknown version"},
      {"s=" + std::string(fieldstar::app::kMaxPermalinkChars + 4, 'A'), "more than"},
      {good + "AAAA", "extra bytes"},
  };
  for (const auto& [hash, words] : bad) {
    INFO(hash.substr(0, 60));
    CHECK_THROWS_WITH(decodePermalink(hash), Catch::Contains("permalink") && Catch::Contains(words));
    const AppOptions o = parseStartup("scenario=case2", hash);
    REQUIRE(o.notices.size() == 1);
    CHECK(o.notices[0].find("permalink") != std::string::npos);
    CHECK(o.scenario == "case2");  // the URL's query stands
    CHECK_FALSE(o.gridDiff.has_value());
  }
  // Edits for a map of another size: the map is shown unedited, with a notice.
  fieldstar::app::Scene other = fieldstar::app::loadScene("case2");
  other.grid.setBlocked(5, 5, !other.grid.blocked(5, 5));
  AppOptions mixed = parseStartup("", fieldstar::app::encodePermalink(other, fieldstar::Algorithm::Hybrid, {}));
  REQUIRE(mixed.gridDiff.has_value());
  mixed.gridDiff->width += 1;
  std::vector<std::string> notices;
  const fieldstar::app::Scene shown = fieldstar::app::startupScene(mixed, notices);
  REQUIRE(notices.size() == 1);
  CHECK(notices[0].find("unedited") != std::string::npos);
  CHECK(shown.grid == fieldstar::app::loadScene("case2").grid);
  // A hash that is not a permalink is not read at all.
  CHECK(parseStartup("scenario=case1", "#section-2").notices.empty());
}
