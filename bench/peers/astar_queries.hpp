// Shared body of bench/peers/native_astar.cpp and bench/peers/wasm_astar.cpp: 8-connected A* or
// JPS (octile, no corner cutting: the Moving AI rule) over every query of Moving AI .scen files.
//
//   <prog> [--min-seconds S] [--algo astar|jps] [--scope plan|search] MAP SCEN [MAP SCEN ...]
//
// For each map it runs one warm-up pass over all queries (it records the answers), then repeats
// whole passes until S seconds (default 0.3) of timed work have accumulated. The planner and its
// buffers are made once per map, as a batch run would. --scope plan (default) times
// Planner::plan(): query check, search, the route as path points, the result. --scope search
// times GridSearch::begin() and run() alone, what warthog's own timer covers (the start node,
// the open list and the search loop; not the path). Output, one line each:
//   map <name> queries <n> passes <p> mean_ns <per-query mean> expansions <per pass> status_fail <n>
//       cpu_ns <per-query mean of the thread's CPU time>
//   len <name> <query index> <path length, or -1 when not reached>
#pragma once

#include "fieldstar/astar.hpp"
#include "fieldstar/jps.hpp"
#include "fieldstar/io/movingai.hpp"

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace fieldstar_peers {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    std::exit(2);
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string stem(const std::string& path) {
  std::string s = path.substr(path.find_last_of('/') + 1);
  const auto dot = s.find('.');
  return dot == std::string::npos ? s : s.substr(0, dot);
}

/// CPU time of this thread [s]: unlike the wall clock it leaves out the time other processes on a
/// shared machine take from us (the table reports the wall clock, like the peers).
inline double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

inline int runQueries(int argc, char** argv) {
  using namespace fieldstar;
  using Clock = std::chrono::steady_clock;
  double minSeconds = 0.3;
  std::string algo = "astar", scope = "plan";
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--min-seconds" && i + 1 < argc) minSeconds = std::atof(argv[++i]);
    else if (a == "--algo" && i + 1 < argc) algo = argv[++i];
    else if (a == "--scope" && i + 1 < argc) scope = argv[++i];
    else files.push_back(a);
  }
  if (files.empty() || files.size() % 2 != 0 || (algo != "astar" && algo != "jps") || (scope != "plan" && scope != "search")) {
    std::fprintf(stderr, "usage: %s [--min-seconds S] [--algo astar|jps] [--scope plan|search] MAP SCEN [MAP SCEN ...]\n",
                 argv[0]);
    return 2;
  }
  for (std::size_t f = 0; f < files.size(); f += 2) {
    const OccupancyGrid grid = io::parseMovingAiMap(slurp(files[f]), files[f]);
    const std::vector<io::ScenQuery> scen = io::parseMovingAiScen(slurp(files[f + 1]), files[f + 1]);
    std::vector<Query> queries;
    queries.reserve(scen.size());
    for (const auto& q : scen) queries.push_back(Query{centreOf(q.start), centreOf(q.goal)});
    GridSearch engine(grid);
    const SearchKind kind = algo == "jps" ? SearchKind::JumpPoint : SearchKind::AStar;
    AStarPlanner astar(grid, defaultAStarParams());  // 8-connected, octile
    JpsPlanner jps(grid, defaultAStarParams());
    Planner& planner = algo == "jps" ? static_cast<Planner&>(jps) : static_cast<Planner&>(astar);
    std::vector<double> lengths(queries.size(), -1.0);
    long expansions = 0, failed = 0;
    for (std::size_t i = 0; i < queries.size(); ++i) {  // warm-up pass, also records the answers
      const PlanResult& r = planner.plan(queries[i]);
      expansions += r.expansions;
      if (r.status == Status::Reached) lengths[i] = r.length;
      else ++failed;
    }
    if (scope == "search")  // its own warm-up: the engine sizes its buffers on the first query
      for (const io::ScenQuery& q : scen) {
        engine.begin(q.start, q.goal, defaultAStarParams(), kind);
        engine.run(std::numeric_limits<std::int64_t>::max(), nullptr, Algorithm::AStar);
      }
    double seconds = 0.0, cpuSeconds = 0.0;
    long passes = 0;
    volatile double sink = 0.0;
    while (passes == 0 || seconds < minSeconds) {
      const double c0 = threadCpuSeconds();
      const auto t0 = Clock::now();
      if (scope == "plan") {
        for (const Query& q : queries) sink = sink + planner.plan(q).length;
      } else {
        for (const io::ScenQuery& q : scen) {
          engine.begin(q.start, q.goal, defaultAStarParams(), kind);
          sink = sink + double(engine.run(std::numeric_limits<std::int64_t>::max(), nullptr, Algorithm::AStar));
        }
      }
      seconds += std::chrono::duration<double>(Clock::now() - t0).count();
      cpuSeconds += threadCpuSeconds() - c0;
      ++passes;
    }
    const std::string name = stem(files[f]);
    const double perQuery = 1e9 / double(passes) / double(queries.size());
    std::printf("map %s queries %zu passes %ld mean_ns %.1f expansions %ld status_fail %ld cpu_ns %.1f\n", name.c_str(),
                queries.size(), passes, seconds * perQuery, expansions, failed, cpuSeconds * perQuery);
    for (std::size_t i = 0; i < queries.size(); ++i) std::printf("len %s %zu %.6f\n", name.c_str(), i, lengths[i]);
  }
  return 0;
}

}  // namespace fieldstar_peers
