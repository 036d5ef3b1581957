// fieldstar: the parameter table, and the validation and defaults derived from it.
#include "fieldstar/params.hpp"

#include "fieldstar/parse.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace fieldstar {

std::string_view heuristicName(Heuristic h) {
  switch (h) {
    case Heuristic::Manhattan: return "manhattan";
    case Heuristic::Octile: return "octile";
    case Heuristic::Euclidean: return "euclidean";
  }
  return "unknown";
}

std::string_view fusionModeName(FusionMode m) { return m == FusionMode::Paper ? "paper" : "robust"; }

std::string_view shorteningName(Shortening s) {
  switch (s) {
    case Shortening::Off: return "false";
    case Shortening::Greedy: return "true";
    case Shortening::Auto: return "auto";
    case Shortening::Taut: return "taut";
  }
  return "unknown";
}

std::string_view predictionName(Prediction p) {
  switch (p) {
    case Prediction::Velocity: return "velocity";
    case Prediction::None: return "none";
    case Prediction::Exact: return "exact";
  }
  return "unknown";
}

std::string_view hybridSearchName(HybridSearch s) { return s == HybridSearch::Jps ? "jps" : "astar"; }

Shortening shorteningFor(const PlannerConfig& config, Algorithm algorithm) {
  if (config.shorten.mode != Shortening::Auto) return config.shorten.mode;
  return algorithm == Algorithm::Hybrid && config.fusion.mode == FusionMode::Robust ? Shortening::Taut : Shortening::Off;
}

std::string_view parameterKindName(ParameterKind kind) {
  switch (kind) {
    case ParameterKind::Number: return "number";
    case ParameterKind::Integer: return "integer";
    case ParameterKind::Bool: return "bool";
    case ParameterKind::Choice: return "choice";
  }
  return "unknown";
}

PlannerConfig defaultPlannerConfig() { return PlannerConfig{}; }

FieldParams fieldParamsFor(const PlannerConfig& config) {
  FieldParams field = config.field;
  field.footprintRadius = config.footprint.radius;
  return field;
}

void applyPaperMode(PlannerConfig& config) {
  config.fusion.mode = FusionMode::Paper;
  config.modifiedApf.stallIterations = 0;
  config.shorten.mode = Shortening::Off;
  config.fusion.search = HybridSearch::AStar;        // the paper's modified A*
  config.apf.maxStepLength = config.apf.stepLength;  // the paper's fixed steps
  config.field.costGain = 0.0;                       // the paper's field knows no terrain costs
}

PlannerConfig paperPlannerConfig() {
  PlannerConfig c;
  applyPaperMode(c);
  return c;
}

AStarParams paperAStarParams() {
  AStarParams p;
  p.connectivity = 4;
  p.heuristic = Heuristic::Manhattan;
  return p;
}

