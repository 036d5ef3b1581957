// fieldstar: potential-field planners.
//
// TraditionalApfPlanner: gradient descent on Khatib's field (O. Khatib, "Real-time obstacle
// avoidance for manipulators and mobile robots", IJRR 5(1), 1986): each step moves a fixed
// length along the total force. It stops at the goal, or where it can no longer descend.
//
// ModifiedApfPlanner: section 2.1 of "Enhanced hybrid path planning algorithm based on APF and
// A-star" (the fusion paper, see docs/algorithm.md): for each new point
//   1. goal check, 2. oscillation check (Algorithm 1: the angle at the middle of the last three
//   points; below 35 degrees the newest point is replaced by the mean of the last two),
//   3. local-minimum check on the 8 points around the current one (Fig. 3b).
// It returns the path to the goal, or the local minimum and the path to it.
//
// With max-step above step (robust; docs/algorithm.md "long steps") each step of modified APF is
// as long as the distance field proves the disc around the point free (sphere tracing, J. C.
// Hart, "Sphere tracing", The Visual Computer 12, 1996), up to max-step, and one field sample
// serves every test of the step: it must lower the potential (else it is halved; a point no
// step down from is the local minimum), then goal, oscillation and stall are checked.
#pragma once

#include "fieldstar/config.hpp"
#include "fieldstar/field.hpp"
#include "fieldstar/grid.hpp"
#include "fieldstar/planner.hpp"

#include <string>

namespace fieldstar {

/// The local-minimum test of section 2.1 (Fig. 3b): the cancellation ratio of the forces at the
/// 8 points at distance `radius` around p, in [0, 1].
double forceCancellationRatio(const PotentialField& field, const Vec2& p, double radius);

/// Fig. 3b, second reading: true when no point of the 8 around p (at `radius`) has a lower potential.
bool isDiscreteMinimum(const PotentialField& field, const Vec2& p, double radius);

/// Algorithm 1 with the law of cosines done right: the angle at p2 (degrees, 0..180) of the
/// triangle p1, p2, p3; 180 for a straight line, 0 for a full reversal. Degenerate sides give 180.
double oscillationAngleDeg(const Vec2& p1, const Vec2& p2, const Vec2& p3);

/// Shared machinery of both APF planners (one copy of the descent step).
class ApfPlannerBase : public Planner {
 public:
  /// Changes the field gains for the next reset() (the fusion manager lowers the repulsive gain).
  void setFieldParams(const FieldParams& params) { fieldParams_ = params; }
  /// The field of the current run (goal = the query goal).
  const PotentialField& field() const { return field_; }
  /// Where the run is now.
  const Vec2& current() const { return result_.path.back(); }

 protected:
  ApfPlannerBase(const OccupancyGrid& grid, const DistanceField& distance, const FieldParams& field, const ApfParams& apf,
                 Algorithm tag);
  void start(const Query& query) override;
  /// Runs advancePoint() up to `budget` times, checking the termination condition now and then.
  void advance(std::int64_t budget) override;
  /// One point of the planner's loop: the part that differs between the planners.
  virtual void advancePoint() = 0;
  /// Appends the goal and finishes Reached when within goalTolerance and visible.
  bool reachGoalIfClose();
  /// Tracks the best potential; true when it has not dropped for `limit` steps (0: never).
  bool stalled(std::int64_t limit);
  /// The same with the potential of the current point already known.
  bool stalledAt(double potential, std::int64_t limit);
  /// Emits LocalMinimum and finishes; `trimToBest` first cuts the path back to the best point.
  void stopInLocalMinimum(const std::string& why, bool trimToBest = false);
  /// One descent step from the current point; false when it cannot move (blocked or no force).
  bool descend(Vec2& next) const;
  /// The part both planners share: goal check, iteration bound, one descent step appended to the
  /// path. False when the run finished instead (Reached, IterationLimit or LocalMinimum).
  bool moveOneStep();
  /// ApfStep for the step just appended: at = its end, to = its start, value = `freeRadius`, the
  /// radius [cells] of the disc around the start that the field proved free (0: fixed steps).
  void emitStep(double freeRadius = 0.0);
  /// Keeps the single segment covering the whole path.
  void pathChanged() { result_.segments.back().last = int(result_.path.size()) - 1; }

  const DistanceField* distance_;
  FieldParams fieldParams_;
  ApfParams apfParams_;
  PotentialField field_;
  double bestPotential_ = 0.0;
  std::int64_t bestIteration_ = 0;
  std::size_t bestIndex_ = 0;  // path index of the best potential
};

class TraditionalApfPlanner : public ApfPlannerBase {
 public:
  TraditionalApfPlanner(const OccupancyGrid& grid, const DistanceField& distance, const FieldParams& field = defaultFieldParams(),
                        const ApfParams& apf = defaultApfParams());

 protected:
  void advancePoint() override;
};

class ModifiedApfPlanner : public ApfPlannerBase {
 public:
  ModifiedApfPlanner(const OccupancyGrid& grid, const DistanceField& distance, const FieldParams& field = defaultFieldParams(),
                     const ApfParams& apf = defaultApfParams(), const ModifiedApfParams& modified = defaultModifiedApfParams());
  /// After LocalMinimum: where it is (the last path point).
  Vec2 localMinimum() const { return result_.path.back(); }
  /// True when the steps are long: max-step above step, and no cost term in the field (a long
  /// step would jump over dear cells it never sampled).
  bool longSteps() const { return apfParams_.maxStepLength > apfParams_.stepLength && !field_.hasCostTerm(); }
  /// A lower bound of the distance from p to the nearest blocked cell of the planner's grid, given
  /// the distance field's rho at p: the disc of this radius around p is free [cells].
  double provedFree(double rho) const;

 protected:
  void start(const Query& query) override;
  void advancePoint() override;

 private:
  /// One long step (sphere tracing); see the header comment.
  void advanceLong();
  /// The step from the current point (field sample `here`) along the force: the longest proved
  /// free (up to max-step) that lowers the potential, halved until it does. False when none does.
  bool stepDown(const FieldSample& here, Vec2& next, FieldSample& there, double& freeRadius) const;
  /// The next step from the current point into ahead_; when there is none, the local minimum
  /// (found in the step that reaches it, as the fixed steps' 8-point check finds it).
  bool lookAhead();

  struct LongStep {
    bool valid = false;
    Vec2 to = Vec2::Zero();
    FieldSample sample;       // the field at `to`
    double freeRadius = 0.0;  // proved free around the step's start [cells]
  };
  ModifiedApfParams modified_;
  FieldSample here_;  // the field at the current point (long steps)
  LongStep ahead_;    // the next long step, found by lookAhead()
};

}  // namespace fieldstar
