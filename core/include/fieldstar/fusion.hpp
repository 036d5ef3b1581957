// fieldstar: the fusion of APF and A*, after "Enhanced hybrid path planning algorithm based on
// APF and A-star" (the fusion paper; docs/algorithm.md quotes it next to each reading made here).
//
// ModifiedAStarPlanner (section 2.2, Algorithm 2): A* from a local minimum toward the goal; after
// the search and before building the route it walks the route and returns the first point that
// is outside the local-minimum area (the field direction agrees with the goal direction), or the
// goal.
//
// FusionPlanner (section 2.3, the "fusion manager"): modified APF from the start; on a local
// minimum, modified A* from it; joins the segments; on a border point lowers the repulsive gain,
// re-plans the stretch border -> local minimum with APF, restores the gain and continues with APF
// from the border point to the goal; repeats for each new local minimum.
#pragma once

#include "fieldstar/apf.hpp"
#include "fieldstar/astar.hpp"

#include <optional>
#include <string_view>
#include <vector>

namespace fieldstar {

/// Algorithm 2's direction matrix, generalised to any goal direction: 3 when the field direction
/// falls in the same of the 8 compass sectors as the goal direction, 2 in a neighbouring sector
/// (the axis cells "leading to the goal" next to the goal cell), 1 for no direction (the centre),
/// 0 otherwise.
int directionScore(const Vec2& fieldDirection, const Vec2& goalDirection);

struct ModifiedAStarParams {
  /// A route point is outside the local-minimum area when directionScore(force, goal - p) is at
  /// least this: 2 = toward the goal along x, y or both (our reading of "== goal direction"),
  /// 3 = the same compass sector only [1..3].
  int borderMinScore = 2;
  /// Route points closer than this to the local minimum are never border points: the force is
  /// near zero there and its direction is noise [cells].
  double minBorderDistance = 2.0;
};
ModifiedAStarParams defaultModifiedAStarParams();
void validate(const ModifiedAStarParams& params);

class ModifiedAStarPlanner : public Planner {
 public:
  /// The field (with the query goal) supplies the force directions of the border test.
  ModifiedAStarPlanner(const OccupancyGrid& grid, const DistanceField& distance,
                       const FieldParams& field = defaultFieldParams(),
                       const AStarParams& astar = defaultAStarParams(),
                       const ModifiedAStarParams& params = defaultModifiedAStarParams());
  Algorithm algorithm() const override { return Algorithm::ModifiedAStar; }
  void setFieldParams(const FieldParams& field) { fieldParams_ = field; }
  void reset(const Query& query) override;
  Status step(long budget) override;
  const PlanResult& result() const override { return result_; }
  void debugDraw(DebugDraw& draw) const override;

  /// After Reached: the whole route local minimum -> goal, and the indices of every route point
  /// that passes the border test, in route order. result().path ends at the first candidate (or
  /// the goal when there is none).
  const std::vector<Vec2>& route() const { return route_; }
  const std::vector<int>& borderCandidates() const { return candidates_; }
  bool endsAtBorder() const { return !candidates_.empty(); }
  const GridSearch& search() const { return search_; }

