// fieldstar UI tests: the options: URL parameters, the JS API's, the fallbacks and their notices.
#include "ui_harness.hpp"

TEST_CASE("URL options: bad values fall back to the defaults with one notice each", "[ui][options]") {
  const AppOptions good =
      parseQuery("?scenario=case1&algo=apf&mode=paper&autoplay=0&speed=12.5&ui=minimal&layers=repulsive,arrows");
  CHECK(good.notices.empty());
  CHECK(good.scenario == "case1");
  CHECK(good.algo == "apf");
  CHECK(good.mode == "paper");
  CHECK_FALSE(good.autoplay);
  CHECK(good.speed == 12.5);
  CHECK(good.minimalUi);
  CHECK(good.layers.field == fieldstar::app::FieldLayer::Repulsive);
  CHECK(good.layers.arrows);
  CHECK_FALSE(good.layers.search);
  CHECK_FALSE(good.layers.basin);
  const AppOptions hybridLayers = parseQuery("layers=none,basin,raw");
  CHECK(hybridLayers.layers.basin);
  CHECK(hybridLayers.layers.raw);
  CHECK_FALSE(hybridLayers.layers.path);
  CHECK(fieldstar::app::layersToString(hybridLayers.layers) == "none,basin,raw");
  CHECK(fieldstar::app::layersToString(AppOptions().layers) == "total,search,path,markers,basin,raw,legend");
  CHECK(parseQuery("speed=max").speedMax);
  CHECK(parseQuery("scenario=64room_000").scenario == "map:64room_000");
  CHECK(parseQuery("scenario=map%3Aarena").scenario == "map:arena");

  const AppOptions bad = parseQuery("scenario=nope&algo=dijkstra&mode=fast&autoplay=maybe&speed=-3&ui=tiny&layers=bogus&zoom=2");
  const AppOptions defaults;
  CHECK(bad.scenario == defaults.scenario);
  CHECK(bad.algo == defaults.algo);
  CHECK(bad.mode.empty());
  CHECK(bad.autoplay == defaults.autoplay);
  CHECK(bad.speed == defaults.speed);
  CHECK_FALSE(bad.speedMax);
  CHECK_FALSE(bad.minimalUi);
  CHECK(bad.notices.size() == 8);
  CHECK(fieldstar::app::parseArguments({"--scenario", "case1", "--speed=max", "algo=astar"}).algo == "astar");
}

// ---- one options parser: the URL and the JS API take the same keys and values ------------------

TEST_CASE("URL options: start, goal and every planner parameter by its CLI flag name", "[ui][options]") {
  const AppOptions o = parseQuery(
      "scenario=case1&start=60,300&goal=390,60&repulsive-gain=1000&connectivity=4"
      "&heuristic=manhattan&mode=paper&border-is-obstacle=false&max-expansions=4000000000");
  INFO((o.notices.empty() ? std::string() : o.notices.front()));
  CHECK(o.notices.empty());
  REQUIRE(o.start.has_value());
  REQUIRE(o.goal.has_value());
  CHECK(o.start->x == 60);
  CHECK(o.start->y == 300);
  CHECK(o.goal->x == 390);
  CHECK(o.mode == "paper");
  fieldstar::PlannerConfig c = fieldstar::defaultPlannerConfig();
  fieldstar::app::applyParameters(c, o);
  CHECK(c.field.repulsiveGain == 1000.0);
  CHECK(c.astar.connectivity == 4);
  CHECK(c.astar.heuristic == fieldstar::Heuristic::Manhattan);
  CHECK(c.fusion.mode == fieldstar::FusionMode::Paper);
  CHECK_FALSE(c.field.borderIsObstacle);
  CHECK(c.astar.maxExpansions == 4000000000LL);  // 64-bit counters
  // mode comes first whatever the order: a parameter given with mode=paper overrides it
  fieldstar::PlannerConfig p = fieldstar::defaultPlannerConfig();
  fieldstar::app::applyParameters(p, parseQuery("modified-stall-iterations=25&mode=paper"));
  CHECK(p.modifiedApf.stallIterations == 25);

  // Bad values: validated like the CLI's flags, one notice each, the scenario's value kept.
  const AppOptions bad = parseQuery(
      "repulsive-gain=-5&connectivity=6&heuristic=chebyshev&border-is-obstacle=maybe"
      "&step=nan&max-iterations=1.5&start=a,b&goal=1.5,2");
  CHECK(bad.notices.size() == 8);
  CHECK(bad.parameters.empty());
  CHECK_FALSE(bad.start.has_value());
  CHECK_FALSE(bad.goal.has_value());
  for (const char* name :
       {"repulsive-gain", "connectivity", "heuristic", "border-is-obstacle", "step", "max-iterations", "start", "goal"}) {
    INFO(name);
    CHECK(std::any_of(bad.notices.begin(), bad.notices.end(),
                      [&](const std::string& n) { return n.find(name) != std::string::npos; }));
  }
}

