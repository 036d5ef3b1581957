// tests/cli: the `fieldstar` command-line tool, run as a process. Checks its documented interface:
// exit codes (0 reached, 1 not reached, 2 bad usage or input), the JSON fields, a batch run on a
// committed Moving AI .scen with zero queries off the optimum, well-formed SVG, flag validation.
#include <catch2/catch.hpp>

#include "cli_run.hpp"
#include "xml_check.hpp"

#include "fieldstar/assets.hpp"
#include "fieldstar/fieldstar.hpp"
#include "fieldstar/io/run_json.hpp"
#include "fieldstar/params.hpp"

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using namespace fscli;

const std::string kAssets = FIELDSTAR_ASSETS_PATH;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out.push_back(line);
  return out;
}

void requirePoint(const json& p) {
  REQUIRE(p.is_array());
  REQUIRE(p.size() == 2);
  CHECK(p[0].is_number());
  CHECK(p[1].is_number());
}

/// The `plan` JSON contract: fields, types, segments covering the path.
void checkPlanJson(const json& j) {
  for (const char* key : {"algo", "status", "length", "time_ms", "field_ms", "expansions", "path", "segments", "events"})
    REQUIRE(j.contains(key));
  CHECK(j["algo"].is_string());
  CHECK(j["status"].is_string());
  const std::set<std::string> statuses = {"reached", "local_minimum", "no_path", "iteration_limit"};
  CHECK(statuses.count(j["status"].get<std::string>()) == 1);
  CHECK(j["length"].is_number());
  CHECK(j["time_ms"].is_number());
  CHECK(j["time_ms"].get<double>() >= 0.0);
  CHECK(j["field_ms"].is_number());
  CHECK(j["field_ms"].get<double>() >= 0.0);
  CHECK(j["expansions"].is_number_integer());
  REQUIRE(j["path"].is_array());
  for (const json& p : j["path"]) requirePoint(p);
  // length is the Euclidean length of the path.
  double length = 0.0;
  for (std::size_t k = 1; k < j["path"].size(); ++k) {
    const double dx = j["path"][k][0].get<double>() - j["path"][k - 1][0].get<double>();
    const double dy = j["path"][k][1].get<double>() - j["path"][k - 1][1].get<double>();
    length += std::sqrt(dx * dx + dy * dy);
  }
  CHECK(j["length"].get<double>() == Approx(length).margin(0.01));
  REQUIRE(j["segments"].is_array());
  int expectedFirst = 0;
  for (const json& s : j["segments"]) {
    std::set<std::string> algos;  // the registry's segment names
    for (const fieldstar::PlannerInfo& p : fieldstar::planners()) algos.insert(std::string(p.segment));
    CHECK(algos.count(s["algo"].get<std::string>()) == 1);
    CHECK(s["first"].get<int>() == expectedFirst);  // consecutive segments share their joint
    CHECK(s["last"].get<int>() >= s["first"].get<int>());
    expectedFirst = s["last"].get<int>();
  }
  if (!j["segments"].empty()) CHECK(j["segments"].back()["last"].get<int>() == int(j["path"].size()) - 1);
  REQUIRE(j["events"].is_array());
  for (const json& e : j["events"]) {
    CHECK(e["type"].is_string());
    CHECK(e["type"] != "apf_step");  // high-volume events stay out of the JSON
    CHECK(e["type"] != "node_expanded");
    requirePoint(e["at"]);
    CHECK(e["iteration"].is_number_integer());
    CHECK(e["value"].is_number());
  }
}

json planJson(const std::string& args, int expectedCode) {
  INFO("fieldstar plan " << args);
  const Run r = run("plan " + args);
  INFO("stderr: " << r.err);
  REQUIRE(r.code == expectedCode);
  CHECK(lines(r.out).size() == 1);  // one object on one line
  const json j = json::parse(r.out);
  checkPlanJson(j);
  return j;
}

int countType(const json& events, const std::string& type) {
  int n = 0;
  for (const json& e : events) n += e["type"] == type ? 1 : 0;
  return n;
}

std::size_t scenQueryCount(const std::string& path) { return lines(readText(path)).size() - 1; }  // minus "version 1"

}  // namespace

TEST_CASE("version and help on every command exit 0", "[cli]") {
  const Run v = run("--version");
  CHECK(v.code == 0);
  CHECK(v.out.find("fieldstar") != std::string::npos);
  for (const char* command : {"", "plan ", "batch ", "bench ", "scenarios "}) {
    INFO(command);
    const Run h = run(std::string(command) + "--help");
    CHECK(h.code == 0);
    CHECK(h.out.find("Usage") != std::string::npos);
  }
  const Run planHelp = run("plan --help");
  for (const char* flag : {"--algo", "--mode", "--connectivity", "--heuristic", "--format", "--attractive-gain",
                           "--repulsive-gain", "--influence", "--step", "--oscillation-angle"})
    CHECK(planHelp.out.find(flag) != std::string::npos);
}

TEST_CASE("no command or an unknown command or flag is bad usage", "[cli]") {
  requireUsageError("", {"subcommand"});
  requireUsageError("frobnicate", {"frobnicate"});
  requireUsageError("plan --scenario case1 --bogus 3", {"--bogus"});
  requireUsageError("plan", {"--scenario"});
}

TEST_CASE("scenarios lists every built-in scenario on one line each", "[cli]") {
  const Run r = run("scenarios");
  REQUIRE(r.code == 0);
  const auto names = fieldstar::assets::scenarioNames();
  const auto out = lines(r.out);
  REQUIRE(out.size() == names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    INFO(out[k]);
    CHECK(out[k].rfind(names[k] + " ", 0) == 0);
    CHECK(out[k].find("start (") != std::string::npos);
    CHECK(out[k].find("goal (") != std::string::npos);
  }
  const auto case1 = std::find_if(out.begin(), out.end(), [](const std::string& l) { return l.rfind("case1 ", 0) == 0; });
  REQUIRE(case1 != out.end());
  CHECK(case1->find("460x360") != std::string::npos);
  CHECK(case1->find("(50,300)") != std::string::npos);
  CHECK(case1->find("(400,50)") != std::string::npos);
  const Run j = run("scenarios --format json");
  REQUIRE(j.code == 0);
  for (const std::string& l : lines(j.out)) CHECK(json::parse(l).contains("name"));
}

