// fieldstar: traditional APF (Khatib 1986) and the fusion paper's modified APF (section 2.1).
#include "fieldstar/apf.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace fieldstar {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kStallMargin = 1e-4;  // relative improvement that counts as progress [1]

}  // namespace

double oscillationAngleDeg(const Vec2& p1, const Vec2& p2, const Vec2& p3) {
  // Algorithm 1: a = |p3 - p1| (opposite the middle point), b = |p2 - p1|, c = |p3 - p2|,
  // theta = acos((b^2 + c^2 - a^2) / (2bc)); the paper prints "2 + b^2" for 2bc.
  const double a = (p3 - p1).norm(), b = (p2 - p1).norm(), c = (p3 - p2).norm();
  if (b < 1e-12 || c < 1e-12) return 180.0;
  const double cosine = std::clamp((b * b + c * c - a * a) / (2.0 * b * c), -1.0, 1.0);
  return std::acos(cosine) * 180.0 / kPi;
}

bool isDiscreteMinimum(const PotentialField& field, const Vec2& p, double radius) {
  static constexpr int kOffsets[8][2] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  const double u = field.potential(p);
  for (const auto& o : kOffsets)
    if (field.potential(p + radius * Vec2(o[0], o[1])) < u) return false;
  return true;
}

double forceCancellationRatio(const PotentialField& field, const Vec2& p, double radius) {
  // Fig. 3b: the 8 points of the 3x3 neighbourhood, scaled by `radius`.
  static constexpr int kOffsets[8][2] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  Vec2 sum = Vec2::Zero();
  double magnitudes = 0.0;
  for (const auto& o : kOffsets) {
    const Vec2 f = field.force(p + radius * Vec2(o[0], o[1]));
    sum += f;
    magnitudes += f.norm();
  }
  return magnitudes > 0.0 ? sum.norm() / magnitudes : 0.0;
}

// ---------------------------------------------------------------------------------------------

ApfPlannerBase::ApfPlannerBase(const OccupancyGrid& grid, const DistanceField& distance, const FieldParams& field,
                               const ApfParams& apf, Algorithm tag)
    : Planner(grid, tag), distance_(&distance), fieldParams_(field), apfParams_(apf), field_(distance, field, Vec2::Zero()) {
  validate(fieldParams_);
  validate(apfParams_);
}

void ApfPlannerBase::start(const Query& query) {
  field_ = PotentialField(*distance_, fieldParams_, query.goal).withCosts(costs());
  result_.path.push_back(query.start);
  result_.segments = {Segment{algorithm(), 0, 0}};
  bestPotential_ = field_.potential(query.start);
  bestIteration_ = 0;
  bestIndex_ = 0;
}

bool ApfPlannerBase::descend(Vec2& next) const {
  const Vec2 p = result_.path.back();
  const Vec2 f = field_.force(p);
  const double magnitude = f.norm();
  const double reference = fieldParams_.attractiveGain * fieldParams_.attractiveDistance;
  if (!(magnitude > apfParams_.forceEpsilon * reference) || !std::isfinite(magnitude)) return false;
  const Vec2 direction = f / magnitude;
  double length = apfParams_.stepLength;
  for (int attempt = 0; attempt <= apfParams_.maxStepHalvings; ++attempt, length *= 0.5) {
    const Vec2 candidate = p + length * direction;
    if (grid_->pointIsFree(candidate) && grid_->segmentIsFree(p, candidate)) {
      next = candidate;
      return true;
    }
  }
  return false;
}

bool ApfPlannerBase::reachGoalIfClose() {
  const Vec2 p = result_.path.back();
  if ((p - query_.goal).norm() > apfParams_.goalTolerance) return false;
  if ((p - query_.goal).norm() > 0.0) {
    if (!grid_->segmentIsFree(p, query_.goal)) return false;
    result_.path.push_back(query_.goal);
    pathChanged();
  }
  finish(Status::Reached, "goal reached");
  return true;
}

bool ApfPlannerBase::stalled(std::int64_t limit) { return stalledAt(field_.potential(result_.path.back()), limit); }

