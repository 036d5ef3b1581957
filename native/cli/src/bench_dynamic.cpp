// fieldstar CLI: `fieldstar bench --suite dynamic`: the simulation (fieldstar::Simulation) on the
// seeded hard scenes (corridorDynamicScene) and the built-in moving_* scenarios, for the hybrid,
// A* and traditional APF with and without prediction, and the space-time reference (predict
// exact): reached, collisions, clearance, time within the margin, replans and their cost.
// An A* replan's expansions (D* Lite) are set beside a fresh A* plan's on the same grid from the
// same point (SimulationParams::compareFullPlans). docs/algorithm.md section 9 holds the table it prints.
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

/// One run and, for A*, the full plans beside its replans.
struct Run {
  std::unique_ptr<Simulation> sim;
  std::int64_t fullExpansions = 0;  ///< full A* plans at the replans' moments, summed
  double fullMs = 0.0;
  int fullPlans = 0;
};

struct Figures {
  int runs = 0, reached = 0, collisions = 0, timeouts = 0, noPath = 0;
  double smallestClearance = std::numeric_limits<double>::infinity();  ///< over runs without a collision
  std::vector<double> clearances;                                      ///< each run's min_clearance
  double belowMargin = 0.0;                                            ///< sum of time_below_margin
  long replans = 0;
  PlanCost first, again;
  std::int64_t fullExpansions = 0;
  double fullMs = 0.0;
  int fullPlans = 0;

  void add(const Run& r) {
    const Simulation& sim = *r.sim;
    ++runs;
    switch (sim.status()) {
      case SimulationStatus::Reached: ++reached; break;
      case SimulationStatus::Collision: ++collisions; break;
      case SimulationStatus::Timeout: ++timeouts; break;
      default: ++noPath; break;
    }
    if (sim.status() != SimulationStatus::Collision) smallestClearance = std::min(smallestClearance, sim.minClearance());
    clearances.push_back(sim.minClearance());
    belowMargin += sim.timeBelowMargin();
    replans += sim.replans();
    for (auto [from, to] : {std::pair{&sim.firstPlanCost(), &first}, std::pair{&sim.replanCost(), &again}}) {
      to->plans += from->plans;
      to->ms += from->ms;
      to->expansions += from->expansions;
      to->iterations += from->iterations;
      to->repaired += from->repaired;
    }
    fullExpansions += r.fullExpansions;
    fullMs += r.fullMs;
    fullPlans += r.fullPlans;
  }
  double median() const {
    if (clearances.empty()) return 0.0;
    std::vector<double> c = clearances;
    std::nth_element(c.begin(), c.begin() + std::ptrdiff_t(c.size() / 2), c.end());
    return c[c.size() / 2];
  }
  double perReplan(double total) const { return again.plans ? total / again.plans : 0.0; }
  /// Replan expansions / a full A* plan's at the same moments (A* variants), else 0.
  double replanRatio() const { return fullExpansions > 0 ? double(again.expansions) / double(fullExpansions) : 0.0; }
};

Json figuresJson(const Figures& f) {
  Json j;
  j["runs"] = f.runs;
  j["reached"] = f.reached;
  j["collisions"] = f.collisions;
  j["timeouts"] = f.timeouts;
  j["no_path"] = f.noPath;
  j["smallest_clearance"] = std::isfinite(f.smallestClearance) ? Json(roundTo(f.smallestClearance, 4)) : Json(nullptr);
  j["median_clearance"] = roundTo(f.median(), 4);
  j["time_below_margin"] = f.runs ? roundTo(f.belowMargin / f.runs, 4) : 0.0;
  j["replans_per_run"] = f.runs ? roundTo(double(f.replans) / f.runs, 3) : 0.0;
  j["plan_expansions"] = f.first.plans ? roundTo(double(f.first.expansions) / f.first.plans, 1) : 0.0;
  j["plan_ms"] = f.first.plans ? roundTo(f.first.ms / f.first.plans, 4) : 0.0;
  j["replan_expansions"] = roundTo(f.perReplan(double(f.again.expansions)), 1);
  j["replan_ms"] = roundTo(f.perReplan(f.again.ms), 4);
  j["incremental_replans"] = f.again.repaired;
  if (f.fullPlans > 0) {
    j["full_replan_expansions"] = roundTo(double(f.fullExpansions) / f.fullPlans, 1);
    j["full_replan_ms"] = roundTo(f.fullMs / f.fullPlans, 4);
    j["replan_expansion_ratio"] = roundTo(f.replanRatio(), 4);
  }
  return j;
}

std::vector<Variant> variantsOf(const PlannerConfig& base) {
  std::vector<Variant> out;
  for (Prediction p : {Prediction::Velocity, Prediction::None})
    for (Algorithm a : {Algorithm::Hybrid, Algorithm::AStar, Algorithm::Apf}) {
      PlannerConfig c = base;
      c.prediction.mode = p;
      out.push_back({a, c, std::string(algorithmName(a)) + " " + std::string(predictionName(p))});
    }
  PlannerConfig exact = base;
  exact.prediction.mode = Prediction::Exact;
  out.push_back({Algorithm::AStar, exact, "reference exact"});
  return out;
}