TEST_CASE("plan case1 with the hybrid keeps the JSON contract and exits 0", "[cli]") {
  const json j = planJson("--scenario case1", 0);
  CHECK(j["algo"] == "hybrid");
  CHECK(j["status"] == "reached");
  CHECK(j["path"].front() == json::array({50.0, 300.0}));
  CHECK(j["path"].back() == json::array({400.0, 50.0}));
  CHECK(j["local_minima"] == 0);
  CHECK(j["scenario"] == "case1");
}

TEST_CASE("plan case2 with the hybrid meets local minima and hands off to A-star", "[cli]") {
  const json j = planJson("--scenario case2", 0);
  CHECK(j["status"] == "reached");
  CHECK(j["local_minima"].get<int>() >= 2);
  CHECK(countType(j["events"], "local_minimum") >= 2);
  CHECK(countType(j["events"], "handoff") >= 1);
  CHECK(countType(j["events"], "border") >= 1);
  std::set<std::string> algos;
  for (const json& s : j["segments"]) algos.insert(s["algo"].get<std::string>());
  CHECK(algos == std::set<std::string>{"apf", "astar"});
  for (const json& e : j["events"])
    if (e["type"] == "local_minimum" || e["type"] == "handoff" || e["type"] == "border") CHECK(e.contains("iteration"));
  // paper mode also reaches the goal here
  const json paper = planJson("--scenario case2 --mode paper", 0);
  CHECK(paper["mode"] == "paper");
}

TEST_CASE("plan runs every algorithm by name and exits 1 when the goal is not reached", "[cli]") {
  for (const fieldstar::PlannerInfo& p : fieldstar::planners()) {
    if (!p.listed) continue;
    const std::string algo(p.id);
    const json j = planJson("--scenario case1 --algo " + algo, 0);
    CHECK(j["algo"] == algo);
  }
  const json theta = planJson("--scenario case1 --algo theta", 0);
  CHECK(theta["segments"][0]["algo"] == "theta");
  const json astar = planJson("--scenario case1 --algo astar --connectivity 4 --heuristic manhattan", 0);
  CHECK(astar["segments"][0]["algo"] == "astar");
  CHECK(astar["connectivity"] == 4);
  CHECK(astar["expansions"].get<long>() > 0);
  // Traditional and modified APF stop in Case II's first trap: planned, not reached.
  const json apf = planJson("--scenario case2 --algo apf", 1);
  CHECK(apf["status"] == "local_minimum");
  const json modified = planJson("--scenario case2 --algo modified-apf", 1);
  CHECK(modified["status"] == "local_minimum");
  CHECK(countType(modified["events"], "local_minimum") == 1);
  // The goal in a closed box: no path.
  const json boxed = planJson("--scenario unreachable --algo astar", 1);
  CHECK(boxed["status"] == "no_path");
  // An iteration bound.
  const json limited = planJson("--scenario case1 --algo apf --max-iterations 10", 1);
  CHECK(limited["status"] == "iteration_limit");
}

TEST_CASE("plan --map with start and goal and bad start or goal or map exit 2", "[cli]") {
  const std::string arena = quote(kAssets + "/maps/arena.map");
  // The first query of arena.map.scen: (1,11) -> (1,12), optimal length 1.
  const json j = planJson("--map " + arena + " --start 1,11 --goal 1,12 --algo astar", 0);
  CHECK(j["length"].get<double>() == Approx(1.0));
  CHECK(j["map"].is_string());
  const json longer = planJson("--map " + arena + " --start 1,7 --goal 47,46 --algo astar", 0);
  CHECK(longer["length"].get<double>() == Approx(62.1543).margin(1e-3));
  requireUsageError("plan --map " + arena + " --start 0,0 --goal 1,12", {"start", "(0,0)", "obstacle"});
  requireUsageError("plan --map " + arena + " --start 1,11 --goal 100,12", {"goal", "(100,12)", "outside"});
  requireUsageError("plan --map " + arena + " --start 1.5,11 --goal 1,12", {"--start", "1.5,11"});
  requireUsageError("plan --map " + arena + " --start 1,11", {"--goal"});
  requireUsageError("plan --scenario case1 --start -1,3", {"start", "(-1,3)"});
  requireUsageError("plan --map " + quote(tmpDir() + "/missing.map") + " --start 1,1 --goal 2,2", {"missing.map"});
  requireUsageError("plan --scenario nosuchcase", {"nosuchcase", "case1"});
  // A malformed map: the reader's message names the file and the line.
  const std::string broken = tmpPath("broken.map");
  writeText(broken, "type octile\nheight abc\nwidth 4\nmap\n....\n");
  requireUsageError("plan --map " + quote(broken) + " --start 0,0 --goal 1,0", {"broken.map", ":2"});
  // An absurd header is refused, not allocated.
  const std::string huge = tmpPath("huge.map");
  writeText(huge, "type octile\nheight 2000000000\nwidth 2000000000\nmap\n");
  requireUsageError("plan --map " + quote(huge) + " --start 0,0 --goal 1,0", {"huge.map"});
}

TEST_CASE("bad flag values exit 2 with one line naming the flag and the value", "[cli]") {
  requireUsageError("plan --scenario case1 --repulsive-gain nan", {"--repulsive-gain", "nan"});
  requireUsageError("plan --scenario case1 --repulsive-gain -5", {"--repulsive-gain", "-5"});
  requireUsageError("plan --scenario case1 --repulsive-gain=-5", {"--repulsive-gain", "-5"});
  requireUsageError("plan --scenario case1 --step inf", {"--step", "inf"});
  requireUsageError("plan --scenario case1 --step 1e999", {"--step", "1e999"});
  requireUsageError("plan --scenario case1 --step 0", {"--step", "0"});
  requireUsageError("plan --scenario case1 --step abc", {"--step", "abc"});
  requireUsageError("plan --scenario case1 --influence -0.5", {"--influence", "-0.5"});
  requireUsageError("plan --scenario case1 --max-iterations 1.5", {"--max-iterations", "1.5"});
  requireUsageError("plan --scenario case1 --oscillation-angle 200", {"--oscillation-angle", "200"});
  requireUsageError("plan --scenario case1 --algo dijkstra", {"--algo", "dijkstra"});
  requireUsageError("plan --scenario case1 --mode fast", {"--mode", "fast"});
  requireUsageError("plan --scenario case1 --connectivity 6", {"--connectivity", "6"});
  requireUsageError("plan --scenario case1 --heuristic chebyshev", {"--heuristic", "chebyshev"});
  requireUsageError("plan --scenario case1 --format png", {"--format", "png"});
  requireUsageError("plan --scenario case1 --replan-stretch maybe", {"--replan-stretch", "maybe"});
  requireUsageError("plan --scenario case1 -o " + quote(tmpDir() + "/no/such/dir/out.json"), {"out.json"});
  requireUsageError("batch --scen " + quote(kAssets + "/maps/arena.map.scen") + " --step nan", {"--step", "nan"});
  requireUsageError("bench --repeat 0", {"--repeat", "0"});
  requireUsageError("bench --scenario case9", {"--scenario", "case9"});
}

