// fieldstar: the fusion paper's fusion manager (section 2.3), paper and robust modes.
#include "fieldstar/fusion.hpp"

#include "fieldstar/costs.hpp"
#include "fieldstar/debug_draw.hpp"
#include "fieldstar/path.hpp"
#include "fieldstar/shorten.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace fieldstar {

FusionPlanner::FusionPlanner(const OccupancyGrid& grid, const DistanceField& distance, const PlannerConfig& config,
                             const OccupancyGrid* hedgeGrid, SearchWorkspace* workspace)
    : Planner(grid, Algorithm::Hybrid),
      config_(config),
      distance_(&distance),
      apf_(grid, distance, config.field, config.apf, config.modifiedApf),
      stretch_(grid, distance, config.field, config.apf, config.modifiedApf),
      astar_(grid, distance, config.field, config.astar, config.modifiedAStar, workspace),
      basins_(grid, workspace),
      hedgeGrid_(hedgeGrid != nullptr ? hedgeGrid : &grid),
      hedge_(*hedgeGrid_, workspace) {
  validate(config_);
  // The arrays of every part now, so that the first query costs what a repeat does.
  astar_.setSearchKind(searchKind());
  shortenGraph_ = graphFor(grid, workspace, GraphParts::Bits, ownShortenGraph_);
  if (robust()) {
    basins_.prepare();
    if (config_.fusion.hedgeRatio > 0.0 || config_.fusion.lengthBound < 1e6) hedge_.prepare(searchKind());
  }
  forward_.owner = this;
  stepsOnly_.owner = this;
  escape_.owner = this;
  certify_.owner = this;
}

// Sinks the sub-planners report to. `Forward` records and passes events on live; `StepsOnly`
// passes only the high-volume ones (the stretch re-plan's own minima are not minima of the run).
void FusionPlanner::Forward::onEvent(const Event& e) {
  if (e.type != EventType::Finished) owner->emit(e);
}
bool FusionPlanner::Forward::wantsHighVolume() const { return owner->sinkWantsHighVolume(); }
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
  knownSinks_.clear();
  handoffs_ = 0;
  fromBorder_ = false;
  basinsReady_ = false;
  currentSink_ = goalSink_ = BasinMap::kNone;
  doneIterations_ = 0;
  doneExpansions_ = 0;
  escapeExpansions_ = 0;
  escapeBasin_.clear();
  rawPath_.clear();
  hedgeStarted_ = hedgeWon_ = false;
  phaseEnded_ = hedgeFirst_ = false;
  sliceEnd_ = std::numeric_limits<std::int64_t>::max();  // set by each slice; start() itself may run the hedge
  // With costs every A* part minimises the cost (the escapes and the hedge) and the APF parts
  // descend the cost potential too (cost-gain; docs/algorithm.md "Terrain costs").
  astar_.setCosts(costs_);
  hedge_.setCosts(costs_);
  apf_.setCosts(costs_);
  stretch_.setCosts(costs_);
  for (Planner* p : std::initializer_list<Planner*>{&apf_, &stretch_, &astar_}) p->setTermination(termination_);
  // A robot radius: the field parts move on whole free cells, the hedge over free centres, which
  // take more points (docs/algorithm.md "Robot radius"). A start or goal only the hedge's grid
  // takes is planned by the hedge alone.
  hedgeOnly_ = hedgeGrid_ != grid_ && (!grid_->pointIsFree(query.start) || !grid_->pointIsFree(query.goal));
  if (hedgeOnly_) {
    finishWithHedge();
    return;
  }
  startApf(query.start);
}

SearchKind FusionPlanner::searchKind() const {
  return robust() && config_.fusion.search == HybridSearch::Jps ? SearchKind::JumpPoint : SearchKind::AStar;
}

const OccupancyGrid& FusionPlanner::queryGrid() const {
  return robust() && config_.fusion.hedgeRatio > 0.0 ? *hedgeGrid_ : *grid_;
}

void FusionPlanner::startApf(const Vec2& from) {
  apf_.setFieldParams(config_.field);
  apf_.setEventSink(&forward_);
  apf_.reset(Query{from, query_.goal});
  phase_ = Phase::Apf;
}

