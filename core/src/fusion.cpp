// fieldstar: the fusion paper's fusion manager (section 2.3).
#include "fieldstar/fusion.hpp"

#include "fieldstar/debug_draw.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace fieldstar {

// ---------------------------------------------------------------------------------------------
// FusionPlanner

FusionPlanner::FusionPlanner(const OccupancyGrid& grid, const DistanceField& distance, const PlannerConfig& config)
    : Planner(grid, Algorithm::Hybrid), config_(config),
      apf_(grid, distance, config.field, config.apf, config.modifiedApf),
      stretch_(grid, distance, config.field, config.apf, config.modifiedApf),
      astar_(grid, distance, config.field, config.astar, config.modifiedAStar) {
  validate(config_);
  forward_.owner = this;
  buffer_.owner = this;
  stepsOnly_.owner = this;
}

// Sinks the sub-planners report to. `Forward` records and passes events on live; `Buffer` keeps a
// probe's events until the probe is accepted; `StepsOnly` passes only the high-volume ones (the
// stretch re-plan's own minima are not minima of the fused run).
void FusionPlanner::Forward::onEvent(const Event& e) {
  if (e.type != EventType::Finished) owner->emit(e);
}
bool FusionPlanner::Forward::wantsHighVolume() const { return owner->sinkWantsHighVolume(); }
void FusionPlanner::Buffer::onEvent(const Event& e) {
  if (e.type != EventType::Finished && !isHighVolume(e.type)) events.push_back(e);
}
void FusionPlanner::StepsOnly::onEvent(const Event& e) {
  if (isHighVolume(e.type) && owner->sink_ != nullptr) owner->sink_->onEvent(e);
}
bool FusionPlanner::StepsOnly::wantsHighVolume() const { return owner->sinkWantsHighVolume(); }

void FusionPlanner::emitAs(EventType type, Algorithm algo, const Vec2& at, double value, const Vec2& to) {
  Event e;
  e.type = type;
  e.algorithm = algo;
  e.iteration = result_.iterations + result_.expansions;
  e.at = at;
  e.value = value;
  e.to = to;
  emit(e);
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
  emitAs(EventType::SegmentJoined, algo, result_.path[std::size_t(first)], double(first), result_.path.back());
}

void FusionPlanner::start(const Query& query) {
  minima_.clear();
  handoffs_ = 0;
  continuation_.reset();
  doneIterations_ = 0;
  doneExpansions_ = 0;
  for (Planner* p : std::initializer_list<Planner*>{&apf_, &stretch_, &astar_}) p->setTermination(termination_);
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
  switch (phase()) {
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
  emitAs(EventType::HandoffToAStar, Algorithm::Hybrid, m, allTheWay ? 1.0 : 0.0, query_.goal);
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
  emitAs(EventType::BorderRejected, Algorithm::Hybrid, astar_.route()[std::size_t(index)], double(index), end);
  const int skipTo = index + config_.fusion.borderProbeSkip;
  while (candidateCursor_ < candidates.size() && candidates[candidateCursor_] <= skipTo) ++candidateCursor_;
  tryNextCandidate();
}

void FusionPlanner::acceptBorder(int routeIndex) {
  borderIndex_ = routeIndex;
  border_ = astar_.route()[std::size_t(routeIndex)];
  emitAs(EventType::BorderPoint, Algorithm::ModifiedAStar, border_, double(routeIndex), currentMinimum_);
  if (!config_.fusion.replanStretch) {
    appendAStarStretch();
    continueAfterBorder();
    return;
  }
  // "the Fusion Manager will reduce the repulsive force first and then, use this point as a
  // current point and the current point as a goal": APF border -> local minimum, lower gain.
  FieldParams reduced = config_.field;
  reduced.repulsiveGain *= config_.fusion.repulsiveGainFactor;
  emitAs(EventType::RepulsiveGainChanged, Algorithm::Hybrid, border_, reduced.repulsiveGain);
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
  emitAs(EventType::RepulsiveGainChanged, Algorithm::Hybrid, border_, config_.field.repulsiveGain);
  continueAfterBorder();
}

void FusionPlanner::continueAfterBorder() {
  emitAs(EventType::HandoffToApf, Algorithm::Hybrid, border_, 0.0, query_.goal);
  if (continuation_) {
    // Robust mode already ran APF from the border (the accepted probe): reuse it.
    PlanResult r = std::move(*continuation_);
    continuation_.reset();
    for (const Event& e : r.events) emit(e);
    handleApfResult(r);
    return;
  }
  startApf(border_);
}

void FusionPlanner::advance(std::int64_t budget) {
  std::int64_t remaining = budget;
  while (remaining > 0 && !finished()) {
    if (stopRequested()) break;
    Planner* active = phase_ == Phase::AStar ? static_cast<Planner*>(&astar_)
                      : phase_ == Phase::Stretch ? static_cast<Planner*>(&stretch_)
                                                 : static_cast<Planner*>(&apf_);
    const std::int64_t before = active->result().iterations + active->result().expansions;
    const Status s = active->step(remaining);
    const std::int64_t used = active->result().iterations + active->result().expansions - before;
    remaining -= std::max<std::int64_t>(used, 1);  // phase changes cost one unit, so the loop always ends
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