TEST_CASE("every parameter of the table has a validated flag", "[cli]") {
  const fieldstar::PlannerConfig defaults = fieldstar::defaultPlannerConfig();
  for (const fieldstar::ParameterInfo& p : fieldstar::parameterTable()) {
    const std::string flag = "--" + std::string(p.name);
    INFO(flag);
    const Run ok = run("plan --scenario case1 --algo modified-apf " + flag + " " + p.text(defaults));
    INFO("stderr: " << ok.err);
    CHECK(ok.code == 0);
    requireUsageError("plan --scenario case1 " + flag + "=nan", {flag, "nan"});
    if (p.kind == fieldstar::ParameterKind::Number || p.kind == fieldstar::ParameterKind::Integer) {
      std::ostringstream below;
      below.precision(17);
      below << (p.minimum - 1.0);
      requireUsageError("plan --scenario case1 " + flag + "=" + below.str(), {flag, below.str()});
    } else {
      requireUsageError("plan --scenario case1 " + flag + "=sideways", {flag, "sideways", "must be"});
    }
  }
}

TEST_CASE("a parameter with no effect is accepted with one notice on stderr and changes nothing", "[cli]") {
  auto withoutTimes = [](const std::string& text) {  // the "time ... ms" line differs from run to run
    std::istringstream in(text);
    std::string out, line;
    while (std::getline(in, line))
      if (line.find(" ms") == std::string::npos) out += line + "\n";
    return out;
  };
  const Run plain = run("plan --scenario case2 --algo hybrid --format text");
  for (const std::string flag : {"--max-border-probes 3", "--border-probe-skip 7"}) {
    INFO(flag);
    const Run r = run("plan --scenario case2 --algo hybrid --format text " + flag);
    CHECK(r.code == plain.code);
    CHECK(withoutTimes(r.out) == withoutTimes(plain.out));
    CHECK(withoutTimes(r.out).find("goal reached") != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find(flag.substr(0, flag.find(' '))) != std::string::npos);
    CHECK(r.err.find("no effect") != std::string::npos);
  }
  CHECK(plain.err.empty());
}

TEST_CASE("plan -o writes the file and nothing to stdout and text format works", "[cli]") {
  const std::string path = tmpPath("case1.json");
  const Run r = run("plan --scenario case1 -o " + quote(path));
  CHECK(r.code == 0);
  CHECK(r.out.empty());
  checkPlanJson(json::parse(readText(path)));
  const Run text = run("plan --scenario case2 --format text");
  CHECK(text.code == 0);
  CHECK(text.out.find("reached") != std::string::npos);
  CHECK(text.out.find("local_minimum") != std::string::npos);
}

TEST_CASE("plan --format svg is well-formed XML with the figure's layers", "[cli]") {
  for (const char* c : {"case1", "case2"}) {
    INFO(c);
    const std::string path = tmpPath(std::string(c) + ".svg");
    const Run r = run(std::string("plan --scenario ") + c + " --format svg -o " + quote(path));
    INFO("stderr: " << r.err);
    REQUIRE(r.code == 0);
    const std::string svg = readText(path);
    CHECK(fieldstar::test::xmlWellFormednessError(svg) == "");
    CHECK(svg.find("<svg") != std::string::npos);
    CHECK(svg.find("data:image/png;base64,") != std::string::npos);  // heat map
    CHECK(svg.find("total potential") != std::string::npos);         // its legend
    CHECK(svg.find("#286ef0") != std::string::npos);                 // an APF segment (palette::apfPath)
    CHECK(svg.find("id=\"field\"") != std::string::npos);
    CHECK(svg.size() < 400000);
  }
  // Case II: A* segments, the search area, local minima and border points are drawn.
  const Run r = run("plan --scenario case2 --format svg");
  REQUIRE(r.code == 0);
  CHECK(fieldstar::test::xmlWellFormednessError(r.out) == "");
  CHECK(r.out.find("#eb3c32") != std::string::npos);  // palette::astarPath
  CHECK(r.out.find("id=\"search-area\"") != std::string::npos);
  CHECK(r.out.find("#ffc800") != std::string::npos);  // palette::localMinimum
  CHECK(r.out.find("#14c85a") != std::string::npos);  // palette::borderPoint
  // A planner that stops early still draws (exit 1), and a plain A* run shows its search area.
  const Run apf = run("plan --scenario case2 --algo apf --format svg");
  CHECK(apf.code == 1);
  CHECK(fieldstar::test::xmlWellFormednessError(apf.out) == "");
  const Run astar = run("plan --scenario case2 --algo astar --format svg");
  CHECK(astar.code == 0);
  CHECK(astar.out.find("id=\"search-area\"") != std::string::npos);
}

TEST_CASE("plan --format svg draws terrain costs: a key and the cost where it differs from the length", "[cli]") {
  // Through the scrub (cost 3) of the swamp scenario: cost = 3 x length.
  const Run scrub = run("plan --scenario swamp --algo astar --start 55,85 --goal 105,85 --format svg");
  INFO("stderr: " << scrub.err);
  REQUIRE(scrub.code == 0);
  CHECK(fieldstar::test::xmlWellFormednessError(scrub.out) == "");
  CHECK(scrub.out.find("terrain cost above 1 (up to 8)") != std::string::npos);
  CHECK(scrub.out.find("length 50.0 cells, cost 150.0,") != std::string::npos);
  // On uniform terrain neither the key nor a cost appears.
  const Run plain = run("plan --scenario case1 --algo astar --format svg");
  REQUIRE(plain.code == 0);
  CHECK(plain.out.find("terrain cost") == std::string::npos);
  CHECK(plain.out.find(", cost ") == std::string::npos);
}