void FusionPlanner::startAStar(const Vec2& from, Search search) {
  // The hedge moves first (the phase's first work, workInPhase()): an A* that answers within its
  // first two attempts (an enclosed start) leaves the escape nothing to add.
  hedgeFirst_ = robust();
  search_ = search;
  currentMinimum_ = from;
  escapeBasin_.clear();
  astar_.setFieldParams(config_.field);
  astar_.setEventSink(&forward_);
  escape_.lookForBorder = search == Search::Escape;
  astar_.setStopRule(robust() ? &escape_ : nullptr);
  AStarParams params = config_.astar;
  if (robust() && search == Search::Escape) params.heuristicWeight *= config_.fusion.escapeWeight;
  astar_.setAStarParams(params);
  astar_.reset(Query{from, query_.goal});
  phase_ = Phase::AStar;
}

bool FusionPlanner::isKnownMinimum(const Vec2& p) const {
  for (const Vec2& m : minima_)
    if ((m - p).norm() <= config_.fusion.minimumMergeRadius) return true;
  return false;
}

bool FusionPlanner::isKnownSink(std::uint32_t sink) const {
  if (std::find(knownSinks_.begin(), knownSinks_.end(), sink) != knownSinks_.end()) return true;
  return isKnownMinimum(centreOf(basins_.cellAt(sink)));
}

std::string_view FusionPlanner::phaseName() const {
  switch (phase()) {
    case Phase::Apf: return "apf";
    case Phase::AStar: return "astar";
    case Phase::Stretch: return "stretch";
    case Phase::Hedge: return "hedge";
    case Phase::Certify: return "certify";
    case Phase::Done: return "done";
  }
  return "";
}

const Planner* FusionPlanner::activePlanner() const {
  switch (phase()) {
    case Phase::Apf: return &apf_;
    case Phase::AStar: return &astar_;
    case Phase::Stretch: return &stretch_;
    default: return nullptr;  // the hedge is a GridSearch, not a planner
  }
}

void FusionPlanner::absorbCounters(const PlanResult& sub) {
  doneIterations_ += sub.iterations;
  doneExpansions_ += sub.expansions;
}

void FusionPlanner::complete(const std::string& message, bool certify) {
  shorten();
  // The certificate needs an admissible hedge (weight 1); a bound of 1e6 or more is "off".
  certify = certify && robust() && config_.fusion.hedgeRatio > 0.0 && config_.astar.heuristicWeight == 1.0 &&
            config_.fusion.lengthBound < 1e6;
  if (certify) {
    // The straight line is a lower bound of every route: most open-map paths are proved at once.
    // Under costs the straight line times the cheapest cell bounds every route's cost.
    const double cheapest = costs_ != nullptr ? costs_->minCost() : 1.0;
    if (!hedgeStarted_) {
      hedge_.begin(cellOf(query_.start), cellOf(query_.goal), config_.astar, searchKind());
      hedgeStarted_ = true;
    }
    // The hedge's heuristic at the start bounds every grid route too (the octile distance, 8%
    // above the straight line on a diagonal), so more paths are proved before any expansion.
    const double lowerBound = std::max((query_.goal - query_.start).norm() * cheapest, hedge_.lowerBound());
    certifyMeasure_ = measureOf(result_.path);
    if (certifyMeasure_ > config_.fusion.lengthBound * lowerBound) {
      message_ = message;
      phase_ = Phase::Certify;
      return;
    }
  }
  finish(Status::Reached, message);
}

bool FusionPlanner::Certify::stopAt(std::uint32_t) {
  const FusionPlanner& f = *owner;
  return f.certifyMeasure_ <= f.config_.fusion.lengthBound * f.hedge_.lowerBound();
}

