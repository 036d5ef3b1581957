// fieldstar demo: scenes (map + query + configuration) from scenarios, maps and options.
#include "scene.hpp"

#include "algorithms.hpp"
#include "permalink.hpp"

#include "fieldstar/assets.hpp"
#include "fieldstar/io/movingai.hpp"
#include "fieldstar/io/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

namespace fieldstar::app {

bool pickEndpoints(const OccupancyGrid& grid, Cell& start, Cell& goal) {
  const int w = grid.width(), h = grid.height();
  if (w <= 0 || h <= 0) return false;
  std::vector<int> label(grid.cellCount(), -1);
  std::vector<int> queue;
  queue.reserve(grid.cellCount());
  int best = -1;
  std::size_t bestSize = 0;
  int next = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = grid.index(x, y);
      if (grid.blocked(x, y) || label[i] >= 0) continue;
      queue.clear();
      queue.push_back(int(i));
      label[i] = next;
      for (std::size_t q = 0; q < queue.size(); ++q) {
        const int cx = queue[q] % w, cy = queue[q] / w;
        const int nx[4] = {cx + 1, cx - 1, cx, cx};
        const int ny[4] = {cy, cy, cy + 1, cy - 1};
        for (int k = 0; k < 4; ++k) {
          if (grid.blocked(nx[k], ny[k])) continue;
          const std::size_t j = grid.index(nx[k], ny[k]);
          if (label[j] >= 0) continue;
          label[j] = next;
          queue.push_back(int(j));
        }
      }
      if (queue.size() > bestSize) {
        bestSize = queue.size();
        best = next;
      }
      ++next;
    }
  }
  if (best < 0 || bestSize < 2) return false;
  double bestStart = std::numeric_limits<double>::max(), bestGoal = bestStart;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (label[grid.index(x, y)] != best) continue;
      const double ds = double(x) * x + double(y) * y;
      const double dg = double(w - 1 - x) * (w - 1 - x) + double(h - 1 - y) * (h - 1 - y);
      if (ds < bestStart) {
        bestStart = ds;
        start = Cell{x, y};
      }
      if (dg < bestGoal) {
        bestGoal = dg;
        goal = Cell{x, y};
      }
    }
  }
  return start != goal;
}

namespace {

Scene sceneFromMap(const std::string& id, OccupancyGrid grid, const std::string& description) {
  Scene s;
  s.id = id;
  s.description = description;
  s.grid = std::move(grid);
  if (!pickEndpoints(s.grid, s.start, s.goal)) throw std::runtime_error(id + ": the map has no two connected free cells");
  return s;
}

Scene fallbackScene() {
  Scene s;
  s.id = "empty";
  s.description = "an empty 64 x 64 map (no built-in scenario could be loaded)";
  s.grid = OccupancyGrid(64, 64);
  s.start = Cell{4, 4};
  s.goal = Cell{59, 59};
  return s;
}

std::string cellText(Cell c) { return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")"; }

}  // namespace

io::RunInfo runInfoOf(const Scene& scene, Algorithm algorithm) {
  io::RunInfo info;
  info.scenario = scene.id;
  info.width = scene.grid.width();
  info.height = scene.grid.height();
  info.start = scene.start;
  info.goal = scene.goal;
  info.algorithm = algorithm;
  info.config = scene.config;
  return info;
}

Scene loadScene(const std::string& rawId) {
  const std::string id = resolveScenarioId(rawId);
  if (id.empty()) throw std::runtime_error("unknown scenario '" + rawId + "'");
  if (id.rfind("map:", 0) == 0) {
    const std::string path = "maps/" + id.substr(4) + ".map";
    const auto text = assets::find(path);
    if (!text) throw std::runtime_error("no bundled map " + path);
    return sceneFromMap(id, io::parseMovingAiMap(*text, path), "Moving AI benchmark map " + path);
  }
  io::Scenario sc = assets::loadScenario(id);
  Scene s;
  s.id = id;
  s.description = sc.description;
  s.grid = std::move(sc.grid);
  s.start = sc.start;
  s.goal = sc.goal;
  s.config = sc.config;
  s.expectedMinMinima = sc.expected.hybridMinLocalMinima;
  s.robot = sc.robot;
  s.moving = std::move(sc.moving);
  // The CLI's World::setCosts: the cost map's walls are obstacles of the map.
  if (!sc.costs.empty()) blockWalls(s.grid, sc.costs);
  s.costs = std::move(sc.costs);
  return s;
}

