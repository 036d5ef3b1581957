// fieldstar: A* and Theta* on the occupancy grid (Hart, Nilsson, Raphael 1968; Nash et al. 2007).
#include "fieldstar/astar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fieldstar {

namespace {
constexpr double kSqrt2 = 1.4142135623730951;
constexpr std::uint32_t kNoParent = std::numeric_limits<std::uint32_t>::max();
}  // namespace

// ---------------------------------------------------------------------------------------------
// GridSearch

GridSearch::GridSearch(const OccupancyGrid& grid) : grid_(&grid), width_(grid.width()) {
  nodes_.assign(grid.cellCount(), Node{0.0, kNoParent, 0});
  heap_.reserve(1024);
}

namespace {
// a ranks below b: higher f, then (ties) lower g (prefer deeper nodes), then higher index.
inline bool worse(double fa, double ga, std::uint32_t ca, double fb, double gb, std::uint32_t cb) {
  if (fa != fb) return fa > fb;
  if (ga != gb) return ga < gb;
  return ca > cb;
}
}  // namespace

void GridSearch::push(const HeapItem& item) {
  heap_.push_back(item);
  HeapItem* h = heap_.data();
  std::size_t i = heap_.size() - 1;
  while (i > 0) {
    const std::size_t parent = (i - 1) / 2;
    if (!worse(h[parent].f, h[parent].g, h[parent].cell, item.f, item.g, item.cell)) break;
    h[i] = h[parent];
    i = parent;
  }
  h[i] = item;
}

GridSearch::HeapItem GridSearch::pop() {
  // Floyd's bottom-up pop: walk the hole down along the better child (one comparison a level),
  // then sift the last item up from there. Fewer comparisons than the textbook sift-down.
  HeapItem* h = heap_.data();
  const HeapItem top = h[0];
  const HeapItem last = h[heap_.size() - 1];
  heap_.pop_back();
  const std::size_t n = heap_.size();
  if (n == 0) return top;
  std::size_t i = 0;
  for (;;) {
    std::size_t child = 2 * i + 1;
    if (child >= n) break;
    if (child + 1 < n && worse(h[child].f, h[child].g, h[child].cell, h[child + 1].f, h[child + 1].g, h[child + 1].cell))
      ++child;
    h[i] = h[child];
    i = child;
  }
  while (i > 0) {
    const std::size_t parent = (i - 1) / 2;
    if (!worse(h[parent].f, h[parent].g, h[parent].cell, last.f, last.g, last.cell)) break;
    h[i] = h[parent];
    i = parent;
  }
  h[i] = last;
  return top;
}

double GridSearch::heuristic(int x, int y) const {
  const double dx = std::abs(x - goalX_), dy = std::abs(y - goalY_);
  double h;
  switch (params_.heuristic) {
    case Heuristic::Manhattan: h = dx + dy; break;
    case Heuristic::Octile: h = dx + dy + (kSqrt2 - 2.0) * std::min(dx, dy); break;
    default: h = std::sqrt(dx * dx + dy * dy); break;
  }
  return h * params_.heuristicWeight;
}

bool GridSearch::lineOfSight(std::uint32_t a, std::uint32_t b) const {
  const Vec2 pa(double(a % std::uint32_t(width_)), double(a / std::uint32_t(width_)));
  const Vec2 pb(double(b % std::uint32_t(width_)), double(b / std::uint32_t(width_)));
  return grid_->segmentIsFree(pa, pb);
}

void GridSearch::begin(Cell start, Cell goal, const AStarParams& params, bool anyAngle) {
  if (nodes_.size() != grid_->cellCount() || width_ != grid_->width()) {
    width_ = grid_->width();
    nodes_.assign(grid_->cellCount(), Node{0.0, kNoParent, 0});
    generation_ = 0;
  }
  params_ = params;
  anyAngle_ = anyAngle;
  ++generation_;
  if (generation_ >= 0x7fffffffu) {  // stamps would wrap: clear once every two billion searches
    for (Node& node : nodes_) node.stamp = 0;
    generation_ = 1;
  }
  heap_.clear();
  found_ = false;
  lastF_ = 0.0;
  expansions_ = 0;
  goalX_ = goal.x;
  goalY_ = goal.y;
  startCell_ = std::uint32_t(grid_->index(start.x, start.y));
  goalCell_ = std::uint32_t(grid_->index(goal.x, goal.y));
  reachedCell_ = goalCell_;
  nodes_[startCell_] = Node{0.0, startCell_, openStamp()};
  push(HeapItem{heuristic(start.x, start.y), 0.0, startCell_});
}

