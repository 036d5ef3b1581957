// fieldstar CLI: `fieldstar bench --suite movingai`: the hybrid against 8-connected A* on every
// Moving AI map, the fusion paper's claims ("faster than A*", "shorter than A*") on real maps.
// Per map: the queries of its .scen (spread evenly when there are more than --queries), else
// seeded random queries between connected free cells; the field is built once per map and
// reported apart; per query the two planners run interleaved --repeat times and the minimum time
// of each counts. Optimal lengths are A*'s (8-connected octile, no corner cutting: equal to a
// Dijkstra's, tests/property) and, for a .scen, checked against the file's.
#include "commands.hpp"
#include "report.hpp"

#include "fieldstar/assets.hpp"
#include "fieldstar/io/files.hpp"
#include "fieldstar/io/movingai.hpp"

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace fieldstar::cli {

namespace {

constexpr double kScenTolerance = 1e-3;  // .scen lengths are printed with limited precision
constexpr int kSeededQueries = 100;      // per map without a .scen (unless --queries is smaller)

struct MapInput {
  std::string name;  ///< file stem
  std::string source;
  OccupancyGrid grid;
  std::vector<io::ScenQuery> scen;  ///< empty: seeded queries
};

struct MapFigures {
  std::string name;
  int width = 0, height = 0;
  std::size_t queries = 0, astarReached = 0, hybridReached = 0, hybridMissed = 0, scenMismatch = 0;
  double astarMs = 0, hybridMs = 0, fieldMs = 0;
  std::int64_t astarExpansions = 0, hybridExpansions = 0, hybridIterations = 0;
  double worstExpansionRatio = 0;  ///< max over queries of hybrid / A* expansions
  double lengthRatioSum = 0, worstLengthRatio = 0, rawRatioSum = 0;
  std::size_t shorterThanAStar = 0;
  bool seeded = false;
};

bool isDirectory(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<MapInput> bundledMaps() {
  std::vector<MapInput> out;
  for (const std::string& name : assets::mapNames()) {
    MapInput m;
    m.name = name;
    m.source = "assets/maps/" + name + ".map";
    m.grid = io::parseMovingAiMap(*assets::find("maps/" + name + ".map"), m.source);
    if (const auto scen = assets::find("maps/" + name + ".map.scen")) m.scen = io::parseMovingAiScen(*scen, m.source + ".scen");
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<MapInput> folderMaps(const std::string& dir, const io::ReadLimits& limits) {
  if (!isDirectory(dir)) throw UsageError("--maps '" + dir + "': not a folder");
  std::vector<std::string> files;
  if (DIR* d = ::opendir(dir.c_str())) {
    // Bounded by the folder's entries.
    while (const dirent* e = ::readdir(d)) {
      const std::string n = e->d_name;
      if (endsWith(n, ".map")) files.push_back(n);
    }
    ::closedir(d);
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw UsageError("--maps '" + dir + "': no .map file in it");
  std::vector<MapInput> out;
  for (const std::string& f : files) {
    MapInput m;
    m.name = f.substr(0, f.size() - 4);
    m.source = dir + "/" + f;
    m.grid = io::loadMap(m.source, limits);
    const std::string scen = m.source + ".scen";
    struct stat st {};
    if (::stat(scen.c_str(), &st) == 0 && S_ISREG(st.st_mode))
      m.scen = io::parseMovingAiScen(io::readFile(scen, limits.maxFileBytes), scen, limits);
    out.push_back(std::move(m));
  }
  return out;
}

/// FNV-1a of the map's name: the seed of its random queries, the same on every machine.
std::uint64_t seedOf(const std::string& name) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : name) h = (h ^ ch) * 1099511628211ull;
  return h;
}

/// Seeded queries between free cells that A* connects (their optimum is A*'s length).
std::vector<io::ScenQuery> seededQueries(const OccupancyGrid& grid, const std::string& name, int count) {
  std::vector<std::uint32_t> freeCells;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      if (grid.free(x, y)) freeCells.push_back(std::uint32_t(grid.index(x, y)));
  std::vector<io::ScenQuery> out;
  if (freeCells.size() < 2) return out;
  SplitMix64 rng(seedOf(name));
  AStarPlanner astar(grid);
  const auto cellAt = [&](std::uint32_t i) { return Cell{int(i % std::uint32_t(grid.width())), int(i / std::uint32_t(grid.width()))}; };
  // At most 20 draws per query: maps whose free cells are mostly disconnected give fewer queries.
  for (int attempt = 0; attempt < 20 * count && int(out.size()) < count; ++attempt) {
    const Cell s = cellAt(freeCells[rng.below(freeCells.size())]);
    const Cell g = cellAt(freeCells[rng.below(freeCells.size())]);
    if (s == g) continue;
    const PlanResult& r = astar.plan(Query{centreOf(s), centreOf(g)});
    if (r.status != Status::Reached) continue;
    io::ScenQuery q;
    q.start = s;
    q.goal = g;
    q.optimalLength = r.length;
    out.push_back(q);
  }
  return out;
}

std::vector<io::ScenQuery> chooseQueries(const MapInput& m, int limit) {
  if (m.scen.empty()) return seededQueries(m.grid, m.name, limit > 0 ? std::min(limit, kSeededQueries) : kSeededQueries);
  if (limit <= 0 || std::size_t(limit) >= m.scen.size()) return m.scen;
  std::vector<io::ScenQuery> out;
  for (int k = 0; k < limit; ++k) out.push_back(m.scen[std::size_t(k) * m.scen.size() / std::size_t(limit)]);
  return out;
}

MapFigures measureMap(const MapInput& m, const BenchOptions& o, const PlannerConfig& hybridConfig) {
  MapFigures f;
  f.name = m.name;
  f.width = m.grid.width();
  f.height = m.grid.height();
  f.seeded = m.scen.empty();
  const std::vector<io::ScenQuery> queries = chooseQueries(m, o.queries);
  for (const io::ScenQuery& q : queries) {
    try {
      requireFreeCell(m.grid, q.start, "start");
      requireFreeCell(m.grid, q.goal, "goal");
    } catch (const UsageError& e) {
      throw UsageError(m.source + ".scen:" + std::to_string(q.line) + ": " + e.what());
    }
  }
  World world(m.grid, hybridConfig.field);
  world.setMemoryLimitMB(o.maxMemoryMB);
  world.requireMemoryFor(Algorithm::Hybrid, hybridConfig);  // the planners below are made directly
  world.distance();  // once per map, outside every timed run
  f.fieldMs = world.fieldBuildMs();
  PlannerConfig astarConfig = hybridConfig;
  astarConfig.astar.connectivity = 8;
  astarConfig.astar.heuristic = Heuristic::Octile;
  astarConfig.astar.heuristicWeight = 1.0;
  AStarPlanner astar(world.grid(), astarConfig.astar);
  FusionPlanner hybrid(world.grid(), world.distance(), hybridConfig);
  Progress progress(queries.size());
  for (std::size_t k = 0; k < queries.size(); ++k) {
    const io::ScenQuery& q = queries[k];
    const Query query{centreOf(q.start), centreOf(q.goal)};
    double astarBest = std::numeric_limits<double>::infinity(), hybridBest = astarBest;
    PlanResult a, h;
    for (int rep = 0; rep < o.repeat; ++rep) {  // interleaved, minimum of each
      a = astar.plan(query);
      astarBest = std::min(astarBest, a.elapsedMs);
      h = hybrid.plan(query);
      hybridBest = std::min(hybridBest, h.elapsedMs);
    }
    ++f.queries;
    f.astarMs += astarBest;
    f.hybridMs += hybridBest;
    f.astarExpansions += a.expansions;
    f.hybridExpansions += h.expansions;
    f.hybridIterations += h.iterations;
    if (a.expansions > 0) f.worstExpansionRatio = std::max(f.worstExpansionRatio, double(h.expansions) / double(a.expansions));
    if (a.status != Status::Reached) continue;
    ++f.astarReached;
    if (!f.seeded && std::abs(a.length - q.optimalLength) > kScenTolerance) ++f.scenMismatch;
    if (h.status != Status::Reached) {
      ++f.hybridMissed;
      continue;
    }
    ++f.hybridReached;
    const double optimal = a.length;
    const double ratio = optimal > 0 ? h.length / optimal : 1.0;
    f.lengthRatioSum += ratio;
    f.rawRatioSum += optimal > 0 ? h.rawLength / optimal : 1.0;
    f.worstLengthRatio = std::max(f.worstLengthRatio, ratio);
    if (h.length < optimal - 1e-9) ++f.shorterThanAStar;
    progress.update(k + 1);
  }
  progress.clear();
  return f;
}

Json figuresJson(const MapFigures& f) {
  Json j;
  j["map"] = f.name;
  j["size"] = Json::array({f.width, f.height});
  j["queries"] = f.queries;
  j["seeded_queries"] = f.seeded;
  j["astar_reached"] = f.astarReached;
  j["hybrid_reached"] = f.hybridReached;
  j["astar_ms"] = roundTo(f.astarMs, 6);
  j["hybrid_ms"] = roundTo(f.hybridMs, 6);
  j["time_ratio"] = f.astarMs > 0 ? roundTo(f.hybridMs / f.astarMs, 4) : 0.0;
  j["field_ms"] = roundTo(f.fieldMs, 6);
  j["astar_expansions"] = f.astarExpansions;
  j["hybrid_expansions"] = f.hybridExpansions;
  j["hybrid_apf_steps"] = f.hybridIterations;
  j["expansion_ratio"] = f.astarExpansions > 0 ? roundTo(double(f.hybridExpansions) / double(f.astarExpansions), 4) : 0.0;
  j["worst_expansion_ratio"] = roundTo(f.worstExpansionRatio, 4);
  j["mean_length_ratio"] = f.hybridReached ? roundTo(f.lengthRatioSum / double(f.hybridReached), 4) : 0.0;
  j["mean_raw_length_ratio"] = f.hybridReached ? roundTo(f.rawRatioSum / double(f.hybridReached), 4) : 0.0;
  j["worst_length_ratio"] = roundTo(f.worstLengthRatio, 4);
  j["shorter_than_astar"] = f.shorterThanAStar;
  if (!f.seeded) j["scen_mismatch"] = f.scenMismatch;
  return j;
}

}  // namespace

int runBenchSuite(const BenchOptions& o) {
  if (o.suite == "dynamic") return runBenchDynamic(o);
  if (o.suite != "movingai") throw UsageError("--suite '" + o.suite + "': unknown (movingai, dynamic)");
  if (o.queries < 0) throw UsageError("--queries '" + std::to_string(o.queries) + "': must be 0 or more");
  const PlannerConfig config = applyFlags(defaultPlannerConfig(), o.planner);
  std::vector<MapInput> maps;
  if (o.bundled) maps = bundledMaps();
  for (const std::string& dir : o.maps)
    for (MapInput& m : folderMaps(dir, readLimitsFor(Algorithm::Hybrid, o.maxMemoryMB))) {
      // A folder's copy of a map already in the suite (same name, same cells) is counted once.
      const bool seen = std::any_of(maps.begin(), maps.end(), [&](const MapInput& k) { return k.name == m.name && k.grid == m.grid; });
      if (!seen) maps.push_back(std::move(m));
    }
  if (maps.empty()) throw UsageError("bench --suite movingai: no maps (--no-bundled needs --maps DIR)");

  Output output(o.output);
  std::ostream& out = output.stream();
  MapFigures total;
  total.name = "all";
  std::vector<MapFigures> rows;
  for (const MapInput& m : maps) {
    rows.push_back(measureMap(m, o, config));
    const MapFigures& f = rows.back();
    total.queries += f.queries;
    total.astarReached += f.astarReached;
    total.hybridReached += f.hybridReached;
    total.hybridMissed += f.hybridMissed;
    total.scenMismatch += f.scenMismatch;
    total.astarMs += f.astarMs;
    total.hybridMs += f.hybridMs;
    total.fieldMs += f.fieldMs;
    total.astarExpansions += f.astarExpansions;
    total.hybridExpansions += f.hybridExpansions;
    total.hybridIterations += f.hybridIterations;
    total.worstExpansionRatio = std::max(total.worstExpansionRatio, f.worstExpansionRatio);
    total.lengthRatioSum += f.lengthRatioSum;
    total.rawRatioSum += f.rawRatioSum;
    total.worstLengthRatio = std::max(total.worstLengthRatio, f.worstLengthRatio);
    total.shorterThanAStar += f.shorterThanAStar;
  }
  const bool allReached = total.hybridReached == total.astarReached;
  if (o.format == "json") {
    Json j;
    j["suite"] = "movingai";
    j["repeat"] = o.repeat;
    j["mode"] = modeName(config);
    j["time"] = "planning time only, minimum of `repeat` interleaved runs per query; field build apart (field_ms)";
    Json list = Json::array();
    for (const MapFigures& f : rows) list.push_back(figuresJson(f));
    j["maps"] = std::move(list);
    j["total"] = figuresJson(total);
    out << j.dump(2) << "\n";
  } else {
    out << "hybrid (" << modeName(config) << " mode) against 8-connected octile A*; per query the minimum of "
        << o.repeat << " interleaved runs; field built once per map (not in the times)\n\n";
    out << format("%-24s %9s %7s %7s %10s %10s %7s %7s %8s %8s %8s %8s\n", "map", "size", "queries", "reached",
                  "A* ms", "hybrid ms", "time", "exp", "exp max", "len mean", "len max", "raw mean");
    auto row = [&](const MapFigures& f) {
      const double hq = f.hybridReached ? double(f.hybridReached) : 1.0;
      out << format("%-24s %9s %7zu %3zu/%-3zu %10.2f %10.2f %7.3f %7.3f %8.2f %8.4f %8.4f %8.4f\n", f.name.c_str(),
                    f.width ? format("%dx%d", f.width, f.height).c_str() : "", f.queries, f.hybridReached,
                    f.astarReached, f.astarMs, f.hybridMs, f.astarMs > 0 ? f.hybridMs / f.astarMs : 0.0,
                    f.astarExpansions ? double(f.hybridExpansions) / double(f.astarExpansions) : 0.0,
                    f.worstExpansionRatio, f.lengthRatioSum / hq, f.worstLengthRatio, f.rawRatioSum / hq);
    };
    for (const MapFigures& f : rows) row(f);
    out << std::string(126, '-') << "\n";
    row(total);
    out << "\ntime = hybrid ms / A* ms (totals); exp = hybrid / A* expansions (totals), exp max = the worst query;\n"
           "len = hybrid length / optimal (mean and worst over reached queries), raw = before shortening;\n"
           "reached = hybrid / A*. ";
    out << format("%zu of %zu queries shorter than A*'s optimum (any-angle). Field builds %.1f ms in all.\n",
                  total.shorterThanAStar, total.hybridReached, total.fieldMs);
    if (total.scenMismatch) out << format("warning: %zu A* lengths differ from the .scen optimum\n", total.scenMismatch);
  }
  output.finish();
  return allReached ? kExitReached : kExitNotReached;
}

}  // namespace fieldstar::cli