CostMap terrainOrNone(CostMap costs) {
  for (const double c : costs.costCells())
    if (c != 1.0) return costs;
  return CostMap();
}

CostMap costMapFromRuns(const CostRuns& r, int width, int height) {
  if (r.width != width || r.height != height)
    throw std::invalid_argument("permalink: its costs are for a " + std::to_string(r.width) + "x" + std::to_string(r.height) +
                                " map, this map is " + std::to_string(width) + "x" + std::to_string(height));
  CostMap costs(width, height);
  const std::uint64_t cells = costs.cellCount();
  std::uint64_t at = 0;
  for (const auto& [count, raw] : r.runs) {
    if (count > cells - at)
      throw std::invalid_argument("permalink: costs run past the map's " + std::to_string(cells) + " cells");
    for (std::uint64_t i = at; i < at + count; ++i) {
      if (raw == 0) costs.setWall(std::size_t(i));
      else costs.setCost(std::size_t(i), std::max(CostMap::kMinCost, double(raw) / double(CostMap::kScale)));
    }
    at += count;
  }
  if (at != cells)
    throw std::invalid_argument("permalink: costs cover " + std::to_string(at) + " of the map's " + std::to_string(cells) +
                                " cells");
  return costs;
}

void applyCostOptions(Scene& scene, const AppOptions& o) {
  if (!o.costs && !o.costRuns) return;
  const int w = scene.grid.width(), h = scene.grid.height();
  CostMap costs = o.costs ? io::parseCosts(*o.costs, w, h, "costs", assets::resolver(), pageReadLimits())
                          : costMapFromRuns(*o.costRuns, w, h);
  blockWalls(scene.grid, costs);
  scene.costs = terrainOrNone(std::move(costs));
}

void applyParameters(PlannerConfig& config, const AppOptions& o) {
  std::vector<std::pair<std::string, std::string>> settings = o.parameters;
  if (!o.mode.empty()) settings.insert(settings.begin(), {"mode", o.mode});
  setParametersText(config, settings);
  validate(config);
}

Scene startupScene(const AppOptions& o, std::vector<std::string>& notices) {
  Scene scene;
  bool loaded = false;
  if (o.gridDiff && o.gridDiff->fromEmpty) {
    // A permalink of a map given to the API: an all-free map with its cells flipped.
    scene.id = "custom";
    scene.description = "map from a permalink";
    scene.grid = OccupancyGrid(o.gridDiff->width, o.gridDiff->height);
    try {
      applyGridDiff(scene.grid, *o.gridDiff);
      if (!pickEndpoints(scene.grid, scene.start, scene.goal))
        throw std::invalid_argument("permalink: the map has no two connected free cells");
      loaded = true;
    } catch (const std::exception& e) {
      notices.push_back(std::string(e.what()) + ", showing case2");
    }
  } else {
    try {
      scene = loadScene(o.scenario);
      loaded = true;
    } catch (const std::exception& e) {
      notices.push_back(std::string("could not load scenario: ") + e.what());
    }
    if (loaded && o.gridDiff) {
      OccupancyGrid edited = scene.grid;
      try {
        applyGridDiff(edited, *o.gridDiff);
        scene.grid = std::move(edited);
      } catch (const std::exception& e) {
        notices.push_back(std::string(e.what()) + ", showing the map unedited");
      }
    }
  }
  if (!loaded) {
    try {
      scene = loadScene("case2");
    } catch (const std::exception&) {
      scene = fallbackScene();
    }
  }
  try {
    Scene costed = scene;
    applyCostOptions(costed, o);
    scene = std::move(costed);
  } catch (const std::exception& e) {
    notices.push_back(std::string(e.what()) + ", using the scenario's costs");
  }
  PlannerConfig config = scene.config;
  try {
    applyParameters(config, o);
    scene.config = config;
  } catch (const std::exception& e) {
    notices.push_back(std::string(e.what()) + ", using the scenario's parameters");
  }
  auto end = [&](const std::optional<Cell>& given, Cell& cell, const char* what) {
    if (!given) return;
    if (scene.grid.free(*given)) {
      cell = *given;
    } else {
      notices.push_back(std::string(what) + " " + cellText(*given) + " is outside the map or on an obstacle, using " +
                        cellText(cell));
    }
  };
  end(o.start, scene.start, "start");
  end(o.goal, scene.goal, "goal");
  return scene;
}

