// fieldstar: the fusion of APF and A*, after "Enhanced hybrid path planning algorithm based on
// APF and A-star" (the fusion paper; docs/algorithm.md quotes it next to each reading made here).
//
// FusionPlanner (section 2.3, the "fusion manager"): modified APF from the start; on a local
// minimum, modified A* from it; joins the segments; on a border point lowers the repulsive gain,
// re-plans the stretch border -> local minimum with APF, restores the gain and continues with APF
// from the border point to the goal; repeats for each new local minimum.
//
// Robust mode (the default) goes further where the paper's rules misfire or cost too much: the
// escape search stops at the first cell outside the minimum's basin (BasinMap); a plain A* from
// the start runs alongside the escapes and wins when they cost too much (a bound on the total
// work); APF that slides back into a known minimum is replaced by the field's discrete descent;
// the joined path is shortened (shortcutPath).
#pragma once

#include "fieldstar/apf.hpp"
#include "fieldstar/basins.hpp"
#include "fieldstar/config.hpp"
#include "fieldstar/modified_astar.hpp"

#include <optional>
#include <string_view>
#include <vector>

namespace fieldstar {

class FusionPlanner : public Planner {
 public:
  /// `grid` is what the field parts (APF, escapes, basins) move on; the hedge searches
  /// `hedgeGrid` when given (for a robot radius: the centre-inflated grid, on which A* keeps
  /// the disc clear and reaches more than on the whole-cell one; it must outlive the planner).
  /// With a workspace (a World's; it must outlive the planner) the searches and the basin labels
  /// borrow their arrays from it.
  FusionPlanner(const OccupancyGrid& grid, const DistanceField& distance, const PlannerConfig& config = defaultPlannerConfig(),
                const OccupancyGrid* hedgeGrid = nullptr, SearchWorkspace* workspace = nullptr);
  void debugDraw(DebugDraw& draw) const override;

  /// Hedge: robust mode lets the A* from the start finish (after a minimum met twice or the
  /// handoff bound).
  /// Certify: robust mode has a path and lets the hedge prove it within length-bound.
  enum class Phase : std::uint8_t { Apf, AStar, Stretch, Hedge, Certify, Done };
  Phase phase() const { return finished() ? Phase::Done : phase_; }
  /// The escape (modified A*), the hedge and its certification search the grid.
  bool inSearchPhase() const override {
    const Phase p = phase();
    return p == Phase::AStar || p == Phase::Hedge || p == Phase::Certify;
  }
  bool hasPhases() const override { return true; }
  std::string_view phaseName() const override;
  /// The planner working in the current phase (for drawing its live state).
  const Planner* activePlanner() const;
  const std::vector<Vec2>& knownMinima() const override { return minima_; }
  /// Robust mode: the basins of the run's field (labels are filled in as escapes ask for them).
  BasinMap& basins() { return basins_; }
  /// Robust mode: the sink of the local minimum being escaped from, BasinMap::kNone otherwise.
  std::uint32_t currentSink() const { return phase() == Phase::AStar ? currentSink_ : BasinMap::kNone; }
  /// Robust mode: the A* from the start that runs alongside the escapes (docs/algorithm.md).
  const GridSearch& hedge() const { return hedge_; }
  /// Robust mode: the cells of the current (or last) minimum's basin that its escape expanded,
  /// row-major indices in expansion order (drawn as the demo's basin layer).
  const std::vector<std::uint32_t>& escapeBasin() const { return escapeBasin_; }
  /// Robust mode: the path before shortening, when shortening changed it (else empty).
  const std::vector<Vec2>& rawPath() const { return rawPath_; }
  /// Robust mode: expansions of the hedge in the current run (part of result().expansions).
  std::int64_t hedgeExpansions() const { return hedgeStarted_ ? hedge_.expansions() : 0; }

 protected:
  void start(const Query& query) override;
  void advance(std::int64_t budget) override;
  /// Robust mode with a hedge on its own grid: the start and goal that grid takes (the hedge
  /// plans alone when the field parts' grid refuses them).
  const OccupancyGrid& queryGrid() const override;

 private:
  struct Forward : EventSink {
    FusionPlanner* owner = nullptr;
    void onEvent(const Event& e) override;
    bool wantsHighVolume() const override;
  };
  struct StepsOnly : EventSink {
    FusionPlanner* owner = nullptr;
    void onEvent(const Event& e) override;
    bool wantsHighVolume() const override;
  };
  /// Robust mode's escape rule: ends the modified A* at the first expanded cell outside the
  /// current basin (docs/algorithm.md, "escape search").
  struct Escape : ExpansionTest {
    FusionPlanner* owner = nullptr;
    bool lookForBorder = true;  // false: only the hedge can stop the search
    bool stopAt(std::uint32_t cell) override;
    bool pause() override;  // the slice's work is done (the hedge's share included)
  };
  /// Ends the hedge once its smallest f proves the path found within length-bound.
  struct Certify : ExpansionTest {
    FusionPlanner* owner = nullptr;
    bool stopAt(std::uint32_t cell) override;
  };

