// fieldstar UI tests: the JSON API (plan(), load()) and the CLI's JSON for the same query.
#include "ui_harness.hpp"

TEST_CASE("the JSON API answers natively: plan() and load()", "[ui][api]") {
  Harness h("scenario=case2&autoplay=0");
  const auto r = nlohmann::json::parse(h.app().planJson(R"({"scenario":"case1","algo":"apf"})"));
  for (const char* f : {"algo", "status", "length", "time_ms", "expansions", "path", "segments", "events"}) CHECK(r.contains(f));
  CHECK(r["algo"] == "apf");
  CHECK(r["path"].size() > 1);
  CHECK(h.app().scene().id == "case2");  // plan() leaves the view alone
  const auto bad = nlohmann::json::parse(h.app().planJson(R"({"algo":"nope"})"));
  CHECK(bad.contains("error"));
  // Options nested 100000 deep are refused by the bounded parser (no stack overflow), for both calls.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  for (const std::string& answer : {h.app().planJson(deep), h.app().loadJson(deep)})
    CHECK(nlohmann::json::parse(answer)["error"].get<std::string>().find("nested deeper than 64") != std::string::npos);
  // The CLI's checks: ends inside the map and free, map size within the page's budget, a deadline.
  const auto errorOf = [&](const std::string& options) {
    const auto answer = nlohmann::json::parse(h.app().planJson(options));
    return answer.contains("error") ? answer["error"].get<std::string>() : std::string("(no error)");
  };
  CHECK_THAT(errorOf(R"({"scenario":"case1","start":[5000,3]})"), Catch::Contains("start (5000, 3) is outside the"));
  CHECK_THAT(errorOf(R"({"scenario":"case1","goal":[250,240]})"), Catch::Contains("goal (250, 240) is on an obstacle"));
  CHECK_THAT(errorOf(R"({"map":{"width":40,"height":30,"obstacles":[{"rect":[0,0,10,10]}]},"start":[3,3],"goal":[36,3]})"),
             Catch::Contains("start [3,3] is outside the map or on an obstacle"));
  CHECK_THAT(errorOf(R"({"map":"type octile\nheight 16384\nwidth 16384\nmap\n","start":[1,1],"goal":[2,2]})"),
             Catch::Contains("limit 1024 MB"));
  CHECK_THAT(errorOf(R"({"scenario":"map:64room_000","algo":"astar","time_limit_ms":0.001})"), Catch::Contains("time_limit_ms"));
  CHECK_THAT(errorOf(R"({"time_limit_ms":-1})"), Catch::Contains("time_limit_ms -1 is not"));
  const auto onScreen = nlohmann::json::parse(h.app().planJson(R"({"algo":"astar"})"));  // the map on screen
  CHECK(onScreen["scenario"] == "case2");
  CHECK(onScreen["status"] == "reached");
  const auto loaded = nlohmann::json::parse(h.app().loadJson(R"({"scenario":"case1","algo":"astar","speed":"max"})"));
  CHECK(loaded["scenario"] == "case1");
  CHECK(loaded["algo"] == "astar");
  REQUIRE(h.runToEnd());
  CHECK(h.app().result().status == fieldstar::Status::Reached);
}

// ---- one serialiser: the page's plan() and state().result are the CLI's plan JSON ---------------

#ifdef FIELDSTAR_CLI_PATH
TEST_CASE("plan() and the CLI give the same JSON for the same query, field by field", "[ui][api][cli]") {
  Harness h("scenario=case2&autoplay=0");
  const std::vector<std::pair<std::string, std::string>> queries = {
      {R"({"scenario":"case2","algo":"hybrid"})", "--scenario case2 --algo hybrid"},
      {R"({"scenario":"case2","algo":"hybrid","mode":"paper"})", "--scenario case2 --algo hybrid --mode paper"},
      {R"({"scenario":"case1","algo":"theta"})", "--scenario case1 --algo theta"},
      {R"({"scenario":"case2","algo":"apf"})", "--scenario case2 --algo apf"},
      {R"({"scenario":"case2","algo":"modified-apf","parameters":{"repulsive-gain":1000,"oscillation-angle":30}})",
       "--scenario case2 --algo modified-apf --repulsive-gain 1000 --oscillation-angle 30"},
      {R"({"scenario":"case1","algo":"astar","start":[60,300],"goal":[390,60],"connectivity":4,"heuristic":"manhattan"})",
       "--scenario case1 --algo astar --start 60,300 --goal 390,60 --connectivity 4 --heuristic manhattan"},
  };
  for (const auto& [options, args] : queries) {
    INFO("plan(" << options << ") vs fieldstar plan " << args);
    const nlohmann::json page = nlohmann::json::parse(h.app().planJson(options));
    const nlohmann::json cli = cliPlan(args);
    requireSameRun(page, cli);
  }
  // Theta* segments carry the core's segment name, as in the CLI.
  CHECK(nlohmann::json::parse(h.app().planJson(R"({"scenario":"case1","algo":"theta"})"))["segments"][0]["algo"] == "theta");
}

TEST_CASE("a run set up by URL parameters ends as the CLI's run with the same flags", "[ui][api][cli]") {
  Harness h("scenario=case1&algo=astar&start=60,300&goal=390,60&connectivity=4&heuristic=manhattan&speed=max");
  REQUIRE(h.app().notices().empty());
  REQUIRE(h.runToEnd());
  const auto s = h.state();
  CHECK(s["start"] == nlohmann::json::array({60, 300}));
  CHECK(s["parameters"]["connectivity"] == "4");
  CHECK(s["parameters"]["heuristic"] == "manhattan");
  requireSameRun(s["result"],
                 cliPlan("--scenario case1 --algo astar --start 60,300 --goal 390,60 --connectivity 4 --heuristic manhattan"));
}
#endif