void FusionPlanner::onCertified() {
  if (!hedge_.found() || hedge_.reachedCell() != cellOf(query_.goal)) {
    // Certified (or the hedge ended without an answer): the hybrid's path stands.
    finish(Status::Reached, message_);
    return;
  }
  // The hedge reached the goal first: A*'s optimum, shortened like the hybrid's path; the shorter wins.
  std::vector<Vec2> path = hedgeRoute();
  std::vector<Segment> segments = {Segment{Algorithm::AStar, 0, int(path.size()) - 1}};
  const double raw = pathLength(path);
  shortenPath(shortenContext(), shorteningFor(config_, Algorithm::Hybrid), path, segments);
  if (measureOf(path) >= certifyMeasure_) {
    finish(Status::Reached, message_);
    return;
  }
  emitAs(EventType::HedgeWon, Algorithm::AStar, query_.start, double(hedge_.expansions()), query_.goal);
  rawPath_ = raw > pathLength(path) ? hedgeRoute() : std::vector<Vec2>();
  result_.path = std::move(path);
  result_.segments = std::move(segments);
  result_.rawLength = raw;
  finish(Status::Reached, "goal reached (by the A* from the start: it proved the hybrid's path too long)");
}

double FusionPlanner::measureOf(const std::vector<Vec2>& path) const {
  return costs_ != nullptr ? pathCost(path, costs_) : pathLength(path);
}

std::vector<Vec2> FusionPlanner::hedgeRoute() const {
  std::vector<Vec2> route;
  for (const Cell& c : hedge_.route()) route.push_back(centreOf(c));
  if (route.empty() || route.front() != query_.start) route.insert(route.begin(), query_.start);
  if (route.back() != query_.goal) route.push_back(query_.goal);
  return route;
}

ShortenContext FusionPlanner::shortenContext() const { return ShortenContext{shortenGraph_, costs_, config_.shorten.clearance}; }

void FusionPlanner::shorten() {
  const double raw = pathLength(result_.path);
  std::vector<Vec2> before = result_.path;
  if (!shortenPath(shortenContext(), shorteningFor(config_, Algorithm::Hybrid), result_.path, result_.segments)) return;
  rawPath_ = std::move(before);
  result_.rawLength = raw;
  result_.length = pathLength(result_.path);
  emitAs(EventType::Shortened, Algorithm::Hybrid, result_.path.front(), raw - result_.length, result_.path.back());
}

void FusionPlanner::handleApfResult(const PlanResult& r) {
  // Robust: APF from a border point that slides back into a minimum already met disagrees with
  // the basin labels the border was chosen by (they are taken at cell centres, APF steps between
  // them); the labels' own descent from the border is used instead.
  if (robust() && fromBorder_ && r.status == Status::LocalMinimum && isKnownMinimum(r.path.back())) {
    fromBorder_ = false;
    descendFrom(border_);
    return;
  }
  fromBorder_ = false;
  append(r.path, Algorithm::Apf);
  switch (r.status) {
    case Status::Reached: complete("goal reached"); return;
    case Status::LocalMinimum: onLocalMinimum(r.path.back()); return;
    case Status::IterationLimit:
      // Robust: an APF run that used its whole iteration bound without reaching the goal or a
      // minimum (fuzz_planners found one creeping up a two-cell corridor, oscillating across it)
      // is handled like a minimum where it stopped, so the hybrid still reaches where A* does.
      if (robust()) {
        onLocalMinimum(r.path.back());
        return;
      }
      [[fallthrough]];
    default: finish(r.status, r.message); return;
  }
}

void FusionPlanner::descendFrom(const Vec2& from) {
  const std::vector<Cell> cells = basins_.descent(cellOf(from));
  std::vector<Vec2> points;
  points.reserve(cells.size() + 1);
  points.push_back(from);
  bool atGoal = false;
  for (const Cell& c : cells) {
    points.push_back(centreOf(c));
    // The goal within APF's reach ends the descent there (the goal's sink can lie past it).
    if ((points.back() - query_.goal).norm() <= config_.apf.goalTolerance && grid_->segmentIsFree(points.back(), query_.goal)) {
      points.push_back(query_.goal);
      atGoal = true;
      break;
    }
  }
  const Vec2 end = points.back();
  emitAs(EventType::Descent, Algorithm::Hybrid, from, double(points.size() - 1), end);
  append(points, Algorithm::Apf);
  if (atGoal) {
    complete("goal reached");
    return;
  }
  emitAs(EventType::LocalMinimum, Algorithm::Hybrid, end, 0.0);
  onLocalMinimum(end);
}