Status GridSearch::run(std::int64_t budget, EventSink* sink, Algorithm tag, ExpansionTest* stopAt) {
  if (found_) return Status::Reached;
  const bool report = sink != nullptr && sink->wantsHighVolume();
  const std::uint8_t* cells = grid_->cells().data();
  Node* nodes = nodes_.data();
  const int w = width_, h = grid_->height();
  const std::uint32_t uw = std::uint32_t(w);
  const std::uint32_t open = openStamp(), closed = closedStamp();
  const bool eight = params_.connectivity == 8;
  for (std::int64_t done = 0; done < budget; ++done) {
    // Pop the best node that is not closed yet (lazy deletion of stale heap entries).
    HeapItem item{};
    bool have = false;
    while (!heap_.empty()) {
      item = pop();
      const Node& n = nodes[item.cell];
      if (n.stamp != closed && item.g <= n.g) {
        have = true;
        break;
      }
    }
    if (!have) return Status::NoPath;
    const std::uint32_t cur = item.cell;
    nodes[cur].stamp = closed;
    ++expansions_;
    lastF_ = item.f;
    const int cy = int(cur / uw), cx = int(cur - std::uint32_t(cy) * uw);
    if (report) {
      Event e;
      e.type = EventType::NodeExpanded;
      e.algorithm = tag;
      e.iteration = expansions_;
      e.at = Vec2(cx, cy);
      sink->onEvent(e);
    }
    if (cur == goalCell_ || (stopAt != nullptr && stopAt->stopAt(cur))) {
      found_ = true;
      reachedCell_ = cur;
      return Status::Reached;
    }
    if (expansions_ >= params_.maxExpansions) return Status::IterationLimit;
    const double gcur = nodes[cur].g;
    const bool left = cx > 0 && !cells[cur - 1], right = cx + 1 < w && !cells[cur + 1];
    const bool up = cy > 0 && !cells[cur - uw], down = cy + 1 < h && !cells[cur + uw];
    const std::uint32_t parentOfCur = nodes[cur].parent;
    auto relax = [&](std::uint32_t nb, int nx, int ny, double stepCost) {
      Node& n = nodes[nb];
      const std::uint32_t st = n.stamp;
      if (st == closed) return;
      double gNew = gcur + stepCost;
      std::uint32_t par = cur;
      if (anyAngle_ && parentOfCur != cur && lineOfSight(parentOfCur, nb)) {
        const double dx = double(int(parentOfCur % uw) - nx);
        const double dy = double(int(parentOfCur / uw) - ny);
        gNew = nodes[parentOfCur].g + std::sqrt(dx * dx + dy * dy);
        par = parentOfCur;
      }
      if (st == open && gNew >= n.g) return;
      n = Node{gNew, par, open};
      push(HeapItem{gNew + heuristic(nx, ny), gNew, nb});
    };
    if (left) relax(cur - 1, cx - 1, cy, 1.0);
    if (right) relax(cur + 1, cx + 1, cy, 1.0);
    if (up) relax(cur - uw, cx, cy - 1, 1.0);
    if (down) relax(cur + uw, cx, cy + 1, 1.0);
    if (eight) {
      // No corner cutting: a diagonal needs both orthogonal neighbours free.
      if (left && up && !cells[cur - uw - 1]) relax(cur - uw - 1, cx - 1, cy - 1, kSqrt2);
      if (right && up && !cells[cur - uw + 1]) relax(cur - uw + 1, cx + 1, cy - 1, kSqrt2);
      if (left && down && !cells[cur + uw - 1]) relax(cur + uw - 1, cx - 1, cy + 1, kSqrt2);
      if (right && down && !cells[cur + uw + 1]) relax(cur + uw + 1, cx + 1, cy + 1, kSqrt2);
    }
  }
  return Status::Running;
}

std::vector<Cell> GridSearch::route() const {
  std::vector<Cell> out;
  if (!found_) return out;
  const std::uint32_t w = std::uint32_t(width_);
  std::uint32_t c = reachedCell_;
  // Bounded by the cell count: parent chains cannot be longer than that.
  for (std::size_t guard = 0; guard <= nodes_.size(); ++guard) {
    out.push_back(Cell{int(c % w), int(c / w)});
    if (c == startCell_) break;
    c = nodes_[c].parent;
  }
  std::reverse(out.begin(), out.end());
  return out;
}

double GridSearch::routeCost() const { return found_ ? nodes_[reachedCell_].g : std::numeric_limits<double>::infinity(); }

// ---------------------------------------------------------------------------------------------
// AStarPlanner

AStarPlanner::AStarPlanner(const OccupancyGrid& grid, const AStarParams& params)
    : AStarPlanner(grid, params, Algorithm::AStar, false) {}

AStarPlanner::AStarPlanner(const OccupancyGrid& grid, const AStarParams& params, Algorithm tag, bool anyAngle)
    : Planner(grid, tag), params_(params), anyAngle_(anyAngle), search_(grid) {
  validate(params_);
}

ThetaStarPlanner::ThetaStarPlanner(const OccupancyGrid& grid, const AStarParams& params)
    : AStarPlanner(grid, params, Algorithm::ThetaStar, true) {}

void AStarPlanner::start(const Query& query) {
  search_.begin(cellOf(query.start), cellOf(query.goal), params_, anyAngle_);
}

void AStarPlanner::advance(std::int64_t budget) {
  const Status s = search_.run(budget, sink_, algorithm());
  result_.expansions = search_.expansions();
  if (s == Status::Reached) {
    for (const Cell& c : search_.route()) result_.path.push_back(centreOf(c));
    result_.segments = {Segment{algorithm(), 0, int(result_.path.size()) - 1}};
    finish(s, "goal reached");
  } else if (s == Status::NoPath) {
    finish(s, "the goal is not reachable from the start");
  } else if (s == Status::IterationLimit) {
    finish(s, "expansion bound reached");
  }
}

}  // namespace fieldstar
