// Readers: Moving AI .map / .scen, PGM, scenario JSON; errors name file, line and value.
#include "helpers.hpp"

#include "fieldstar/io/files.hpp"
#include "fieldstar/io/pgm.hpp"
#include "fieldstar/io/run_json.hpp"

using namespace fstest;
using fieldstar::io::ReadError;

TEST_CASE("Moving AI map: valid files, CRLF and a missing final newline", "[io][movingai]") {
  const std::string lf = "type octile\nheight 2\nwidth 3\nmap\n.@.\nGTS\n";
  const OccupancyGrid a = io::parseMovingAiMap(lf, "a.map");
  REQUIRE(a.width() == 3);
  REQUIRE(a.height() == 2);
  REQUIRE(a.blocked(1, 0));
  REQUIRE(a.blocked(1, 1));
  REQUIRE(a.free(2, 1));  // swamp is passable
  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  REQUIRE(io::parseMovingAiMap(crlf, "b.map") == a);
  REQUIRE(io::parseMovingAiMap(lf.substr(0, lf.size() - 1), "c.map") == a);
  REQUIRE(io::parseMovingAiMap(io::formatMovingAiMap(a), "d.map").blockedCount() == a.blockedCount());
  const OccupancyGrid arena = io::parseMovingAiMap(*assets::find("maps/arena.map"), "arena.map");
  REQUIRE(arena.width() == 49);
}

TEST_CASE("Moving AI map errors name the file, the line and the value", "[io][movingai]") {
  auto fails = [](const std::string& text, const std::string& needle) {
    INFO(text);
    REQUIRE_THROWS_WITH(io::parseMovingAiMap(text, "m.map"), Catch::Contains(needle));
  };
  fails("", "m.map: empty file");
  fails("\x01\x02\x7f binary", "expected 'type octile'");
  fails("type octile\nheight x\nwidth 3\nmap\n...\n", "m.map:2: height 'x' is not a number");
  fails("type octile\nheight -2\nwidth 3\nmap\n", "must be positive");
  fails("type octile\nheight 0\nwidth 3\nmap\n", "must be positive");
  fails("type octile\nmap\nheight 2\nwidth 3\n", "m.map:2: expected a 'height' or 'width' line");
  fails("type octile\nheight 2\nwidth 3\n", "file ends inside the header");
  fails("type octile\nheight 2\nwidth 3\nmap\n...\n..\n", "m.map:6: row 1 has 2 characters, width is 3");
  fails("type octile\nheight 2\nwidth 3\nmap\n...\n", "expected 2 map rows, found 1");
  fails("type octile\nheight 1\nwidth 3\nmap\n.x.\n", "m.map:5: unknown terrain 'x' at column 2");
  fails("type octile\nheight 1\nwidth 3\nmap\n...\n...\n", "more rows than the height");
  // Absurd sizes are refused before any allocation.
  fails("type octile\nheight 1000000000\nwidth 1000000000\nmap\n", "exceeds the limit");
  io::ReadLimits small;
  small.maxCells = 4;
  REQUIRE_THROWS_WITH(io::parseMovingAiMap("type octile\nheight 2\nwidth 3\nmap\n...\n...\n", "m.map", small),
                      Catch::Contains("exceeds the limit of 4 cells"));
}

TEST_CASE("Moving AI .scen reader", "[io][movingai]") {
  const auto qs = io::parseMovingAiScen(*assets::find("maps/arena.map.scen"), "arena.map.scen");
  REQUIRE(qs.size() > 100);
  REQUIRE(qs[0].start == Cell{1, 11});
  REQUIRE(qs[0].goal == Cell{1, 12});
  REQUIRE(qs[0].optimalLength == Approx(1.0));
  REQUIRE_THROWS_WITH(io::parseMovingAiScen("version 2\n", "s.scen"), Catch::Contains("s.scen:1: expected 'version 1'"));
  REQUIRE_THROWS_WITH(io::parseMovingAiScen("version 1\n0\tm.map\t4\t4\t1\t1\t2\n", "s.scen"),
                      Catch::Contains("s.scen:2: expected 9 fields"));
  REQUIRE_THROWS_WITH(io::parseMovingAiScen("version 1\n0\tm.map\t4\t4\t1\tq\t2\t2\t1.0\n", "s.scen"),
                      Catch::Contains("start y 'q'"));
  REQUIRE_THROWS_WITH(io::parseMovingAiScen("version 1\r\n0\tm.map\t4\t4\t1\t1\t2\t2\tnan\r\n", "s.scen"),
                      Catch::Contains("optimal length 'nan'"));
}