TEST_CASE("the XML checker refuses what is not well-formed", "[cli]") {
  using fieldstar::test::xmlWellFormednessError;
  CHECK(xmlWellFormednessError("<?xml version=\"1.0\"?>\n<svg a=\"1\"><g/><text>a &amp; b</text></svg>\n") == "");
  CHECK(xmlWellFormednessError("<svg><g></svg>") != "");
  CHECK(xmlWellFormednessError("<svg a=1/>") != "");
  CHECK(xmlWellFormednessError("<svg a=\"1\" a=\"2\"/>") != "");
  CHECK(xmlWellFormednessError("<svg>a & b</svg>") != "");
  CHECK(xmlWellFormednessError("<svg/><svg/>") != "");
  CHECK(xmlWellFormednessError("") != "");
}

TEST_CASE("batch on arena.map gives one line per query and zero off the optimum", "[cli]") {
  const std::string scen = kAssets + "/maps/arena.map.scen";
  const Run r = run("batch --map " + quote(kAssets + "/maps/arena.map") + " --scen " + quote(scen));
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());  // no progress bar when stderr is not a terminal
  const auto out = lines(r.out);
  const std::size_t queries = scenQueryCount(scen);
  REQUIRE(queries > 100);
  REQUIRE(out.size() == queries + 1);
  for (std::size_t k = 0; k < queries; ++k) {
    const json q = json::parse(out[k]);
    for (const char* key : {"id", "start", "goal", "status", "length", "optimal", "time_ms", "expansions"})
      REQUIRE(q.contains(key));
    CHECK(q["id"] == k);  // file order
    CHECK(q["status"] == "reached");
    CHECK(q["length"].get<double>() == Approx(q["optimal"].get<double>()).margin(1e-3));
  }
  const json s = json::parse(out.back());
  CHECK(s["queries"] == queries);
  CHECK(s["reached"] == queries);
  CHECK(s["off_optimum"] == 0);
  for (const char* key : {"total_ms", "mean_ms", "ns_per_expansion"}) {
    REQUIRE(s.contains(key));
    CHECK(s[key].is_number());
  }
  CHECK(s["mean_ms"].get<double>() == Approx(s["total_ms"].get<double>() / double(queries)).epsilon(1e-3));
}

TEST_CASE("batch limit and text format and the map implied by the scen name and bad input", "[cli]") {
  const std::string scen = quote(kAssets + "/maps/arena.map.scen");
  const Run limited = run("batch --scen " + scen + " --limit 5");
  REQUIRE(limited.code == 0);
  const auto out = lines(limited.out);
  REQUIRE(out.size() == 6);
  CHECK(json::parse(out.back())["queries"] == 5);
  const Run text = run("batch --scen " + scen + " --format text");
  REQUIRE(text.code == 0);
  CHECK(text.out.find("0 off the optimum") != std::string::npos);
  const Run hybrid = run("batch --scen " + scen + " --limit 20 --algo hybrid");
  CHECK((hybrid.code == 0 || hybrid.code == 1));
  CHECK(json::parse(lines(hybrid.out).back())["queries"] == 20);
  // The arena queries on another map: refused, naming the line.
  requireUsageError("batch --map " + quote(kAssets + "/maps/lak304d.map") + " --scen " + scen, {"arena.map.scen:2"});
  requireUsageError("batch --scen " + quote(tmpDir() + "/none.map.scen"), {"--map"});
  requireUsageError("batch --scen " + scen + " --limit -2", {"--limit", "-2"});
  requireUsageError("batch --scen " + scen + " --format svg", {"--format", "svg"});
  const std::string garbage = tmpPath("garbage.map.scen");
  writeText(garbage, "version 1\nnot a query\n");
  requireUsageError("batch --map " + quote(kAssets + "/maps/arena.map") + " --scen " + quote(garbage), {"garbage.map.scen"});
}

/// A batch's JSON lines without the fields that measure time (they differ from run to run).
std::vector<json> withoutTimes(const std::string& out) {
  std::vector<json> rows;
  for (const std::string& line : lines(out)) {
    json j = json::parse(line);
    for (const char* key : {"time_ms", "total_ms", "mean_ms", "ns_per_expansion"}) j.erase(key);
    rows.push_back(std::move(j));
  }
  return rows;
}

TEST_CASE("batch --jobs gives the same lines in the same order for 1 and 3 jobs and bad values exit 2", "[cli]") {
  const std::string scen = quote(kAssets + "/maps/lak304d.map.scen");
  for (const char* algo : {"astar", "jps", "theta"}) {
    INFO(algo);
    const Run one = run("batch --scen " + scen + " --limit 150 --algo " + algo + " --jobs 1");
    const Run three = run("batch --scen " + scen + " --limit 150 --algo " + algo + " --jobs 3");
    REQUIRE(one.code == 0);
    REQUIRE(three.code == 0);
    CHECK(three.err.empty());  // no progress bar when stderr is not a terminal
    const std::vector<json> a = withoutTimes(one.out), b = withoutTimes(three.out);
    REQUIRE(a.size() == 151);
    REQUIRE(b.size() == a.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      INFO("line " << k);
      REQUIRE(a[k] == b[k]);
    }
    CHECK(a.back()["reached"] == 150);
  }
  // The default (one job per core) and more jobs than queries give the same lines too.
  const std::vector<json> ref = withoutTimes(run("batch --scen " + scen + " --limit 7 --jobs 1").out);
  CHECK(withoutTimes(run("batch --scen " + scen + " --limit 7").out) == ref);
  CHECK(withoutTimes(run("batch --scen " + scen + " --limit 7 --jobs 16").out) == ref);
  for (const char* bad : {"0", "-1", "x", "2.5", "''", "257", "1e3"})
    requireUsageError("batch --scen " + scen + " --jobs " + bad, {"--jobs"});
}

