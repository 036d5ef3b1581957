// fieldstar: the fusion paper's modified A* (section 2.2, Algorithm 2; docs/algorithm.md quotes
// it next to each reading made here): A* from a local minimum toward the goal; after the search
// and before building the route it walks the route and returns the first point that is outside
// the local-minimum area (the field direction agrees with the goal direction), or the goal.
//
// With a stop rule (the robust hybrid's escape, docs/algorithm.md "escape search") the search
// itself ends at the first expanded cell the rule accepts, and the route ends there.
#pragma once

#include "fieldstar/astar.hpp"
#include "fieldstar/config.hpp"
#include "fieldstar/field.hpp"

#include <string>
#include <vector>

namespace fieldstar {

/// Algorithm 2's direction matrix, generalised to any goal direction: 3 when the field direction
/// falls in the same of the 8 compass sectors as the goal direction, 2 in a neighbouring sector
/// (the axis cells "leading to the goal" next to the goal cell), 1 for no direction (the centre),
/// 0 otherwise.
int directionScore(const Vec2& fieldDirection, const Vec2& goalDirection);

class ModifiedAStarPlanner : public Planner {
 public:
  /// The field (with the query goal) supplies the force directions of the border test.
  ModifiedAStarPlanner(const OccupancyGrid& grid, const DistanceField& distance, const FieldParams& field = defaultFieldParams(),
                       const AStarParams& astar = defaultAStarParams(),
                       const ModifiedAStarParams& params = defaultModifiedAStarParams(), SearchWorkspace* workspace = nullptr);
  void setFieldParams(const FieldParams& field) { fieldParams_ = field; }
  bool inSearchPhase() const override { return true; }
  /// The search parameters for the next reset() (the robust escape searches greedier than A*).
  void setAStarParams(const AStarParams& astar) { astar_ = astar; }
  /// The rule that ends the search at a border cell (not owned; nullptr: the paper's search to
  /// the goal and route walk). Takes effect at the next reset().
  void setStopRule(ExpansionTest* rule) { stopRule_ = rule; }
  /// true (the fusion's stretch): result().path ends at the first border candidate. false (the
  /// planner on its own, the registry's "modified-astar"): it goes on to the goal, so Reached
  /// keeps its meaning, and the border is only marked (message, debug draw, borderCandidates()).
  void setStopAtBorder(bool stop) { stopAtBorder_ = stop; }
  /// The engine of the next reset()'s search (A* or Jump Point Search; prepared when set).
  void setSearchKind(SearchKind kind) {
    kind_ = kind;
    search_.prepare(kind_);
  }
  void debugDraw(DebugDraw& draw) const override;

  /// After Reached: the whole route local minimum -> goal, and the indices of every route point
  /// that passes the border test, in route order. result().path ends at the first candidate (or
  /// the goal when there is none, or when the planner does not stop at the border).
  const std::vector<Vec2>& route() const { return route_; }
  const std::vector<int>& borderCandidates() const { return candidates_; }
  bool endsAtBorder() const { return !candidates_.empty(); }
  const GridSearch& search() const { return search_; }

 protected:
  void start(const Query& query) override;
  void advance(std::int64_t budget) override;

 private:
  std::string reachedMessage() const;
  const DistanceField* distance_;
  FieldParams fieldParams_;
  AStarParams astar_;
  ModifiedAStarParams params_;
  GridSearch search_;
  SearchKind kind_ = SearchKind::AStar;
  ExpansionTest* stopRule_ = nullptr;
  bool stopAtBorder_ = true;
  std::vector<Vec2> route_;
  std::vector<int> candidates_;
};

}  // namespace fieldstar
