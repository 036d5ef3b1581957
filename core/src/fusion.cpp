// fieldstar: the fusion paper's modified A* (section 2.2) and fusion manager (section 2.3).
#include "fieldstar/fusion.hpp"

#include "validate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fieldstar {

namespace {
// The 3x3 cell (each component -1, 0 or 1) a direction points into: the 8 compass octants.
void octantCell(const Vec2& v, int& cx, int& cy) {
  constexpr double kTan22_5 = 0.41421356237309503;
  const double ax = std::abs(v.x()), ay = std::abs(v.y());
  cx = ax > kTan22_5 * ay ? (v.x() > 0 ? 1 : -1) : 0;
  cy = ay > kTan22_5 * ax ? (v.y() > 0 ? 1 : -1) : 0;
}

}  // namespace

int directionScore(const Vec2& fieldDirection, const Vec2& goalDirection) {
  if (!(fieldDirection.norm() > 0.0) || !(goalDirection.norm() > 0.0)) return 1;
  // Algorithm 2: a 3x3 matrix, centre 1, the x- and y-axis cells leading to the goal 2, the goal
  // cell 3; the field direction's cell is looked up in it.
  int matrix[3][3] = {{0, 0, 0}, {0, 1, 0}, {0, 0, 0}};
  int gx, gy;
  octantCell(goalDirection, gx, gy);
  if (gx != 0) matrix[1][1 + gx] = 2;
  if (gy != 0) matrix[1 + gy][1] = 2;
  matrix[1 + gy][1 + gx] = 3;
  int fx, fy;
  octantCell(fieldDirection, fx, fy);
  return matrix[1 + fy][1 + fx];
}

ModifiedAStarParams defaultModifiedAStarParams() { return ModifiedAStarParams{}; }

void validate(const ModifiedAStarParams& p) {
  requireRange(double(p.borderMinScore), 2.0, 3.0, "border-score");
  requireRange(p.minBorderDistance, 0.0, 1e6, "border-min-distance");
}

std::string_view fusionModeName(FusionMode m) { return m == FusionMode::Paper ? "paper" : "robust"; }

FusionParams defaultFusionParams() { return FusionParams{}; }

void validate(const FusionParams& p) {
  requireRange(p.repulsiveGainFactor, 1e-6, 1.0, "repulsive-gain-factor");
  requireRange(double(p.maxHandoffs), 1.0, 1e6, "max-handoffs");
  requireRange(double(p.maxBorderProbes), 1.0, 1e6, "max-border-probes");
  requireRange(double(p.borderProbeSkip), 0.0, 1e6, "border-probe-skip");
  requireRange(p.minimumMergeRadius, 0.0, 1e6, "minimum-merge-radius");
  requireRange(p.minimumProgress, 0.0, 1e6, "minimum-progress");
}

PlannerConfig defaultPlannerConfig() { return PlannerConfig{}; }

PlannerConfig paperPlannerConfig() {
  PlannerConfig c;
  c.fusion.mode = FusionMode::Paper;
  c.modifiedApf.stallIterations = 0;
  return c;
}

void validate(const PlannerConfig& c) {
  validate(c.field);
  validate(c.astar);
  validate(c.apf);
  validate(c.modifiedApf);
  validate(c.modifiedAStar);
  validate(c.fusion);
}

// ---------------------------------------------------------------------------------------------
// ModifiedAStarPlanner

ModifiedAStarPlanner::ModifiedAStarPlanner(const OccupancyGrid& grid, const DistanceField& distance,
                                           const FieldParams& field, const AStarParams& astar,
                                           const ModifiedAStarParams& params)
    : grid_(&grid), distance_(&distance), fieldParams_(field), astar_(astar), params_(params), search_(grid) {
  validate(fieldParams_);
  validate(astar_);
  validate(params_);
  result_.algorithm = Algorithm::ModifiedAStar;
}

