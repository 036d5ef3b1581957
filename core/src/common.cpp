// fieldstar: names, palette and the Planner base helpers.
#include "fieldstar/checked.hpp"
#include "fieldstar/costs.hpp"
#include "fieldstar/clearance.hpp"
#include "fieldstar/debug_draw.hpp"
#include "fieldstar/events.hpp"
#include "fieldstar/planner.hpp"
#include "fieldstar/registry.hpp"
#include "fieldstar/shorten.hpp"
#include "fieldstar/types.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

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
  const PlannerInfo* p = findPlanner(a);
  return p != nullptr ? p->id : "unknown";
}

std::string_view segmentName(Algorithm a) {
  const PlannerInfo* p = findPlanner(a);
  return p != nullptr ? p->segment : "unknown";
}

std::string_view eventName(EventType t) { return eventInfo(t).name; }

Color colorFor(Algorithm a) {
  const PlannerInfo* p = findPlanner(a);
  return p != nullptr ? p->color : palette::apfPath;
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
               std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double, std::milli>(ms));
  return t;
}

Status checkQuery(const OccupancyGrid& grid, const Query& query) {
  if (!query.start.allFinite() || !grid.pointIsFree(query.start)) return Status::InvalidStart;
  if (!query.goal.allFinite() || !grid.pointIsFree(query.goal)) return Status::InvalidGoal;
  return Status::Running;
}

std::string invalidQueryMessage(Status s) {
  return s == Status::InvalidStart ? "start is outside the map or on an obstacle" : "goal is outside the map or on an obstacle";
}

Planner::Planner(const OccupancyGrid& grid, Algorithm algorithm) : grid_(&grid), algorithm_(algorithm) {
  result_.algorithm = algorithm;
}

const std::vector<Vec2>& Planner::knownMinima() const {
  static const std::vector<Vec2> none;
  return none;
}

void Planner::reset(const Query& query) {
  query_ = query;
  // A fresh result that keeps the vectors' storage: short queries then allocate nothing.
  std::vector<Vec2> path = std::move(result_.path);
  std::vector<Segment> segments = std::move(result_.segments);
  std::vector<Event> events = std::move(result_.events);
  result_ = PlanResult{};
  result_.path = std::move(path);
  result_.path.clear();
  result_.segments = std::move(segments);
  result_.segments.clear();
  result_.events = std::move(events);
  result_.events.clear();
  result_.algorithm = algorithm_;
  Status check = checkQuery(queryGrid(), query);
  if (check == Status::Running && radius_ > 0.0) {
    // The inflated grid vouches for the cells; a sub-cell point must itself keep the disc clear.
    if (pointClearance(*map_, query.start, radius_) < radius_) check = Status::InvalidStart;
    else if (pointClearance(*map_, query.goal, radius_) < radius_) check = Status::InvalidGoal;
  }
  if (check != Status::Running) {
    finish(check, radius_ > 0.0 ? footprintMessage(check) : invalidQueryMessage(check));
    return;
  }
  start(query);
}

std::string Planner::footprintMessage(Status s) const {
  const bool isStart = s == Status::InvalidStart;
  const Vec2& p = isStart ? query_.start : query_.goal;
  if (!p.allFinite() || !map_->pointIsFree(p)) return invalidQueryMessage(s);
  char text[320];
  const double clearance = pointClearance(*map_, p);
  const char* which = isStart ? "start" : "goal";
  if (clearance < radius_)
    std::snprintf(text, sizeof text, "%s (%g, %g) is %.4g from an obstacle or the map's edge, closer than the robot radius %g",
                  which, p.x(), p.y(), clearance, radius_);
  else
    std::snprintf(text, sizeof text,
                  "%s (%g, %g) is %.4g from an obstacle or the map's edge, but its cell comes closer than the robot "
                  "radius %g (%s keeps every point of its cells clear; see docs/algorithm.md, \"robot radius\")",
                  which, p.x(), p.y(), clearance, radius_, std::string(algorithmName(algorithm_)).c_str());
  return text;
}

Status Planner::step(std::int64_t budget) {
  if (isFinished(result_.status)) return result_.status;
  if (stopRequested()) return result_.status;
  const auto t0 = std::chrono::steady_clock::now();
  advance(std::max<std::int64_t>(budget, 1));
  result_.elapsedMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result_.status;
}

bool Planner::stopRequested() {
  Status stop = Status::Running;
  if (termination_.cancel && termination_.cancel()) stop = Status::Cancelled;
  // No clock read without a deadline: a run with none never depends on the time (which also keeps
  // the fuzzers' comparison feedback free of clock values, so fixed-run fuzzing repeats exactly).
  else if (termination_.deadline != std::chrono::steady_clock::time_point::max() &&
           std::chrono::steady_clock::now() > termination_.deadline)
    stop = Status::Timeout;
  if (stop == Status::Running) return false;
  finish(stop, stop == Status::Cancelled ? "cancelled" : "deadline passed");
  return true;
}

void Planner::emit(const Event& e) {
  const bool high = isHighVolume(e.type);
  if (!high) result_.events.push_back(e);
  if (sink_ != nullptr && (!high || sink_->wantsHighVolume())) sink_->onEvent(e);
}

void Planner::emit(EventType type, const Vec2& at, double value, const Vec2& to) {
  if (isHighVolume(type) && !sinkWantsHighVolume()) return;
  Event e;
  e.type = type;
  e.algorithm = algorithm_;
  e.iteration = result_.iterations + result_.expansions;
  e.at = at;
  e.value = value;
  e.to = to;
  emit(e);
}

void Planner::shortenFound() {
  const double raw = pathLength(result_.path);
  if (!shortenPath(shortenContext_, shortening_, result_.path, result_.segments)) return;
  result_.rawLength = raw;
  emit(EventType::Shortened, result_.path.front(), raw - pathLength(result_.path), result_.path.back());
}

void Planner::finish(Status s, std::string message) {
  if (s == Status::Reached && shortening_ != Shortening::Off && shortenContext_.graph != nullptr) shortenFound();
  result_.status = s;
  result_.message = std::move(message);
  result_.length = pathLength(result_.path);
  result_.cost = costs_ != nullptr ? pathCost(result_.path, costs_) : result_.length;
  if (!(result_.rawLength > result_.length)) result_.rawLength = result_.length;  // set above only when shortened
  emit(EventType::Finished, result_.path.empty() ? query_.start : result_.path.back(), double(int(s)));
}

const PlanResult& Planner::plan(const Query& query) {
  reset(query);
  // Each step() call is bounded by its budget; the planners' own iteration bounds end the loop.
  while (!isFinished(step(std::int64_t(1) << 20))) {
  }
  return result();
}

void Planner::debugDraw(DebugDraw& draw) const {
  const PlanResult& r = result();
  if (draw.wants(DebugLayer::Path)) {
    // A robot disc: the band it sweeps along the path, under the path, and the disc where it is.
    if (radius_ > 0.0 && !r.path.empty()) {
      const float width = float(2.0 * radius_);
      for (std::size_t i = 1; i < r.path.size(); ++i) draw.line(r.path[i - 1], r.path[i], palette::footprint, width);
      draw.point(r.path.back(), float(radius_), palette::footprint);
    }
    for (const Segment& s : r.segments) {
      const Color c = colorFor(s.algorithm);
      for (int i = s.first; i < s.last && i + 1 < int(r.path.size()); ++i) draw.line(r.path[i], r.path[i + 1], c, 0.35f);
    }
  }
  if (!draw.wants(DebugLayer::Markers)) return;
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