TEST_CASE("batch --jobs 3 with the field planners shares one distance field and gives the lines of one job", "[cli]") {
  // The hybrid and the APF planners read the world's distance field from every thread.
  const std::string scen = quote(kAssets + "/maps/lak304d.map.scen");
  for (const char* algo : {"hybrid", "modified-apf"}) {
    INFO(algo);
    const Run one = run("batch --scen " + scen + " --limit 40 --algo " + algo + " --jobs 1");
    const Run three = run("batch --scen " + scen + " --limit 40 --algo " + algo + " --jobs 3");
    REQUIRE((one.code == 0 || one.code == 1));  // 1: some query not reached (modified APF's traps)
    REQUIRE(three.code == one.code);
    CHECK(three.err.empty());
    std::vector<json> a = withoutTimes(one.out), b = withoutTimes(three.out);
    REQUIRE(a.size() == 41);
    a.back().erase("field_ms");  // the summary's distance-field build time
    b.back().erase("field_ms");
    CHECK(b == a);
  }
}

TEST_CASE("bench prints the paper's Table 6 layout with the paper's figures and the ratios", "[cli]") {
  const Run r = run("bench --scenario all --repeat 1");
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  for (const char* needle : {"Case I", "Case II", "A* (4-connected, Manhattan)", "traditional APF", "modified APF", "hybrid",
                             "Theta*", "1.163 s", "929", "0.032 s", "0.046 s", "669.7", "2.084 s", "951", "1.621 s", "748.4",
                             "hybrid time / A* time", "hybrid length / A* length", "hybrid length / Theta* length"})
    CHECK(r.out.find(needle) != std::string::npos);
  const Run j = run("bench --scenario case2 --repeat 2 --format json");
  REQUIRE(j.code == 0);
  const json b = json::parse(j.out);
  REQUIRE(b["cases"].size() == 1);
  const json& c = b["cases"][0];
  CHECK(c["case"] == "case2");
  REQUIRE(c["rows"].size() == 9);
  CHECK(c["rows"][0]["connectivity"] == 4);
  CHECK(c["rows"][0]["heuristic"] == "manhattan");
  CHECK(c["rows"][0]["paper_time_s"] == 2.084);
  CHECK(c["rows"][1]["status"] == "local_minimum");  // traditional APF fails in Case II, as in the paper
  CHECK(c["rows"][3]["algo"] == "hybrid");
  CHECK(c["rows"][3]["status"] == "reached");
  for (const char* key : {"hybrid_time_over_astar_time", "hybrid_length_over_astar_length", "hybrid_length_over_theta_length",
                          "hybrid_length_over_astar_ps_length", "hybrid_time_over_astar_ps_time", "hybrid_time_over_jps_ps_time"})
    CHECK(c["ratios"][key]["ours"].is_number());
  // "shorter than A*" holds against the paper's 4-connected A*.
  CHECK(c["ratios"]["hybrid_length_over_astar_length"]["ours"].get<double>() < 1.0);
}

TEST_CASE("plan --format json is the run serialiser's output (the page's too), field by field", "[cli]") {
  // The same run planned in this process and written by fieldstar::io::planJson, which the page's
  // plan() and state() use as well: every field the CLI prints has the same value (times are
  // measured, so only their presence is compared) and nothing is missing on either side.
  struct Query {
    const char* scenario;
    fieldstar::Algorithm algo;
    const char* flags;
  };
  for (const Query& q : {Query{"case2", fieldstar::Algorithm::Hybrid, ""}, Query{"case1", fieldstar::Algorithm::ThetaStar, ""},
                         Query{"case2", fieldstar::Algorithm::Apf, ""},
                         Query{"case2", fieldstar::Algorithm::Hybrid, " --mode paper --repulsive-gain 1500"}}) {
    const std::string algo(fieldstar::algorithmName(q.algo));
    INFO(q.scenario << " " << algo << q.flags);
    const Run r = run(std::string("plan --scenario ") + q.scenario + " --algo " + algo + q.flags);
    REQUIRE((r.code == 0 || r.code == 1));
    const json cli = json::parse(r.out);

    fieldstar::io::Scenario s = fieldstar::assets::loadScenario(q.scenario);
    if (std::string(q.flags).find("paper") != std::string::npos) {
      fieldstar::setParameterText(s.config, "mode", "paper");
      fieldstar::setParameterText(s.config, "repulsive-gain", "1500");
    }
    const fieldstar::World world(s.grid, s.config.field);
    const auto planner = fieldstar::makePlanner(q.algo, world, s.config);
    const fieldstar::PlanResult& result = planner->plan({fieldstar::centreOf(s.start), fieldstar::centreOf(s.goal)});
    fieldstar::io::RunInfo info;
    info.scenario = q.scenario;
    info.width = s.grid.width();
    info.height = s.grid.height();
    info.start = s.start;
    info.goal = s.goal;
    info.algorithm = q.algo;
    info.config = s.config;
    info.grid = &world.grid();
    const json mine = json::parse(fieldstar::io::planJson(info, result).dump());

    CHECK(cli.size() == mine.size());
    for (auto it = mine.begin(); it != mine.end(); ++it) {
      INFO("field " << it.key());
      REQUIRE(cli.contains(it.key()));
      if (it.key() == "time_ms" || it.key() == "field_ms") continue;
      CHECK(cli[it.key()] == *it);
    }
    // The contract's event fields (docs/embedding.md): type, at, iteration, value, algo; a
    // handoff and a border carry the other end as the point `to`.
    for (const json& e : cli["events"]) {
      for (const char* key : {"type", "at", "iteration", "value", "algo", "planner"}) CHECK(e.contains(key));
      if (e["type"] == "handoff" || e["type"] == "border") requirePoint(e["to"]);
    }
  }
}

TEST_CASE("plan JSON has raw_length: the hybrid's length before shortening", "[cli]") {
  const json robust = planJson("--scenario case2", 0);
  REQUIRE(robust.contains("raw_length"));
  CHECK(robust["raw_length"].get<double>() > robust["length"].get<double>());
  CHECK(countType(robust["events"], "shortened") == 1);
  const json paper = planJson("--scenario case2 --mode paper", 0);
  CHECK(paper["raw_length"].get<double>() == paper["length"].get<double>());  // paper mode does not shorten
  CHECK(countType(paper["events"], "shortened") == 0);
  const json off = planJson("--scenario case2 --shorten false --length-bound 1000000", 0);
  CHECK(off["length"].get<double>() == Approx(robust["raw_length"].get<double>()));
}

