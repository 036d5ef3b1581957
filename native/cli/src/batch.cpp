// fieldstar CLI: `fieldstar batch`, every query of a Moving AI scenario file on one map.
#include "commands.hpp"
#include "report.hpp"

#include "fieldstar/io/files.hpp"
#include "fieldstar/io/movingai.hpp"

#include <CLI/CLI.hpp>

#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace fieldstar::cli {

namespace {
constexpr double kOptimumTolerance = 1e-3;  // .scen lengths are printed with 5 decimals

bool fileExists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string endsWithScen(const std::string& path) {
  const std::string suffix = ".scen";
  if (path.size() > suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0)
    return path.substr(0, path.size() - suffix.size());
  return "";
}
/// Hard bound on --jobs: more threads than this only cost memory (one planner each).
constexpr long kMaxJobs = 256;

/// --jobs as typed: a whole number from 1 to kMaxJobs; not given: one per core.
std::size_t parseJobs(const std::string& text, bool given) {
  if (!given) return std::max(1u, std::thread::hardware_concurrency());
  bool digits = !text.empty() && text.size() <= 6;
  for (char c : text) digits = digits && c >= '0' && c <= '9';
  const long n = digits ? std::stol(text) : 0;
  if (!digits || n < 1 || n > kMaxJobs)
    throw UsageError("--jobs '" + text + "': must be a whole number from 1 to " + std::to_string(kMaxJobs));
  return std::size_t(n);
}

/// What the output needs of one query's run (the planner's result is reused by its next query).
struct QueryOutcome {
  Status status = Status::Running;
  double length = 0.0;
  double elapsedMs = 0.0;
  std::int64_t expansions = 0;
  std::int64_t iterations = 0;
  double clearance = 0.0;  ///< pathClearance on the uninflated map [cells]; +inf without a path
};

QueryOutcome outcomeOf(const PlanResult& r, const OccupancyGrid& map) {
  return QueryOutcome{r.status,     r.length,     r.elapsedMs,
                      r.expansions, r.iterations, pathClearance(map, r.path, kReportedClearanceLimit)};
}

/// Runs queries [0, count) on `planners.size()` threads, one planner each, taking queries in turn
/// from a shared counter; `emit(k, outcome)` is called on the calling thread for k = 0, 1, ... in
/// order, as soon as query k is done. Each query's result does not depend on the queries its
/// planner ran before, so the output is the same for any number of threads.
template <class Emit>
void runInOrder(const std::vector<std::unique_ptr<Planner>>& planners, const OccupancyGrid& map,
                const std::vector<io::ScenQuery>& queries, std::size_t count, Emit emit) {
  std::vector<QueryOutcome> outcomes(count);
  std::vector<char> done(count, 0);
  std::mutex mutex;
  std::condition_variable ready;
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  auto work = [&](Planner& planner) {
    try {
      for (std::size_t k = next++; k < count; k = next++) {
        const io::ScenQuery& q = queries[k];
        const PlanResult& r = planner.plan(Query{centreOf(q.start), centreOf(q.goal)});
        const QueryOutcome outcome = outcomeOf(r, map);
        std::lock_guard<std::mutex> lock(mutex);
        outcomes[k] = outcome;
        done[k] = 1;
        ready.notify_one();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
      next = count;  // the others stop after their current query
      ready.notify_one();
    }
  };
  if (planners.size() == 1) {  // on this thread, each query written as soon as it is done
    for (std::size_t k = 0; k < count; ++k) {
      const io::ScenQuery& q = queries[k];
      const PlanResult& r = planners[0]->plan(Query{centreOf(q.start), centreOf(q.goal)});
      emit(k, outcomeOf(r, map));
    }
    return;
  }
  std::vector<std::thread> threads;
  for (const auto& planner : planners) threads.emplace_back(work, std::ref(*planner));
  for (std::size_t k = 0; k < count; ++k) {
    QueryOutcome outcome;
    {
      std::unique_lock<std::mutex> lock(mutex);
      ready.wait(lock, [&] { return done[k] != 0 || failure; });
      if (failure) break;
      outcome = outcomes[k];
    }
    emit(k, outcome);
  }
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}
/// The checks on the flags that need no file; returns the map's path (--map, or the .scen's name without .scen).
std::string checkBatchFlags(const BatchOptions& o) {
  if (o.format != "json" && o.format != "text") throw UsageError("--format '" + o.format + "': must be json or text");
  if (o.scen.empty()) throw UsageError("batch needs --scen FILE (a Moving AI .map.scen, version 1)");
  if (o.limit < -1) throw UsageError("--limit '" + std::to_string(o.limit) + "': must be 0 or more");
  if (!o.map.empty()) return o.map;
  // Addition: M.map.scen implies M.map when --map is left out.
  const std::string mapPath = endsWithScen(o.scen);
  if (mapPath.empty() || !fileExists(mapPath)) throw UsageError("batch needs --map FILE (the map of " + o.scen + ")");
  return mapPath;
}

/// Every one of the first `count` queries is for a map of the grid's size, with free start and goal cells.
void requireQueriesFit(const OccupancyGrid& grid, const std::vector<io::ScenQuery>& queries, std::size_t count,
                       const std::string& scen, const std::string& mapPath) {
  for (std::size_t k = 0; k < count; ++k) {
    const io::ScenQuery& q = queries[k];
    const std::string at = scen + ":" + std::to_string(q.line) + ": ";
    if ((q.mapWidth != 0 || q.mapHeight != 0) && (q.mapWidth != grid.width() || q.mapHeight != grid.height()))
      throw UsageError(at + "query is for a " + std::to_string(q.mapWidth) + "x" + std::to_string(q.mapHeight) + " map, " +
                       mapPath + " is " + std::to_string(grid.width()) + "x" + std::to_string(grid.height()));
    try {
      requireFreeCell(grid, q.start, "start");
      requireFreeCell(grid, q.goal, "goal");
    } catch (const UsageError& e) {
      throw UsageError(at + e.what());
    }
  }
}

/// With --costs: the cost map's walls may cover a query's cells.
void requireQueriesOffCostWalls(const World& world, const std::vector<io::ScenQuery>& queries, std::size_t count,
                                const BatchOptions& o) {
  if (o.costs.empty()) return;
  for (std::size_t k = 0; k < count; ++k) {
    try {
      requireFreeCell(world.grid(), queries[k].start, "start");
      requireFreeCell(world.grid(), queries[k].goal, "goal");
    } catch (const UsageError& e) {
      throw UsageError(o.scen + ":" + std::to_string(queries[k].line) + ": " + e.what() + " (a wall of " + o.costs + ")");
    }
  }
}

/// One planner per thread (at most one per query), after checking that they all fit the memory budget.
std::vector<std::unique_ptr<Planner>> makeBatchPlanners(Algorithm algo, World& world, const PlannerConfig& config,
                                                        std::size_t jobs, std::size_t count, double maxMemoryMB) {
  const std::size_t plannerCount = std::max<std::size_t>(1, std::min(jobs, count));
  // Each thread's planner holds its own search and path: the budget counts them all.
  MemoryEstimate need = estimateMemory(algo, world.grid().width(), world.grid().height(), config);
  need.search *= plannerCount;
  need.path *= plannerCount;
  need.history *= plannerCount;
  requireMemory(need, maxMemoryMB, "batch with " + std::to_string(plannerCount) + " jobs");
  std::vector<std::unique_ptr<Planner>> planners;
  for (std::size_t j = 0; j < plannerCount; ++j)
    planners.push_back(makePlanner(algo, world, config));  // each refuses a run over the budget first
  return planners;
}

/// The summary's counts and sums over the queries run so far.
struct BatchTotals {
  std::size_t reached = 0, offOptimum = 0, aboveOptimum = 0, belowOptimum = 0;
  double totalMs = 0.0;
  long long totalExpansions = 0, totalIterations = 0;

  void add(const io::ScenQuery& q, const QueryOutcome& r, bool off) {
    const bool ok = r.status == Status::Reached;
    reached += ok ? 1 : 0;
    offOptimum += ok && off ? 1 : 0;
    aboveOptimum += ok && off && r.length > q.optimalLength ? 1 : 0;  // e.g. APF detours
    belowOptimum += ok && off && r.length < q.optimalLength ? 1 : 0;  // e.g. any-angle Theta*
    totalMs += r.elapsedMs;
    totalExpansions += r.expansions;
    totalIterations += r.iterations;
  }
};

/// The line of query `k` (json or text).
void writeQueryLine(std::ostream& out, const std::string& outputFormat, std::size_t k, const io::ScenQuery& q,
                    const QueryOutcome& r, bool off) {
  const bool ok = r.status == Status::Reached;
  if (outputFormat == "json") {
    Json j;
    j["id"] = k;
    j["start"] = cellJson(q.start);
    j["goal"] = cellJson(q.goal);
    j["status"] = std::string(statusName(r.status));
    j["length"] = r.length;
    j["clearance"] = std::isfinite(r.clearance) ? Json(roundTo(r.clearance, 6)) : Json(nullptr);
    j["optimal"] = q.optimalLength;
    j["time_ms"] = roundTo(r.elapsedMs, 6);
    j["expansions"] = r.expansions;
    j["bucket"] = q.bucket;
    j["off_optimum"] = off;
    if (r.iterations > 0) j["iterations"] = r.iterations;
    out << j.dump() << "\n";
  } else {
    out << format("%6zu %-9s %-9s %-15s %12.5f %12.5f %10.4f %10ld%s\n", k, cellText(q.start).c_str(), cellText(q.goal).c_str(),
                  std::string(statusName(r.status)).c_str(), r.length, q.optimalLength, r.elapsedMs, r.expansions,
                  ok && off ? "  off optimum" : "");
  }
}

/// What the summary line says besides the totals.
struct BatchSetup {
  std::size_t count;
  const World& world;
  Algorithm algo;
  const PlannerConfig& config;
  const std::string& mapPath;
  const std::string& scen;
};

void writeSummaryJson(std::ostream& out, const BatchTotals& t, const BatchSetup& b) {
  const double meanMs = b.count > 0 ? t.totalMs / double(b.count) : 0.0;
  Json s;
  s["summary"] = true;
  s["queries"] = b.count;
  s["reached"] = t.reached;
  s["off_optimum"] = t.offOptimum;
  s["above_optimum"] = t.aboveOptimum;
  s["below_optimum"] = t.belowOptimum;
  s["total_ms"] = roundTo(t.totalMs, 6);
  s["mean_ms"] = roundTo(meanMs, 6);
  if (t.totalExpansions > 0) s["ns_per_expansion"] = roundTo(t.totalMs * 1e6 / double(t.totalExpansions), 3);
  else s["ns_per_expansion"] = nullptr;
  s["expansions"] = t.totalExpansions;
  s["iterations"] = t.totalIterations;
  s["field_ms"] = roundTo(b.world.fieldBuildMs(), 6);
  s["algo"] = std::string(algorithmName(b.algo));
  s["connectivity"] = b.config.astar.connectivity;
  s["heuristic"] = std::string(heuristicName(b.config.astar.heuristic));
  s["radius"] = b.config.footprint.radius;
  s["map"] = b.mapPath;
  s["scen"] = b.scen;
  s["size"] = Json::array({b.world.grid().width(), b.world.grid().height()});
  out << s.dump() << "\n";
}

void writeSummaryText(std::ostream& out, const BatchTotals& t, const BatchSetup& b) {
  const double meanMs = b.count > 0 ? t.totalMs / double(b.count) : 0.0;
  const double nsPerExpansion = t.totalExpansions > 0 ? t.totalMs * 1e6 / double(t.totalExpansions) : 0.0;
  const std::string nsText = t.totalExpansions > 0 ? format("%.1f", nsPerExpansion) : std::string("-");
  out << format(
      "summary: %zu queries, %zu reached, %zu off the optimum by more than %g (%zu longer, %zu shorter); total %.3f ms, mean "
      "%.4f ms, "
      "%s ns per expansion (%lld expansions); field build %.3f ms; %s, %d-connected %s on %s\n",
      b.count, t.reached, t.offOptimum, kOptimumTolerance, t.aboveOptimum, t.belowOptimum, t.totalMs, meanMs, nsText.c_str(),
      t.totalExpansions, b.world.fieldBuildMs(), std::string(algorithmName(b.algo)).c_str(), b.config.astar.connectivity,
      std::string(heuristicName(b.config.astar.heuristic)).c_str(), b.mapPath.c_str());
}

/// Runs the queries, writing one line each in file order; returns the totals.
BatchTotals runQueries(std::ostream& out, const std::string& outputFormat, const std::vector<std::unique_ptr<Planner>>& planners,
                       const OccupancyGrid& map, const std::vector<io::ScenQuery>& queries, std::size_t count) {
  BatchTotals totals;
  if (outputFormat == "text")
    out << format("%6s %-9s %-9s %-15s %12s %12s %10s %10s\n", "id", "start", "goal", "status", "length", "optimal", "time_ms",
                  "expansions");
  Progress progress(count);
  runInOrder(planners, map, queries, count, [&](std::size_t k, const QueryOutcome& r) {
    const io::ScenQuery& q = queries[k];
    const bool off = r.status != Status::Reached || std::abs(r.length - q.optimalLength) > kOptimumTolerance;
    totals.add(q, r, off);
    writeQueryLine(out, outputFormat, k, q, r, off);
    progress.update(k + 1);
  });
  progress.clear();
  return totals;
}
}  // namespace

int runBatch(const BatchOptions& o) {
  const std::string mapPath = checkBatchFlags(o);
  const Algorithm algo = parseAlgorithmFlag(o.planner.algo.empty() ? "astar" : o.planner.algo);
  const std::size_t jobs = parseJobs(o.jobs, o.jobsGiven);
  const PlannerConfig config = applyFlags(defaultPlannerConfig(), o.planner);
  requireMemoryFlag(o.maxMemoryMB);
  const io::ReadLimits limits = readLimitsFor(algo, o.maxMemoryMB);

  OccupancyGrid grid = io::loadMap(mapPath, limits);
  const std::vector<io::ScenQuery> queries = io::parseMovingAiScen(io::readFile(o.scen, limits.maxFileBytes), o.scen, limits);
  const std::size_t count = o.limit < 0 ? queries.size() : std::min(queries.size(), std::size_t(o.limit));
  requireQueriesFit(grid, queries, count, o.scen, mapPath);

  Output output(o.output);
  // One world (grid + distance field) and one planner per thread for every query: A* keeps its
  // search buffers. The planners are made here, so a distance field is built before any thread.
  World world(std::move(grid), config.field);
  world.setMemoryLimitMB(o.maxMemoryMB);
  applyCostsFlag(world, o.costs, limits);
  requireQueriesOffCostWalls(world, queries, count, o);
  const auto planners = makeBatchPlanners(algo, world, config, jobs, count, o.maxMemoryMB);

  const BatchTotals totals = runQueries(output.stream(), o.format, planners, world.grid(), queries, count);
  const BatchSetup setup{count, world, algo, config, mapPath, o.scen};
  if (o.format == "json") writeSummaryJson(output.stream(), totals, setup);
  else writeSummaryText(output.stream(), totals, setup);
  output.finish();
  return totals.reached == count ? kExitReached : kExitNotReached;
}

Command batchCommand() {
  const auto o = std::make_shared<BatchOptions>();
  const auto jobsOption = std::make_shared<CLI::Option*>(nullptr);
  Command c;
  c.name = "batch";
  c.description = "Run every query of a Moving AI scenario file (.map.scen, version 1)";
  c.addFlags = [o, jobsOption](CLI::App& app) {
    app.add_option("--map", o->map, "the Moving AI .map (default: the .scen name without .scen)")->type_name("FILE");
    addCostsFlag(app, o->costs);
    app.add_option("--scen", o->scen, "the Moving AI .map.scen")->type_name("FILE")->required();
    app.add_option("--limit", o->limit, "run only the first N queries")->type_name("N");
    addOutputFlags(app, o->format, "json | text (default json: one line per query, then a summary line)", o->output,
                   o->maxMemoryMB);
    *jobsOption = app.add_option("--jobs", o->jobs,
                                 "worker threads, each with its own planner (default: the machine's cores); the output is "
                                 "the same for every N, in file order")
                      ->type_name("N");
  };
  c.planner = &o->planner;
  c.defaultAlgo = "astar";
  c.run = [o, jobsOption] {
    o->jobsGiven = (*jobsOption)->count() > 0;
    return runBatch(*o);
  };
  return c;
}

}  // namespace fieldstar::cli
