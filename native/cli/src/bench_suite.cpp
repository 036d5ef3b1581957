// fieldstar CLI: `fieldstar bench --suite movingai`: the hybrid against the baselines a user could
// pick instead, on every Moving AI map: 8-connected A*, A* with line-of-sight post-smoothing
// (A* PS), JPS, JPS PS and Theta* (the fusion paper's claims "faster than A*", "shorter than A*"
// on real maps, against strong baselines). Per map: the queries of its .scen (spread evenly when
// there are more than --queries), else seeded random queries between connected free cells; the
// field is built once per map and reported apart; per query every planner runs interleaved
// --repeat times and the minimum time of each counts. Lengths are divided by the 8-connected
// octile optimum (A*'s, equal to a Dijkstra's: tests/property; for a .scen checked against it).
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
  const auto cellAt = [&](std::uint32_t i) {
    return Cell{int(i % std::uint32_t(grid.width())), int(i / std::uint32_t(grid.width()))};
  };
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

/// One row of the suite: a planner as a user would run it.
struct Contender {
  const char* label;  ///< the row's name (and --planners key)
  Algorithm algorithm;
  void (*adjust)(PlannerConfig&);  ///< on top of the configuration given by the flags
};

void strongAStar(PlannerConfig& c) {
  c.astar.connectivity = 8;
  c.astar.heuristic = Heuristic::Octile;
  c.astar.heuristicWeight = 1.0;
  c.shorten.mode = Shortening::Off;
}
void strongAStarPs(PlannerConfig& c) {
  strongAStar(c);
  c.shorten.mode = Shortening::Greedy;
}
void strongAStarTaut(PlannerConfig& c) {
  strongAStar(c);
  c.shorten.mode = Shortening::Taut;
}
void asGiven(PlannerConfig&) {}
void hybridOnAStar(PlannerConfig& c) { c.fusion.search = HybridSearch::AStar; }
void hybridOnJps(PlannerConfig& c) { c.fusion.search = HybridSearch::Jps; }

/// The rows, baselines first; the optimum every length is divided by is the first row's.
constexpr Contender kContenders[] = {
    {"astar", Algorithm::AStar, strongAStar},       {"astar-ps", Algorithm::AStar, strongAStarPs},
    {"jps", Algorithm::Jps, strongAStar},           {"jps-ps", Algorithm::Jps, strongAStarPs},
    {"theta", Algorithm::ThetaStar, strongAStar},   {"astar-taut", Algorithm::AStar, strongAStarTaut},
    {"hybrid", Algorithm::Hybrid, asGiven},         {"hybrid-astar", Algorithm::Hybrid, hybridOnAStar},
    {"hybrid-jps", Algorithm::Hybrid, hybridOnJps},
};
constexpr const char* kDefaultRows = "astar,astar-ps,jps,jps-ps,theta,hybrid";

/// What one row measured on one map (or in total).
struct RowFigures {
  double ms = 0;  ///< sum over queries of the minimum planning time
  std::size_t reached = 0, missed = 0;
  std::int64_t expansions = 0, iterations = 0;
  double worstExpansionRatio = 0;  ///< max over queries of expansions / A*'s
  double lengthRatioSum = 0, worstLengthRatio = 0, rawRatioSum = 0;
  std::size_t shorterThanOptimum = 0;
  double apfLength = 0, pathLength = 0;  ///< the hybrid: path length made by APF segments, and in all
  std::size_t hedgeAnswered = 0;         ///< the hybrid: queries the A* hedge answered
  void add(const RowFigures& o);
};

void RowFigures::add(const RowFigures& o) {
  ms += o.ms;
  reached += o.reached;
  missed += o.missed;
  expansions += o.expansions;
  iterations += o.iterations;
  worstExpansionRatio = std::max(worstExpansionRatio, o.worstExpansionRatio);
  lengthRatioSum += o.lengthRatioSum;
  worstLengthRatio = std::max(worstLengthRatio, o.worstLengthRatio);
  rawRatioSum += o.rawRatioSum;
  shorterThanOptimum += o.shorterThanOptimum;
  apfLength += o.apfLength;
  pathLength += o.pathLength;
  hedgeAnswered += o.hedgeAnswered;
}

struct MapFigures {
  std::string name;
  int width = 0, height = 0;
  std::size_t queries = 0, optimumKnown = 0, scenMismatch = 0;
  double fieldMs = 0;
  bool seeded = false;
  std::vector<RowFigures> rows;  ///< one per chosen contender
};