Run simulate(const DynamicScene& s, const Variant& v, double memoryMB) {
  SimulationParams params;
  params.memoryLimitMB = memoryMB;
  params.compareFullPlans = true;  // A* replans beside fresh A* plans on the same grids
  Run r;
  r.sim = std::make_unique<Simulation>(s.grid, s.start, s.goal, s.robot, s.moving, v.algorithm, v.config, params);
  r.sim->run();
  const PlanCost& again = r.sim->replanCost();
  if (again.fullExpansions > 0) {
    r.fullExpansions = again.fullExpansions;
    r.fullMs = again.fullMs;
    r.fullPlans = again.plans;
  }
  return r;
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

void printTable(std::ostream& out, const std::vector<std::string>& labels, const std::vector<Figures>& rows) {
  out << format("%-18s %5s %5s %5s %5s %7s %7s %7s %8s %9s %9s %9s %6s\n", "variant", "runs", "reach", "coll", "tout", "min cl",
                "med cl", "<margin", "replans", "plan exp", "repl exp", "full exp", "ratio");
  for (std::size_t v = 0; v < rows.size(); ++v) {
    const Figures& f = rows[v];
    out << format("%-18s %5d %5d %5d %5d %7.3f %7.3f %6.2f%% %8.2f %9.0f %9.0f %9s %6s\n", labels[v].c_str(), f.runs, f.reached,
                  f.collisions, f.timeouts, std::isfinite(f.smallestClearance) ? f.smallestClearance : 0.0, f.median(),
                  f.runs ? 100.0 * f.belowMargin / f.runs : 0.0, f.runs ? double(f.replans) / f.runs : 0.0,
                  f.first.plans ? double(f.first.expansions) / f.first.plans : 0.0, f.perReplan(double(f.again.expansions)),
                  f.fullPlans ? format("%.0f", double(f.fullExpansions) / f.fullPlans).c_str() : "-",
                  f.fullPlans ? format("%.3f", f.replanRatio()).c_str() : "-");
  }
}

}  // namespace

int runBenchDynamic(const BenchOptions& o) {
  if (o.queries < 0) throw UsageError("--queries '" + std::to_string(o.queries) + "': must be 0 or more");
  const int scenes = o.queries == 0 ? kDefaultScenes : o.queries;
  const PlannerConfig config = applyFlags(defaultPlannerConfig(), o.planner);
  const std::vector<Variant> variants = variantsOf(config);
  std::vector<std::string> labels;
  for (const Variant& v : variants) labels.push_back(v.label);
  std::vector<Figures> hard(variants.size());
  Progress progress{std::size_t(scenes)};
  for (int seed = 1; seed <= scenes; ++seed) {
    const DynamicScene s = corridorDynamicScene(std::uint64_t(seed));
    for (std::size_t v = 0; v < variants.size(); ++v) hard[v].add(simulate(s, variants[v], o.maxMemoryMB));
    progress.update(std::size_t(seed));
  }
  progress.clear();
  std::vector<std::string> names;  // --no-bundled: the hard scenes alone
  for (const std::string& n : assets::scenarioNames())
    if (o.bundled && n.rfind("moving_", 0) == 0) names.push_back(n);
  std::vector<std::vector<Figures>> builtIns(names.size(), std::vector<Figures>(variants.size()));
  for (std::size_t n = 0; n < names.size(); ++n) {
    const DynamicScene s = builtIn(names[n]);
    for (std::size_t v = 0; v < variants.size(); ++v) builtIns[n][v].add(simulate(s, variants[v], o.maxMemoryMB));
  }

  Output output(o.output);
  std::ostream& out = output.stream();
  if (o.format == "json") {
    Json j;
    j["suite"] = "dynamic";
    j["scenes"] = scenes;
    j["safety_margin"] = config.prediction.safetyMargin;
    j["prediction_horizon"] = config.prediction.horizon;
    auto rowsJson = [&](const std::vector<Figures>& rows) {
      Json list = Json::array();
      for (std::size_t v = 0; v < rows.size(); ++v) {
        Json r = figuresJson(rows[v]);
        r["variant"] = labels[v];
        list.push_back(std::move(r));
      }
      return list;
    };
    j["hard"] = rowsJson(hard);
    Json b;
    for (std::size_t n = 0; n < names.size(); ++n) b[names[n]] = rowsJson(builtIns[n]);
    j["built_in"] = std::move(b);
    out << j.dump(2) << "\n";
  } else {
    out << format(
        "%d hard scenes (corridorDynamicScene seeds 1-%d: robot radius 0.8, speed 4; 6-10 discs at 0.3-0.85x its "
        "speed); safety margin %g cells, prediction horizon %g s. Clearances are min_clearance over runs without "
        "a collision (min) and over all runs (median); <margin: mean share of ticks within the margin of a disc; "
        "plan / repl exp: expansions of a first plan / a replan; full exp: a full A* plan's at the replans' moments; "
        "ratio: repl exp / full exp\n\n",
        scenes, scenes, config.prediction.safetyMargin, config.prediction.horizon);
    printTable(out, labels, hard);
    for (std::size_t n = 0; n < names.size(); ++n) {
      out << "\n" << names[n] << "\n";
      printTable(out, labels, builtIns[n]);
    }
  }
  output.finish();
  return kExitReached;
}

}  // namespace fieldstar::cli
