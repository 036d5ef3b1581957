// Bad input at the library level: deep JSON, numbers outside int, headers that ask for more than
// the data has, 20 MB of newlines, files that are not regular files, the maze size limits.
#include "alloc_meter.hpp"

#include "fieldstar/assets.hpp"
#include "fieldstar/fieldstar.hpp"
#include "fieldstar/io/files.hpp"
#include "fieldstar/io/json.hpp"
#include "fieldstar/io/movingai.hpp"
#include "fieldstar/io/pgm.hpp"
#include "fieldstar/io/scenario.hpp"

#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

using namespace fieldstar;
using fieldstar::io::ReadError;
using fsrobust::AllocationMeter;
using nlohmann::json;

namespace {

constexpr std::size_t kMiB = std::size_t(1) << 20;

std::string scratch(const std::string& name) {
  const std::string dir = std::string(FIELDSTAR_TEST_TMP) + "/" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  return dir + "/" + name;
}

std::string nested(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

std::string scenarioWith(const std::string& obstacle, const std::string& start = "[1,6]") {
  return R"({"map":{"width":8,"height":8,"obstacles":[)" + obstacle + R"(]},"start":)" + start + R"(,"goal":[6,6]})";
}

}  // namespace

TEST_CASE("JSON nested 100000 deep is refused with the limit, not a stack overflow", "[robustness][json]") {
  const std::string deep = nested(100000);  // a recursive parser with no depth limit overflows the stack here
  REQUIRE_THROWS_WITH(io::parseScenario(deep, "d.json", nullptr), Catch::Contains("d.json:1: JSON nested deeper than 64 levels"));
  REQUIRE_THROWS_WITH(io::parseJson(deep, "options"), Catch::Contains("nested deeper than 64"));
  // The limit itself: 64 levels parse, 65 do not; the line of the first bracket too deep is named.
  REQUIRE(io::parseJson(nested(io::kMaxJsonDepth), "ok.json").is_array());
  REQUIRE_THROWS_WITH(io::parseJson(nested(io::kMaxJsonDepth + 1), "x.json"), Catch::Contains("x.json:1:"));
  REQUIRE_THROWS_WITH(io::parseJson("{\"a\":\n" + nested(100), "x.json"), Catch::Contains("x.json:2:"));
  // Brackets inside strings (and escaped quotes) do not count.
  const std::string inString = "{\"k\":\"" + std::string(1000, '[') + "\\\"" + std::string(1000, '{') + "\"}";
  REQUIRE(io::parseJson(inString, "s.json")["k"].get<std::string>().size() == 2001);
  REQUIRE(io::jsonNestingDepth(inString, 64).depth == 1);
  REQUIRE(io::jsonNestingDepth("[{}, [[1]]]", 64).depth == 3);
  // nlohmann's own errors stay ReadErrors naming the file.
  REQUIRE_THROWS_WITH(io::parseJson("[1,", "t.json"), Catch::Contains("t.json:1: invalid JSON"));
}

TEST_CASE("the JSON shortener is bounded in length and works on any depth", "[robustness][json]") {
  // Built iteratively, 100000 deep: dump() would recurse once per level.
  json deep = json::array();
  for (int i = 0; i < 100000; ++i) {
    json outer = json::array();
    outer.push_back(std::move(deep));
    deep = std::move(outer);
  }
  const std::string s = io::shortJson(deep);
  REQUIRE(s.size() == 60);
  REQUIRE(s == std::string(57, '[') + "...");
  // Short values are quoted whole, long ones cut to the bound.
  REQUIRE(io::shortJson(json::parse(R"({"rect":[0,0,1.5,"a"]})")) == R"({"rect":[0,0,1.5,"a"]})");
  json big = json::array();
  for (int i = 0; i < 100000; ++i) big.push_back(i);
  REQUIRE(io::shortJson(big, 20) == "[0,1,2,3,4,5,6,7,...");
  REQUIRE(io::shortJson(json(std::string(1 << 20, 'x')), 10).size() == 10);
  // A string cut inside a UTF-8 sequence does not throw and ends on a whole character.
  const std::string cut =
      io::shortJson(json(std::string(40, 'a') + "\xc3\xa9\xc3\xa9\xc3\xa9\xc3\xa9" + std::string(40, 'b')), 46);
  REQUIRE(cut.size() <= 46);
  REQUIRE(cut.substr(cut.size() - 3) == "...");
  REQUIRE_NOTHROW(json(cut).dump());  // valid UTF-8 (dump() throws on a broken sequence)
  const std::string cutInside = io::shortJson(json(std::string(41, 'a') + "\xc3\xa9\xc3\xa9" + std::string(40, 'b')), 46);
  REQUIRE(cutInside == "\"" + std::string(41, 'a') + "...");  // the half character is gone
  REQUIRE_NOTHROW(json(cutInside).dump());
}

TEST_CASE("the checked double to int conversion is defined for every double", "[robustness][numbers]") {
  REQUIRE(clampToInt(2.7) == 2);
  REQUIRE(clampToInt(-2.7) == -2);
  REQUIRE(clampToInt(1.66667e+24) == std::numeric_limits<int>::max());
  REQUIRE(clampToInt(-3e9) == std::numeric_limits<int>::min());
  REQUIRE(clampToInt(std::nan("")) == std::numeric_limits<int>::min());
  REQUIRE(clampToInt(std::numeric_limits<double>::infinity(), -1, 8) == 8);
  REQUIRE(clampToInt(-1e300, -1, 8) == -1);
  REQUIRE(checkedInt(3.0) == 3);
  REQUIRE_FALSE(checkedInt(3.5).has_value());
  REQUIRE_FALSE(checkedInt(3e9).has_value());
  REQUIRE_FALSE(checkedInt(std::nan("")).has_value());
  REQUIRE_FALSE(checkedInt(9.0, 0, 8).has_value());
  REQUIRE(checkedInt(-2147483648.0) == std::numeric_limits<int>::min());
  // Points far away or NaN land on a cell outside every grid.
  REQUIRE(cellOf(Vec2(1e300, -1e300)) == Cell{std::numeric_limits<int>::max(), std::numeric_limits<int>::min()});
  REQUIRE_FALSE(OccupancyGrid(4, 4).inBounds(cellOf(Vec2(std::nan(""), 1.0))));
}

TEST_CASE("shapes far outside the map are clamped to it: rect, circle, segment", "[robustness][numbers]") {
  // The finding of fuzz_scenario: a rect corner of 1.66667e+24 (UB: cast to int).
  const io::Scenario s = io::parseScenario(scenarioWith(R"({"rect":[0,0,1.66667e+24,3]})"), "r.json", nullptr);
  for (int x = 0; x < 8; ++x) {
    REQUIRE(s.grid.blocked(x, 0));
    REQUIRE(s.grid.blocked(x, 3));
    REQUIRE(s.grid.free(x, 4));
  }
  REQUIRE(s.grid.blockedCount() == 32);
  // Corners entirely outside the map draw nothing.
  REQUIRE(io::parseScenario(scenarioWith(R"({"rect":[-1e30,0,-5,7]},{"rect":[9,0,1e30,7]})"), "r.json", nullptr)
              .grid.blockedCount() == 0);
  // A circle of radius 3e9 covers the map like one of radius 1e9 (a radius squared past int range must not wrap).
  for (const char* r : {"1e9", "3e9", "1e300"})
    REQUIRE_THROWS_WITH(io::parseScenario(scenarioWith(std::string(R"({"circle":[5,5,)") + r + "]}"), "c.json", nullptr),
                        Catch::Contains("start [1,6] is outside the map or on an obstacle"));
  OccupancyGrid g(8, 8);
  g.fillCircle(5, 5, 3e9);
  REQUIRE(g.blockedCount() == 64);
  OccupancyGrid far(8, 8);
  far.fillCircle(1e300, -1e300, 2.0);
  far.fillCircle(std::nan(""), 1, 2.0);
  REQUIRE(far.blockedCount() == 0);
  OccupancyGrid seg(8, 8);
  seg.fillSegment(Vec2(-3e9, 2), Vec2(3e9, 2), 0.4);
  REQUIRE(seg.blockedCount() == 8);
  seg.fillSegment(Vec2(0, 0), Vec2(1, 1), 1e300);
  REQUIRE(seg.blockedCount() == 64);
}

TEST_CASE("a 21-byte P2 header asking for 16384x16384 pixels allocates nothing big", "[robustness][memory]") {
  const std::string p2 = "P2\n16384 16384\n255\n0\n";  // 266 MB allocated before the data was counted
  const AllocationMeter meter;
  REQUIRE_THROWS_WITH(io::parsePgm(p2, "p.pgm"), Catch::Contains("p.pgm:5: truncated pixel data: 1 of 268435456 pixels"));
  CHECK(meter.peakBytes() < kMiB);
  // P5 counts bytes the same way.
  const AllocationMeter meter5;
  REQUIRE_THROWS_WITH(io::parsePgm("P5\n16384 16384\n255\n\x01", "p.pgm"), Catch::Contains("truncated pixel data"));
  CHECK(meter5.peakBytes() < kMiB);
}

TEST_CASE("20 MB of newlines as a .map or a .scen costs no more than the text", "[robustness][memory]") {
  // Scaled down from 200 MB (4.4 GB and 32 s before: the readers split every line into a vector).
  const std::string newlines(20 * kMiB, '\n');
  {
    const AllocationMeter meter;
    REQUIRE_THROWS_WITH(io::parseMovingAiMap(newlines, "n.map"), Catch::Contains("n.map:1: expected 'type octile'"));
    CHECK(meter.peakBytes() < kMiB);
  }
  {
    const std::string scen = "version 1\n" + newlines;
    const AllocationMeter meter;
    REQUIRE_THROWS_WITH(io::parseMovingAiScen(scen, "n.map.scen"), Catch::Contains("n.map.scen: no queries"));
    CHECK(meter.peakBytes() < kMiB);
  }
  {
    // A header whose rows are not there: counted before the grid is allocated.
    const AllocationMeter meter;
    REQUIRE_THROWS_WITH(io::parseMovingAiMap("type octile\nheight 16000\nwidth 16000\nmap\n" + newlines.substr(0, 1000), "r.map"),
                        Catch::Contains("r.map:1005: expected 16000 map rows, found 1000"));
    CHECK(meter.peakBytes() < kMiB);
  }
}

TEST_CASE("a .scen with no query is an error naming the file", "[robustness][scen]") {
  REQUIRE_THROWS_WITH(io::parseMovingAiScen("version 1\n", "b.map.scen"), Catch::Contains("b.map.scen: no queries"));
  REQUIRE_THROWS_WITH(io::parseMovingAiScen("version 1\n\n  \n\t\n", "b.map.scen"), Catch::Contains("no queries"));
  // A line with a million fields is counted, not stored.
  std::string wide = "version 1\n";
  for (int i = 0; i < 1000000; ++i) wide += "1 ";
  REQUIRE_THROWS_WITH(io::parseMovingAiScen(wide, "w.map.scen"),
                      Catch::Contains("w.map.scen:2: expected 9 fields, found 1000000"));
}

TEST_CASE("files: a FIFO and a directory are refused by name, without blocking", "[robustness][files]") {
  const std::string fifo = scratch("pipe.map");
  std::filesystem::remove(fifo);
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  // Opening a FIFO for reading blocks for ever waiting for a writer: it is refused before it is opened.
  REQUIRE_THROWS_WITH(io::readFile(fifo), Catch::Contains("pipe.map: is not a regular file"));
  REQUIRE_THROWS_WITH(io::loadMap(fifo), Catch::Contains("is not a regular file"));
  const std::string dir = scratch("folder.map");
  std::filesystem::create_directories(dir);
  REQUIRE_THROWS_WITH(io::loadMap(dir), Catch::Contains("folder.map: is a directory"));
  REQUIRE_THROWS_WITH(io::loadScenarioFile(dir), Catch::Contains("is a directory"));
  REQUIRE_THROWS_WITH(io::readFile("/dev/null"), Catch::Contains("/dev/null: is not a regular file"));
  REQUIRE_THROWS_WITH(io::readFile(scratch("absent.map")), Catch::Contains("cannot open file: No such file"));
  // A scenario naming a directory as its map says so, under the scenario's name.
  const std::string scenarioPath = scratch("uses_dir.json");
  std::ofstream(scenarioPath) << R"({"map":{"file":"folder.map"},"start":[0,0],"goal":[1,1]})";
  REQUIRE_THROWS_WITH(io::loadScenarioFile(scenarioPath),
                      Catch::Contains("uses_dir.json:1: map.file:") && Catch::Contains("is a directory"));
  // A regular file larger than the limit is refused before reading it.
  const std::string big = scratch("big.map");
  std::ofstream(big) << std::string(4096, '.');
  REQUIRE_THROWS_WITH(io::readFile(big, 100), Catch::Contains("file of 4096 bytes exceeds the limit of 100 bytes"));
  REQUIRE(io::readFile(big).size() == 4096);
}

TEST_CASE("maze sizes respect the per-side limit and range errors name the file", "[robustness][maze]") {
  // 4096 x 1 rooms, corridor 30: a 126977 x 32 map got past the 65536 per-side limit.
  const std::string wide =
      R"({"map":{"generator":"maze","cols":4096,"rows":1,"corridor":30,"wall":1},"start":[1,1],"goal":[2,2]})";
  REQUIRE_THROWS_WITH(io::parseScenario(wide, "m.json", nullptr),
                      Catch::Contains("m.json:1: map of 126977x32 cells: a side exceeds the limit of 65536"));
  REQUIRE(mazeSize(4096, 1, 30, 1).width == 126977);
  // The generator's own range check (corridor <= 256) reaches the user with the file name.
  const std::string corridor =
      R"({"map":{"generator":"maze","cols":2,"rows":2,"corridor":300,"wall":1},"start":[1,1],"goal":[2,2]})";
  REQUIRE_THROWS_WITH(io::parseScenario(corridor, "c.json", nullptr),
                      Catch::Contains("c.json:1: map: maze size") && Catch::Contains("out of range"));
  // The per-side limit applies to random maps and inline maps too.
  io::ReadLimits small;
  small.maxDimension = 100;
  REQUIRE_THROWS_WITH(io::parseScenario(R"({"map":{"generator":"random","width":101,"height":2},"start":[0,0],"goal":[1,1]})",
                                        "g.json", nullptr, small),
                      Catch::Contains("g.json"));
}
