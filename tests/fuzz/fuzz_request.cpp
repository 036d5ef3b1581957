// The C++ side of the page's plan() and load() requests (web/app/app_api.cpp: the options of a
// request reach parseOptionsJson, then resolveRequest, then a planner), as the JS API and the
// embed's postMessage handler hand them over: the input is the options object's JSON text.
//   - only std::exception escapes, with a bounded message (the page answers {error: message});
//   - a resolved request has its start and goal on free cells of a map within the page's budget,
//     parameters that validate and a known algorithm;
//   - on a map of at most kPlanCells cells the planner runs as plan() runs it (budgeted steps, the
//     page's memory budget), for at most kMaxSteps steps: a reached path is valid.
// What is not given comes from a fixed 24 x 16 scene (a wall with a gap, a cost patch), as
// plan() takes it from the scene on screen.
#include "fuzz_app.hpp"

#include "fieldstar/fieldstar.hpp"

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>

using namespace fieldstar;
using namespace fieldstar::app;

namespace {

constexpr std::uint64_t kPlanCells = 1u << 14;
constexpr std::int64_t kStepBudget = 1 << 10;  // plan() takes 16384; smaller keeps inputs cheap
constexpr int kMaxSteps = 40;

Scene currentScene() {
  Scene s;
  s.id = "custom";
  s.description = "the fuzz target's scene";
  s.grid = OccupancyGrid(24, 16);
  s.grid.fillRect(11, 0, 12, 11);
  s.start = Cell{2, 8};
  s.goal = Cell{21, 3};
  CostMap costs(24, 16);
  for (int y = 12; y < 16; ++y)
    for (int x = 4; x < 10; ++x) costs.setCost(costs.index(x, y), 5.0);
  s.costs = std::move(costs);
  return s;
}

void run(const Request& req) {
  World world(req.scene.grid, req.scene.config.field);
  world.setMemoryLimitMB(kPageMemoryLimitMB);
  if (!req.scene.costs.empty()) world.setCosts(req.scene.costs);
  std::unique_ptr<Planner> planner;
  try {
    planner = makePlanner(req.algorithm, world, req.scene.config);
  } catch (const MemoryLimitError& e) {
    fsfuzz::checkMessage(messageLine(e.what()), "makePlanner");
    return;
  }
  const Query q{centreOf(req.scene.start), centreOf(req.scene.goal)};
  planner->reset(q);
  for (int k = 0; k < kMaxSteps && !planner->finished(); ++k) planner->step(kStepBudget);
  const PlanResult& r = planner->result();
  if (r.status == Status::Reached) {
    const PathCheck c = validatePath(world.grid(), r.path, q.start, q.goal);
    if (!c.valid) {
      std::fprintf(stderr, "%s reached with an invalid path: %s\n", std::string(algorithmName(req.algorithm)).c_str(),
                   c.problem.c_str());
      std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Scene current = currentScene();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Request req;
  try {
    const AppOptions o = parseOptionsJson(text);
    fsfuzz::checkOptions(o, "parseOptionsJson");
    req = resolveRequest(o, &current, Algorithm::Hybrid);
  } catch (const std::exception& e) {  // invalid_argument, io::ReadError, runtime_error: the page's {error}
    // The page answers messageLine(what()); the raw text must say something, and not at length.
    const std::string raw = e.what();
    if (raw.empty() || raw.size() > 4 * fieldstar::app::kMaxMessageBytes) {
      std::fprintf(stderr, "request: a refusal of %zu bytes: %.200s\n", raw.size(), raw.c_str());
      std::abort();
    }
    fsfuzz::checkMessage(messageLine(raw), "request");
    return 0;
  }
  // From here on the request is accepted: nothing may throw.
  const OccupancyGrid& g = req.scene.grid;
  if (!g.free(req.scene.start) || !g.free(req.scene.goal)) fsfuzz::fail("resolveRequest: start or goal not free");
  if (double(g.cellCount()) * pageReadLimits().memoryBytesPerCell > kPageMemoryLimitMB * 1024.0 * 1024.0)
    fsfuzz::fail("resolveRequest: a map over the page's budget");
  if (!req.scene.costs.empty() && (req.scene.costs.width() != g.width() || req.scene.costs.height() != g.height()))
    fsfuzz::fail("resolveRequest: costs of another size than the map");
  fsfuzz::expectNoException("an accepted request", [&] {
    validate(req.scene.config);
    if (g.cellCount() <= kPlanCells) run(req);
  });
  return 0;
}