TEST_CASE("PGM P2 and P5 occupancy images", "[io][pgm]") {
  const std::string p2 = "P2\n# a comment\n3 2\n255\n0 255 255\n255 10 255\n";
  const OccupancyGrid g = io::parsePgm(p2, "a.pgm");
  REQUIRE(g.width() == 3);
  REQUIRE(g.blocked(0, 0));
  REQUIRE(g.blocked(1, 1));
  REQUIRE(g.blockedCount() == 2);
  REQUIRE(io::parsePgm(io::formatPgm(g), "b.pgm") == g);
  const std::string p5wide = std::string("P5 2 1 65535\n") + char(0xff) + char(0xff) + char(0x00) + char(0x10);
  const OccupancyGrid w = io::parsePgm(p5wide, "w.pgm");
  REQUIRE(w.free(0, 0));
  REQUIRE(w.blocked(1, 0));
  REQUIRE_THROWS_WITH(io::parsePgm("P6\n1 1\n255\n", "c.pgm"), Catch::Contains("not P2 or P5"));
  REQUIRE_THROWS_WITH(io::parsePgm("P5\n4 4\n255\nab", "c.pgm"), Catch::Contains("truncated pixel data"));
  REQUIRE_THROWS_WITH(io::parsePgm("P2\n2 1\n255\n0 300\n", "c.pgm"), Catch::Contains("c.pgm:4: pixel value '300'"));
  REQUIRE_THROWS_WITH(io::parsePgm("P2\n99999999 99999999\n255\n", "c.pgm"), Catch::Contains("exceeds the limit"));
  REQUIRE_THROWS_WITH(io::parsePgm("", "c.pgm"), Catch::Contains("empty file"));
}

TEST_CASE("scenario JSON: maps from shapes, rows, files and generators", "[io][scenario]") {
  const std::string rows = R"({"name":"r","map":{"rows":["....","..@.","...."]},"start":[0,0],"goal":[3,2],
                                "parameters":{"repulsive-gain":123,"connectivity":4,"mode":"paper"},
                                "expected":{"astar":"reached","hybrid_min_local_minima":1}})";
  const io::Scenario s = io::parseScenario(rows, "r.json", nullptr);
  REQUIRE(s.grid.blocked(2, 1));
  REQUIRE(s.config.field.repulsiveGain == 123);
  REQUIRE(s.config.astar.connectivity == 4);
  REQUIRE(s.config.fusion.mode == FusionMode::Paper);
  REQUIRE(s.expected.status.at("astar") == "reached");
  REQUIRE(s.expected.hybridMinLocalMinima == 1);
  const io::Scenario arena = assets::loadScenario("arena");
  REQUIRE(arena.grid.width() == 49);
  const io::Scenario m = assets::loadScenario("maze");
  REQUIRE(m.grid.width() == 12 * 6 + 2);
}

