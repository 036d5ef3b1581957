// fieldstar demo: scenes (map + query + configuration) and the JS API's request options.
#include "scene.hpp"

#include "options.hpp"

#include "fieldstar/assets.hpp"
#include "fieldstar/io/movingai.hpp"
#include "fieldstar/io/scenario.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace fieldstar::app {

using nlohmann::json;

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
      if (ds < bestStart) { bestStart = ds; start = Cell{x, y}; }
      if (dg < bestGoal) { bestGoal = dg; goal = Cell{x, y}; }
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
  if (!pickEndpoints(s.grid, s.start, s.goal))
    throw std::runtime_error(id + ": the map has no two connected free cells");
  return s;
}

Cell cellFromJson(const json& v, const char* what) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    throw std::invalid_argument(std::string(what) + ": " + v.dump() + " is not [x, y]");
  const double x = v[0].get<double>(), y = v[1].get<double>();
  if (!std::isfinite(x) || !std::isfinite(y) || std::abs(x) > 1e7 || std::abs(y) > 1e7)
    throw std::invalid_argument(std::string(what) + ": " + v.dump() + " is not a cell");
  return Cell{int(std::lround(x)), int(std::lround(y))};
}

std::string settingValue(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return v.dump();
}

}  // namespace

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
  return s;
}

void applySettings(PlannerConfig& config, const json& parameters) {
  if (!parameters.is_object()) throw std::invalid_argument("parameters: " + parameters.dump() + " is not an object");
  for (auto it = parameters.begin(); it != parameters.end(); ++it) setParameterText(config, it.key(), settingValue(*it));
}

Request resolveRequest(const json& o, const Scene* current, Algorithm currentAlgorithm) {
  if (!o.is_object()) throw std::invalid_argument("options: expected an object, got " + o.dump());
  for (auto it = o.begin(); it != o.end(); ++it) {
    const std::string& k = it.key();
    if (k != "scenario" && k != "map" && k != "start" && k != "goal" && k != "algo" && k != "mode" &&
        k != "parameters" && k != "speed" && k != "autoplay" && k != "layers" && k != "compare" && k != "play" &&
        k != "path" && k != "events")
      throw std::invalid_argument("options: unknown key '" + k + "'");
  }
  Request r;
  if (o.contains("scenario")) {
    if (!o["scenario"].is_string()) throw std::invalid_argument("scenario: " + o["scenario"].dump() + " is not a name");
    r.scene = loadScene(o["scenario"].get<std::string>());
    r.sceneChanged = true;
  } else if (o.contains("map")) {
    const json& m = o["map"];
    if (m.is_string()) {
      const std::string text = m.get<std::string>();
      if (text.find('\n') != std::string::npos) {
        r.scene = sceneFromMap("custom", io::parseMapFile(text, "options.map"), "map given to the API");
      } else {
        std::string id = resolveScenarioId(text.rfind("map:", 0) == 0 ? text : "map:" + text);
        if (id.empty()) throw std::invalid_argument("map: no bundled map '" + text + "'");
        r.scene = loadScene(id);
      }
    } else if (m.is_object()) {
      if (!o.contains("start") || !o.contains("goal"))
        throw std::invalid_argument("map: a map object needs start and goal");
      json sc = {{"name", "custom"}, {"map", m}, {"start", o["start"]}, {"goal", o["goal"]}};
      io::Scenario s = io::parseScenario(sc.dump(), "options", assets::resolver());
      r.scene.id = "custom";
      r.scene.description = "map given to the API";
      r.scene.grid = std::move(s.grid);
      r.scene.start = s.start;
      r.scene.goal = s.goal;
    } else {
      throw std::invalid_argument("map: expected a bundled map name, Moving AI map text or a map object");
    }
    r.sceneChanged = true;
  } else if (current != nullptr) {
    r.scene = *current;
  } else {
    r.scene = loadScene("case2");
    r.sceneChanged = true;
  }
  if (o.contains("start")) r.scene.start = cellFromJson(o["start"], "start");
  if (o.contains("goal")) r.scene.goal = cellFromJson(o["goal"], "goal");
  r.algorithm = r.sceneChanged ? Algorithm::Hybrid : currentAlgorithm;
  if (o.contains("algo")) {
    const json& a = o["algo"];
    std::string name = a.is_string() ? a.get<std::string>() : std::string();
    if (name == "hybrid-paper") {
      name = "hybrid";
      setParameterText(r.scene.config, "mode", "paper");
    }
    const auto alg = parseAlgorithm(name);
    if (!alg) throw std::invalid_argument("algo: " + a.dump() + " is not astar, theta, jps, apf, modified-apf or hybrid");
    r.algorithm = *alg;
    r.algorithmGiven = true;
  }
  if (o.contains("mode")) {
    if (!o["mode"].is_string()) throw std::invalid_argument("mode: " + o["mode"].dump() + " is not robust or paper");
    setParameterText(r.scene.config, "mode", o["mode"].get<std::string>());
  }
  if (o.contains("parameters")) applySettings(r.scene.config, o["parameters"]);
  validate(r.scene.config);
  return r;
}

}  // namespace fieldstar::app