TEST_CASE("bench --suite movingai: per map queries, reached, time and length ratios", "[cli]") {
  const Run r = run("bench --suite movingai --queries 2 --repeat 1 --format json");
  INFO("stderr: " << r.err);
  REQUIRE(r.code == 0);
  const json b = json::parse(r.out);
  CHECK(b["suite"] == "movingai");
  std::set<std::string> maps;
  for (const json& m : b["maps"]) {
    maps.insert(m["map"].get<std::string>());
    CHECK(m["queries"].get<int>() == 2);
    CHECK(m["hybrid_reached"] == m["astar_reached"]);
    for (const char* key : {"astar_ms", "hybrid_ms", "time_ratio", "expansion_ratio", "mean_length_ratio", "worst_length_ratio",
                            "field_ms", "seeded_queries"})
      CHECK(m.contains(key));
    // The hybrid's work bound (hedge ratio 2) and length bound (1.15) hold on every query.
    CHECK(m["worst_expansion_ratio"].get<double>() <= 1.5);
    CHECK(m["worst_length_ratio"].get<double>() <= 1.15 + 1e-6);
  }
  CHECK(maps.count("64room_000") == 1);       // a map with a .scen
  CHECK(maps.count("maze-128-128-10") == 1);  // a map with seeded queries
  CHECK(b["total"]["queries"].get<int>() == 2 * int(b["maps"].size()));
  // A folder holding the bundled maps again adds none of them twice.
  const Run again = run("bench --suite movingai --queries 1 --repeat 1 --format json --maps " + quote(kAssets + "/maps"));
  REQUIRE(again.code == 0);
  CHECK(json::parse(again.out)["maps"].size() == b["maps"].size());
  requireUsageError("bench --suite moving", {"--suite", "moving"});
  requireUsageError("bench --suite movingai --maps /nonexistent-folder", {"--maps", "/nonexistent-folder"});
  requireUsageError("bench --suite movingai --no-bundled", {"no maps"});
}

// ---------------------------------------------------------------------------------------------
// simulate: the robot among moving obstacles.

namespace {

/// The `simulate` JSON contract.
void checkSimulateJson(const json& j) {
  for (const char* key : {"status", "time", "trajectory", "replans", "min_clearance", "length", "events"})
    REQUIRE(j.contains(key));
  const std::set<std::string> statuses = {"reached", "collision", "timeout", "no_path"};
  CHECK(statuses.count(j["status"].get<std::string>()) == 1);
  REQUIRE(j["trajectory"].is_array());
  REQUIRE(j["trajectory"].size() >= 1);
  CHECK(j["trajectory"][0][0].get<double>() == 0.0);
  double last = -1.0;
  for (const json& p : j["trajectory"]) {
    REQUIRE(p.size() == 3);
    CHECK(p[0].get<double>() > last);
    last = p[0].get<double>();
  }
  CHECK(last == Approx(j["time"].get<double>()));
  int replanEvents = 0;
  for (const json& e : j["events"]) {
    REQUIRE(e.contains("type"));
    if (e["type"] == "replan") {
      ++replanEvents;
      const std::set<std::string> reasons = {"blocked", "local_minimum", "goal_moved", "retry"};
      CHECK(reasons.count(e["reason"].get<std::string>()) == 1);
    }
  }
  CHECK(replanEvents == j["replans"].get<int>());
  // The clearances, the margin, the plans' cost and what the robot knew of the discs.
  for (const char* key : {"min_disc_clearance", "min_static_clearance"}) {
    REQUIRE(j.contains(key));
    CHECK((j[key].is_null() || j[key].get<double>() >= j["min_clearance"].get<double>() - 1e-4));
  }
  REQUIRE(j.contains("time_below_margin"));
  CHECK(j["time_below_margin"].get<double>() >= 0.0);
  CHECK(j["time_below_margin"].get<double>() <= 1.0);
  for (const char* key : {"plan_ms", "plan_expansions", "replan_ms", "replan_expansions", "incremental_replans",
                          "prediction_horizon", "safety_margin"}) {
    REQUIRE(j.contains(key));
    CHECK(j[key].get<double>() >= 0.0);
  }
  CHECK(j["incremental_replans"].get<int>() <= j["replans"].get<int>());
  const std::set<std::string> predictions = {"velocity", "none", "exact"};
  CHECK(predictions.count(j["predict"].get<std::string>()) == 1);
}

std::string corridorScenario(const std::string& robot, const std::string& moving) {
  return R"({"name": "dead end", "map": {"width": 30, "height": 3, "obstacles": [{"rect": [0, 0, 29, 0]}, {"rect": [0, 2, 29, 2]}]},
  "start": [3, 1], "goal": [28, 1],
  "robot": )" +
         robot + R"(,
  "moving": )" +
         moving + "}\n";
}

}  // namespace

TEST_CASE("simulate on every dynamic built-in scenario reaches the goal without collision, exit 0", "[cli][simulate]") {
  for (const char* name : {"moving_corridor", "moving_door", "moving_crowd", "moving_hall"}) {
    INFO(name);
    const Run r = run(std::string("simulate --scenario ") + name);
    INFO(r.err);
    REQUIRE(r.code == 0);
    const json j = json::parse(r.out);
    checkSimulateJson(j);
    CHECK(j["status"] == "reached");
    CHECK(j["min_clearance"].get<double>() >= 0.0);
    CHECK(j["length"].get<double>() > 0.0);
    CHECK(j["algo"] == "hybrid");
    // The robot moves at most speed * dt (4 * 0.05) per tick.
    const json& tr = j["trajectory"];
    for (std::size_t k = 1; k < tr.size(); ++k)
      CHECK(std::hypot(tr[k][1].get<double>() - tr[k - 1][1].get<double>(),
                       tr[k][2].get<double>() - tr[k - 1][2].get<double>()) <= 0.2 + 1e-3);
  }
  // The corridor's discs cross the route: the hybrid replans, and says why.
  const json j = json::parse(run("simulate --scenario moving_corridor").out);
  CHECK(j["replans"].get<int>() >= 1);
}