void ModifiedAStarPlanner::reset(const Query& query) {
  query_ = query;
  result_ = PlanResult{};
  result_.algorithm = Algorithm::ModifiedAStar;
  route_.clear();
  candidates_.clear();
  const Status check = checkQuery(*grid_, query);
  if (check != Status::Running) {
    result_.status = check;
    result_.message = check == Status::InvalidStart ? "start is outside the map or on an obstacle"
                                                    : "goal is outside the map or on an obstacle";
    return;
  }
  search_.begin(cellOf(query.start), cellOf(query.goal), astar_, false);
}

Status ModifiedAStarPlanner::step(long budget) {
  if (isFinished(result_.status)) return result_.status;
  if (const Status stop = terminationStatus(); stop != Status::Running) {
    result_.status = stop;
    result_.message = terminationMessage(stop);
    return result_.status;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Status s = search_.run(std::max(budget, 1L), sink_, Algorithm::ModifiedAStar);
  result_.expansions = search_.expansions();
  if (s == Status::Reached) {
    // The route from the (sub-cell) local minimum through cell centres to the (sub-cell) goal.
    const std::vector<Cell> cells = search_.route();
    if (centreOf(cells.front()) != query_.start) route_.push_back(query_.start);
    for (const Cell& c : cells) route_.push_back(centreOf(c));
    if (route_.back() != query_.goal) route_.push_back(query_.goal);
    // Algorithm 2 on each route point, before the route is used: the first point outside the
    // local-minimum area (the field direction agrees with the goal direction) is the border.
    const PotentialField field(*distance_, fieldParams_, query_.goal);
    for (int i = 1; i + 1 < int(route_.size()); ++i) {
      const Vec2& p = route_[std::size_t(i)];
      if ((p - query_.start).norm() < params_.minBorderDistance) continue;
      if (directionScore(field.force(p), query_.goal - p) >= params_.borderMinScore) candidates_.push_back(i);
    }
    const int last = candidates_.empty() ? int(route_.size()) - 1 : candidates_.front();
    result_.path.assign(route_.begin(), route_.begin() + last + 1);
    result_.segments = {Segment{Algorithm::AStar, 0, last}};
    result_.length = pathLength(result_.path);
    result_.message = candidates_.empty() ? "goal reached" : "local-minimum border reached";
  } else if (s == Status::NoPath) {
    result_.message = "the goal is not reachable from the local minimum";
  } else if (s == Status::IterationLimit) {
    result_.message = "expansion bound reached";
  }
  result_.status = s;
  result_.elapsedMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result_.status;
}

void ModifiedAStarPlanner::debugDraw(DebugDraw& draw) const {
  Planner::debugDraw(draw);
  if (!candidates_.empty()) draw.point(route_[std::size_t(candidates_.front())], 1.2f, palette::borderPoint);
}

// ---------------------------------------------------------------------------------------------
// FusionPlanner

FusionPlanner::FusionPlanner(const OccupancyGrid& grid, const DistanceField& distance, const PlannerConfig& config)
    : grid_(&grid), config_(config),
      apf_(grid, distance, config.field, config.apf, config.modifiedApf),
      stretch_(grid, distance, config.field, config.apf, config.modifiedApf),
      astar_(grid, distance, config.field, config.astar, config.modifiedAStar) {
  validate(config_);
  result_.algorithm = Algorithm::Hybrid;
  forward_.owner = this;
  buffer_.owner = this;
  stepsOnly_.owner = this;
}

// Sinks the sub-planners report to. `Forward` records and passes events on live; `Buffer` keeps a
// probe's events until the probe is accepted; `StepsOnly` passes only the high-volume ones (the
// stretch re-plan's own minima are not minima of the fused run).
void FusionPlanner::Forward::onEvent(const Event& e) {
  if (e.type == EventType::Finished) return;
  if (!isHighVolume(e.type)) owner->result_.events.push_back(e);
  if (owner->sink_ != nullptr) owner->sink_->onEvent(e);
}
bool FusionPlanner::Forward::wantsHighVolume() const { return owner->sink_ != nullptr && owner->sink_->wantsHighVolume(); }
void FusionPlanner::Buffer::onEvent(const Event& e) {
  if (e.type != EventType::Finished && !isHighVolume(e.type)) events.push_back(e);
}
void FusionPlanner::StepsOnly::onEvent(const Event& e) {
  if (isHighVolume(e.type) && owner->sink_ != nullptr) owner->sink_->onEvent(e);
}
bool FusionPlanner::StepsOnly::wantsHighVolume() const { return owner->sink_ != nullptr && owner->sink_->wantsHighVolume(); }

void FusionPlanner::emit(EventType type, Algorithm algo, const Vec2& at, double value, const Vec2& to) {
  Event e;
  e.type = type;
  e.algorithm = algo;
  e.iteration = result_.iterations + result_.expansions;
  e.at = at;
  e.value = value;
  e.to = to;
  result_.events.push_back(e);
  if (sink_ != nullptr) sink_->onEvent(e);
}

void FusionPlanner::finish(Status s, std::string message) {
  phase_ = Phase::Done;
  result_.status = s;
  result_.message = std::move(message);
  result_.length = pathLength(result_.path);
  emit(EventType::Finished, Algorithm::Hybrid, result_.path.empty() ? query_.start : result_.path.back(), double(int(s)));
}

void FusionPlanner::append(const std::vector<Vec2>& points, Algorithm algo) {
  if (points.empty()) return;
  std::size_t from = 0;
  int first = 0;
  if (!result_.path.empty()) {
    first = int(result_.path.size()) - 1;
    if ((points.front() - result_.path.back()).norm() < 1e-9) from = 1;
  }
  if (from >= points.size()) return;
  result_.path.insert(result_.path.end(), points.begin() + std::ptrdiff_t(from), points.end());
  result_.segments.push_back(Segment{algo, first, int(result_.path.size()) - 1});
  result_.length = pathLength(result_.path);
  emit(EventType::SegmentJoined, algo, result_.path[std::size_t(first)], double(first), result_.path.back());
}

void FusionPlanner::reset(const Query& query) {
  query_ = query;
  result_ = PlanResult{};
  result_.algorithm = Algorithm::Hybrid;
  minima_.clear();
  handoffs_ = 0;
  continuation_.reset();
  doneIterations_ = 0;
  doneExpansions_ = 0;
  for (Planner* p : std::initializer_list<Planner*>{&apf_, &stretch_, &astar_}) p->setTermination(termination_);
  const Status check = checkQuery(*grid_, query);
  if (check != Status::Running) {
    finish(check, check == Status::InvalidStart ? "start is outside the map or on an obstacle"
                                                : "goal is outside the map or on an obstacle");
    return;
  }
  startApf(query.start);
}

void FusionPlanner::startApf(const Vec2& from) {
  apf_.setFieldParams(config_.field);
  apf_.setEventSink(&forward_);
  apf_.reset(Query{from, query_.goal});
  phase_ = Phase::Apf;
}

void FusionPlanner::startAStar(const Vec2& from, bool allTheWay) {
  astarAllTheWay_ = allTheWay;
  currentMinimum_ = from;
  astar_.setFieldParams(config_.field);
  astar_.setEventSink(&forward_);
  astar_.reset(Query{from, query_.goal});
  phase_ = Phase::AStar;
}

bool FusionPlanner::isKnownMinimum(const Vec2& p) const {
  for (const Vec2& m : minima_)
    if ((m - p).norm() <= config_.fusion.minimumMergeRadius) return true;
  return false;
}

const Planner* FusionPlanner::activePlanner() const {
  switch (phase_) {
    case Phase::Apf:
    case Phase::Probe: return &apf_;
    case Phase::AStar: return &astar_;
    case Phase::Stretch: return &stretch_;
    default: return nullptr;
  }
}

void FusionPlanner::absorbCounters(const PlanResult& sub) {
  doneIterations_ += sub.iterations;
  doneExpansions_ += sub.expansions;
}

void FusionPlanner::handleApfResult(const PlanResult& r) {
  append(r.path, Algorithm::Apf);
  switch (r.status) {
    case Status::Reached: finish(Status::Reached, "goal reached"); return;
    case Status::LocalMinimum: break;
    default: finish(r.status, r.message); return;
  }
  const Vec2 m = r.path.back();
  const bool robust = config_.fusion.mode == FusionMode::Robust;
  const bool bounded = handoffs_ >= config_.fusion.maxHandoffs;
  if (bounded && !robust) {
    finish(Status::IterationLimit, "handoff bound (" + std::to_string(config_.fusion.maxHandoffs) + ") reached");
    return;
  }
  ++handoffs_;
  const bool known = isKnownMinimum(m);
  if (!known) minima_.push_back(m);
  // Robust: a minimum met twice, or one past the handoff bound, is left with A* all the way.
  const bool allTheWay = robust && (known || bounded);
  emit(EventType::HandoffToAStar, Algorithm::Hybrid, m, allTheWay ? 1.0 : 0.0, query_.goal);
  startAStar(m, allTheWay);
}

void FusionPlanner::onAStarFinished() {
  const PlanResult& r = astar_.result();
  if (r.status != Status::Reached) {
    finish(r.status, r.message);
    return;
  }
  const auto& route = astar_.route();
  if (astarAllTheWay_ || !astar_.endsAtBorder()) {
    append(route, Algorithm::AStar);
    finish(Status::Reached, astarAllTheWay_ ? "goal reached (A* all the way from a minimum met twice)" : "goal reached");
    return;
  }
  candidateCursor_ = 0;
  probes_ = 0;
  if (config_.fusion.mode == FusionMode::Paper) {
    acceptBorder(astar_.borderCandidates().front());
    return;
  }
  tryNextCandidate();
}

void FusionPlanner::tryNextCandidate() {
  const auto& candidates = astar_.borderCandidates();
  if (candidateCursor_ < candidates.size() && probes_ < config_.fusion.maxBorderProbes) {
    const int index = candidates[candidateCursor_];
    ++probes_;
    probeBuffer().clear();
    apf_.setFieldParams(config_.field);
    apf_.setEventSink(&buffer_);
    apf_.reset(Query{astar_.route()[std::size_t(index)], query_.goal});
    phase_ = Phase::Probe;
    return;
  }
  // No acceptable border: A* all the way to the goal.
  append(astar_.route(), Algorithm::AStar);
  finish(Status::Reached, "goal reached (A* all the way: no border point leaves the minimum)");
}

void FusionPlanner::onProbeFinished() {
  const PlanResult& r = apf_.result();
  const auto& candidates = astar_.borderCandidates();
  const int index = candidates[candidateCursor_];
  const Vec2 end = r.path.empty() ? Vec2::Zero() : r.path.back();
  const double progress = (currentMinimum_ - query_.goal).norm() - (end - query_.goal).norm();
  const bool accepted = r.status == Status::Reached ||
                        (r.status == Status::LocalMinimum && !isKnownMinimum(end) &&
                         (end - currentMinimum_).norm() > config_.fusion.minimumMergeRadius &&
                         progress >= config_.fusion.minimumProgress);
  if (accepted) {
    continuation_ = r;
    continuation_->events = probeBuffer();
    acceptBorder(index);
    return;
  }
  emit(EventType::BorderRejected, Algorithm::Hybrid, astar_.route()[std::size_t(index)], double(index), end);
  const int skipTo = index + config_.fusion.borderProbeSkip;
  while (candidateCursor_ < candidates.size() && candidates[candidateCursor_] <= skipTo) ++candidateCursor_;
  tryNextCandidate();
}

void FusionPlanner::acceptBorder(int routeIndex) {
  borderIndex_ = routeIndex;
  border_ = astar_.route()[std::size_t(routeIndex)];
  emit(EventType::BorderPoint, Algorithm::ModifiedAStar, border_, double(routeIndex), currentMinimum_);
  if (!config_.fusion.replanStretch) {
    appendAStarStretch();
    continueAfterBorder();
    return;
  }
  // "the Fusion Manager will reduce the repulsive force first and then, use this point as a
  // current point and the current point as a goal": APF border -> local minimum, lower gain.
  FieldParams reduced = config_.field;
  reduced.repulsiveGain *= config_.fusion.repulsiveGainFactor;
  emit(EventType::RepulsiveGainChanged, Algorithm::Hybrid, border_, reduced.repulsiveGain);
  stretch_.setFieldParams(reduced);
  stretch_.setEventSink(&stepsOnly_);
  stretch_.reset(Query{border_, currentMinimum_});
  phase_ = Phase::Stretch;
}

void FusionPlanner::appendAStarStretch() {
  const auto& route = astar_.route();
  append(std::vector<Vec2>(route.begin(), route.begin() + borderIndex_ + 1), Algorithm::AStar);
}

void FusionPlanner::onStretchFinished() {
  const PlanResult& r = stretch_.result();
  const auto& route = astar_.route();
  const double astarLength = pathLength(std::vector<Vec2>(route.begin(), route.begin() + borderIndex_ + 1));
  const bool useApf = r.status == Status::Reached &&
                      (config_.fusion.mode == FusionMode::Paper || r.length < astarLength);
  if (useApf) {
    std::vector<Vec2> reversed(r.path.rbegin(), r.path.rend());
    append(reversed, Algorithm::Apf);
  } else {
    appendAStarStretch();
  }
  emit(EventType::RepulsiveGainChanged, Algorithm::Hybrid, border_, config_.field.repulsiveGain);
  continueAfterBorder();
}

void FusionPlanner::continueAfterBorder() {
  emit(EventType::HandoffToApf, Algorithm::Hybrid, border_, 0.0, query_.goal);
  if (continuation_) {
    // Robust mode already ran APF from the border (the accepted probe): reuse it.
    PlanResult r = std::move(*continuation_);
    continuation_.reset();
    for (const Event& e : r.events) {
      result_.events.push_back(e);
      if (sink_ != nullptr) sink_->onEvent(e);
    }
    handleApfResult(r);
    return;
  }
  startApf(border_);
}

Status FusionPlanner::step(long budget) {
  if (isFinished(result_.status)) return result_.status;
  const auto t0 = std::chrono::steady_clock::now();
  long remaining = std::max(budget, 1L);
  while (remaining > 0 && !isFinished(result_.status)) {
    if (const Status stop = terminationStatus(); stop != Status::Running) {
      finish(stop, terminationMessage(stop));
      break;
    }
    Planner* active = phase_ == Phase::AStar ? static_cast<Planner*>(&astar_)
                      : phase_ == Phase::Stretch ? static_cast<Planner*>(&stretch_)
                                                 : static_cast<Planner*>(&apf_);
    const long before = active->result().iterations + active->result().expansions;
    const Status s = active->step(remaining);
    const long used = active->result().iterations + active->result().expansions - before;
    remaining -= std::max(used, 1L);  // phase changes cost one unit, so the loop always ends
    result_.iterations = doneIterations_ + (phase_ == Phase::AStar ? 0 : active->result().iterations);
    result_.expansions = doneExpansions_ + (phase_ == Phase::AStar ? active->result().expansions : 0);
    if (!isFinished(s)) continue;
    absorbCounters(active->result());
    result_.iterations = doneIterations_;
    result_.expansions = doneExpansions_;
    switch (phase_) {
      case Phase::Apf: handleApfResult(apf_.result()); break;
      case Phase::AStar: onAStarFinished(); break;
      case Phase::Probe: onProbeFinished(); break;
      case Phase::Stretch: onStretchFinished(); break;
      case Phase::Done: break;
    }
  }
  result_.elapsedMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result_.status;
}

void FusionPlanner::debugDraw(DebugDraw& draw) const {
  Planner::debugDraw(draw);
  if (const Planner* active = activePlanner()) {
    const auto& path = active->result().path;
    Color c = colorFor(active->algorithm());
    c.a = 160;
    for (std::size_t i = 1; i < path.size(); ++i) draw.line(path[i - 1], path[i], c, 0.25f);
  }
}

}  // namespace fieldstar