bool ApfPlannerBase::stalledAt(double u, std::int64_t limit) {
  // A new best must be better by a relative margin: an oscillation that converges on a point
  // improves by ever smaller amounts and would otherwise never count as stalled.
  if (u < bestPotential_ - kStallMargin * std::max(1.0, std::abs(bestPotential_))) {
    bestPotential_ = u;
    bestIteration_ = result_.iterations;
    bestIndex_ = result_.path.size() - 1;
    return false;
  }
  return limit > 0 && result_.iterations - bestIteration_ >= limit;
}

void ApfPlannerBase::stopInLocalMinimum(const std::string& why, bool trimToBest) {
  if (trimToBest && bestIndex_ + 1 < result_.path.size()) {
    result_.path.resize(bestIndex_ + 1);
    pathChanged();
  }
  const Vec2 p = result_.path.back();
  emit(EventType::LocalMinimum, p, forceCancellationRatio(field_, p, 1.0));
  finish(Status::LocalMinimum, why);
}

void ApfPlannerBase::advance(std::int64_t budget) {
  for (std::int64_t done = 0; done < budget && !isFinished(result_.status); ++done) {
    if ((done & 1023) == 1023 && stopRequested()) break;
    advancePoint();
  }
}

bool ApfPlannerBase::moveOneStep() {
  if (reachGoalIfClose()) return false;
  if (result_.iterations >= apfParams_.maxIterations) {
    finish(Status::IterationLimit, "iteration bound reached");
    return false;
  }
  Vec2 next;
  if (!descend(next)) {
    stopInLocalMinimum("no descent direction (zero force or blocked)");
    return false;
  }
  result_.path.push_back(next);
  ++result_.iterations;
  pathChanged();
  return true;
}

void ApfPlannerBase::emitStep(double freeRadius) {
  const std::size_t n = result_.path.size();
  emit(EventType::ApfStep, result_.path[n - 1], freeRadius, result_.path[n - 2]);
}

// ---------------------------------------------------------------------------------------------

TraditionalApfPlanner::TraditionalApfPlanner(const OccupancyGrid& grid, const DistanceField& distance, const FieldParams& field,
                                             const ApfParams& apf)
    : ApfPlannerBase(grid, distance, field, apf, Algorithm::Apf) {}

void TraditionalApfPlanner::advancePoint() {
  if (!moveOneStep()) return;
  emitStep();
  if (stalled(apfParams_.stallIterations))
    stopInLocalMinimum("potential did not drop for " + std::to_string(apfParams_.stallIterations) + " steps");
}

// ---------------------------------------------------------------------------------------------

ModifiedApfPlanner::ModifiedApfPlanner(const OccupancyGrid& grid, const DistanceField& distance, const FieldParams& field,
                                       const ApfParams& apf, const ModifiedApfParams& modified)
    : ApfPlannerBase(grid, distance, field, apf, Algorithm::ModifiedApf), modified_(modified) {
  validate(modified_);
}

void ModifiedApfPlanner::start(const Query& query) {
  ApfPlannerBase::start(query);
  ahead_.valid = false;
  if (longSteps()) here_ = field_.sample(query.start);
}

double ModifiedApfPlanner::provedFree(double rho) const {
  // rho interpolates cell-centre distances minus half a cell: the true distance to a blocked
  // square is at least rho - (sqrt 2 + sqrt 2 / 2 - 0.5) (1-Lipschitz corners within sqrt 2, a
  // square within sqrt 2 / 2 of its centre). A robot disc's whole-cell grid blocks every cell
  // within radius + sqrt 2 of an obstacle.
  constexpr double kInterpolationSlack = 1.6214;
  const double r = fieldParams_.footprintRadius;
  return rho - kInterpolationSlack - (r > 0.0 ? r + 1.4143 : 0.0);
}

bool ModifiedApfPlanner::stepDown(const FieldSample& here, Vec2& next, FieldSample& there, double& freeRadius) const {
  const Vec2 p = result_.path.back();
  const double magnitude = here.force.norm();
  const double reference = fieldParams_.attractiveGain * fieldParams_.attractiveDistance;
  if (!(magnitude > apfParams_.forceEpsilon * reference) || !std::isfinite(magnitude)) return false;
  const Vec2 direction = here.force / magnitude;
  freeRadius = std::max(0.0, provedFree(here.rho));
  double length = std::clamp(freeRadius, apfParams_.stepLength, apfParams_.maxStepLength);
  // The shortest step tried: 1/8 of `step` (a minimum is then located to 1/8 cell).
  const double shortest = apfParams_.stepLength / double(1 << std::min(apfParams_.maxStepHalvings, 3));
  for (int attempt = 0; attempt < 64 && length >= shortest; ++attempt, length *= 0.5) {
    const Vec2 q = p + length * direction;
    if (!grid_->pointIsFree(q) || !grid_->segmentIsFree(p, q)) continue;
    there = field_.sample(q);
    if (there.potential < here.potential) {
      next = q;
      return true;
    }
  }
  return false;
}