TEST_CASE("simulate: collision and timeout exit 1, and the flags reach the run", "[cli][simulate]") {
  // A corridor one cell wide and a faster disc sweeping it: the robot cannot get by.
  const std::string file = tmpPath("dead_end.json");
  writeText(file,
            corridorScenario(R"({"radius": 0, "speed": 4})", R"([{"radius": 0.75, "path": [[27, 1], [0, 1]], "speed": 10}])"));
  const Run c = run("simulate --algo astar --scenario " + quote(file));
  INFO(c.err);
  CHECK(c.code == 1);
  const json cj = json::parse(c.out);
  checkSimulateJson(cj);
  CHECK(cj["status"] == "collision");
  CHECK(cj["min_clearance"].get<double>() < 0.0);
  // No time to get there: timeout; --dt sets the tick.
  const Run t = run("simulate --scenario moving_crowd --max-time 1 --dt 0.1");
  CHECK(t.code == 1);
  const json tj = json::parse(t.out);
  checkSimulateJson(tj);
  CHECK(tj["status"] == "timeout");
  CHECK(tj["time"].get<double>() == Approx(1.0));
  CHECK(tj["trajectory"].size() == 11);
  // A planner flag reaches the planner: A* with 4-connectivity.
  const json a = json::parse(run("simulate --scenario moving_crowd --algo astar --connectivity 4").out);
  CHECK(a["connectivity"] == 4);
  CHECK(a["algo"] == "astar");
  // A robot too wide for the one-cell corridor: no_path, exit 1.
  const std::string wide = tmpPath("wide.json");
  writeText(wide, corridorScenario(R"({"radius": 0.5})", "[]"));
  const Run n = run("simulate --scenario " + quote(wide));
  CHECK(n.code == 1);
  CHECK(json::parse(n.out)["status"] == "no_path");
}

TEST_CASE("simulate: prediction, safety margin and incremental replans reach the run", "[cli][simulate]") {
  // The default: the discs' velocities, the margin kept on the built-in scenes.
  const json v = json::parse(run("simulate --scenario moving_door").out);
  CHECK(v["predict"] == "velocity");
  CHECK(v["safety_margin"] == 0.5);
  CHECK(v["prediction_horizon"] == 1.0);
  CHECK(v["min_clearance"].get<double>() >= 0.5);
  // The flags are the parameter table's rows.
  const json m = json::parse(run("simulate --scenario moving_door --safety-margin 1 --prediction-horizon 2").out);
  CHECK(m["safety_margin"] == 1.0);
  CHECK(m["prediction_horizon"] == 2.0);
  // A* replans repair the last search (D* Lite) unless told not to.
  const json a = json::parse(run("simulate --scenario moving_door --algo astar").out);
  REQUIRE(a["replans"].get<int>() >= 1);
  CHECK(a["incremental_replans"] == a["replans"]);
  const json f = json::parse(run("simulate --scenario moving_door --algo astar --incremental-replan false").out);
  CHECK(f["incremental_replans"] == 0);
  // The door shut: a fresh A* explores the robot's side to find no way; the repair does not.
  CHECK(a["replan_expansions"].get<double>() <= 0.25 * f["replan_expansions"].get<double>());
  // The space-time reference knows the polylines: it never replans and keeps the margin here.
  const Run e = run("simulate --scenario moving_door --predict exact");
  INFO(e.err);
  REQUIRE(e.code == 0);
  const json ej = json::parse(e.out);
  checkSimulateJson(ej);
  CHECK(ej["predict"] == "exact");
  CHECK(ej["replans"] == 0);
  CHECK(ej["min_disc_clearance"].get<double>() >= 0.5);
  requireUsageError("simulate --scenario moving_door --predict sometimes", {"predict", "sometimes"});
  requireUsageError("simulate --scenario moving_door --safety-margin -1", {"safety-margin", "-1"});
}

TEST_CASE("bench --suite dynamic gives the table's rows for the hard scenes and the built-in ones", "[cli][simulate][bench]") {
  const Run r = run("bench --suite dynamic --queries 2 --format json");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const json j = json::parse(r.out);
  CHECK(j["suite"] == "dynamic");
  CHECK(j["scenes"] == 2);
  REQUIRE(j["hard"].size() == 7);  // hybrid, A*, APF with and without prediction, and the reference
  for (const json& row : j["hard"]) {
    CHECK(row["runs"] == 2);
    CHECK(row["reached"].get<int>() + row["collisions"].get<int>() + row["timeouts"].get<int>() + row["no_path"].get<int>() == 2);
  }
  CHECK(j["hard"][6]["variant"] == "reference exact");
  for (const char* name : {"moving_corridor", "moving_crowd", "moving_door", "moving_hall"}) CHECK(j["built_in"].contains(name));
  const json& astar = j["built_in"]["moving_door"][1];
  CHECK(astar["variant"] == "astar velocity");
  CHECK(astar.contains("replan_expansion_ratio"));
  const Run t = run("bench --suite dynamic --queries 1 --no-bundled");
  REQUIRE(t.code == 0);
  CHECK(t.out.find("reference exact") != std::string::npos);
  CHECK(t.out.find("moving_door") == std::string::npos);
}

TEST_CASE("simulate text and svg formats", "[cli][simulate]") {
  const Run t = run("simulate --scenario moving_door --format text");
  REQUIRE(t.code == 0);
  CHECK(t.out.find("status        reached") != std::string::npos);
  CHECK(t.out.find("replans") != std::string::npos);
  const Run s = run("simulate --scenario moving_corridor --format svg");
  REQUIRE(s.code == 0);
  CHECK(fieldstar::test::xmlWellFormednessError(s.out) == "");
  CHECK(s.out.find("id=\"tracks\"") != std::string::npos);
  CHECK(s.out.find("id=\"trajectory\"") != std::string::npos);
}

TEST_CASE("simulate: bad input exits 2 with a message naming it", "[cli][simulate]") {
  requireUsageError("simulate --scenario moving_crowd --dt 0", {"--dt", "0"});
  requireUsageError("simulate --scenario moving_crowd --dt abc", {"--dt", "abc"});
  requireUsageError("simulate --scenario moving_crowd --max-time -3", {"--max-time", "-3"});
  requireUsageError("simulate --scenario moving_crowd --dt 1e-9", {"ticks"});
  requireUsageError("simulate --scenario moving_crowd --format png", {"--format", "png"});
  requireUsageError("simulate --scenario no_such_scenario", {"unknown scenario"});
  requireUsageError("simulate", {"--scenario"});
  requireUsageError("simulate --scenario moving_crowd --repulsive-gain -1", {"repulsive-gain"});
  const std::string file = tmpPath("bad_robot.json");
  writeText(file, corridorScenario(R"({"radius": -1})", "[]"));
  requireUsageError("simulate --scenario " + quote(file), {"bad_robot.json:3", "robot.radius", "-1"});
  const std::string disc = tmpPath("bad_disc.json");
  writeText(disc, corridorScenario("{}", R"([{"path": [[1, "x"]]}])"));
  requireUsageError("simulate --scenario " + quote(disc), {"bad_disc.json:4", "moving[0].path[0][1]", "\"x\""});
}