void FusionPlanner::onLocalMinimum(const Vec2& m) {
  const bool bounded = handoffs_ >= config_.fusion.maxHandoffs;
  if (bounded && !robust()) {
    finish(Status::IterationLimit, "handoff bound (" + std::to_string(config_.fusion.maxHandoffs) + ") reached");
    return;
  }
  ++handoffs_;
  const bool known = isKnownMinimum(m);
  if (!known) minima_.push_back(m);
  if (robust()) {
    if (!basinsReady_) {
      basins_.reset(PotentialField(*distance_, config_.field, query_.goal).withCosts(costs_));
      goalSink_ = basins_.sinkOf(cellOf(query_.goal));
      basinsReady_ = true;
    }
    currentSink_ = basins_.sinkOf(cellOf(m));
    knownSinks_.push_back(currentSink_);
    // A minimum in the goal's own basin: APF stalled between cell centres (a door, a gap) where
    // the labels still lead down to the goal; follow them.
    if (currentSink_ == goalSink_ && !known && cellOf(m) != basins_.cellAt(goalSink_)) {
      descendFrom(m);
      return;
    }
  }
  // Robust: a minimum met twice or one past the handoff bound means the field keeps leading the
  // robot astray: the A* from the start finishes the plan (within the work bound, and optimal).
  // Without the hedge, and at the goal's sink itself (the goal is then beyond APF's reach, e.g. in
  // a pocket), A* goes on from the minimum.
  if (robust() && (known || bounded) && config_.fusion.hedgeRatio > 0.0) {
    finishWithHedge();
    return;
  }
  const bool allTheWay = robust() && (known || bounded || currentSink_ == goalSink_);
  emitAs(EventType::HandoffToAStar, Algorithm::Hybrid, m, allTheWay ? 1.0 : 0.0, query_.goal);
  startAStar(m, allTheWay ? Search::ToGoal : Search::Escape);
}

bool FusionPlanner::advanceHedge(std::int64_t escapeExpansions) {
  const double ratio = config_.fusion.hedgeRatio;
  if (!(ratio > 0.0)) return false;
  if (!hedgeStarted_) {
    hedge_.begin(cellOf(query_.start), cellOf(query_.goal), config_.astar, searchKind());
    hedgeStarted_ = true;
  }
  // Before the escapes' expansion k + 1 the hedge has had 2 + ratio * k attempts. It answers
  // after E expansions (Reached), or E + 1 attempts when the last finds the open list empty
  // (NoPath), so the escapes have spent at most ceil((E - 1) / ratio) then: with ratio 2 the run
  // expands at most 1.5 E cells (docs/algorithm.md, "work bound").
  const double allowed = std::min(2.0 + ratio * double(escapeExpansions), 4e18);
  const std::int64_t owed = std::int64_t(allowed) - hedge_.expansions();
  if (owed <= 0) return false;
  const Status s = hedge_.run(owed, sink_, Algorithm::AStar);
  if (s == Status::Running) return false;
  // Reached, or NoPath / IterationLimit: the hedge has the answer A* gives either way.
  hedgeWon_ = true;
  return true;
}

bool FusionPlanner::Escape::stopAt(std::uint32_t cell) {
  FusionPlanner& f = *owner;
  if (f.advanceHedge(++f.escapeExpansions_)) return true;  // ends the escape; onAStarFinished() takes the hedge
  if (!lookForBorder) return false;
  if (f.basins_.sinkOf(cell) == f.currentSink_) f.escapeBasin_.push_back(cell);
  return f.isBorder(cell);
}

bool FusionPlanner::isBorder(std::uint32_t cell) {
  const Vec2 p = centreOf(basins_.cellAt(cell));
  const std::uint32_t sink = basins_.sinkOf(cell);
  if (sink == currentSink_ || (p - currentMinimum_).norm() < config_.modifiedAStar.minBorderDistance) return false;
  if (sink != goalSink_) {
    if (isKnownSink(sink)) return false;
    const double progress = (currentMinimum_ - query_.goal).norm() - (centreOf(basins_.cellAt(sink)) - query_.goal).norm();
    if (progress < config_.fusion.minimumProgress) return false;
  }
  // Algorithm 2's direction test, as in the paper: the field leads toward the goal here.
  const Vec2 force = PotentialField(*distance_, config_.field, query_.goal).withCosts(costs_).force(p);
  return directionScore(force, query_.goal - p) >= config_.modifiedAStar.borderMinScore;
}