bool ModifiedApfPlanner::lookAhead() {
  ahead_.valid = stepDown(here_, ahead_.to, ahead_.sample, ahead_.freeRadius);
  if (!ahead_.valid) stopInLocalMinimum("no step along the force lowers the potential");
  return ahead_.valid;
}

void ModifiedApfPlanner::advanceLong() {
  if (reachGoalIfClose()) return;
  if (result_.iterations >= apfParams_.maxIterations) {
    finish(Status::IterationLimit, "iteration bound reached");
    return;
  }
  if (!ahead_.valid && !lookAhead()) return;
  ahead_.valid = false;
  result_.path.push_back(ahead_.to);
  ++result_.iterations;
  pathChanged();
  here_ = ahead_.sample;
  // Algorithm 1 on the last three points, as with fixed steps; the mean point is sampled again.
  const std::size_t n = result_.path.size();
  if (n >= 3) {
    const double angle = oscillationAngleDeg(result_.path[n - 3], result_.path[n - 2], result_.path[n - 1]);
    if (angle < modified_.oscillationAngleDeg) {
      result_.path[n - 1] = 0.5 * (result_.path[n - 2] + result_.path[n - 1]);
      here_ = field_.sample(result_.path[n - 1]);
      emit(EventType::Oscillation, result_.path[n - 1], angle);
    }
  }
  emitStep(ahead_.freeRadius);
  if (reachGoalIfClose()) return;
  if (stalledAt(here_.potential, modified_.stallIterations)) {
    stopInLocalMinimum("potential did not drop for " + std::to_string(modified_.stallIterations) + " steps", true);
    return;
  }
  if (result_.iterations < apfParams_.maxIterations) lookAhead();
}

void ModifiedApfPlanner::advancePoint() {
  if (longSteps()) {
    advanceLong();
    return;
  }
  // Section 2.1, for each point of the path: 1. goal check, 2. oscillation check, 3. local-minimum
  // check. The start point only gets the goal check (there is no triangle and no history yet).
  if (!moveOneStep()) return;
  // 1. Goal check for the new point.
  if (reachGoalIfClose()) return;
  // 2. Oscillation check (Algorithm 1) on the last three points; on oscillation the newest point
  //    becomes the mean of the last two (it stays on the free segment between them).
  const std::size_t n = result_.path.size();
  if (n >= 3) {
    const double angle = oscillationAngleDeg(result_.path[n - 3], result_.path[n - 2], result_.path[n - 1]);
    if (angle < modified_.oscillationAngleDeg) {
      result_.path[n - 1] = 0.5 * (result_.path[n - 2] + result_.path[n - 1]);
      emit(EventType::Oscillation, result_.path[n - 1], angle);
    }
  }
  emitStep();
  // 3. Local-minimum check on the 8 surrounding points (Fig. 3b).
  const Vec2 p = result_.path.back();
  const double ratio = forceCancellationRatio(field_, p, modified_.localMinimumProbeRadius);
  if (ratio < modified_.localMinimumRatio) {
    emit(EventType::LocalMinimum, p, ratio);
    finish(Status::LocalMinimum, "the forces around the point cancel (ratio " + std::to_string(ratio) + ")");
    return;
  }
  if (modified_.discreteMinimumTest && isDiscreteMinimum(field_, p, modified_.localMinimumProbeRadius)) {
    emit(EventType::LocalMinimum, p, ratio);
    finish(Status::LocalMinimum, "no lower point around it");
    return;
  }
  // Robust addition: no new best potential for a long time is a minimum too; the path is cut
  // back to the best point (the limit cycle after it is no progress).
  if (stalled(modified_.stallIterations))
    stopInLocalMinimum("potential did not drop for " + std::to_string(modified_.stallIterations) + " steps", true);
}

}  // namespace fieldstar
