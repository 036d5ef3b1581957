// fieldstar CLI: `fieldstar bench --suite dynamic`: the simulation (fieldstar::Simulation) on the
// seeded hard scenes (corridorDynamicScene) and the built-in moving_* scenarios, for the hybrid,
// A* and traditional APF: reached, collisions, clearance, replans. docs/algorithm.md section 9
// holds the table it prints.
#include "commands.hpp"
#include "report.hpp"

#include "fieldstar/assets.hpp"
#include "fieldstar/generate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fieldstar::cli {

namespace {

constexpr int kDefaultScenes = 200;

struct Variant {
  Algorithm algorithm;
  PlannerConfig config;
  std::string label;
};

struct Figures {
  int runs = 0, reached = 0, collisions = 0, timeouts = 0, noPath = 0;
  double smallestClearance = std::numeric_limits<double>::infinity();  ///< over runs without a collision
  std::vector<double> clearances;                                        ///< each run's min_clearance
  long replans = 0;
  double seconds = 0.0;  ///< simulated time of reached runs [s]

  void add(const Simulation& sim) {
    ++runs;
    switch (sim.status()) {
      case SimulationStatus::Reached: ++reached; seconds += sim.time(); break;
      case SimulationStatus::Collision: ++collisions; break;
      case SimulationStatus::Timeout: ++timeouts; break;
      default: ++noPath; break;
    }
    if (sim.status() != SimulationStatus::Collision) smallestClearance = std::min(smallestClearance, sim.minClearance());
    clearances.push_back(sim.minClearance());
    replans += sim.replans();
  }
  double median() const {
    if (clearances.empty()) return 0.0;
    std::vector<double> c = clearances;
    std::nth_element(c.begin(), c.begin() + std::ptrdiff_t(c.size() / 2), c.end());
    return c[c.size() / 2];
  }
  int below(double margin) const {
    return int(std::count_if(clearances.begin(), clearances.end(), [&](double c) { return c < margin; }));
  }
};

Json figuresJson(const Figures& f, double margin) {
  Json j;
  j["runs"] = f.runs;
  j["reached"] = f.reached;
  j["collisions"] = f.collisions;
  j["timeouts"] = f.timeouts;
  j["no_path"] = f.noPath;
  j["smallest_clearance"] = std::isfinite(f.smallestClearance) ? Json(roundTo(f.smallestClearance, 4)) : Json(nullptr);
  j["median_clearance"] = roundTo(f.median(), 4);
  j["runs_below_margin"] = f.below(margin);
  j["replans_per_run"] = f.runs ? roundTo(double(f.replans) / f.runs, 3) : 0.0;
  j["mean_time_reached"] = f.reached ? roundTo(f.seconds / f.reached, 3) : 0.0;
  return j;
}

std::vector<Variant> variantsOf(const PlannerConfig& base) {
  std::vector<Variant> out;
  for (Algorithm a : {Algorithm::Hybrid, Algorithm::AStar, Algorithm::Apf}) out.push_back({a, base, std::string(algorithmName(a))});
  return out;
}

std::unique_ptr<Simulation> simulate(const DynamicScene& s, const Variant& v, double memoryMB) {
  SimulationParams params;
  params.memoryLimitMB = memoryMB;
  auto sim = std::make_unique<Simulation>(s.grid, s.start, s.goal, s.robot, s.moving, v.algorithm, v.config, params);
  sim->run();
  return sim;
}

DynamicScene builtIn(const std::string& name) {
  io::Scenario sc = assets::loadScenario(name);
  DynamicScene s;
  s.grid = std::move(sc.grid);
  s.start = centreOf(sc.start);
  s.goal = centreOf(sc.goal);
  s.robot = sc.robot;
  s.moving = std::move(sc.moving);
  return s;
}

}  // namespace

int runBenchDynamic(const BenchOptions& o) {
  if (o.queries < 0) throw UsageError("--queries '" + std::to_string(o.queries) + "': must be 0 or more");
  const int scenes = o.queries == 0 || o.queries == 200 ? kDefaultScenes : o.queries;
  const PlannerConfig config = applyFlags(defaultPlannerConfig(), o.planner);
  const double margin = SimulationParams{}.safetyMargin;
  const std::vector<Variant> variants = variantsOf(config);
  std::vector<Figures> hard(variants.size());
  Progress progress{std::size_t(scenes)};
  for (int seed = 1; seed <= scenes; ++seed) {
    const DynamicScene s = corridorDynamicScene(std::uint64_t(seed));
    for (std::size_t v = 0; v < variants.size(); ++v) hard[v].add(*simulate(s, variants[v], o.maxMemoryMB));
    progress.update(std::size_t(seed));
  }
  progress.clear();
  std::vector<std::string> names;
  for (const std::string& n : assets::scenarioNames())
    if (n.rfind("moving_", 0) == 0) names.push_back(n);
  struct BuiltInRun {
    std::string scenario, label;
    std::unique_ptr<Simulation> sim;
  };
  std::vector<BuiltInRun> builtIns;
  for (const std::string& n : names) {
    const DynamicScene s = builtIn(n);
    for (const Variant& v : variants) builtIns.push_back({n, v.label, simulate(s, v, o.maxMemoryMB)});
  }

  Output output(o.output);
  std::ostream& out = output.stream();
  if (o.format == "json") {
    Json j;
    j["suite"] = "dynamic";
    j["scenes"] = scenes;
    j["safety_margin"] = margin;
    Json rows = Json::array();
    for (std::size_t v = 0; v < variants.size(); ++v) {
      Json r = figuresJson(hard[v], margin);
      r["variant"] = variants[v].label;
      rows.push_back(std::move(r));
    }
    j["hard"] = std::move(rows);
    Json b = Json::array();
    for (const BuiltInRun& r : builtIns)
      b.push_back({{"scenario", r.scenario}, {"variant", r.label}, {"status", std::string(simulationStatusName(r.sim->status()))},
                   {"time", roundTo(r.sim->time(), 3)}, {"replans", r.sim->replans()},
                   {"min_clearance", roundTo(r.sim->minClearance(), 4)}});
    j["built_in"] = std::move(b);
    out << j.dump(2) << "\n";
  } else {
    out << format("%d hard scenes (corridorDynamicScene seeds 1-%d: robot radius 0.8, speed 4; 6-10 discs at 0.3-0.85x "
                  "its speed); safety margin %g cells\n\n",
                  scenes, scenes, margin);
    out << format("%-16s %8s %6s %8s %6s %10s %10s %8s %8s\n", "variant", "reached", "coll", "timeout", "nopath",
                  "min clear", "med clear", "<margin", "replans");
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const Figures& f = hard[v];
      out << format("%-16s %8d %6d %8d %6d %10.3f %10.3f %8d %8.2f\n", variants[v].label.c_str(), f.reached, f.collisions,
                    f.timeouts, f.noPath, std::isfinite(f.smallestClearance) ? f.smallestClearance : 0.0, f.median(),
                    f.below(margin), f.runs ? double(f.replans) / f.runs : 0.0);
    }
    out << "\nbuilt-in scenes\n";
    out << format("%-16s %-16s %-10s %8s %8s %10s\n", "scenario", "variant", "status", "time s", "replans", "min clear");
    for (const BuiltInRun& r : builtIns)
      out << format("%-16s %-16s %-10s %8.2f %8d %10.3f\n", r.scenario.c_str(), r.label.c_str(),
                    std::string(simulationStatusName(r.sim->status())).c_str(), r.sim->time(), r.sim->replans(),
                    r.sim->minClearance());
  }
  output.finish();
  return kExitReached;
}

}  // namespace fieldstar::cli
