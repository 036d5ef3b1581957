// fieldstar::io: scenario JSON files.
#include "fieldstar/io/scenario.hpp"

#include "fieldstar/checked.hpp"
#include "fieldstar/generate.hpp"
#include "fieldstar/io/json.hpp"
#include "fieldstar/io/costmap.hpp"
#include "fieldstar/io/movingai.hpp"
#include "fieldstar/io/pgm.hpp"
#include "fieldstar/params.hpp"
#include "text.hpp"

#include <algorithm>
#include <cmath>

namespace fieldstar::io {

using nlohmann::json;

namespace {

// Error context: the scenario text (to find the line of a key) and its source name.
struct Context {
  std::string_view text;
  const std::string& source;
  long lineOfKey(const std::string& key) const {
    const std::size_t at = text.find("\"" + key + "\"");
    if (at == std::string_view::npos) return 0;
    return long(std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n')) + 1;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw ReadError(source, lineOfKey(key), problem);
  }
};

std::string shortDump(const json& v) { return shortJson(v, 60); }

/// True when the parameters object sets `name` (either spelling, '-' or '_').
bool findParameterIn(const json& parameters, std::string_view name) {
  if (!parameters.is_object()) return false;
  for (auto it = parameters.begin(); it != parameters.end(); ++it) {
    const ParameterInfo* info = findParameter(it.key());
    if (info != nullptr && info->name == name) return true;
  }
  return false;
}

double number(const Context& cx, const json& v, const std::string& key, const std::string& path) {
  if (!v.is_number()) cx.fail(key, path + ": " + shortDump(v) + " is not a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) cx.fail(key, path + ": " + shortDump(v) + " is not finite");
  return d;
}

long long integer(const Context& cx, const json& v, const std::string& key, const std::string& path, long long lo, long long hi) {
  const double d = number(cx, v, key, path);
  if (d != std::floor(d) || d < double(lo) || d > double(hi))
    cx.fail(key, path + ": " + shortDump(v) + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return (long long)d;
}

Cell point(const Context& cx, const json& root, const std::string& key) {
  if (!root.contains(key)) cx.fail(key, "missing \"" + key + "\"");
  const json& v = root[key];
  if (!v.is_array() || v.size() != 2) cx.fail(key, key + ": " + shortDump(v) + " is not an [x, y] pair");
  return Cell{clampToInt(double(integer(cx, v[0], key, key + "[0]", -(1LL << 30), 1LL << 30))),
              clampToInt(double(integer(cx, v[1], key, key + "[1]", -(1LL << 30), 1LL << 30)))};
}

/// map.width or map.height: an integer from 1 to the reader's largest side.
int mapSide(const Context& cx, const json& map, const char* key, const ReadLimits& limits) {
  if (!map.contains(key)) cx.fail("map", std::string("map: missing \"") + key + "\"");
  return clampToInt(double(integer(cx, map[key], key, std::string("map.") + key, 1, limits.maxDimension)));
}

/// Per side, cells and memory budget, before the grid is allocated.
void checkMapCells(const Context& cx, const ReadLimits& limits, long long w, long long h) {
  if (const std::string problem = detail::gridSizeProblem(limits, w, h, "map"); !problem.empty()) cx.fail("map", problem);
}

/// Runs a generator; its own range errors (std::invalid_argument) name the file too.
template <class Make>
OccupancyGrid generated(const Context& cx, const char* key, Make&& make) {
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    cx.fail(key, std::string("map: ") + e.what());
  }
}

/// "file": a Moving AI .map or a PGM, read through `resolve`.
OccupancyGrid mapFromFile(const Context& cx, const json& map, const Resolver& resolve, const ReadLimits& limits) {
  if (!map["file"].is_string()) cx.fail("file", "map.file: " + shortDump(map["file"]) + " is not a string");
  const std::string path = map["file"].get<std::string>();
  std::optional<std::string> content;
  try {
    if (resolve) content = resolve(path);
  } catch (const ReadError& e) {  // e.g. "maps/x.map: is a directory"
    cx.fail("file", std::string("map.file: ") + e.what());
  }
  if (!content) cx.fail("file", "map.file: cannot read '" + path + "'");
  return parseMapFile(*content, path, limits);
}

/// "generator": "random" (clutter of map.density, with "clear" circles kept open) or "maze".
OccupancyGrid generatedMap(const Context& cx, const json& map, const ReadLimits& limits) {
  const std::string gen = map["generator"].is_string() ? map["generator"].get<std::string>() : "";
  const auto seed = std::uint64_t(map.contains("seed") ? integer(cx, map["seed"], "seed", "map.seed", 0, 1LL << 53) : 1);
  if (gen == "random") {
    const int w = mapSide(cx, map, "width", limits), h = mapSide(cx, map, "height", limits);
    checkMapCells(cx, limits, w, h);
    const double density = map.contains("density") ? number(cx, map["density"], "density", "map.density") : 0.2;
    if (density < 0 || density > 1) cx.fail("density", "map.density: " + std::to_string(density) + " must be in [0, 1]");
    OccupancyGrid g = generated(cx, "generator", [&] { return randomClutter(w, h, density, seed); });
    // "clear" areas keep the start and goal surroundings open.
    if (map.contains("clear"))
      for (const json& c : map["clear"]) {
        if (!c.is_array() || c.size() != 3) cx.fail("clear", "map.clear: " + shortDump(c) + " is not [cx, cy, r]");
        g.fillCircle(number(cx, c[0], "clear", "map.clear"), number(cx, c[1], "clear", "map.clear"),
                     number(cx, c[2], "clear", "map.clear"), false);
      }
    return g;
  }
  if (gen == "maze") {
    auto get = [&](const char* k, long long def) {
      return clampToInt(double(map.contains(k) ? integer(cx, map[k], k, std::string("map.") + k, 1, 4096) : def));
    };
    const int cols = get("cols", 10), rows = get("rows", 10), corridor = get("corridor", 4), wall = get("wall", 2);
    const MazeSize size = mazeSize(cols, rows, corridor, wall);
    checkMapCells(cx, limits, size.width, size.height);
    return generated(cx, "generator", [&] { return maze(cols, rows, corridor, wall, seed); });
  }
  cx.fail("generator", "map.generator: " + shortDump(map["generator"]) + " is not \"random\" or \"maze\"");
}

/// "rows": the map drawn as strings in Moving AI characters, one per row.
OccupancyGrid mapFromRows(const Context& cx, const json& map, const ReadLimits& limits) {
  const json& rows = map["rows"];
  if (!rows.is_array() || rows.empty()) cx.fail("rows", "map.rows: not a non-empty array of strings");
  std::string text = "type octile\nheight " + std::to_string(rows.size()) + "\nwidth ";
  std::string body;
  std::size_t width = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!rows[i].is_string()) cx.fail("rows", "map.rows[" + std::to_string(i) + "]: " + shortDump(rows[i]) + " is not a string");
    const std::string r = rows[i].get<std::string>();
    if (i == 0) width = r.size();
    body += r + "\n";
  }
  text += std::to_string(width) + "\nmap\n" + body;
  try {
    return parseMovingAiMap(text, cx.source + " (map.rows)", limits);
  } catch (const ReadError& e) {
    cx.fail("rows", std::string("map.rows: ") + e.what());
  }
}

/// Draws map.obstacles[i] (a rect, circle or segment; "clear": true carves it free) into `g`.
void drawObstacle(const Context& cx, OccupancyGrid& g, const json& o, std::size_t i) {
  const int w = g.width(), h = g.height();
  const std::string path = "map.obstacles[" + std::to_string(i) + "]";
  auto nums = [&](const char* kind, std::size_t n) {
    const json& a = o[kind];
    if (!a.is_array() || a.size() != n)
      cx.fail(kind, path + "." + kind + ": " + shortDump(a) + " needs " + std::to_string(n) + " numbers");
    std::vector<double> v;
    for (std::size_t k = 0; k < n; ++k) v.push_back(number(cx, a[k], kind, path + "." + kind));
    return v;
  };
  const bool clear = o.contains("clear") && o["clear"].is_boolean() && o["clear"].get<bool>();
  if (o.contains("rect")) {
    const auto v = nums("rect", 4);
    // Corners far outside the map are clamped to just outside it: the same cells, no UB.
    g.fillRect(clampToInt(v[0], -1, w), clampToInt(v[1], -1, h), clampToInt(v[2], -1, w), clampToInt(v[3], -1, h), !clear);
  } else if (o.contains("circle")) {
    const auto v = nums("circle", 3);
    g.fillCircle(v[0], v[1], v[2], !clear);
  } else if (o.contains("segment")) {
    const auto v = nums("segment", 5);
    g.fillSegment(Vec2(v[0], v[1]), Vec2(v[2], v[3]), v[4], !clear);
  } else {
    cx.fail("obstacles", path + ": " + shortDump(o) + " is not a rect, circle or segment");
  }
}

/// map.width x map.height free cells with map.obstacles drawn in.
OccupancyGrid mapFromShapes(const Context& cx, const json& map, const ReadLimits& limits) {
  const int w = mapSide(cx, map, "width", limits), h = mapSide(cx, map, "height", limits);
  checkMapCells(cx, limits, w, h);
  OccupancyGrid g(w, h);
  if (map.contains("obstacles")) {
    const json& obs = map["obstacles"];
    if (!obs.is_array()) cx.fail("obstacles", "map.obstacles: not an array");
    for (std::size_t i = 0; i < obs.size(); ++i) drawObstacle(cx, g, obs[i], i);
  }
  return g;
}

OccupancyGrid buildMap(const Context& cx, const json& map, const Resolver& resolve, const ReadLimits& limits) {
  if (!map.is_object()) cx.fail("map", "map: " + shortDump(map) + " is not an object");
  if (map.contains("file")) return mapFromFile(cx, map, resolve, limits);
  if (map.contains("generator")) return generatedMap(cx, map, limits);
  if (map.contains("rows")) return mapFromRows(cx, map, limits);
  return mapFromShapes(cx, map, limits);
}

// Coordinates of moving obstacles: finite and within this of the origin [cells].
constexpr double kMaxCoordinate = 1e7;

RobotParams robotParams(const Context& cx, const json& r) {
  if (!r.is_object()) cx.fail("robot", "robot: " + shortDump(r) + " is not an object");
  RobotParams robot;
  for (auto it = r.begin(); it != r.end(); ++it)
    if (it.key() != "radius" && it.key() != "speed") cx.fail("robot", "robot: unknown field '" + it.key() + "'");
  if (r.contains("radius")) {
    robot.radius = number(cx, r["radius"], "robot", "robot.radius");
    if (robot.radius < 0 || robot.radius > kMaxCoordinate)
      cx.fail("robot", "robot.radius: " + shortDump(r["radius"]) + " must be in [0, 1e7]");
  }
  if (r.contains("speed")) {
    robot.speed = number(cx, r["speed"], "robot", "robot.speed");
    if (!(robot.speed > 0) || robot.speed > kMaxCoordinate)
      cx.fail("robot", "robot.speed: " + shortDump(r["speed"]) + " must be > 0 (and at most 1e7)");
  }
  return robot;
}

std::vector<MovingDisc> movingDiscs(const Context& cx, const json& m) {
  if (!m.is_array()) cx.fail("moving", "moving: " + shortDump(m) + " is not an array");
  if (m.size() > kMaxMovingObstacles)
    cx.fail("moving", "moving: " + std::to_string(m.size()) + " obstacles, more than " + std::to_string(kMaxMovingObstacles));
  std::vector<MovingDisc> out;
  std::size_t points = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const json& o = m[i];
    const std::string at = "moving[" + std::to_string(i) + "]";
    if (!o.is_object()) cx.fail("moving", at + ": " + shortDump(o) + " is not an object");
    for (auto it = o.begin(); it != o.end(); ++it)
      if (it.key() != "radius" && it.key() != "speed" && it.key() != "path")
        cx.fail("moving", at + ": unknown field '" + it.key() + "'");
    MovingDisc d;
    if (o.contains("radius")) {
      d.radius = number(cx, o["radius"], "moving", at + ".radius");
      if (d.radius < 0 || d.radius > kMaxCoordinate)
        cx.fail("moving", at + ".radius: " + shortDump(o["radius"]) + " must be in [0, 1e7]");
    }
    if (o.contains("speed")) {
      d.speed = number(cx, o["speed"], "moving", at + ".speed");
      if (d.speed < 0 || d.speed > kMaxCoordinate)
        cx.fail("moving", at + ".speed: " + shortDump(o["speed"]) + " must be in [0, 1e7]");
    }
    if (!o.contains("path")) cx.fail("moving", at + ": missing \"path\"");
    const json& path = o["path"];
    if (!path.is_array() || path.empty())
      cx.fail("moving", at + ".path: " + shortDump(path) + " is not a non-empty array of [x, y]");
    if (path.size() > kMaxMovingPathPoints)
      cx.fail("moving",
              at + ".path: " + std::to_string(path.size()) + " points, more than " + std::to_string(kMaxMovingPathPoints));
    points += path.size();
    if (points > kMaxMovingPointsInAll)
      cx.fail("moving", at + ".path: more than " + std::to_string(kMaxMovingPointsInAll) + " path points in all");
    for (std::size_t k = 0; k < path.size(); ++k) {
      const json& p = path[k];
      const std::string where = at + ".path[" + std::to_string(k) + "]";
      if (!p.is_array() || p.size() != 2) cx.fail("moving", where + ": " + shortDump(p) + " is not an [x, y] pair");
      const double x = number(cx, p[0], "moving", where + "[0]"), y = number(cx, p[1], "moving", where + "[1]");
      if (std::abs(x) > kMaxCoordinate || std::abs(y) > kMaxCoordinate)
        cx.fail("moving", where + ": " + shortDump(p) + " is further than 1e7 cells from the origin");
      d.path.emplace_back(x, y);
    }
    out.push_back(std::move(d));
  }
  return out;
}

// "costs": {"file": F, "regions": [...]} or [regions...]; each region {"rect": [x0,y0,x1,y1], "cost": c}.
CostMap terrainCosts(const Context& cx, const json& v, const OccupancyGrid& grid, const Resolver& resolve,
                     const ReadLimits& limits) {
  const json* regions = nullptr;
  CostMap costs(grid.width(), grid.height());
  if (v.is_array()) {
    regions = &v;
  } else if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it)
      if (it.key() != "file" && it.key() != "regions") cx.fail("costs", "costs: unknown field '" + it.key() + "'");
    if (v.contains("file")) {
      if (!v["file"].is_string()) cx.fail("costs", "costs.file: " + shortDump(v["file"]) + " is not a string");
      const std::string path = v["file"].get<std::string>();
      std::optional<std::string> content;
      try {
        if (resolve) content = resolve(path);
      } catch (const ReadError& e) {
        cx.fail("costs", std::string("costs.file: ") + e.what());
      }
      if (!content) cx.fail("costs", "costs.file: cannot read '" + path + "'");
      costs = parseCostMap(*content, path, limits);
      if (costs.width() != grid.width() || costs.height() != grid.height())
        cx.fail("costs", "costs.file: " + path + " is " + std::to_string(costs.width()) + "x" + std::to_string(costs.height()) +
                             ", the map " + std::to_string(grid.width()) + "x" + std::to_string(grid.height()));
    }
    if (v.contains("regions")) regions = &v["regions"];
  } else {
    cx.fail("costs", "costs: " + shortDump(v) + " is neither an object nor an array of regions");
  }
  if (regions == nullptr) return costs;
  if (!regions->is_array()) cx.fail("costs", "costs.regions: " + shortDump(*regions) + " is not an array");
  if (regions->size() > kMaxMovingObstacles * 10) cx.fail("costs", "costs: more than 10000 regions");
  for (std::size_t k = 0; k < regions->size(); ++k) {
    const json& r = (*regions)[k];
    const std::string at = "costs[" + std::to_string(k) + "]";
    if (!r.is_object() || !r.contains("rect") || !r.contains("cost"))
      cx.fail("costs", at + ": " + shortDump(r) + " is not {\"rect\": [x0, y0, x1, y1], \"cost\": c}");
    const json& rect = r["rect"];
    if (!rect.is_array() || rect.size() != 4) cx.fail("costs", at + ".rect: " + shortDump(rect) + " is not [x0, y0, x1, y1]");
    long long c[4];
    for (int i = 0; i < 4; ++i) c[i] = integer(cx, rect[std::size_t(i)], "costs", at + ".rect", -(1LL << 30), 1LL << 30);
    const double cost = number(cx, r["cost"], "costs", at + ".cost");
    if (!(cost >= 1.0 && cost <= 255.0)) cx.fail("costs", at + ".cost: " + shortDump(r["cost"]) + " must be in [1, 255]");
    costs.fillRect(int(c[0]), int(c[1]), int(c[2]), int(c[3]), cost);
  }
  return costs;
}

}  // namespace

