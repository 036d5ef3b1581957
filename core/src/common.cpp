// fieldstar: names, palette and the Planner base helpers.
#include "fieldstar/checked.hpp"
#include "fieldstar/events.hpp"
#include "fieldstar/planner.hpp"
#include "fieldstar/types.hpp"

#include <cmath>

namespace fieldstar {

Cell cellOf(const Vec2& p) {
  // Far-away or NaN points land on a cell outside every grid (INT_MIN / INT_MAX), never UB.
  return Cell{clampToInt(std::floor(p.x() + 0.5)), clampToInt(std::floor(p.y() + 0.5))};
}

std::string_view statusName(Status s) {
  switch (s) {
    case Status::Running: return "running";
    case Status::Reached: return "reached";
    case Status::LocalMinimum: return "local_minimum";
    case Status::NoPath: return "no_path";
    case Status::InvalidStart: return "invalid_start";
    case Status::InvalidGoal: return "invalid_goal";
    case Status::IterationLimit: return "iteration_limit";
    case Status::Cancelled: return "cancelled";
    case Status::Timeout: return "timeout";
  }
  return "unknown";
}

std::string_view algorithmName(Algorithm a) {
  switch (a) {
    case Algorithm::AStar: return "astar";
    case Algorithm::Apf: return "apf";
    case Algorithm::ModifiedApf: return "modified-apf";
    case Algorithm::ModifiedAStar: return "modified-astar";
    case Algorithm::Hybrid: return "hybrid";
    case Algorithm::ThetaStar: return "theta";
  }
  return "unknown";
}

std::string_view eventName(EventType t) {
  switch (t) {
    case EventType::ApfStep: return "apf_step";
    case EventType::NodeExpanded: return "node_expanded";
    case EventType::Oscillation: return "oscillation";
    case EventType::LocalMinimum: return "local_minimum";
    case EventType::HandoffToAStar: return "handoff";
    case EventType::HandoffToApf: return "handoff";
    case EventType::BorderPoint: return "border";
    case EventType::BorderRejected: return "border_rejected";
    case EventType::RepulsiveGainChanged: return "repulsion";
    case EventType::SegmentJoined: return "segment";
    case EventType::Finished: return "finished";
  }
  return "unknown";
}

Color colorFor(Algorithm a) {
  switch (a) {
    case Algorithm::AStar:
    case Algorithm::ModifiedAStar: return palette::astarPath;
    case Algorithm::ThetaStar: return palette::thetaPath;
    default: return palette::apfPath;
  }
}

int PlanResult::countEvents(EventType t) const {
  int n = 0;
  for (const Event& e : events) n += e.type == t ? 1 : 0;
  return n;
}

int PlanResult::localMinimumCount() const { return countEvents(EventType::LocalMinimum); }

Termination Termination::after(double ms) {
  Termination t;
  t.deadline = std::chrono::steady_clock::now() +
               std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                   std::chrono::duration<double, std::milli>(ms));
  return t;
}

Status Planner::terminationStatus() const {
  if (termination_.cancel && termination_.cancel()) return Status::Cancelled;
  // No clock read without a deadline: a run with none never depends on the time (which also keeps
  // the fuzzers' comparison feedback free of clock values, so fixed-run fuzzing repeats exactly).
  if (termination_.deadline != std::chrono::steady_clock::time_point::max() &&
      std::chrono::steady_clock::now() > termination_.deadline)
    return Status::Timeout;
  return Status::Running;
}

const PlanResult& Planner::plan(const Query& query) {
  reset(query);
  // Each step() call is bounded by its budget; the planners' own iteration bounds end the loop.
  while (!isFinished(step(1L << 20))) {
  }
  return result();
}

void Planner::debugDraw(DebugDraw& draw) const {
  const PlanResult& r = result();
  for (const Segment& s : r.segments) {
    const Color c = colorFor(s.algorithm);
    for (int i = s.first; i < s.last && i + 1 < int(r.path.size()); ++i) draw.line(r.path[i], r.path[i + 1], c, 0.35f);
  }
  for (const Event& e : r.events) {
    if (e.type == EventType::LocalMinimum) draw.point(e.at, 1.2f, palette::localMinimum);
    if (e.type == EventType::BorderPoint) draw.point(e.at, 1.2f, palette::borderPoint);
  }
}

double pathLength(const std::vector<Vec2>& path) {
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) total += (path[i] - path[i - 1]).norm();
  return total;
}

}  // namespace fieldstar