TEST_CASE("plan --costs: the JSON cost beside the length, A* around dear terrain, bad cost maps exit 2", "[cli][costs]") {
  // A 20x9 open map; the cost map makes the column band x = 8..11 cost 5 except the top row.
  std::string map = "P2\n20 9\n255\n", costs = "P2\n20 9\n255\n";
  for (int y = 0; y < 9; ++y) {
    for (int x = 0; x < 20; ++x) {
      map += "255 ";
      costs += (x >= 8 && x <= 11 && y > 0) ? "51 " : "255 ";
    }
    map += "\n";
    costs += "\n";
  }
  const std::string mapPath = tmpPath("open.pgm"), costPath = tmpPath("band.pgm");
  writeText(mapPath, map);
  writeText(costPath, costs);
  const std::string base = "--algo astar --map " + quote(mapPath) + " --start 0,8 --goal 19,8";
  const json plain = planJson(base, 0);
  CHECK(plain["cost"].get<double>() == Approx(plain["length"].get<double>()));
  const json costed = planJson(base + " --costs " + quote(costPath), 0);
  const double cost = costed["cost"].get<double>(), length = costed["length"].get<double>();
  CHECK(length > plain["length"].get<double>());  // the detour over the cheap top row
  CHECK(cost < 5.0 * plain["length"].get<double>());
  CHECK(cost == Approx(length));  // the top row is all open ground
  bool viaTop = false;
  for (const json& p : costed["path"]) viaTop = viaTop || (p[0].get<double>() == 10.0 && p[1].get<double>() == 0.0);
  CHECK(viaTop);
  // Inflation flags come from the parameter table.
  const json inflated = planJson(base + " --inflation-radius 3 --cost-scaling 0.5 --max-cost 10", 0);
  CHECK(inflated["cost"].get<double>() > inflated["length"].get<double>());

  requireUsageError("plan " + base + " --costs " + quote(tmpPath("missing.pgm")), {"missing.pgm"});
  const std::string small = tmpPath("small.pgm");
  writeText(small, "P2\n2 2\n255\n255 255 255 255\n");
  requireUsageError("plan " + base + " --costs " + quote(small), {"--costs", "small.pgm", "2x2", "20x9"});
  const std::string broken = tmpPath("broken.pgm");
  std::string bad = "P2\n20 9\n255\n";
  for (int k = 0; k < 180; ++k) bad += k == 42 ? "x\n" : "255\n";
  writeText(broken, bad);
  requireUsageError("plan " + base + " --costs " + quote(broken), {"broken.pgm:46", "'x'"});
  requireUsageError("plan " + base + " --max-cost 0.5", {"max-cost", "0.5"});
}

// The robot radius: every command takes --radius; the JSON says the radius and the path's clearance.
TEST_CASE("plan --radius keeps the path that far from every obstacle, clearance and radius in the JSON", "[cli][radius]") {
  for (const std::string algo : {"astar", "jps", "theta", "hybrid"}) {
    INFO(algo);
    const json point = planJson("--scenario case2 --algo " + algo, 0);
    REQUIRE(point["radius"].get<double>() == 0.0);
    REQUIRE(point["clearance"].is_number());
    const json disc = planJson("--scenario case2 --algo " + algo + " --radius 1.5", 0);
    REQUIRE(disc["radius"].get<double>() == 1.5);
    CHECK(disc["clearance"].get<double>() >= 1.5 - 1e-6);
    CHECK(disc["clearance"].get<double>() > point["clearance"].get<double>());  // the point's path hugs a wall
    CHECK(disc["length"].get<double>() >= point["length"].get<double>() - 1e-9);
  }
  // A start closer than the radius to a wall: invalid_start, exit 2, and the message says why.
  const std::string arena = quote(kAssets + "/maps/arena.map");
  const Run near = run("plan --map " + arena + " --start 3,3 --goal 40,40 --algo astar --radius 3");
  INFO(near.err);
  CHECK(near.code == 2);
  CHECK(near.err.find("invalid_start") != std::string::npos);
  CHECK(near.err.find("closer than the robot radius 3") != std::string::npos);
  requireUsageError("plan --scenario case2 --radius -1", {"--radius", "-1"});
}

TEST_CASE("batch, bench and simulate take --radius", "[cli][radius]") {
  const std::string map = quote(kAssets + "/maps/64room_000.map"), scen = quote(kAssets + "/maps/64room_000.map.scen");
  const Run b = run("batch --map " + map + " --scen " + scen + " --limit 20 --format json --radius 1");
  INFO(b.err);
  REQUIRE((b.code == 0 || b.code == 1));  // 1: some queries start or end too near a wall for the disc
  int rows = 0, reached = 0;
  for (const std::string& line : lines(b.out)) {
    const json j = json::parse(line);
    if (j.contains("summary")) {
      CHECK(j["radius"].get<double>() == 1.0);
      continue;
    }
    ++rows;
    if (j["status"] == "reached") {
      ++reached;
      CHECK(j["clearance"].get<double>() >= 1.0 - 1e-6);
    } else {
      CHECK((j["status"] == "invalid_start" || j["status"] == "invalid_goal"));
    }
  }
  CHECK(rows == 20);
  CHECK(reached >= 10);
  const Run bench = run("bench --scenario case2 --radius 1 --repeat 1");
  INFO(bench.err);
  CHECK(bench.code == 0);
  const json sim = json::parse(run("simulate --scenario moving_corridor --radius 1.25").out);
  CHECK(sim["robot"]["radius"].get<double>() == 1.25);
  const json defaults = json::parse(run("simulate --scenario moving_corridor").out);
  CHECK(defaults["robot"]["radius"].get<double>() == 0.5);  // the scenario's robot
}
