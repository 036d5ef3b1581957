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
#pragma once

#include "fieldstar/field.hpp"
#include "fieldstar/grid.hpp"
#include "fieldstar/planner.hpp"

#include <string>

namespace fieldstar {

struct ApfParams {
  double stepLength = 1.0;      ///< length of one descent step [cells]
  long maxIterations = 20000;   ///< iteration bound [steps]
  double goalTolerance = 1.0;   ///< the goal counts as reached within this distance [cells]
  /// Traditional APF declares a local minimum when the best potential seen has not dropped for
  /// this many steps (fixed-length descent bounces forever around a minimum) [steps].
  long stallIterations = 60;
  /// A force smaller than this fraction of the conic attractive force xi*d* is "no force" [1].
  double forceEpsilon = 1e-9;
  /// A step into an obstacle is retried at half length this many times before giving up.
  int maxStepHalvings = 6;
};
ApfParams defaultApfParams();
void validate(const ApfParams& params);

struct ModifiedApfParams {
  /// Algorithm 1: an angle at the middle of the last three points below this is oscillation [deg].
  double oscillationAngleDeg = 35.0;
  /// Distance of the 8 probe points of the local-minimum test from the current point [cells].
  double localMinimumProbeRadius = 1.0;
  /// Local-minimum test: the cancellation ratio |mean of the 8 forces| / mean of their magnitudes
  /// (1 = all forces parallel, 0 = they cancel, see docs/algorithm.md) must be below this [1].
  double localMinimumRatio = 0.25;
  /// Local-minimum test, second reading of Fig. 3b: the point is a minimum when none of the 8
  /// surrounding points has a lower potential (catches the valley along a concave corner's
  /// bisector, where the forces flip rather than cancel).
  bool discreteMinimumTest = true;
  /// Robust addition: a local minimum is also declared after this many steps without a new best
  /// potential (catches limit cycles the angle test misses); the path is then cut back to the
  /// best point, which is reported as the minimum. 0 disables (paper mode) [steps].
  long stallIterations = 40;
};
ModifiedApfParams defaultModifiedApfParams();
void validate(const ModifiedApfParams& params);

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
  const PlanResult& result() const override { return result_; }
  void debugDraw(DebugDraw& draw) const override;
  /// Changes the field gains for the next reset() (the fusion manager lowers the repulsive gain).
  void setFieldParams(const FieldParams& params) { fieldParams_ = params; }
  const FieldParams& fieldParams() const { return fieldParams_; }
  const ApfParams& apfParams() const { return apfParams_; }
  /// The field of the current run (goal = the query goal).
  const PotentialField& field() const { return field_; }
  /// Where the run is now.
  const Vec2& current() const { return result_.path.back(); }
  /// Runs advance() up to `budget` times (shared by both planners).
  Status step(long budget) override;

 protected:
  ApfPlannerBase(const OccupancyGrid& grid, const DistanceField& distance, const FieldParams& field,
                 const ApfParams& apf, Algorithm tag);
  void beginRun(const Query& query);
  Status checkQueryPoints(const Query& query) const;
  /// One point of the planner's loop: the part that differs between the planners.
  virtual void advance() = 0;
  /// Appends the goal and finishes Reached when within goalTolerance and visible.
  bool reachGoalIfClose();
  /// Tracks the best potential; true when it has not dropped for `limit` steps (0: never).
  bool stalled(long limit);
  /// Emits LocalMinimum and finishes; `trimToBest` first cuts the path back to the best point.
  void stopInLocalMinimum(const std::string& why, bool trimToBest = false);
  /// One descent step from the current point; false when it cannot move (blocked or no force).
  bool descend(Vec2& next) const;
  /// The part both planners share: goal check, iteration bound, one descent step appended to the
  /// path. False when the run finished instead (Reached, IterationLimit or LocalMinimum).
  bool moveOneStep();
  void emit(EventType type, const Vec2& at, double value);
  void finish(Status s, std::string message);
  bool terminationRequested();
  void trackBest(double potential);

  const OccupancyGrid* grid_;
  const DistanceField* distance_;
  FieldParams fieldParams_;
  ApfParams apfParams_;
  Algorithm tag_;
  Query query_;
  PotentialField field_;
  PlanResult result_;
  double bestPotential_ = 0.0;
  long bestIteration_ = 0;
  std::size_t bestIndex_ = 0;  // path index of the best potential
};

class TraditionalApfPlanner : public ApfPlannerBase {
 public:
  TraditionalApfPlanner(const OccupancyGrid& grid, const DistanceField& distance,
                        const FieldParams& field = defaultFieldParams(),
                        const ApfParams& apf = defaultApfParams());
  Algorithm algorithm() const override { return Algorithm::Apf; }
  void reset(const Query& query) override;

 protected:
  void advance() override;
};

class ModifiedApfPlanner : public ApfPlannerBase {
 public:
  ModifiedApfPlanner(const OccupancyGrid& grid, const DistanceField& distance,
                     const FieldParams& field = defaultFieldParams(),
                     const ApfParams& apf = defaultApfParams(),
                     const ModifiedApfParams& modified = defaultModifiedApfParams());
  Algorithm algorithm() const override { return Algorithm::ModifiedApf; }
  void reset(const Query& query) override;
  const ModifiedApfParams& modifiedParams() const { return modified_; }
  /// After LocalMinimum: where it is (the last path point).
  Vec2 localMinimum() const { return result_.path.back(); }

 protected:
  void advance() override;

 private:
  ModifiedApfParams modified_;
};

}  // namespace fieldstar