std::vector<const Contender*> chooseContenders(const std::string& list) {
  std::vector<const Contender*> out;
  std::size_t from = 0;
  while (from <= list.size()) {
    const std::size_t comma = std::min(list.find(',', from), list.size());
    const std::string key = list.substr(from, comma - from);
    const auto it =
        std::find_if(std::begin(kContenders), std::end(kContenders), [&](const Contender& c) { return key == c.label; });
    if (it == std::end(kContenders)) {
      std::string names;
      for (const Contender& c : kContenders) names += std::string(names.empty() ? "" : ", ") + c.label;
      throw UsageError("--planners: unknown '" + key + "' (one of " + names + ")");
    }
    if (std::find(out.begin(), out.end(), &*it) == out.end()) out.push_back(&*it);
    from = comma + 1;
  }
  return out;
}

double apfShareLength(const PlanResult& r) {
  double apf = 0;
  for (const Segment& s : r.segments)
    if (s.algorithm == Algorithm::Apf || s.algorithm == Algorithm::ModifiedApf)
      for (int i = s.first; i < s.last; ++i) apf += (r.path[std::size_t(i) + 1] - r.path[std::size_t(i)]).norm();
  return apf;
}

/// Adds one query's best run of a row: `optimum` is A*'s length (0: unknown, the query unreached).
void countQuery(RowFigures& f, const PlanResult& r, double bestMs, double optimum, std::int64_t astarExpansions) {
  f.ms += bestMs;
  f.expansions += r.expansions;
  f.iterations += r.iterations;
  if (astarExpansions > 0)
    f.worstExpansionRatio = std::max(f.worstExpansionRatio, double(r.expansions) / double(astarExpansions));
  if (!(optimum > 0)) return;
  if (r.status != Status::Reached) {
    ++f.missed;
    return;
  }
  ++f.reached;
  const double ratio = r.length / optimum;
  f.lengthRatioSum += ratio;
  f.rawRatioSum += r.rawLength / optimum;
  f.worstLengthRatio = std::max(f.worstLengthRatio, ratio);
  if (r.length < optimum - 1e-9) ++f.shorterThanOptimum;
  f.apfLength += apfShareLength(r);
  f.pathLength += r.length;
  if (r.countEvents(EventType::HedgeWon) > 0) ++f.hedgeAnswered;
}

MapFigures measureMap(const MapInput& m, const BenchOptions& o, const PlannerConfig& given,
                      const std::vector<const Contender*>& contenders) {
  MapFigures f;
  f.name = m.name;
  f.width = m.grid.width();
  f.height = m.grid.height();
  f.seeded = m.scen.empty();
  f.rows.resize(contenders.size());
  const std::vector<io::ScenQuery> queries = chooseQueries(m, o.queries);
  for (const io::ScenQuery& q : queries) {
    try {
      requireFreeCell(m.grid, q.start, "start");
      requireFreeCell(m.grid, q.goal, "goal");
    } catch (const UsageError& e) {
      throw UsageError(m.source + ".scen:" + std::to_string(q.line) + ": " + e.what());
    }
  }
  World world(m.grid, given.field);
  world.setMemoryLimitMB(o.maxMemoryMB);
  world.distance();  // once per map, outside every timed run
  f.fieldMs = world.fieldBuildMs();
  // The optimum comes from A* itself (first row or not): a strong A* of its own.
  PlannerConfig optimumConfig = given;
  strongAStar(optimumConfig);
  const auto optimumPlanner = makePlanner(Algorithm::AStar, world, optimumConfig);
  std::vector<std::unique_ptr<Planner>> planners;
  for (const Contender* c : contenders) {
    PlannerConfig config = given;
    c->adjust(config);
    planners.push_back(makePlanner(c->algorithm, world, config));  // refuses a run over --max-memory
  }
  Progress progress(queries.size());
  std::vector<PlanResult> results(planners.size());
  std::vector<double> best(planners.size());
  for (std::size_t k = 0; k < queries.size(); ++k) {
    const io::ScenQuery& q = queries[k];
    const Query query{centreOf(q.start), centreOf(q.goal)};
    const PlanResult optimum = optimumPlanner->plan(query);
    std::fill(best.begin(), best.end(), std::numeric_limits<double>::infinity());
    for (int rep = 0; rep < o.repeat; ++rep)  // interleaved, the minimum of each
      for (std::size_t i = 0; i < planners.size(); ++i) {
        results[i] = planners[i]->plan(query);
        best[i] = std::min(best[i], results[i].elapsedMs);
      }
    ++f.queries;
    const bool known = optimum.status == Status::Reached;
    if (known) ++f.optimumKnown;
    if (known && !f.seeded && std::abs(optimum.length - q.optimalLength) > kScenTolerance) ++f.scenMismatch;
    for (std::size_t i = 0; i < planners.size(); ++i)
      countQuery(f.rows[i], results[i], best[i], known ? optimum.length : 0.0, optimum.expansions);
    progress.update(k + 1);
  }
  progress.clear();
  return f;
}

