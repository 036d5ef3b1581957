// fieldstar: the fusion of APF and A*, after "Enhanced hybrid path planning algorithm based on
// APF and A-star" (the fusion paper; docs/algorithm.md quotes it next to each reading made here).
//
// FusionPlanner (section 2.3, the "fusion manager"): modified APF from the start; on a local
// minimum, modified A* from it; joins the segments; on a border point lowers the repulsive gain,
// re-plans the stretch border -> local minimum with APF, restores the gain and continues with APF
// from the border point to the goal; repeats for each new local minimum.
#pragma once

#include "fieldstar/apf.hpp"
#include "fieldstar/config.hpp"
#include "fieldstar/modified_astar.hpp"

#include <optional>
#include <vector>

namespace fieldstar {

class FusionPlanner : public Planner {
 public:
  FusionPlanner(const OccupancyGrid& grid, const DistanceField& distance,
                const PlannerConfig& config = defaultPlannerConfig());
  void debugDraw(DebugDraw& draw) const override;

  enum class Phase : std::uint8_t { Apf, AStar, Probe, Stretch, Done };
  Phase phase() const { return finished() ? Phase::Done : phase_; }
  /// The planner working in the current phase (for drawing its live state).
  const Planner* activePlanner() const;
  const std::vector<Vec2>& knownMinima() const { return minima_; }

 protected:
  void start(const Query& query) override;
  void advance(std::int64_t budget) override;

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

  /// Planner::emit() with the algorithm that made the event (the hybrid or a sub-planner).
  void emitAs(EventType type, Algorithm algo, const Vec2& at, double value, const Vec2& to = Vec2::Zero());
  void append(const std::vector<Vec2>& points, Algorithm algo);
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

  PlannerConfig config_;
  ModifiedApfPlanner apf_;      // main descent and the robust mode's border probes
  ModifiedApfPlanner stretch_;  // reduced-gain re-plan border -> local minimum
  ModifiedAStarPlanner astar_;
  Forward forward_;
  Buffer buffer_;
  StepsOnly stepsOnly_;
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
  std::int64_t doneIterations_ = 0;
  std::int64_t doneExpansions_ = 0;
};

}  // namespace fieldstar
