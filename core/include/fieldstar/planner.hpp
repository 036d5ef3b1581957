// fieldstar: the planner interface (after OMPL's ompl::base::Planner): every planner runs to
// completion with plan() or in budgeted slices with step(budget); slicing gives exactly the
// one-shot result, so the demo animates the code the tests check.
#pragma once

#include "fieldstar/events.hpp"
#include "fieldstar/types.hpp"

#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace fieldstar {

class DebugDraw;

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
  std::vector<Vec2> path;          ///< sub-cell points, start first [cells]
  std::vector<Segment> segments;   ///< cover the path; consecutive segments share their joint
  double length = 0.0;             ///< Euclidean length of `path` [cells]
  long iterations = 0;             ///< APF steps (all phases, for the hybrid)
  long expansions = 0;             ///< A* / Theta* node expansions (all phases)
  double elapsedMs = 0.0;          ///< time spent inside plan()/step() [ms]
  std::vector<Event> events;       ///< the low-volume events, in order
  std::string message;             ///< why it stopped, for people

  int localMinimumCount() const;
  int countEvents(EventType t) const;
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

class Planner {
 public:
  virtual ~Planner() = default;
  virtual Algorithm algorithm() const = 0;

  /// Starts a new run (clears the previous result). Validates start and goal; an invalid query
  /// finishes at once with InvalidStart / InvalidGoal.
  virtual void reset(const Query& query) = 0;
  /// Does at most `budget` units of work (APF steps or node expansions; at least 1) and returns
  /// the status: Running until the run ends.
  virtual Status step(long budget) = 0;
  /// The result so far (final once step() returned something other than Running).
  virtual const PlanResult& result() const = 0;
  /// Draws the current state: path so far, markers (search areas come through events).
  virtual void debugDraw(DebugDraw& draw) const;

  /// reset() then step() until done.
  const PlanResult& plan(const Query& query);
  Status status() const { return result().status; }
  bool finished() const { return isFinished(status()); }

  void setEventSink(EventSink* sink) { sink_ = sink; }
  EventSink* eventSink() const { return sink_; }
  void setTermination(Termination termination) { termination_ = std::move(termination); }
  const Termination& termination() const { return termination_; }

 protected:
  /// Cancelled or Timeout when the termination condition says stop, else Running.
  Status terminationStatus() const;
  static const char* terminationMessage(Status s) { return s == Status::Cancelled ? "cancelled" : "deadline passed"; }

  EventSink* sink_ = nullptr;
  Termination termination_;
};

/// Sum of the segment lengths of a polyline [cells].
double pathLength(const std::vector<Vec2>& path);

}  // namespace fieldstar