int FusionPlanner::firstBorderOnRoute() {
  // Jump Point Search expands only the route's turning points: the cells between them were never
  // asked, so the route is walked as Algorithm 2 walks it. For A* every route cell was asked
  // before the one the escape stopped at, so the walk finds that one.
  const std::vector<Vec2>& route = astar_.route();
  for (std::size_t i = 1; i < route.size(); ++i) {
    const Cell c = cellOf(route[i]);
    if (grid_->inBounds(c) && isBorder(basins_.index(c))) return int(i);
  }
  return -1;
}

void FusionPlanner::finishWithHedge() {
  if (hedgeWon_) {
    takeHedge();
    return;
  }
  if (!hedgeStarted_) {
    hedge_.begin(cellOf(query_.start), cellOf(query_.goal), config_.astar, searchKind());
    hedgeStarted_ = true;
  }
  phase_ = Phase::Hedge;  // the hedge runs to its end there
}

void FusionPlanner::takeHedge() {
  const double hedgeExpansions = double(hedge_.expansions());
  if (!hedge_.found()) {
    const Status s = hedge_.expansions() >= config_.astar.maxExpansions ? Status::IterationLimit : Status::NoPath;
    finish(s, s == Status::NoPath ? "the goal is not reachable from the start" : "expansion bound reached");
    return;
  }
  result_.path.clear();
  result_.segments.clear();
  emitAs(EventType::HedgeWon, Algorithm::AStar, query_.start, hedgeExpansions, query_.goal);
  append(hedgeRoute(), Algorithm::AStar);
  complete(hedgeOnly_ ? "goal reached (by A* over cell centres: the start or goal lies in a cell that the field "
                        "planners' whole-cell rule for the robot radius blocks)"
                      : "goal reached (by the A* from the start, which ran alongside the escapes and got there first)",
           false);
}

void FusionPlanner::onAStarFinished() {
  const PlanResult& r = astar_.result();
  if (hedgeWon_) {
    takeHedge();
    return;
  }
  if (r.status != Status::Reached) {
    // On its own grid the hedge may still pass where the escape's whole cells could not.
    if (r.status == Status::NoPath && hedgeGrid_ != grid_ && robust() && config_.fusion.hedgeRatio > 0.0) {
      finishWithHedge();
      return;
    }
    finish(r.status, r.message);
    return;
  }
  const auto& route = astar_.route();
  if (search_ == Search::Escape && robust()) {
    // The first route point outside the minimum's basin that passes the border tests (a JPS
    // escape may have run past it, or seen the goal from a jump point inside the basin).
    const int border = firstBorderOnRoute();
    if (border > 0) {
      acceptBorder(border);
      return;
    }
  }
  if (search_ != Search::Escape || !astar_.endsAtBorder()) {
    append(route, Algorithm::AStar);
    complete(search_ == Search::ToGoal ? "goal reached (A* all the way from a minimum met twice, past the handoff "
                                         "bound or in the goal's own basin)"
                                       : "goal reached");
    return;
  }
  acceptBorder(astar_.borderCandidates().front());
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
  const bool useApf = r.status == Status::Reached && (!robust() || r.length < astarLength);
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
  startApf(border_);
  fromBorder_ = true;
}

std::int64_t FusionPlanner::activeWork() const {
  switch (phase_) {
    case Phase::Apf: return apf_.result().iterations;
    case Phase::Stretch: return stretch_.result().iterations;
    case Phase::AStar: return astar_.search().expansions();  // live: the escape may pause mid-run
    default: return 0;                                       // the hedge is counted on its own
  }
}

std::int64_t FusionPlanner::totalWork() const { return doneIterations_ + doneExpansions_ + activeWork() + hedgeExpansions(); }

