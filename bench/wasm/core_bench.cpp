// fieldstar_core_bench: the search core alone (no SDL, no Google Benchmark), one program built twice,
// natively and with em++ (run under node), so bench/wasm/run can put the two side by side.
//
//   fieldstar_core_bench [--min-seconds S] [--queries N] MAPS_DIR
//
// MAPS_DIR holds the Moving AI maps and .scen files (assets/maps; under node, -sNODERAWFS=1 reads
// them). Workloads, each over a fixed input:
//   astar-<map>, jps-<map>  GridSearch::begin() + run() (8-connected, octile) over N queries of
//                           <map>.map.scen (evenly spaced over the file; default 60), one pass = all N
//   hybrid-case2            the hybrid planner's plan() on Case II, its field built once
//   field-case2             a new DistanceField of Case II (460 x 360), allocation included
//   field-1024              DistanceField::build() of a 1024^2 random map (20 % blocked) into its buffers
// Each workload runs one warm-up pass, then whole passes until S seconds (default 0.5) have been
// timed; it prints the fastest pass (the least disturbed by other processes) and a check value that
// both builds must agree on (expansions, or a sum over the field):
//   <workload> min_ns <fastest pass> passes <n> check <value>
#include "fieldstar/assets.hpp"
#include "fieldstar/astar.hpp"
#include "fieldstar/field.hpp"
#include "fieldstar/generate.hpp"
#include "fieldstar/io/movingai.hpp"
#include "fieldstar/world.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {
using namespace fieldstar;

struct Options {
  double minSeconds = 0.5;
  std::size_t queries = 60;
  std::string mapsDir;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs `pass` (which returns its check value) once to warm up, then until `minSeconds` of passes
/// are timed; prints the fastest pass [ns].
void measure(const std::string& name, double minSeconds, const std::function<double()>& pass) {
  using Clock = std::chrono::steady_clock;
  const double check = pass();
  double fastest = std::numeric_limits<double>::infinity(), total = 0.0;
  long passes = 0;
  volatile double sink = 0.0;
  while (passes < 3 || total < minSeconds) {
    const auto t0 = Clock::now();
    sink = sink + pass();
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    fastest = std::min(fastest, s);
    total += s;
    ++passes;
  }
  std::printf("%s min_ns %.0f passes %ld check %.6g\n", name.c_str(), fastest * 1e9, passes, check);
  std::fflush(stdout);
}

/// Query k of n taken at index floor(k * size / n), as bench/peers/run selects them.
std::vector<io::ScenQuery> spacedQueries(const std::vector<io::ScenQuery>& all, std::size_t n) {
  if (n == 0 || n >= all.size()) return all;
  std::vector<io::ScenQuery> picked;
  for (std::size_t k = 0; k < n; ++k) picked.push_back(all[k * all.size() / n]);
  return picked;
}

void benchSearches(const Options& o, const std::string& map) {
  const std::string base = o.mapsDir + "/" + map + ".map";
  const OccupancyGrid grid = io::parseMovingAiMap(slurp(base), base);
  const auto queries = spacedQueries(io::parseMovingAiScen(slurp(base + ".scen"), base + ".scen"), o.queries);
  GridSearch engine(grid);
  for (const SearchKind kind : {SearchKind::AStar, SearchKind::JumpPoint}) {
    const auto pass = [&] {
      double expansions = 0.0;
      for (const io::ScenQuery& q : queries) {
        engine.begin(q.start, q.goal, defaultAStarParams(), kind);
        engine.run(std::numeric_limits<std::int64_t>::max(), nullptr, Algorithm::AStar);
        expansions += double(engine.expansions());
      }
      return expansions;
    };
    measure(std::string(kind == SearchKind::AStar ? "astar-" : "jps-") + map, o.minSeconds, pass);
  }
}

void benchHybridAndField(const Options& o) {
  const io::Scenario s = assets::loadScenario("case2");
  const World world(s.grid, s.config.field);
  auto planner = makePlanner(Algorithm::Hybrid, world, s.config);
  const Query q{centreOf(s.start), centreOf(s.goal)};
  measure("hybrid-case2", o.minSeconds, [&] { return double(planner->plan(q).expansions); });
  measure("field-case2", o.minSeconds, [&] {
    const DistanceField field(s.grid, s.config.field.borderIsObstacle, s.config.field.minimumDistance);
    return field.rhoAt(s.grid.width() / 2, s.grid.height() / 2);
  });
  const OccupancyGrid clutter = randomClutter(1024, 1024, 0.2, 42);
  DistanceField field(clutter);
  measure("field-1024", o.minSeconds, [&] {
    field.build(clutter);
    return field.rhoAt(512, 512) + field.rhoAt(100, 900);
  });
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--min-seconds" && i + 1 < argc) o.minSeconds = std::atof(argv[++i]);
    else if (a == "--queries" && i + 1 < argc) o.queries = std::size_t(std::atol(argv[++i]));
    else if (o.mapsDir.empty() && a.rfind("--", 0) != 0) o.mapsDir = a;
    else throw std::invalid_argument("unknown argument '" + a + "'");
  }
  if (o.mapsDir.empty()) throw std::invalid_argument("no MAPS_DIR given");
  if (!(o.minSeconds >= 0.0 && o.minSeconds <= 600.0)) throw std::invalid_argument("--min-seconds: 0..600");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    for (const char* map : {"arena", "lak304d", "64room_000"}) benchSearches(o, map);
    benchHybridAndField(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fieldstar_core_bench: %s\nusage: fieldstar_core_bench [--min-seconds S] [--queries N] MAPS_DIR\n",
                 e.what());
    return 2;
  }
  return 0;
}
