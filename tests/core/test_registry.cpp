// The planner registry (fieldstar/registry.hpp): every name, label, estimate and factory comes
// from its rows, a planner registered at run time joins them all, and docs/embedding.md lists
// the planners the registry offers. Its own executable: the test planner registered here must
// not join the other tests' "every planner" loops (and the tests before it here run before it
// registers: Catch runs them in file order).
#include "fieldstar/fieldstar.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace fieldstar;

namespace {

/// An unused Algorithm value for the test planner.
constexpr Algorithm kStraight = Algorithm(200);

/// The trivial planner: the straight line from start to goal, in one step (obstacles ignored).
class StraightLinePlanner : public Planner {
 public:
  explicit StraightLinePlanner(const OccupancyGrid& grid) : Planner(grid, kStraight) {}

 protected:
  void start(const Query&) override {}
  void advance(std::int64_t) override {
    result_.path = {query_.start, query_.goal};
    result_.segments = {Segment{kStraight, 0, 1}};
    ++result_.iterations;
    finish(Status::Reached, "straight line");
  }
};

std::unique_ptr<Planner> makeStraight(const World& world, const PlannerConfig&) {
  return std::make_unique<StraightLinePlanner>(world.planningGrid());
}

void registerStraight() {
  if (findPlanner(kStraight) != nullptr) return;
  PlannerInfo row{kStraight, "straight", "straight line", "straight",   Color{1, 2, 3, 255}, false,
                  false,     true,       PlannerMemory{}, &makeStraight};
  row.memory.historyBytesPerStep = 16.0;
  row.memory.historyRuns = 1.0;
  registerPlanner(row);
}

}  // namespace

TEST_CASE("the registry names every built-in planner once, in a fixed order", "[registry]") {
  std::vector<std::string> ids;
  std::set<int> values;
  for (const PlannerInfo& p : planners()) {
    ids.emplace_back(p.id);
    values.insert(int(p.algorithm));
    CHECK(algorithmName(p.algorithm) == p.id);
    CHECK(parseAlgorithm(p.id) == p.algorithm);
    CHECK(findPlanner(p.algorithm) == &p);
    CHECK(!p.label.empty());
    CHECK(p.make != nullptr);
  }
  CHECK(ids == std::vector<std::string>{"astar", "jps", "theta", "apf", "modified-apf", "modified-astar", "hybrid"});
  CHECK(values.size() == ids.size());
  CHECK(segmentName(Algorithm::ModifiedApf) == "apf");
  CHECK(segmentName(Algorithm::ModifiedAStar) == "astar");
  CHECK(plannerIdList() == "astar, jps, theta, apf, modified-apf, hybrid");  // modified-astar is internal
  CHECK(!parseAlgorithm("straight").has_value());
  CHECK(!parseAlgorithm("A*").has_value());
}

TEST_CASE("docs/embedding.md's algo row lists the registry's planners", "[registry][docs]") {
  std::ifstream in(std::string(FIELDSTAR_SOURCE_DIR) + "/docs/embedding.md");
  REQUIRE(in.good());
  std::string line, row;
  while (std::getline(in, line))
    if (line.rfind("| `algo` |", 0) == 0) row = line;
  REQUIRE(!row.empty());
  // The second column up to the first "(": the ids in backticks.
  const std::string values = row.substr(10, row.find('(') - 10);
  std::vector<std::string> documented;
  const std::regex id("`([a-z-]+)`");
  for (auto it = std::sregex_iterator(values.begin(), values.end(), id); it != std::sregex_iterator(); ++it)
    documented.push_back((*it)[1]);
  std::vector<std::string> listed;
  for (const PlannerInfo& p : planners())
    if (p.listed) listed.emplace_back(p.id);
  CHECK(documented == listed);
}

TEST_CASE("registerPlanner refuses a taken id or Algorithm value and a row without a factory", "[registry]") {
  PlannerInfo row{Algorithm(201), "astar", "x", "x", Color{}, false, false, true, PlannerMemory{}, &makeStraight};
  CHECK_THROWS_AS(registerPlanner(row), std::invalid_argument);
  row.id = "another";
  row.algorithm = Algorithm::Jps;
  CHECK_THROWS_AS(registerPlanner(row), std::invalid_argument);
  row.algorithm = Algorithm(201);
  row.make = nullptr;
  CHECK_THROWS_AS(registerPlanner(row), std::invalid_argument);
  row.id = "";
  CHECK_THROWS_AS(registerPlanner(row), std::invalid_argument);
  CHECK(findPlanner(Algorithm(201)) == nullptr);
}

TEST_CASE("a planner registered at run time is named, parsed, estimated and made like the others", "[registry]") {
  const std::size_t before = planners().size();
  registerStraight();
  REQUIRE(planners().size() == before + 1);
  CHECK(planners().back().id == "straight");
  CHECK(parseAlgorithm("straight") == kStraight);
  CHECK(algorithmName(kStraight) == "straight");
  CHECK(segmentName(kStraight) == "straight");
  CHECK(colorFor(kStraight).r == 1);
  CHECK(plannerIdList() == "astar, jps, theta, apf, modified-apf, hybrid, straight");
  // The estimate: the grid, no field, no search; the history the row gives per step.
  PlannerConfig config;
  config.apf.maxIterations = 98;
  const MemoryEstimate e = estimateMemory(kStraight, 100, 10, config);
  CHECK(e.grid == 1000);
  CHECK(e.field == 0);
  CHECK(e.search == 0);
  CHECK(e.history == 100 * 16);
  CHECK(memoryBytesPerCell(kStraight) == 1.0);
  OccupancyGrid grid(20, 10);
  World world(grid);
  const auto planner = makePlanner(kStraight, world, config);
  REQUIRE(planner != nullptr);
  CHECK(planner->algorithm() == kStraight);
  CHECK_FALSE(planner->inSearchPhase());
  CHECK_FALSE(planner->hasPhases());
  const PlanResult& r = planner->plan(Query{Vec2(1, 1), Vec2(15, 8)});
  CHECK(r.status == Status::Reached);
  CHECK(r.path.size() == 2);
  CHECK(r.length == Approx(std::hypot(14.0, 7.0)));
  CHECK_THROWS_AS(makePlanner(Algorithm(202), world, config), std::invalid_argument);
}