Json rowJson(const RowFigures& r, const RowFigures* astar) {
  Json j;
  const double reached = r.reached ? double(r.reached) : 1.0;
  j["ms"] = roundTo(r.ms, 6);
  if (astar != nullptr && astar->ms > 0) j["time_ratio"] = roundTo(r.ms / astar->ms, 4);
  j["reached"] = r.reached;
  j["expansions"] = r.expansions;
  j["iterations"] = r.iterations;
  j["mean_length_ratio"] = roundTo(r.lengthRatioSum / reached, 4);
  j["worst_length_ratio"] = roundTo(r.worstLengthRatio, 4);
  j["mean_raw_length_ratio"] = roundTo(r.rawRatioSum / reached, 4);
  j["shorter_than_optimum"] = r.shorterThanOptimum;
  if (r.pathLength > 0 && r.apfLength > 0) j["apf_share"] = roundTo(r.apfLength / r.pathLength, 4);
  j["hedge_answered"] = r.hedgeAnswered;
  return j;
}

/// The row of `label` among the chosen contenders, or nullptr.
const RowFigures* rowOf(const MapFigures& f, const std::vector<const Contender*>& contenders, const char* label) {
  for (std::size_t i = 0; i < contenders.size(); ++i)
    if (std::string(contenders[i]->label) == label) return &f.rows[i];
  return nullptr;
}

Json figuresJson(const MapFigures& f, const std::vector<const Contender*>& contenders) {
  Json j;
  j["map"] = f.name;
  j["size"] = Json::array({f.width, f.height});
  j["queries"] = f.queries;
  j["seeded_queries"] = f.seeded;
  j["field_ms"] = roundTo(f.fieldMs, 6);
  if (!f.seeded) j["scen_mismatch"] = f.scenMismatch;
  const RowFigures* astar = rowOf(f, contenders, "astar");
  Json rows = Json::object();
  for (std::size_t i = 0; i < contenders.size(); ++i) rows[contenders[i]->label] = rowJson(f.rows[i], astar);
  j["planners"] = std::move(rows);
  // The first suite's fields, hybrid against A*, when both rows are there.
  const RowFigures* hybrid = rowOf(f, contenders, "hybrid");
  if (astar != nullptr && hybrid != nullptr) {
    j["astar_reached"] = astar->reached;
    j["hybrid_reached"] = hybrid->reached;
    j["astar_ms"] = roundTo(astar->ms, 6);
    j["hybrid_ms"] = roundTo(hybrid->ms, 6);
    j["time_ratio"] = astar->ms > 0 ? roundTo(hybrid->ms / astar->ms, 4) : 0.0;
    j["astar_expansions"] = astar->expansions;
    j["hybrid_expansions"] = hybrid->expansions;
    j["hybrid_apf_steps"] = hybrid->iterations;
    j["expansion_ratio"] = astar->expansions > 0 ? roundTo(double(hybrid->expansions) / double(astar->expansions), 4) : 0.0;
    j["worst_expansion_ratio"] = roundTo(hybrid->worstExpansionRatio, 4);
    const double reached = hybrid->reached ? double(hybrid->reached) : 1.0;
    j["mean_length_ratio"] = roundTo(hybrid->lengthRatioSum / reached, 4);
    j["mean_raw_length_ratio"] = roundTo(hybrid->rawRatioSum / reached, 4);
    j["worst_length_ratio"] = roundTo(hybrid->worstLengthRatio, 4);
    j["shorter_than_astar"] = hybrid->shorterThanOptimum;
  }
  return j;
}

