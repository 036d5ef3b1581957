// fieldstar: the planner interface (after OMPL's ompl::base::Planner): every planner runs to
// completion with plan() or in budgeted slices with step(budget); slicing gives exactly the
// one-shot result, so the demo animates the code the tests check.
//
// The base holds what every planner shares: the query check, the result, the timing, the
// termination condition and the event plumbing. A planner supplies start() and advance().
#pragma once

#include "fieldstar/config.hpp"
#include "fieldstar/events.hpp"
#include "fieldstar/grid.hpp"
#include "fieldstar/types.hpp"

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace fieldstar {

class CostMap;
class DebugDraw;
class DistanceField;
class SearchGraph;

/// A contiguous run of path points made by one algorithm: path[first..last], inclusive.
struct Segment {
  Algorithm algorithm = Algorithm::Apf;
  int first = 0;
  int last = 0;
};

/// Everything a run reports. During a sliced run it holds the progress so far.
struct PlanResult {
  Algorithm algorithm = Algorithm::AStar;
  Status status = Status::Running;
  std::vector<Vec2> path;         ///< sub-cell points, start first [cells]
  std::vector<Segment> segments;  ///< cover the path; consecutive segments share their joint
  double length = 0.0;            ///< Euclidean length of `path` [cells]
  double rawLength = 0.0;         ///< length before the hybrid's shortening (= length otherwise) [cells]
  double cost = 0.0;              ///< pathCost of `path` under the planner's costs (= length without) [cost x cells]
  std::int64_t iterations = 0;    ///< APF steps (all phases, for the hybrid)
  std::int64_t expansions = 0;    ///< A* / Theta* node expansions (all phases)
  double elapsedMs = 0.0;         ///< time spent inside plan()/step() [ms]
  std::vector<Event> events;      ///< the low-volume events, in order
  std::string message;            ///< why it stopped, for people

  int localMinimumCount() const;
  int countEvents(EventType t) const;
};

/// What a shortening pass (fieldstar/shorten.hpp) works with: the search graph (with its bits)
/// of the grid whose cells the segments must not touch and whose blocked cells the clearance
/// rule measures from, and the costs (nullptr: uniform). Not owned.
struct ShortenContext {
  const SearchGraph* graph = nullptr;
  const CostMap* costs = nullptr;
  double clearance = 0.5;  ///< ShortenParams::clearance [cells]
};

/// When to give up. Checked every few iterations; both optional.
struct Termination {
  std::function<bool()> cancel;  ///< return true to stop with Status::Cancelled
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  /// Convenience: a deadline `ms` milliseconds from now.
  static Termination after(double ms);
};

/// A query: start and goal in cells (sub-cell allowed; grid planners use the containing cell).
struct Query {
  Vec2 start = Vec2::Zero();
  Vec2 goal = Vec2::Zero();
};

/// InvalidStart / InvalidGoal when a point is not finite, outside the grid or in a blocked cell,
/// else Running.
Status checkQuery(const OccupancyGrid& grid, const Query& query);
/// The message of an invalid query ("start is outside the map or on an obstacle").
std::string invalidQueryMessage(Status s);

class Planner {
 public:
  virtual ~Planner() = default;
  Algorithm algorithm() const { return algorithm_; }

  /// Starts a new run (clears the previous result). Validates start and goal; an invalid query
  /// finishes at once with InvalidStart / InvalidGoal.
  void reset(const Query& query);
  /// Does at most `budget` units of work (APF steps or node expansions; at least 1) and returns
  /// the status: Running until the run ends.
  Status step(std::int64_t budget);
  /// The result so far (final once step() returned something other than Running).
  const PlanResult& result() const { return result_; }
  /// Draws the current state: path so far, markers (search areas come through events).
  virtual void debugDraw(DebugDraw& draw) const;
  /// True while the current work is a grid search, whose units (node expansions) are cheaper than
  /// APF steps (the demo paces its runs by it).
  virtual bool inSearchPhase() const { return false; }
  /// True for a planner that moves through named phases (the hybrid).
  virtual bool hasPhases() const { return false; }
  /// The current phase ("apf", "astar", "stretch", "hedge", "certify", "done"); "" without phases.
  virtual std::string_view phaseName() const { return ""; }
  /// The local minima the run has met so far, in order (empty for a planner that keeps none).
  virtual const std::vector<Vec2>& knownMinima() const;

  /// reset() then step() until done.
  const PlanResult& plan(const Query& query);
  Status status() const { return result_.status; }
  bool finished() const { return isFinished(result_.status); }
  const Query& query() const { return query_; }
  const OccupancyGrid& grid() const { return *grid_; }

  void setEventSink(EventSink* sink) { sink_ = sink; }
  EventSink* eventSink() const { return sink_; }
  void setTermination(Termination termination) { termination_ = std::move(termination); }
  const Termination& termination() const { return termination_; }
  /// Terrain costs (fieldstar/costs.hpp; not owned; nullptr = uniform, the default), taken at
  /// the next reset(). The grid searches (A*, and JPS and Theta* as costed A*, modified A*, the
  /// hybrid's escapes and hedge) minimise the cost; every planner reports it (PlanResult::cost).
  void setCosts(const CostMap* costs) { costs_ = costs; }
  const CostMap* costs() const { return costs_; }
  /// Plans for a robot disc of `radius` on the inflated grid it was made with (makePlanner):
  /// reset() then also refuses a start or goal point closer than `radius` to an obstacle of `map`
  /// (the uninflated grid, which must outlive the planner) and says so.
  void setFootprint(const OccupancyGrid& map, double radius) {
    map_ = &map;
    radius_ = radius;
  }
  double footprintRadius() const { return radius_; }
  /// Shortens every path found (Reached) with `mode` (Greedy or Taut; Off: none, the default)
  /// before the run finishes: the post-process of `shorten` (makePlanner sets it). The hybrid
  /// shortens inside its own run instead.
  void setShortening(Shortening mode, const ShortenContext& context) {
    shortening_ = mode;
    shortenContext_ = context;
  }
  Shortening shortening() const { return shortening_; }

 protected:
  Planner(const OccupancyGrid& grid, Algorithm algorithm);
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// Sets up a run for a valid query (query_ and an empty result_ are in place).
  virtual void start(const Query& query) = 0;
  /// Does at most `budget` (>= 1) units of work; ends the run with finish().
  virtual void advance(std::int64_t budget) = 0;
  /// The grid reset() checks the start and goal against (the one the planner searches, unless a
  /// planner can take points that grid refuses).
  virtual const OccupancyGrid& queryGrid() const { return *grid_; }

  /// Ends the run: status, message, length, and the Finished event.
  void finish(Status s, std::string message);
  /// Records a low-volume event in the result and passes it to the sink; high-volume events go
  /// only to a sink that wants them. `iteration` is the result's steps + expansions.
  void emit(EventType type, const Vec2& at, double value = 0.0, const Vec2& to = Vec2::Zero());
  /// The same for a ready event (a sub-planner's, or one made in another planner's name).
  void emit(const Event& event);
  /// True (and the run finished Cancelled / Timeout) when the termination condition says stop.
  bool stopRequested();
  bool sinkWantsHighVolume() const { return sink_ != nullptr && sink_->wantsHighVolume(); }
  /// Why the start or goal (InvalidStart / InvalidGoal) cannot take the robot disc.
  std::string footprintMessage(Status s) const;

  const OccupancyGrid* grid_;
  Query query_;
  PlanResult result_;
  EventSink* sink_ = nullptr;
  Termination termination_;
  const CostMap* costs_ = nullptr;

 private:
  /// Applies the shortening to the path found (finish() with Reached).
  void shortenFound();

  Algorithm algorithm_;
  const OccupancyGrid* map_ = nullptr;
  double radius_ = 0.0;
  Shortening shortening_ = Shortening::Off;
  ShortenContext shortenContext_;
};

/// Sum of the segment lengths of a polyline [cells].
double pathLength(const std::vector<Vec2>& path);

}  // namespace fieldstar