void FusionPlanner::syncCounters() {
  // A part that ended still counts until endPhase() absorbs it (the phase then moves on).
  const std::int64_t active = finished() ? 0 : activeWork();
  result_.iterations = doneIterations_ + (phase_ == Phase::Apf || phase_ == Phase::Stretch ? active : 0);
  result_.expansions = doneExpansions_ + (phase_ == Phase::AStar ? active : 0) + hedgeExpansions();
}

void FusionPlanner::workInPhase(std::int64_t units) {
  Status s;
  if (phase_ == Phase::Certify || phase_ == Phase::Hedge) {
    s = hedge_.run(units, sink_, Algorithm::AStar, phase_ == Phase::Certify ? &certify_ : nullptr);
  } else if (phase_ == Phase::AStar && hedgeFirst_) {
    hedgeFirst_ = false;
    s = advanceHedge(escapeExpansions_) ? Status::Reached : Status::Running;  // won: onAStarFinished takes it
  } else {
    Planner& active = phase_ == Phase::AStar     ? static_cast<Planner&>(astar_)
                      : phase_ == Phase::Stretch ? static_cast<Planner&>(stretch_)
                                                 : static_cast<Planner&>(apf_);
    s = active.step(units);
  }
  phaseEnded_ = s != Status::Running;
}

void FusionPlanner::endPhase() {
  phaseEnded_ = false;
  switch (phase_) {
    case Phase::Certify: onCertified(); return;
    case Phase::Hedge: takeHedge(); return;
    case Phase::Apf:
      absorbCounters(apf_.result());
      handleApfResult(apf_.result());
      return;
    case Phase::AStar:
      absorbCounters(astar_.result());
      onAStarFinished();
      return;
    case Phase::Stretch:
      absorbCounters(stretch_.result());
      onStretchFinished();
      return;
    case Phase::Done: return;
  }
}

void FusionPlanner::advance(std::int64_t budget) {
  // A slice stops at the first point of the run where the work (APF steps + expansions, the
  // hedge's included) reaches its end, after taking up a phase that ended there (phase changes
  // do no work; the hedge's move at a handoff is the next phase's first work): every slicing
  // passes through the same states (the page's replay relies on it).
  sliceEnd_ = totalWork() + budget;
  // Each pass works up to the slice's end or moves to the next phase; the phases are bounded
  // by the handoff bound and each part's own bound, and a slice by kMaxPassesPerSlice.
  for (int pass = 0; pass < kMaxPassesPerSlice && !finished(); ++pass) {
    if (stopRequested()) break;
    if (phaseEnded_) {
      endPhase();
    } else {
      if (totalWork() >= sliceEnd_) break;
      workInPhase(sliceEnd_ - totalWork());
    }
    syncCounters();
  }
}

bool FusionPlanner::Escape::pause() { return owner->totalWork() >= owner->sliceEnd_; }

std::string_view firstAStarEnd(const PlanResult& r) {
  bool inAStar = false;
  for (const Event& e : r.events) {
    if (e.type == EventType::HandoffToAStar) {
      if (inAStar) return "";
      inAStar = true;
    } else if (inAStar && e.type == EventType::BorderPoint) {
      return "border";
    }
  }
  return inAStar && r.status == Status::Reached ? "goal" : "";
}

void FusionPlanner::debugDraw(DebugDraw& draw) const {
  // Under the path: the basin cells the escape expanded and the path before shortening.
  if (draw.wants(DebugLayer::Basin) && !escapeBasin_.empty()) {
    const int w = grid_->width();
    for (std::uint32_t i : escapeBasin_) draw.cell(Cell{int(i % std::uint32_t(w)), int(i / std::uint32_t(w))}, palette::basin);
  }
  if (draw.wants(DebugLayer::RawPath))
    for (std::size_t i = 1; i < rawPath_.size(); ++i) draw.line(rawPath_[i - 1], rawPath_[i], palette::rawPath, 0.2f);
  Planner::debugDraw(draw);
  const Planner* active = draw.wants(DebugLayer::Path) ? activePlanner() : nullptr;
  if (active != nullptr) {
    const auto& path = active->result().path;
    Color c = colorFor(active->algorithm());
    c.a = 160;
    for (std::size_t i = 1; i < path.size(); ++i) draw.line(path[i - 1], path[i], c, 0.25f);
  }
}

}  // namespace fieldstar
