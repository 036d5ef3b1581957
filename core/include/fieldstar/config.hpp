// fieldstar: the definition structs of every planner (Box2D style: plain structs with defaults)
// and PlannerConfig, which holds one of each. The ranges, kinds and names of the fields are in
// one place, the parameter table (params.hpp); validate() checks against it.
#pragma once

#include "fieldstar/types.hpp"

#include <cstdint>
#include <string_view>

namespace fieldstar {

/// Field parameters. Units: cells for distances; gains are in potential units per cell^2
/// (attractive) and potential units * cell^2 (repulsive). Only the ratio of the forces matters to
/// the planners (APF steps along the force direction with a fixed step length).
struct FieldParams {
  double attractiveGain = 1.0;       ///< xi: attractive gain
  double attractiveDistance = 20.0;  ///< d*: quadratic within, conic beyond [cells]
  double repulsiveGain = 2000.0;     ///< eta: repulsive gain
  double influenceDistance = 8.0;    ///< rho0: obstacles further than this do not repel [cells]
  double minimumDistance = 0.25;     ///< rho is clamped to at least this, so U stays finite [cells]
  bool borderIsObstacle = true;      ///< the map border repels like a wall
  /// k_c: terrain cost as potential, U_c = k_c (c - 1) with c the bilinearly sampled cost layer;
  /// 0 (paper mode) leaves the descent cost-blind. No effect without costs [potential per cost].
  double costGain = 10.0;
  /// rho is measured from the robot disc's edge (rho - this): FootprintParams::radius, copied in by
  /// makePlanner (fieldParamsFor); not a parameter of its own [cells].
  double footprintRadius = 0.0;
};

enum class Heuristic : std::uint8_t { Manhattan, Octile, Euclidean };
/// "manhattan", "octile", "euclidean".
std::string_view heuristicName(Heuristic h);

struct AStarParams {
  int connectivity = 8;  ///< 4 or 8
  Heuristic heuristic = Heuristic::Octile;
  double heuristicWeight = 1.0;              ///< >1 gives weighted A* (not optimal) [1]
  std::int64_t maxExpansions = 100'000'000;  ///< iteration bound [expansions]
};

struct ApfParams {
  double stepLength = 1.0;  ///< length of one descent step [cells]
  /// Modified APF: a step may be as long as the distance field proves the disc around the point
  /// free, up to this (sphere tracing, docs/algorithm.md "long steps"); at or below stepLength
  /// every step is stepLength long, as in the paper (paper mode), and so it is on a field with a
  /// cost term (a long step would jump over dear cells it never sampled) [cells].
  double maxStepLength = 8.0;
  std::int64_t maxIterations = 20000;  ///< iteration bound [steps]
  double goalTolerance = 1.0;          ///< the goal counts as reached within this distance [cells]
  /// Traditional APF declares a local minimum when the best potential seen has not dropped for
  /// this many steps (fixed-length descent bounces forever around a minimum) [steps].
  std::int64_t stallIterations = 60;
  /// A force smaller than this fraction of the conic attractive force xi*d* is "no force" [1].
  double forceEpsilon = 1e-9;
  /// A step into an obstacle is retried at half length this many times before giving up.
  int maxStepHalvings = 6;
};

struct ModifiedApfParams {
  /// Algorithm 1: an angle at the middle of the last three points below this is oscillation [deg].
  double oscillationAngleDeg = 35.0;
  /// Distance of the 8 probe points of the local-minimum test from the current point [cells].
  double localMinimumProbeRadius = 1.0;
  /// Local-minimum test: the cancellation ratio |mean of the 8 forces| / mean of their magnitudes
  /// (1 = all forces parallel, 0 = they cancel, see docs/algorithm.md) must be below this [1].
  double localMinimumRatio = 0.25;
  /// Local-minimum test, second reading of Fig. 3b: the point is a minimum when none of the 8
  /// surrounding points has a lower potential (catches the valley along a concave corner's
  /// bisector, where the forces flip rather than cancel).
  bool discreteMinimumTest = true;
  /// Robust addition: a local minimum is also declared after this many steps without a new best
  /// potential (catches limit cycles the angle test misses); the path is then cut back to the
  /// best point, which is reported as the minimum. 0 disables (paper mode) [steps].
  std::int64_t stallIterations = 40;
};

struct ModifiedAStarParams {
  /// A route point is outside the local-minimum area when directionScore(force, goal - p) is at
  /// least this: 2 = toward the goal along x, y or both (our reading of "== goal direction"),
  /// 3 = the same compass sector only [2..3].
  int borderMinScore = 2;
  /// Route points closer than this to the local minimum are never border points: the force is
  /// near zero there and its direction is noise [cells].
  double minBorderDistance = 2.0;
};

enum class FusionMode : std::uint8_t {
  /// Robust default: a border point is accepted only if modified APF from it does not descend
  /// into a minimum already met; a minimum met twice is left with A* all the way to the goal.
  Robust,
  /// Exactly the paper: the first border point is taken; can loop (bounded by maxHandoffs).
  Paper,
};
/// "robust", "paper".
std::string_view fusionModeName(FusionMode m);

/// The grid search under the hybrid's escapes and its hedge.
enum class HybridSearch : std::uint8_t {
  AStar,  ///< "astar": A* with the A* parameters (the paper's modified A*)
  Jps,    ///< "jps": Jump Point Search (8-connected, octile; the same optimum as 8-connected A*)
};
/// "astar", "jps".
std::string_view hybridSearchName(HybridSearch s);

struct FusionParams {
  FusionMode mode = FusionMode::Robust;
  /// Robust: the engine of the escapes and the hedge (docs/algorithm.md, "search engine"); paper
  /// mode always runs A*.
  HybridSearch search = HybridSearch::Jps;
  /// "the Fusion Manager will reduce the repulsive force": the repulsive gain is multiplied by
  /// this while the stretch border -> local minimum is re-planned [1, in (0, 1]].
  double repulsiveGainFactor = 0.5;
  /// Re-plan the A* stretch with reduced-gain APF (section 2.3); off keeps the A* stretch.
  bool replanStretch = true;
  /// Bound on APF -> A* handoffs. Past it, robust mode goes A* all the way from the current
  /// minimum; paper mode ends with IterationLimit [handoffs].
  int maxHandoffs = 16;
  /// No effect since robust escapes stop at the basin border (accepted so that existing command
  /// lines and scenario files keep working) [probes].
  int maxBorderProbes = 8;
  /// No effect since robust escapes stop at the basin border (kept for compatibility) [points].
  int borderProbeSkip = 3;
  /// Two local minima closer than this are the same minimum [cells].
  double minimumMergeRadius = 3.0;
  /// Robust: the escape from a minimum stops only at a cell that drains to the goal's basin or to
  /// a new minimum at least this much closer to the goal than the current one (a trap's back
  /// wall is a valley of "new" minima side by side; this keeps the manager from walking along
  /// it) [cells].
  double minimumProgress = 5.0;
  /// Robust: the heuristic weight of the escape searches (times A*'s own): an escape looks for the
  /// nearest way out of a basin, not for an optimal route, so it may be greedy [1].
  double escapeWeight = 3.0;
  /// Robust: a plain A* from the start runs alongside the escapes, this many expansions for each
  /// escape expansion, and wins if it reaches the goal first; with 2 or more the hybrid never
  /// expands more than (1 + 1/ratio) times the cells of that A* (docs/algorithm.md, "work
  /// bound"). 0 switches it off [1].
  double hedgeRatio = 2.0;
  /// Robust: the path is at most this many times the optimum of the hedge's A* (A*'s own
  /// connectivity): once the hybrid has a path, the hedge runs on until its smallest f proves the
  /// bound, or it finds the optimum, whichever comes first; within the work bound either way.
  /// Needs the hedge (hedge-ratio > 0) and heuristic-weight 1; large values switch it off [1].
  /// 1 (the default): never longer than A*'s optimum; bench --suite movingai, docs/reproduction.md.
  double lengthBound = 1.0;
};

/// How a planner's final path is shortened (fieldstar/shorten.hpp). The names are the
/// `shorten` parameter's values; false and true keep their numbers 0 and 1.
enum class Shortening : std::uint8_t {
  Off,     ///< "false": the path as planned
  Greedy,  ///< "true": line-of-sight post-smoothing (A* PS): the farthest point in sight is kept next
  Auto,    ///< "auto": the planner's own choice: taut for the robust hybrid, off for the others
  Taut,    ///< "taut": post-smoothing, then every vertex slid toward its corner until the path is taut
};
/// "false", "true", "auto", "taut".
std::string_view shorteningName(Shortening s);

/// The post-process every planner can apply to the path it found (docs/algorithm.md, "Shortening").
struct ShortenParams {
  Shortening mode = Shortening::Auto;
  /// A shortcut or a slid vertex keeps at least min(this, the clearance of the path it replaces)
  /// from every obstacle [cells].
  double clearance = 0.5;
};

/// The robot's footprint every planner plans for (docs/algorithm.md, "robot radius").
struct FootprintParams {
  /// A disc of this radius: no point of a path, nor of a segment between path points, comes closer
  /// than this to an obstacle cell (a unit square) or to the map's edge; 0 plans for a point [cells].
  double radius = 0.0;
};

/// The inflation cost layer (after nav2's inflation layer): cells near obstacles cost more, so
/// the grid searches keep away from walls but may still pass a narrow door (fieldstar/costs.hpp).
struct CostParams {
  /// Cells closer than this to an obstacle surface get an inflation cost; 0 switches it off [cells].
  double inflationRadius = 0.0;
  /// How fast the inflation cost falls off with distance beyond the robot radius [1/cells].
  double costScaling = 1.0;
  /// The inflation cost at (or within) the robot radius [1 = open ground].
  double maxCost = 20.0;
};

/// What the simulated robot knows of the moving discs' motion (docs/algorithm.md, "Moving obstacles").
enum class Prediction : std::uint8_t {
  Velocity,  ///< each disc's position and its velocity over the last tick, carried on (a tracker's view)
  None,      ///< each disc where it is now, standing still
  Exact,     ///< the discs' polylines: the space-time reference planner (space_time.hpp) drives
};
/// "velocity", "none", "exact".
std::string_view predictionName(Prediction p);

/// The simulation's view of the moving discs (Simulation; `fieldstar simulate`).
struct PredictionParams {
  Prediction mode = Prediction::Velocity;
  /// The discs are predicted this far ahead: the field and the planners' grid see the capsule each
  /// disc sweeps over it, and each tick's motion is checked against where they will be [s].
  double horizon = 1.0;
  /// Extra room kept from the discs: the planners' grid stamps them with radius + robot radius +
  /// this, and a tick's motion keeps this clearance over the horizon when it can [cells].
  double safetyMargin = 0.5;
  /// Replans of A* repair the last search (D* Lite, dstar_lite.hpp) instead of starting over.
  bool incremental = true;
};

/// Every parameter of every planner, as one definition.
struct PlannerConfig {
  FootprintParams footprint;
  CostParams costs;
  FieldParams field;
  AStarParams astar;
  ApfParams apf;
  ModifiedApfParams modifiedApf;
  ModifiedAStarParams modifiedAStar;
  FusionParams fusion;
  ShortenParams shorten;
  PredictionParams prediction;
};

/// What `config.shorten.mode` means for `algorithm`: Auto resolved (taut for the robust hybrid,
/// off for every other planner and for paper mode).
Shortening shorteningFor(const PlannerConfig& config, Algorithm algorithm);

/// config.field with the robot's radius in it (what every planner's field uses).
FieldParams fieldParamsFor(const PlannerConfig& config);

/// The defaults (the values written above).
PlannerConfig defaultPlannerConfig();
/// The paper-faithful configuration: FusionMode::Paper and no robust additions (no stall test).
PlannerConfig paperPlannerConfig();
/// Turns `config` into paper mode (what "mode": "paper" means everywhere).
void applyPaperMode(PlannerConfig& config);

inline FieldParams defaultFieldParams() { return FieldParams{}; }
inline AStarParams defaultAStarParams() { return AStarParams{}; }
/// The paper's A*: 4-connected, Manhattan heuristic (section 2.2, "Manhattan Distance which was tested").
AStarParams paperAStarParams();
inline ApfParams defaultApfParams() { return ApfParams{}; }
inline ModifiedApfParams defaultModifiedApfParams() { return ModifiedApfParams{}; }
inline ModifiedAStarParams defaultModifiedAStarParams() { return ModifiedAStarParams{}; }
inline FusionParams defaultFusionParams() { return FusionParams{}; }
inline ShortenParams defaultShortenParams() { return ShortenParams{}; }

/// Each throws std::invalid_argument("parameter NAME: VALUE ...") naming the first value that is
/// outside its range in the parameter table (or breaks a rule between two parameters).
void validate(const FootprintParams& params);
void validate(const CostParams& params);
void validate(const FieldParams& params);
void validate(const AStarParams& params);
void validate(const ApfParams& params);
void validate(const ModifiedApfParams& params);
void validate(const ModifiedAStarParams& params);
void validate(const FusionParams& params);
void validate(const ShortenParams& params);
void validate(const PredictionParams& params);
void validate(const PlannerConfig& config);

}  // namespace fieldstar
