// fieldstar: the fusion paper's modified A* (section 2.2, Algorithm 2).
#include "fieldstar/modified_astar.hpp"

#include "fieldstar/debug_draw.hpp"

#include <cmath>
#include <cstdio>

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

ModifiedAStarPlanner::ModifiedAStarPlanner(const OccupancyGrid& grid, const DistanceField& distance, const FieldParams& field,
                                           const AStarParams& astar, const ModifiedAStarParams& params,
                                           SearchWorkspace* workspace)
    : Planner(grid, Algorithm::ModifiedAStar),
      distance_(&distance),
      fieldParams_(field),
      astar_(astar),
      params_(params),
      search_(grid, workspace) {
  validate(fieldParams_);
  validate(astar_);
  validate(params_);
  search_.prepare(SearchKind::AStar);
}

void ModifiedAStarPlanner::start(const Query& query) {
  route_.clear();
  candidates_.clear();
  search_.setCosts(costs_);
  search_.begin(cellOf(query.start), cellOf(query.goal), astar_, kind_);
}

void ModifiedAStarPlanner::advance(std::int64_t budget) {
  const Status s = search_.run(budget, sink_, Algorithm::ModifiedAStar, stopRule_);
  result_.expansions = search_.expansions();
  if (s == Status::NoPath) return finish(s, "the goal is not reachable from the local minimum");
  if (s == Status::IterationLimit) return finish(s, "expansion bound reached");
  if (s != Status::Reached) return;
  // The route from the (sub-cell) local minimum through cell centres to the (sub-cell) goal, or
  // to the cell the stop rule accepted.
  const std::vector<Cell> cells = search_.route();
  const bool atGoal = search_.reachedCell() == cellOf(query_.goal);
  if (centreOf(cells.front()) != query_.start) route_.push_back(query_.start);
  for (const Cell& c : cells) route_.push_back(centreOf(c));
  if (atGoal && route_.back() != query_.goal) route_.push_back(query_.goal);
  if (stopRule_ != nullptr) {
    if (!atGoal) candidates_.push_back(int(route_.size()) - 1);
  } else {
    // Algorithm 2 on each route point, before the route is used: the first point outside the
    // local-minimum area (the field direction agrees with the goal direction) is the border.
    const PotentialField field = PotentialField(*distance_, fieldParams_, query_.goal).withCosts(costs());
    for (int i = 1; i + 1 < int(route_.size()); ++i) {
      const Vec2& p = route_[std::size_t(i)];
      if ((p - query_.start).norm() < params_.minBorderDistance) continue;
      if (directionScore(field.force(p), query_.goal - p) >= params_.borderMinScore) candidates_.push_back(i);
    }
  }
  const int last = stopAtBorder_ && !candidates_.empty() ? candidates_.front() : int(route_.size()) - 1;
  result_.path.assign(route_.begin(), route_.begin() + last + 1);
  result_.segments = {Segment{Algorithm::AStar, 0, last}};
  // A stop rule's route ends at its border cell, short of the goal, either way.
  const bool endsAtGoal = atGoal && last == int(route_.size()) - 1;
  finish(Status::Reached, endsAtGoal ? reachedMessage() : "local-minimum border reached");
}

std::string ModifiedAStarPlanner::reachedMessage() const {
  if (candidates_.empty()) return "goal reached (no route point passes the border test)";
  const Vec2& b = route_[std::size_t(candidates_.front())];
  char text[160];
  std::snprintf(text, sizeof text, "goal reached; the local-minimum border (Algorithm 2) is at (%.1f, %.1f)", b.x(), b.y());
  return text;
}

void ModifiedAStarPlanner::debugDraw(DebugDraw& draw) const {
  Planner::debugDraw(draw);
  if (!candidates_.empty()) draw.point(route_[std::size_t(candidates_.front())], 1.2f, palette::borderPoint);
}

}  // namespace fieldstar