 private:
  const OccupancyGrid* grid_;
  const DistanceField* distance_;
  FieldParams fieldParams_;
  AStarParams astar_;
  ModifiedAStarParams params_;
  GridSearch search_;
  Query query_;
  PlanResult result_;
  std::vector<Vec2> route_;
  std::vector<int> candidates_;
};

enum class FusionMode : std::uint8_t {
  /// Robust default: a border point is accepted only if modified APF from it does not descend
  /// into a minimum already met; a minimum met twice is left with A* all the way to the goal.
  Robust,
  /// Exactly the paper: the first border point is taken; can loop (bounded by maxHandoffs).
  Paper,
};
std::string_view fusionModeName(FusionMode m);

struct FusionParams {
  FusionMode mode = FusionMode::Robust;
  /// "the Fusion Manager will reduce the repulsive force": the repulsive gain is multiplied by
  /// this while the stretch border -> local minimum is re-planned [1, in (0, 1]].
  double repulsiveGainFactor = 0.5;
  /// Re-plan the A* stretch with reduced-gain APF (section 2.3); off keeps the A* stretch.
  bool replanStretch = true;
  /// Bound on APF -> A* handoffs. Past it, robust mode goes A* all the way from the current
  /// minimum; paper mode ends with IterationLimit [handoffs].
  int maxHandoffs = 16;
  /// Robust: border candidates tried per local minimum before going A* all the way [probes].
  int maxBorderProbes = 8;
  /// Robust: after a rejected candidate, skip this many route points [points].
  int borderProbeSkip = 3;
  /// Two local minima closer than this are the same minimum [cells].
  double minimumMergeRadius = 3.0;
  /// Robust: a probe that ends in a new minimum is accepted only if that minimum is at least this
  /// much closer to the goal than the current one (a trap's back wall is a valley of "new"
  /// minima side by side; this keeps the manager from walking along it) [cells].
  double minimumProgress = 5.0;
};
FusionParams defaultFusionParams();
void validate(const FusionParams& params);

/// Every parameter of every planner, as one definition (Box2D style).
struct PlannerConfig {
  FieldParams field = defaultFieldParams();
  AStarParams astar = defaultAStarParams();
  ApfParams apf = defaultApfParams();
  ModifiedApfParams modifiedApf = defaultModifiedApfParams();
  ModifiedAStarParams modifiedAStar = defaultModifiedAStarParams();
  FusionParams fusion = defaultFusionParams();
};
PlannerConfig defaultPlannerConfig();
/// The paper-faithful configuration: FusionMode::Paper and no robust additions (no stall test).
PlannerConfig paperPlannerConfig();
void validate(const PlannerConfig& config);

class FusionPlanner : public Planner {
 public:
  FusionPlanner(const OccupancyGrid& grid, const DistanceField& distance,
                const PlannerConfig& config = defaultPlannerConfig());
  FusionPlanner(const FusionPlanner&) = delete;  // sub-planner sinks point back at this object
  FusionPlanner& operator=(const FusionPlanner&) = delete;
  Algorithm algorithm() const override { return Algorithm::Hybrid; }
  void reset(const Query& query) override;
  Status step(long budget) override;
  const PlanResult& result() const override { return result_; }
  void debugDraw(DebugDraw& draw) const override;

  enum class Phase : std::uint8_t { Apf, AStar, Probe, Stretch, Done };
  Phase phase() const { return phase_; }
  /// The planner working in the current phase (for drawing its live state).
  const Planner* activePlanner() const;
  const std::vector<Vec2>& knownMinima() const { return minima_; }

 private:
  struct Forward : EventSink {
    FusionPlanner* owner = nullptr;
    void onEvent(const Event& e) override;
    bool wantsHighVolume() const override;
  };
  struct Buffer : EventSink {
    FusionPlanner* owner = nullptr;
    std::vector<Event> events;
    void onEvent(const Event& e) override;
  };
  struct StepsOnly : EventSink {
    FusionPlanner* owner = nullptr;
    void onEvent(const Event& e) override;
    bool wantsHighVolume() const override;
  };

  void emit(EventType type, Algorithm algo, const Vec2& at, double value, const Vec2& to = Vec2::Zero());
  void append(const std::vector<Vec2>& points, Algorithm algo);
  void finish(Status s, std::string message);
  void startApf(const Vec2& from);
  void startAStar(const Vec2& from, bool allTheWay);
  void handleApfResult(const PlanResult& r);
  void onAStarFinished();
  void tryNextCandidate();
  void onProbeFinished();
  void acceptBorder(int routeIndex);
  void appendAStarStretch();
  void onStretchFinished();
  void continueAfterBorder();
  bool isKnownMinimum(const Vec2& p) const;
  void absorbCounters(const PlanResult& sub);
  std::vector<Event>& probeBuffer() { return buffer_.events; }

  const OccupancyGrid* grid_;
  PlannerConfig config_;
  ModifiedApfPlanner apf_;      // main descent and the robust mode's border probes
  ModifiedApfPlanner stretch_;  // reduced-gain re-plan border -> local minimum
  ModifiedAStarPlanner astar_;
  Forward forward_;
  Buffer buffer_;
  StepsOnly stepsOnly_;
  Query query_;
  PlanResult result_;
  Phase phase_ = Phase::Done;
  std::vector<Vec2> minima_;
  Vec2 currentMinimum_ = Vec2::Zero();
  Vec2 border_ = Vec2::Zero();
  int borderIndex_ = 0;
  std::size_t candidateCursor_ = 0;
  int probes_ = 0;
  int handoffs_ = 0;
  bool astarAllTheWay_ = false;
  std::optional<PlanResult> continuation_;  // robust: the accepted probe, reused as the next APF run
  long doneIterations_ = 0;
  long doneExpansions_ = 0;
};

}  // namespace fieldstar