io::ReadLimits pageReadLimits() {
  io::ReadLimits limits;
  limits.memoryLimitMB = kPageMemoryLimitMB;
  limits.memoryBytesPerCell = memoryBytesPerCell(Algorithm::Hybrid) + kPageBytesPerCell;
  return limits;
}

MemoryEstimate pageOwnMemory(long long width, long long height) {
  MemoryEstimate e;
  e.grid = std::uint64_t(std::max(0.0, double(width) * double(height) * kPageBytesPerCell));
  return e;
}

void requirePageMemory(const MemoryEstimate& more, std::uint64_t heldBytes, const std::string& what) {
  const double heldMB = double(heldBytes) / double(1u << 20);
  const double leftMB = std::max(1.0, std::floor(kPageMemoryLimitMB - heldMB));
  char held[64];
  std::snprintf(held, sizeof held, " (the page holds %.0f MB of its %.0f MB)", std::ceil(heldMB), kPageMemoryLimitMB);
  requireMemory(more, leftMB, what + held);
}

Request resolveRequest(const AppOptions& o, const Scene* current, Algorithm currentAlgorithm) {
  Request r;
  if (o.has("scenario")) {
    r.scene = loadScene(o.scenario);
    r.sceneChanged = true;
  } else if (o.map) {
    const nlohmann::json& m = *o.map;
    if (m.is_string()) {
      r.scene =
          sceneFromMap("custom", io::parseMapFile(m.get<std::string>(), "options.map", pageReadLimits()), "map given to the API");
    } else {
      if (!o.start || !o.goal) throw std::invalid_argument("map: a map object needs start and goal");
      const nlohmann::json sc = {
          {"name", "custom"}, {"map", m}, {"start", {o.start->x, o.start->y}}, {"goal", {o.goal->x, o.goal->y}}};
      io::Scenario s = io::parseScenario(sc.dump(), "options", assets::resolver(), pageReadLimits());
      r.scene.id = "custom";
      r.scene.description = "map given to the API";
      r.scene.grid = std::move(s.grid);
      r.scene.start = s.start;
      r.scene.goal = s.goal;
    }
    r.sceneChanged = true;
  } else if (current != nullptr) {
    r.scene = *current;
  } else {
    r.scene = loadScene("case2");
    r.sceneChanged = true;
  }
  applyCostOptions(r.scene, o);
  if (o.start) r.scene.start = *o.start;
  if (o.goal) r.scene.goal = *o.goal;
  // The CLI's checks: both ends inside the map and on free cells (a planner would only say
  // "invalid_start"; the message names the cell and the map).
  const OccupancyGrid& g = r.scene.grid;
  for (const auto& [name, c] : {std::pair<const char*, Cell>{"start", r.scene.start}, {"goal", r.scene.goal}}) {
    const std::string at = std::string(name) + " (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
    if (!g.inBounds(c.x, c.y))
      throw std::invalid_argument(at + " is outside the " + std::to_string(g.width()) + "x" + std::to_string(g.height()) +
                                  " map");
    if (g.blocked(c.x, c.y)) throw std::invalid_argument(at + " is on an obstacle");
  }
  r.algorithm = r.sceneChanged ? Algorithm::Hybrid : currentAlgorithm;
  if (o.has("algo")) {
    const AlgorithmEntry* a = findAlgorithm(o.algo);
    if (a == nullptr) throw std::invalid_argument("unknown algo '" + o.algo + "' (" + algorithmList() + ")");
    r.algorithm = a->algorithm;
  }
  applyParameters(r.scene.config, o);
  return r;
}

}  // namespace fieldstar::app