namespace {
using K = ParameterKind;
using G = ParameterGroup;

// A numeric row: FIELD is a member path of PlannerConfig (e.g. field.attractiveGain).
#define FS_NUMBER(NAME, DESC, UNIT, KIND, GROUP, LO, HI, FIELD)                                        \
  ParameterInfo {                                                                                      \
    NAME, DESC, UNIT, KIND, GROUP, LO, HI, {}, [](const PlannerConfig& c) { return double(c.FIELD); }, \
        [](PlannerConfig& c, double v) { c.FIELD = static_cast<decltype(c.FIELD)>(v); }                \
  }
// A fusion parameter with no effect: accepted and range-checked, with a notice (ParameterInfo::deprecation).
#define FS_DEPRECATED(NAME, UNIT, LO, HI, FIELD)                                                                              \
  ParameterInfo {                                                                                                             \
    NAME, "no effect (robust escapes stop at the basin border); kept for compatibility", UNIT, K::Integer, G::Fusion, LO, HI, \
        {}, [](const PlannerConfig& c) { return double(c.FIELD); },                                                           \
        [](PlannerConfig& c, double v) { c.FIELD = static_cast<decltype(c.FIELD)>(v); },                                      \
        "has no effect: the robust escapes stop at the basin border (docs/algorithm.md, section 6)"                           \
  }
#define FS_BOOL(NAME, DESC, GROUP, FIELD)                                                                                       \
  ParameterInfo {                                                                                                               \
    NAME, DESC, "bool", K::Bool, G::GROUP, 0, 1, {"false", "true"}, [](const PlannerConfig& c) { return c.FIELD ? 1.0 : 0.0; }, \
        [](PlannerConfig& c, double v) { c.FIELD = v != 0.0; }                                                                  \
  }

std::string numberText(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

std::string canonicalName(std::string_view name) {
  std::string key(name);
  std::replace(key.begin(), key.end(), '_', '-');
  return key;
}

[[noreturn]] void refuse(const ParameterInfo& p, const std::string& shown, const std::string& why) {
  throw std::invalid_argument("parameter " + std::string(p.name) + ": " + shown + " " + why);
}

std::string choiceList(const ParameterInfo& p) {
  std::string out;
  for (std::size_t i = 0; i < p.choices.size(); ++i) {
    if (i > 0) out += i + 1 == p.choices.size() ? " or " : ", ";
    out += std::string(p.choices[i]);
  }
  return out;
}

// The range check shared by setParameter and validateGroup; `shown` is the value as the user wrote it.
void check(const ParameterInfo& p, double v, const std::string& shown) {
  if (!std::isfinite(v)) refuse(p, shown, "is not a finite number");
  if (p.kind == K::Choice) {
    if (v != std::floor(v) || v < p.minimum || v > p.maximum) refuse(p, shown, "must be " + choiceList(p));
    return;
  }
  if (p.kind == K::Bool) {
    if (v != 0.0 && v != 1.0) refuse(p, shown, "must be true or false");
    return;
  }
  if (v < p.minimum || v > p.maximum)
    refuse(p, shown, "is outside [" + numberText(p.minimum) + ", " + numberText(p.maximum) + "]");
  if (p.kind == K::Integer && v != std::floor(v)) refuse(p, shown, "must be an integer");
}
}  // namespace

const std::vector<ParameterInfo>& parameterTable() {
  static const std::vector<ParameterInfo> table = {
      // Fusion mode first: "paper" also switches off the robust additions (applyPaperMode).
      ParameterInfo{"mode",
                    "fusion manager: robust, or paper = exactly the paper (first border point, no stall test)",
                    "choice",
                    K::Choice,
                    G::Fusion,
                    0,
                    1,
                    {"robust", "paper"},
                    [](const PlannerConfig& c) { return double(int(c.fusion.mode)); },
                    [](PlannerConfig& c, double v) {
                      if (v == 1.0) applyPaperMode(c);
                      else c.fusion.mode = FusionMode::Robust;
                    }},
      FS_NUMBER("radius", "robot radius: every planner keeps the whole disc off obstacles and the map's edge", "cells", K::Number,
                G::Footprint, 0.0, 1e3, footprint.radius),
      FS_NUMBER("inflation-radius",
                "grid searches: cells closer than this to an obstacle cost more (nav2's inflation layer); 0 = off", "cells",
                K::Number, G::Costs, 0.0, 1e3, costs.inflationRadius),
      FS_NUMBER("cost-scaling", "inflation cost fall-off beyond the robot radius: 1 + (max-cost - 1) exp(-K (d - radius))",
                "1/cells", K::Number, G::Costs, 0.0, 1e3, costs.costScaling),
      FS_NUMBER("max-cost", "inflation cost at the robot radius (open ground costs 1)", "1", K::Number, G::Costs, 1.0, 255.0,
                costs.maxCost),
      ParameterInfo{"connectivity",
                    "A* neighbourhood: 4 or 8 cells",
                    "choice",
                    K::Choice,
                    G::AStar,
                    0,
                    1,
                    {"4", "8"},
                    [](const PlannerConfig& c) { return c.astar.connectivity == 4 ? 0.0 : 1.0; },
                    [](PlannerConfig& c, double v) { c.astar.connectivity = v == 0.0 ? 4 : 8; }},
      ParameterInfo{"heuristic",
                    "A* heuristic",
                    "choice",
                    K::Choice,
                    G::AStar,
                    0,
                    2,
                    {"manhattan", "octile", "euclidean"},
                    [](const PlannerConfig& c) { return double(int(c.astar.heuristic)); },
                    [](PlannerConfig& c, double v) { c.astar.heuristic = Heuristic(int(v)); }},
      FS_NUMBER("heuristic-weight", "A* heuristic weight (1 = optimal)", "1", K::Number, G::AStar, 1.0, 100.0,
                astar.heuristicWeight),
      FS_NUMBER("max-expansions", "A* expansion bound", "expansions", K::Integer, G::AStar, 1, 4e9, astar.maxExpansions),
      FS_NUMBER("attractive-gain", "attractive gain xi", "1/cell^2", K::Number, G::Field, 1e-9, 1e9, field.attractiveGain),
      FS_NUMBER("attractive-distance", "d*: attractive potential quadratic within, conic beyond", "cells", K::Number, G::Field,
                1e-6, 1e9, field.attractiveDistance),
      FS_NUMBER("repulsive-gain", "repulsive gain eta", "cell^2", K::Number, G::Field, 0.0, 1e12, field.repulsiveGain),
      FS_NUMBER("influence", "rho0: obstacles further away do not repel", "cells", K::Number, G::Field, 1e-3, 1e6,
                field.influenceDistance),
      FS_NUMBER("minimum-distance", "rho is clamped to at least this (must be below influence)", "cells", K::Number, G::Field,
                1e-6, 1e3, field.minimumDistance),
      FS_BOOL("border-is-obstacle", "the map border repels like a wall", Field, field.borderIsObstacle),
      FS_NUMBER("cost-gain", "APF: terrain cost as potential k_c (c - 1), so the descent slides off dear cells; 0 = cost-blind",
                "1", K::Number, G::Field, 0.0, 1e9, field.costGain),
      FS_NUMBER("step", "APF step length", "cells", K::Number, G::Apf, 1e-3, 100.0, apf.stepLength),
      FS_NUMBER(
          "max-step",
          "modified APF: steps as long as the distance field proves free, up to this; at or below step: fixed steps (paper mode)",
          "cells", K::Number, G::Apf, 1e-3, 1000.0, apf.maxStepLength),
      FS_NUMBER("max-iterations", "APF iteration bound per run", "steps", K::Integer, G::Apf, 1, 1e9, apf.maxIterations),
      FS_NUMBER("goal-tolerance", "APF reaches the goal within this distance", "cells", K::Number, G::Apf, 1e-6, 1e6,
                apf.goalTolerance),
      FS_NUMBER("stall-iterations", "traditional APF: steps without a new best potential = local minimum", "steps", K::Integer,
                G::Apf, 1, 1e9, apf.stallIterations),
      FS_NUMBER("force-epsilon", "APF: a force below this fraction of xi*d* is no force", "1", K::Number, G::Apf, 0.0, 1.0,
                apf.forceEpsilon),
      FS_NUMBER("max-step-halvings", "APF: a blocked step is retried at half length this many times", "halvings", K::Integer,
                G::Apf, 0, 30, apf.maxStepHalvings),
      FS_NUMBER("oscillation-angle", "Algorithm 1: angles below this are oscillation", "deg", K::Number, G::ModifiedApf, 0.0,
                180.0, modifiedApf.oscillationAngleDeg),
      FS_NUMBER("local-minimum-radius", "distance of the 8 probe points of the local-minimum test", "cells", K::Number,
                G::ModifiedApf, 1e-3, 100.0, modifiedApf.localMinimumProbeRadius),
      FS_NUMBER("local-minimum-ratio", "force cancellation ratio below which a point is a local minimum", "1", K::Number,
                G::ModifiedApf, 0.0, 1.0, modifiedApf.localMinimumRatio),
      FS_BOOL("discrete-minimum-test", "local-minimum test: also a minimum when none of the 8 points is lower", ModifiedApf,
              modifiedApf.discreteMinimumTest),
      FS_NUMBER("modified-stall-iterations", "modified APF (robust): steps without progress = local minimum; 0 off", "steps",
                K::Integer, G::ModifiedApf, 0, 1e9, modifiedApf.stallIterations),
      FS_NUMBER("border-score", "Algorithm 2: direction-matrix score that counts as toward the goal (2 or 3)", "1", K::Integer,
                G::ModifiedAStar, 2, 3, modifiedAStar.borderMinScore),
      FS_NUMBER("border-min-distance", "route points closer to the minimum are never border points", "cells", K::Number,
                G::ModifiedAStar, 0.0, 1e6, modifiedAStar.minBorderDistance),
      FS_NUMBER("repulsive-gain-factor", "repulsive gain multiplier while re-planning a stretch", "1", K::Number, G::Fusion, 1e-6,
                1.0, fusion.repulsiveGainFactor),
      FS_BOOL("replan-stretch", "re-plan the A* stretch border -> local minimum with reduced-gain APF", Fusion,
              fusion.replanStretch),
      FS_NUMBER("max-handoffs", "fusion manager: bound on APF -> A* handoffs", "handoffs", K::Integer, G::Fusion, 1, 1e6,
                fusion.maxHandoffs),
      FS_DEPRECATED("max-border-probes", "probes", 1, 1e6, fusion.maxBorderProbes),
      FS_DEPRECATED("border-probe-skip", "points", 0, 1e6, fusion.borderProbeSkip),
      FS_NUMBER("minimum-merge-radius", "two local minima closer than this are the same", "cells", K::Number, G::Fusion, 0.0, 1e6,
                fusion.minimumMergeRadius),
      FS_NUMBER("minimum-progress",
                "robust: an escape ends only where descent leads to the goal or to a minimum this much closer", "cells",
                K::Number, G::Fusion, 0.0, 1e6, fusion.minimumProgress),
      ParameterInfo{"search",
                    "robust hybrid: the grid search of its escapes and its A* hedge (jps: 8-connected)",
                    "choice",
                    K::Choice,
                    G::Fusion,
                    0,
                    1,
                    {"astar", "jps"},
                    [](const PlannerConfig& c) { return double(int(c.fusion.search)); },
                    [](PlannerConfig& c, double v) { c.fusion.search = HybridSearch(int(v)); }},
      FS_NUMBER("escape-weight", "robust: heuristic weight of the escape searches (times heuristic-weight)", "1", K::Number,
                G::Fusion, 1.0, 100.0, fusion.escapeWeight),
      FS_NUMBER("hedge-ratio", "robust: A* from the start runs this many expansions per escape expansion; 0 off", "1", K::Number,
                G::Fusion, 0.0, 1e6, fusion.hedgeRatio),
      FS_NUMBER("length-bound", "robust: the path is proved within this factor of A*'s optimum (hedge A* runs on)", "1",
                K::Number, G::Fusion, 1.0, 1e6, fusion.lengthBound),
      ParameterInfo{"shorten",
                    "shorten the path: true = line-of-sight post-smoothing (A* PS), taut = then slide each vertex to its "
                    "corner, auto = taut for the robust hybrid and off for the others",
                    "choice",
                    K::Choice,
                    G::Shorten,
                    0,
                    3,
                    {"false", "true", "auto", "taut"},
                    [](const PlannerConfig& c) { return double(int(c.shorten.mode)); },
                    [](PlannerConfig& c, double v) { c.shorten.mode = Shortening(int(v)); }},
      FS_NUMBER("shortcut-clearance", "a shortcut keeps at least min(this, the replaced path's clearance) from obstacles",
                "cells", K::Number, G::Shorten, 0.0, 1e3, shorten.clearance),
      // The simulation's (simulate, the demo's Simulate): what the robot knows of the moving discs.
      ParameterInfo{"predict",
                    "simulate: velocity = each disc's last-tick velocity carried on; none = discs stand still; "
                    "exact = their polylines (the space-time reference)",
                    "choice",
                    K::Choice,
                    G::Prediction,
                    0,
                    2,
                    {"velocity", "none", "exact"},
                    [](const PlannerConfig& c) { return double(int(c.prediction.mode)); },
                    [](PlannerConfig& c, double v) { c.prediction.mode = Prediction(int(v)); }},
      FS_NUMBER("prediction-horizon", "simulate: the discs are predicted this far ahead (field, grid and each tick's motion)",
                "s", K::Number, G::Prediction, 0.0, 10.0, prediction.horizon),
      FS_NUMBER("safety-margin", "simulate: room kept from the moving discs (grid stamps, each tick's motion)", "cells",
                K::Number, G::Prediction, 0.0, 100.0, prediction.safetyMargin),
      FS_BOOL("incremental-replan", "simulate: A* replans repair the last search (D* Lite) instead of starting over", Prediction,
              prediction.incremental),
  };
  return table;
}
#undef FS_NUMBER
#undef FS_BOOL
#undef FS_DEPRECATED

double ParameterInfo::defaultValue() const { return get(defaultPlannerConfig()); }

std::string ParameterInfo::format(double value) const {
  if ((kind == K::Choice || kind == K::Bool) && value >= 0.0 && value < double(choices.size()) && value == std::floor(value))
    return std::string(choices[std::size_t(value)]);
  return numberText(value);
}

std::string ParameterInfo::text(const PlannerConfig& config) const { return format(get(config)); }

std::string ParameterInfo::summary() const {
  std::string range;
  switch (kind) {
    case K::Choice: range = choiceList(*this); break;
    case K::Bool: range = "true or false"; break;
    default:
      range =
          std::string(unit) + "; " + numberText(minimum) + " to " + numberText(maximum) + (kind == K::Integer ? ", integer" : "");
  }
  return "[" + range + "; default " + format(defaultValue()) + "]";
}

const ParameterInfo* findParameter(std::string_view name) {
  const std::string key = canonicalName(name);
  for (const ParameterInfo& p : parameterTable())
    if (p.name == key) return &p;
  return nullptr;
}

namespace {
const ParameterInfo& lookup(std::string_view name) {
  const ParameterInfo* p = findParameter(name);
  if (p == nullptr) throw std::invalid_argument("unknown parameter '" + std::string(name) + "'");
  return *p;
}
}  // namespace

void setParameter(PlannerConfig& config, std::string_view name, double value) {
  const ParameterInfo& p = lookup(name);
  check(p, value, numberText(value));
  p.set(config, value);
}

void setParameterText(PlannerConfig& config, std::string_view name, std::string_view text) {
  const ParameterInfo& p = lookup(name);
  // Names are quoted in messages, numbers are not: "parameter mode: 'sideways' must be ...".
  const bool named = p.kind == K::Choice || p.kind == K::Bool;
  const std::string shown = named ? "'" + std::string(text) + "'" : std::string(text);
  double value = 0.0;
  if (p.kind == K::Choice || p.kind == K::Bool) {
    const auto it = std::find(p.choices.begin(), p.choices.end(), text);
    if (it != p.choices.end()) value = double(it - p.choices.begin());
    else if (p.kind == K::Bool && (text == "1" || text == "0")) value = text == "1" ? 1.0 : 0.0;
    else refuse(p, shown, p.kind == K::Bool ? "must be true or false" : "must be " + choiceList(p));
  } else {
    const std::optional<double> number = parseStrictNumber(text);
    if (!number) refuse(p, shown, "is not a number");
    value = *number;
  }
  check(p, value, shown);
  p.set(config, value);
}

void setParametersText(PlannerConfig& config, const std::vector<std::pair<std::string, std::string>>& settings) {
  for (const auto& [name, text] : settings) lookup(name);  // unknown names first, whatever the order
  for (const ParameterInfo& p : parameterTable())
    for (const auto& [name, text] : settings)
      if (canonicalName(name) == p.name) setParameterText(config, p.name, text);
}

void validateGroup(const PlannerConfig& config, ParameterGroup group) {
  // The one value a Choice getter cannot map to an index: a connectivity set directly in the struct.
  if (group == G::AStar && config.astar.connectivity != 4 && config.astar.connectivity != 8)
    throw std::invalid_argument("parameter connectivity: " + std::to_string(config.astar.connectivity) + " must be 4 or 8");
  for (const ParameterInfo& p : parameterTable())
    if (p.group == group) check(p, p.get(config), p.text(config));
  if (group == G::Field && !(config.field.minimumDistance < config.field.influenceDistance))
    throw std::invalid_argument("parameter minimum-distance: " + numberText(config.field.minimumDistance) +
                                " must be below influence " + numberText(config.field.influenceDistance));
}

namespace {
template <typename Params>
void validateOne(const Params& params, Params PlannerConfig::*member, ParameterGroup group) {
  PlannerConfig c;
  c.*member = params;
  validateGroup(c, group);
}
}  // namespace

void validate(const FootprintParams& p) { validateOne(p, &PlannerConfig::footprint, G::Footprint); }
void validate(const CostParams& p) { validateOne(p, &PlannerConfig::costs, G::Costs); }
void validate(const FieldParams& p) { validateOne(p, &PlannerConfig::field, G::Field); }
void validate(const AStarParams& p) { validateOne(p, &PlannerConfig::astar, G::AStar); }
void validate(const ApfParams& p) { validateOne(p, &PlannerConfig::apf, G::Apf); }
void validate(const ModifiedApfParams& p) { validateOne(p, &PlannerConfig::modifiedApf, G::ModifiedApf); }
void validate(const ModifiedAStarParams& p) { validateOne(p, &PlannerConfig::modifiedAStar, G::ModifiedAStar); }
void validate(const FusionParams& p) { validateOne(p, &PlannerConfig::fusion, G::Fusion); }
void validate(const ShortenParams& p) { validateOne(p, &PlannerConfig::shorten, G::Shorten); }
void validate(const PredictionParams& p) { validateOne(p, &PlannerConfig::prediction, G::Prediction); }

void validate(const PlannerConfig& config) {
  for (ParameterGroup g : {G::Fusion, G::AStar, G::Field, G::Apf, G::ModifiedApf, G::ModifiedAStar, G::Footprint, G::Costs,
                           G::Shorten, G::Prediction})
    validateGroup(config, g);
}

}  // namespace fieldstar