  bool robust() const { return config_.fusion.mode == FusionMode::Robust; }
  /// The engine of the escapes and the hedge: JPS only when robust mode asks for it.
  SearchKind searchKind() const;
  /// Planner::emit() with the algorithm that made the event (the hybrid or a sub-planner).
  void emitAs(EventType type, Algorithm algo, const Vec2& at, double value, const Vec2& to = Vec2::Zero());
  void append(const std::vector<Vec2>& points, Algorithm algo);
  void startApf(const Vec2& from);
  /// What a modified A* run is for: an escape that stops at the basin border, or A* all the way
  /// to the goal (robust: both advance the hedge).
  enum class Search : std::uint8_t { Escape, ToGoal };
  void startAStar(const Vec2& from, Search search);
  /// Robust: gives the hedge its share for `escapeExpansions`; true when it reached the goal.
  bool advanceHedge(std::int64_t escapeExpansions);
  /// Robust: the hedge's route replaces the path.
  void takeHedge();
  /// Robust: the hedge's run is the rest of the plan (Phase::Hedge).
  void finishWithHedge();
  /// The hedge's route start -> goal (after it reached the goal).
  std::vector<Vec2> hedgeRoute() const;
  void handleApfResult(const PlanResult& r);
  void onLocalMinimum(const Vec2& m);
  void onAStarFinished();
  /// Robust: the escape's border rule at a free cell (docs/algorithm.md, "escape search").
  bool isBorder(std::uint32_t cell);
  /// Robust: the index of the first point of the escape's route that isBorder() accepts, or -1.
  int firstBorderOnRoute();
  void acceptBorder(int routeIndex);
  void appendAStarStretch();
  void onStretchFinished();
  void continueAfterBorder();
  /// Robust: follows the field's discrete descent (BasinMap::descent) from `from` to its sink, in
  /// place of an APF run that disagrees with the labels.
  void descendFrom(const Vec2& from);
  /// Ends a run that reached the goal: shortens the path and has it certified (robust), finishes.
  void complete(const std::string& message, bool certify = true);
  /// Robust: the hedge's last word on a path found: shorter, or proved within the bound.
  void onCertified();
  void shorten();
  ShortenContext shortenContext() const;
  bool isKnownMinimum(const Vec2& p) const;
  bool isKnownSink(std::uint32_t sink) const;
  void absorbCounters(const PlanResult& sub);
  /// Work of the run so far, live: the finished parts, the active one and the hedge [units].
  std::int64_t totalWork() const;
  std::int64_t activeWork() const;
  /// result_'s counters from the parts.
  void syncCounters();
  /// Does at most `units` of the current phase's work (an escape expansion and the hedge's share
  /// of it are one step); notes when the phase's part finished.
  void workInPhase(std::int64_t units);
  /// Takes up the result of the part that finished: the next phase, or the end of the run.
  void endPhase();
  static constexpr int kMaxPassesPerSlice = 64;

  PlannerConfig config_;
  const DistanceField* distance_;
  ModifiedApfPlanner apf_;      // main descent
  ModifiedApfPlanner stretch_;  // reduced-gain re-plan border -> local minimum
  ModifiedAStarPlanner astar_;
  BasinMap basins_;
  Forward forward_;
  StepsOnly stepsOnly_;
  Escape escape_;
  Certify certify_;
  std::string message_;  // the message of a run waiting for its certificate
  Phase phase_ = Phase::Done;
  std::vector<Vec2> minima_;
  std::vector<std::uint32_t> knownSinks_;  // robust: the sinks of the minima met
  Vec2 currentMinimum_ = Vec2::Zero();
  std::uint32_t currentSink_ = BasinMap::kNone;
  std::uint32_t goalSink_ = BasinMap::kNone;
  bool basinsReady_ = false;
  Vec2 border_ = Vec2::Zero();
  int borderIndex_ = 0;
  bool fromBorder_ = false;  // the APF run in progress started at border_
  int handoffs_ = 0;
  Search search_ = Search::Escape;
  const OccupancyGrid* hedgeGrid_;  // the grid the hedge searches (grid_ unless given)
  GridSearch hedge_;                // robust: A* from the start, advanced by the escapes
  // The graph (with bits) of the field parts' grid: the shortening's lines of sight and clearance.
  SearchGraph* shortenGraph_ = nullptr;
  std::unique_ptr<SearchGraph> ownShortenGraph_;
  bool hedgeStarted_ = false;
  bool hedgeOnly_ = false;  // the field parts' grid refused the start or goal: the hedge plans alone
  // What the certificate bounds: the path's length, or its cost under costs (pathCost) [cells].
  double certifyMeasure_ = 0.0;
  double measureOf(const std::vector<Vec2>& path) const;
  bool hedgeWon_ = false;
  std::int64_t escapeExpansions_ = 0;       // all escape and to-goal expansions of the run
  std::vector<std::uint32_t> escapeBasin_;  // see escapeBasin()
  std::vector<Vec2> rawPath_;               // see rawPath()
  std::int64_t doneIterations_ = 0;
  std::int64_t doneExpansions_ = 0;
  std::int64_t sliceEnd_ = 0;  // the work at which the current step() slice ends [units]
  bool phaseEnded_ = false;    // the current phase's part finished; endPhase() not yet run
  bool hedgeFirst_ = false;    // the A* phase starts with the hedge's share
};

/// How the first A* stretch of a hybrid run ended, from its events: "border" (a border point
/// handed back to APF), "goal" (A* reached the goal), "" (no A* stretch, or the run failed).
std::string_view firstAStarEnd(const PlanResult& hybridResult);

}  // namespace fieldstar
