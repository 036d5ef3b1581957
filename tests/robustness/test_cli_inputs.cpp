// The same bad inputs through the `fieldstar` binary: exit 2 with one line naming the problem,
// never a crash (a stack overflow on deep JSON), a hang (a FIFO) or a run that eats the machine.
#include "../cli/cli_run.hpp"

#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <string>

using namespace fscli;

namespace {
std::string written(const std::string& name, const std::string& text) {
  const std::string path = tmpPath(name);
  writeText(path, text);
  return quote(path);
}
}  // namespace

TEST_CASE("cli: a scenario nested 100000 deep exits 2 naming the limit", "[robustness][cli]") {
  const std::string d = written("d.json", std::string(100000, '[') + std::string(100000, ']'));
  requireUsageError("plan --scenario " + d, {"d.json:1: JSON nested deeper than 64 levels"});
}

TEST_CASE("cli: huge shape numbers are clamped, not undefined", "[robustness][cli]") {
  const std::string rect = written(
      "rect.json", R"({"map":{"width":8,"height":8,"obstacles":[{"rect":[0,0,1.66667e+24,3]}]},"start":[1,5],"goal":[6,6]})");
  const Run r = run("plan --scenario " + rect + " --algo astar");
  INFO(r.err);
  CHECK(r.code == 0);  // reached around the clamped rect
  const std::string circle =
      written("circle.json", R"({"map":{"width":8,"height":8,"obstacles":[{"circle":[5,5,3e9]}]},"start":[1,1],"goal":[6,6]})");
  requireUsageError("plan --scenario " + circle, {"circle.json", "start [1,1] is outside the map or on an obstacle"});
}

TEST_CASE("cli: the 21-byte P2 file, a blank .scen, a FIFO and a directory exit 2 by name", "[robustness][cli]") {
  const std::string p2 = written("p.pgm", "P2\n16384 16384\n255\n0\n");
  requireUsageError("plan --map " + p2 + " --start 0,0 --goal 1,1",
                    {"p.pgm:3: image of 16384x16384 cells needs", "limit 2048 MB"});
  requireUsageError("plan --map " + p2 + " --start 0,0 --goal 1,1 --max-memory 100000",
                    {"p.pgm:5: truncated pixel data: 1 of 268435456 pixels"});
  const std::string map = written("m.map", "type octile\nheight 2\nwidth 3\nmap\n...\n...\n");
  const std::string scen = written("m.map.scen", "version 1\n\n\n");
  requireUsageError("batch --map " + map + " --scen " + scen, {"m.map.scen: no queries"});
  const std::string fifo = tmpPath("f.map");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  requireUsageError("plan --map " + quote(fifo) + " --start 0,0 --goal 1,1", {"f.map: is not a regular file"});
  requireUsageError("plan --scenario " + quote(fifo), {"f.map: is not a regular file"});
  const std::string dir = tmpPath("d.map");
  REQUIRE(::mkdir(dir.c_str(), 0700) == 0);
  requireUsageError("plan --map " + quote(dir) + " --start 0,0 --goal 1,1", {"d.map: is a directory"});
  requireUsageError("batch --map " + quote(dir) + " --scen " + scen, {"d.map: is a directory"});
}

TEST_CASE("cli: the maze generator keeps the per-side limit", "[robustness][cli]") {
  const std::string maze = written(
      "maze.json", R"({"map":{"generator":"maze","cols":4096,"rows":1,"corridor":30,"wall":1},"start":[1,1],"goal":[2,2]})");
  requireUsageError("plan --scenario " + maze, {"maze.json:1: map of 126977x32 cells: a side exceeds the limit of 65536"});
}

TEST_CASE("cli: --max-memory refuses a run before it allocates, exit 2, needs N MB, limit M MB", "[robustness][cli][budget]") {
  const std::string big = written("big.map", "type octile\nheight 16384\nwidth 16384\nmap\n");
  requireUsageError("plan --map " + big + " --start 1,1 --goal 2,2",
                    {"big.map: map of 16384x16384 cells needs", "MB, limit 2048 MB"});
  requireUsageError("plan --map " + big + " --start 1,1 --goal 2,2 --algo astar --max-memory 100",
                    {"map of 16384x16384 cells needs", "MB, limit 100 MB"});
  requireUsageError("plan --scenario case2 --max-memory 1", {"hybrid on a", "map needs", "MB, limit 1 MB"});
  requireUsageError(
      "batch --map " + big + " --scen " + written("big.map.scen", "version 1\n0\tbig.map\t16384\t16384\t1\t1\t2\t2\t1\n"),
      {"needs", "limit 2048 MB"});
  requireUsageError("bench --scenario case1 --max-memory 0.01 --repeat 1", {"needs", "limit 0.01 MB"});
  for (const char* bad : {"0", "-5", "nan", "inf"})
    requireUsageError(std::string("plan --scenario case1 --max-memory ") + bad, {"--max-memory"});
  requireUsageError("plan --scenario case1 --max-memory abc", {"--max-memory"});
  const Run ok = run("plan --scenario case1 --max-memory 64");
  CHECK(ok.code == 0);
}

TEST_CASE("cli: APF with a billion iterations and no stall test is refused before running", "[robustness][cli][apf]") {
  requireUsageError("plan --scenario utrap --algo apf --stall-iterations 1e9 --max-iterations 1e9",
                    {"apf on a 200x150 map needs", "limit 2048 MB", "APF history"});
  const Run bounded = run("plan --scenario utrap --algo apf --stall-iterations 1e9 --max-iterations 3000 --format text");
  CHECK(bounded.code == 1);
  CHECK(bounded.out.find("iteration_limit") != std::string::npos);
}