TEST_CASE("URL start, goal and parameters that do not fit the map or each other fall back with a notice", "[ui][options]") {
  std::vector<std::string> notices;
  const fieldstar::app::Scene plain = fieldstar::app::loadScene("case2");
  fieldstar::Cell blocked{-1, -1};
  for (int y = 0; y < plain.grid.height() && blocked.x < 0; ++y)
    for (int x = 0; x < plain.grid.width() && blocked.x < 0; ++x)
      if (plain.grid.blocked(x, y)) blocked = fieldstar::Cell{x, y};
  REQUIRE(blocked.x >= 0);
  const std::string query = "scenario=case2&start=" + std::to_string(blocked.x) + "," + std::to_string(blocked.y) +
                            "&goal=100000,3&minimum-distance=9&influence=8";
  const AppOptions o = parseQuery(query);
  CHECK(o.notices.empty());  // each value is in its range; the map and the rule between them are checked next
  const fieldstar::app::Scene s = fieldstar::app::startupScene(o, notices);
  CHECK(notices.size() == 3);
  CHECK(s.start == plain.start);
  CHECK(s.goal == plain.goal);
  CHECK(s.config.field.influenceDistance == plain.config.field.influenceDistance);
  CHECK(s.config.field.minimumDistance == plain.config.field.minimumDistance);
}

TEST_CASE("the JS API's options are the URL's: same keys, same values, errors instead of notices", "[ui][options]") {
  using fieldstar::app::parseOptionsJson;
  const AppOptions fromUrl = parseQuery(
      "scenario=case1&algo=hybrid-paper&start=60,300&goal=390,60&repulsive-gain=1000"
      "&connectivity=4&speed=max&layers=repulsive,arrows&autoplay=0&compare=1");
  const AppOptions fromJson = parseOptionsJson(
      R"({"scenario":"case1","algo":"hybrid-paper","start":[60,300],"goal":"390,60","parameters":{"repulsive-gain":1000},
          "connectivity":4,"speed":"max","layers":"repulsive,arrows","autoplay":false,"compare":true})");
  CHECK(fromUrl.notices.empty());
  CHECK(fromJson.scenario == fromUrl.scenario);
  CHECK(fromJson.algo == fromUrl.algo);
  CHECK(fromJson.mode == fromUrl.mode);
  CHECK(fromJson.mode == "paper");
  CHECK(fromJson.start->x == fromUrl.start->x);
  CHECK(fromJson.goal->y == fromUrl.goal->y);
  CHECK(fromJson.speedMax == fromUrl.speedMax);
  CHECK(fromJson.layers.field == fromUrl.layers.field);
  CHECK(fromJson.layers.arrows == fromUrl.layers.arrows);
  CHECK(fromJson.autoplay == fromUrl.autoplay);
  CHECK(fromJson.compare == fromUrl.compare);
  CHECK(fromJson.given == fromUrl.given);
  fieldstar::PlannerConfig a = fieldstar::defaultPlannerConfig(), b = a;
  fieldstar::app::applyParameters(a, fromUrl);
  fieldstar::app::applyParameters(b, fromJson);
  for (const fieldstar::ParameterInfo& p : fieldstar::parameterTable()) CHECK(p.text(a) == p.text(b));

  // A bad value: the URL gives a notice, the JS API throws with the same words.
  const AppOptions urlBad = parseQuery("repulsive-gain=-5");
  REQUIRE(urlBad.notices.size() == 1);
  try {
    parseOptionsJson(R"({"parameters":{"repulsive-gain":-5}})");
    FAIL("no error");
  } catch (const std::invalid_argument& e) {
    CHECK(urlBad.notices.front().rfind(e.what(), 0) == 0);
  }
  for (const char* badJson : {R"({"layers":"total,bogus"})", R"({"speed":-1})", R"({"zoom":2})", R"({"start":[1]})",
                              R"({"algo":"dijkstra"})", R"({"mode":"fast"})", R"({"autoplay":"maybe"})", R"([1,2])", "{"}) {
    INFO(badJson);
    CHECK_THROWS_AS(parseOptionsJson(badJson), std::invalid_argument);
  }
}