void writeText(std::ostream& out, const std::vector<MapFigures>& maps, const MapFigures& total,
               const std::vector<const Contender*>& contenders, const BenchOptions& o, const PlannerConfig& given) {
  out << "hybrid (" << modeName(given)
      << " mode) against 8-connected octile A*, A* PS (post-smoothed), JPS, JPS PS and "
         "Theta*; per query the minimum of "
      << o.repeat << " interleaved runs; field built once per map (not in the times)\n";
  out << "time: ms over the map's queries (x = / A*'s); length: mean and worst / the octile optimum\n\n";
  std::string head = format("%-24s %8s", "map", "queries");
  for (const Contender* c : contenders) head += format(" %21s", c->label);
  out << head << "\n";
  auto line = [&](const MapFigures& f) {
    const RowFigures* astar = rowOf(f, contenders, "astar");
    std::string time = format("%-24s %8zu", f.name.c_str(), f.queries), length = format("%-24s %8s", "", "");
    for (const RowFigures& r : f.rows) {
      const double ratio = astar != nullptr && astar->ms > 0 ? r.ms / astar->ms : 0.0;
      time += format(" %11.2f ms %5.2fx", r.ms, ratio);
      const double reached = r.reached ? double(r.reached) : 1.0;
      length += format(" %9.4f %7.4f %3s", r.lengthRatioSum / reached, r.worstLengthRatio,
                       r.missed ? format("-%zu", r.missed).c_str() : "");
    }
    out << time << "\n" << length << "\n";
  };
  for (const MapFigures& f : maps) line(f);
  out << std::string(33 + 22 * contenders.size(), '-') << "\n";
  line(total);
  if (const RowFigures* h = rowOf(total, contenders, "hybrid"))
    out << format(
        "\nhybrid: %.1f %% of its path length made by APF stretches, %zu of %zu reached queries answered by "
        "the A* hedge, %lld APF steps; field builds %.1f ms in all. -N after a length: queries not reached.\n",
        h->pathLength > 0 ? 100.0 * h->apfLength / h->pathLength : 0.0, h->hedgeAnswered, h->reached, (long long)h->iterations,
        total.fieldMs);
  if (total.scenMismatch) out << format("warning: %zu A* lengths differ from the .scen optimum\n", total.scenMismatch);
}

}  // namespace

int runBenchSuite(const BenchOptions& o) {
  if (o.suite == "dynamic") return runBenchDynamic(o);
  if (o.suite != "movingai") throw UsageError("--suite '" + o.suite + "': unknown (movingai, dynamic)");
  if (o.queries < 0) throw UsageError("--queries '" + std::to_string(o.queries) + "': must be 0 or more");
  const PlannerConfig config = applyFlags(defaultPlannerConfig(), o.planner);
  const std::vector<const Contender*> contenders = chooseContenders(o.planners.empty() ? kDefaultRows : o.planners);
  std::vector<MapInput> maps;
  if (o.bundled) maps = bundledMaps();
  for (const std::string& dir : o.maps)
    for (MapInput& m : folderMaps(dir, readLimitsFor(Algorithm::Hybrid, o.maxMemoryMB))) {
      // A folder's copy of a map already in the suite (same name, same cells) is counted once.
      const bool seen =
          std::any_of(maps.begin(), maps.end(), [&](const MapInput& k) { return k.name == m.name && k.grid == m.grid; });
      if (!seen) maps.push_back(std::move(m));
    }
  if (maps.empty()) throw UsageError("bench --suite movingai: no maps (--no-bundled needs --maps DIR)");

  Output output(o.output);
  std::ostream& out = output.stream();
  MapFigures total;
  total.name = "all";
  total.rows.resize(contenders.size());
  std::vector<MapFigures> rows;
  for (const MapInput& m : maps) {
    rows.push_back(measureMap(m, o, config, contenders));
    const MapFigures& f = rows.back();
    total.queries += f.queries;
    total.optimumKnown += f.optimumKnown;
    total.scenMismatch += f.scenMismatch;
    total.fieldMs += f.fieldMs;
    for (std::size_t i = 0; i < contenders.size(); ++i) total.rows[i].add(f.rows[i]);
  }
  bool allReached = true;
  for (const RowFigures& r : total.rows) allReached = allReached && r.missed == 0;
  if (o.format == "json") {
    Json j;
    j["suite"] = "movingai";
    j["repeat"] = o.repeat;
    j["mode"] = modeName(config);
    j["time"] = "planning time only, minimum of `repeat` interleaved runs per query; field build apart (field_ms)";
    j["length"] = "path length / the 8-connected octile optimum (A*'s), over the queries each planner reached";
    Json list = Json::array();
    for (const MapFigures& f : rows) list.push_back(figuresJson(f, contenders));
    j["maps"] = std::move(list);
    j["total"] = figuresJson(total, contenders);
    out << j.dump(2) << "\n";
  } else {
    writeText(out, rows, total, contenders, o, config);
  }
  output.finish();
  return allReached ? kExitReached : kExitNotReached;
}

}  // namespace fieldstar::cli