CostMap parseCosts(const json& costs, int width, int height, const std::string& source, const Resolver& resolve,
                   const ReadLimits& limits) {
  const std::string text = costs.dump();
  const Context cx{text, source};
  return terrainCosts(cx, costs, OccupancyGrid(width, height), resolve, limits);
}

OccupancyGrid parseMapFile(std::string_view content, const std::string& source, const ReadLimits& limits) {
  auto endsWith = [&](const char* suffix) {
    const std::string s(suffix);
    return source.size() >= s.size() && source.compare(source.size() - s.size(), s.size(), s) == 0;
  };
  if (endsWith(".pgm")) return parsePgm(content, source, 0.5, limits);
  if (endsWith(".map")) return parseMovingAiMap(content, source, limits);
  // Unknown extension: sniff.
  if (content.size() >= 2 && content[0] == 'P' && (content[1] == '2' || content[1] == '5'))
    return parsePgm(content, source, 0.5, limits);
  return parseMovingAiMap(content, source, limits);
}

Scenario parseScenario(std::string_view text, const std::string& source, const Resolver& resolve, const ReadLimits& limits) {
  const Context cx{text, source};
  if (detail::trim(text).empty()) throw ReadError(source, 0, "empty file");
  const json root = parseJson(text, source);  // bounded nesting; every JSON error is a ReadError
  if (!root.is_object()) throw ReadError(source, 1, "a scenario is a JSON object, got " + shortDump(root));
  Scenario s;
  s.source = source;
  s.name = root.contains("name") && root["name"].is_string() ? root["name"].get<std::string>() : source;
  s.description = root.contains("description") && root["description"].is_string() ? root["description"].get<std::string>() : "";
  if (!root.contains("map")) cx.fail("map", "missing \"map\"");
  s.grid = buildMap(cx, root["map"], resolve, limits);
  s.start = point(cx, root, "start");
  s.goal = point(cx, root, "goal");
  if (!s.grid.inBounds(s.start) || s.grid.blocked(s.start))
    cx.fail("start",
            "start [" + std::to_string(s.start.x) + "," + std::to_string(s.start.y) + "] is outside the map or on an obstacle");
  if (!s.grid.inBounds(s.goal) || s.grid.blocked(s.goal))
    cx.fail("goal",
            "goal [" + std::to_string(s.goal.x) + "," + std::to_string(s.goal.y) + "] is outside the map or on an obstacle");
  if (root.contains("parameters")) {
    const json& p = root["parameters"];
    if (!p.is_object()) cx.fail("parameters", "parameters: not an object");
    // Applied in the parameter table's order (mode first), whatever the order in the file.
    std::vector<std::pair<std::size_t, json::const_iterator>> settings;
    for (auto it = p.begin(); it != p.end(); ++it) {
      const ParameterInfo* info = findParameter(it.key());
      if (info == nullptr) cx.fail(it.key(), "unknown parameter '" + it.key() + "'");
      settings.emplace_back(std::size_t(info - parameterTable().data()), it);
    }
    std::stable_sort(settings.begin(), settings.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [index, it] : settings) {
      try {
        setParameterText(s.config, it.key(), it->is_string() ? it->get<std::string>() : it->dump());
      } catch (const std::invalid_argument& e) {
        cx.fail(it.key(), e.what());
      }
    }
    try {
      validate(s.config);
    } catch (const std::invalid_argument& e) {
      cx.fail("parameters", e.what());
    }
  }
  if (root.contains("costs")) {
    s.costs = terrainCosts(cx, root["costs"], s.grid, resolve, limits);
    for (const auto& [what, c] : {std::pair<const char*, Cell>{"start", s.start}, {"goal", s.goal}})
      if (s.costs.wall(s.costs.index(c.x, c.y)))
        cx.fail("costs",
                std::string(what) + " [" + std::to_string(c.x) + "," + std::to_string(c.y) + "] is on a wall of the costs");
  }
  if (root.contains("robot")) {
    s.robot = robotParams(cx, root["robot"]);
    // A given radius is the disc every planner plans for (parameters.radius, if also given, must agree).
    if (root["robot"].contains("radius")) {
      const bool both = root.contains("parameters") && findParameterIn(root["parameters"], "radius");
      if (both && s.config.footprint.radius != s.robot.radius)
        cx.fail("robot", "robot.radius " + shortDump(root["robot"]["radius"]) + " and parameters.radius " +
                             std::to_string(s.config.footprint.radius) + " disagree");
      try {
        setParameter(s.config, "radius", s.robot.radius);
      } catch (const std::invalid_argument& e) {
        cx.fail("robot", std::string("robot.radius: ") + e.what());
      }
    }
  }
  if (root.contains("moving")) s.moving = movingDiscs(cx, root["moving"]);
  if (root.contains("expected")) {
    const json& e = root["expected"];
    if (!e.is_object()) cx.fail("expected", "expected: not an object");
    for (auto it = e.begin(); it != e.end(); ++it) {
      if (it.key() == "hybrid_min_local_minima")
        s.expected.hybridMinLocalMinima = int(integer(cx, *it, it.key(), "expected." + it.key(), 0, 1000));
      else if (it.key() == "hybrid_first_astar_ends_at" && it->is_string())
        s.expected.hybridFirstAStarEndsAt = it->get<std::string>();
      else if (it->is_string()) s.expected.status[it.key()] = it->get<std::string>();
      else cx.fail(it.key(), "expected." + it.key() + ": " + shortDump(*it) + " is not a status name");
    }
  }
  return s;
}

}  // namespace fieldstar::io