TEST_CASE("scenario JSON errors name the file, the line and the value", "[io][scenario]") {
  auto fails = [](const std::string& text, const std::string& needle) {
    INFO(text);
    REQUIRE_THROWS_WITH(io::parseScenario(text, "s.json", nullptr), Catch::Contains(needle));
  };
  fails("", "s.json: empty file");
  fails("{\n \"map\": {\"width\": 4,\n \"height\": }\n}", "s.json:3: invalid JSON");
  fails("[1,2]", "a scenario is a JSON object");
  fails("{\"name\":33E33333333333331334}", "number overflow");  // found by fuzz_scenario
  fails(R"({"map":{"width":4,"height":4},"goal":[1,1]})", "missing \"start\"");
  fails("{\"map\":{\"width\":4,\"height\":4},\n\"start\":[9,9],\"goal\":[1,1]}", "s.json:2: start [9,9] is outside");
  fails(R"({"map":{"width":4,"height":4,"obstacles":[{"rect":[0,0,3,3]}]},"start":[1,1],"goal":[2,2]})", "on an obstacle");
  fails(R"({"map":{"width":4,"height":4},"start":[0,0],"goal":[1,1],"parameters":{"step":-2}})", "parameter step: -2");
  fails(R"({"map":{"width":4,"height":4},"start":[0,0],"goal":[1,1],"parameters":{"warp":1}})", "unknown parameter 'warp'");
  fails(R"({"map":{"width":4,"height":4},"start":[0,0],"goal":[1,1],"parameters":{"heuristic":"psychic"}})",
        "heuristic: 'psychic'");
  fails(R"({"map":{"width":1e12,"height":4},"start":[0,0],"goal":[1,1]})", "map.width");
  fails(R"({"map":{"width":60000,"height":60000},"start":[0,0],"goal":[1,1]})", "exceeds the limit");
  fails(R"({"map":{"file":"nope.map"},"start":[0,0],"goal":[1,1]})", "cannot read 'nope.map'");
  fails(R"({"map":{"rows":["..","x."]},"start":[0,0],"goal":[1,1]})", "unknown terrain 'x'");
  fails(R"({"map":{"width":4,"height":4,"obstacles":[{"rect":[0,0,"a",3]}]},"start":[0,0],"goal":[1,1]})", "is not a number");
  REQUIRE_THROWS_WITH(io::loadScenarioFile("/nonexistent/x.json"), Catch::Contains("/nonexistent/x.json: cannot open file"));
  REQUIRE_THROWS_WITH(assets::loadScenario("nope"), Catch::Contains("unknown scenario"));
}

TEST_CASE("the scenario library has the required scenarios and each one loads", "[io][scenarios]") {
  const auto names = assets::scenarioNames();
  for (const char* required : {"case1", "case2", "utrap", "two_traps", "narrow_passage", "random_clutter", "maze", "unreachable"})
    REQUIRE(std::find(names.begin(), names.end(), required) != names.end());
  for (const auto& n : names) {
    const io::Scenario s = assets::loadScenario(n);
    INFO(n);
    REQUIRE_FALSE(s.description.empty());
    REQUIRE(s.grid.free(s.start));
    REQUIRE(s.grid.free(s.goal));
  }
  const auto c2 = assets::loadScenario("case2");
  REQUIRE(c2.start == Cell{50, 300});
  REQUIRE(c2.goal == Cell{400, 50});
  REQUIRE(c2.expected.hybridFirstAStarEndsAt == "border");
  for (const char* map : {"arena", "lak304d", "64room_000"}) REQUIRE(assets::find(std::string("maps/") + map + ".map.scen"));
}

TEST_CASE("the event table has one row per type and the JSON writes each row's keys", "[io][events]") {
  const auto& table = fieldstar::eventTable();
  REQUIRE(table.size() == std::size_t(fieldstar::EventType::Finished) + 1);
  for (std::size_t i = 0; i < table.size(); ++i) {
    const fieldstar::EventInfo& info = table[i];
    CHECK(std::size_t(info.type) == i);
    CHECK(fieldstar::eventName(info.type) == info.name);
    CHECK_FALSE(info.label.empty());
    CHECK(info.valueMeaning.empty() == (info.valueKind == fieldstar::EventValue::None));
    fieldstar::Event e;
    e.type = info.type;
    e.value = 1.0;
    e.to = fieldstar::Vec2(3.0, 4.0);
    const auto j = fieldstar::io::eventJson(e);
    CHECK(j["type"] == std::string(info.name));
    for (const char* key : {"type", "at", "iteration", "value", "algo", "planner"}) CHECK(j.contains(key));
    if (!info.valueKey.empty()) CHECK(j.contains(std::string(info.valueKey)));
    if (!info.toKey.empty()) CHECK(j[std::string(info.toKey)] == fieldstar::io::Json::array({3.0, 4.0}));
    CHECK(j.contains("to") == info.toIsOtherEnd);
  }
  // The run JSON says its format's version; a result alone (a compare row) does not.
  CHECK(fieldstar::io::planJson(fieldstar::io::RunInfo{}, fieldstar::PlanResult{})["version"] == fieldstar::io::kRunJsonVersion);
  CHECK_FALSE(fieldstar::io::resultJson(fieldstar::PlanResult{}).contains("version"));
}
