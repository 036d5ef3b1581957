// fieldstar: A* and Lazy Theta* on the occupancy grid (Hart, Nilsson, Raphael 1968; Nash, Koenig,
// Tovey 2010), and the GridSearch engine they share with JPS (jps.cpp).
#include "fieldstar/astar.hpp"

#include "grid_search_impl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fieldstar {

// ---------------------------------------------------------------------------------------------
// GridSearch

using namespace search_detail;

GridSearch::GridSearch(const OccupancyGrid& grid, SearchWorkspace* workspace)
    : grid_(&grid), losGrid_(&grid), workspace_(workspace), width_(grid.width()), height_(grid.height()) {}

void GridSearch::prepare(SearchKind kind) {
  // JPS jumps over the bit rows; Lazy Theta* walks its lines of sight over them.
  graph_ = graphFor(*grid_, workspace_, kind == SearchKind::JumpPoint ? GraphParts::Bits : GraphParts::Moves, ownGraph_);
  if (kind == SearchKind::LazyTheta)
    losGraph_ = graphFor(*losGrid_, workspace_, GraphParts::Sight, losGrid_ == grid_ ? ownGraph_ : ownLosGraph_);
  width_ = grid_->width();
  height_ = grid_->height();
  inverseWidth_ = 1.0 / double(width_);
  const std::size_t n = grid_->cellCount();
  if (!records_) records_ = workspace_ != nullptr ? workspace_->searchRecords(n) : RecordsLease<SearchRecords>(new SearchRecords);
  records_->fit(n);
}

bool GridSearch::lineOfSight(std::uint32_t a, std::uint32_t b) const {
  const std::uint32_t w = std::uint32_t(width_);
  const std::uint32_t ay = rowOf(a), by = rowOf(b);
  return losGraph_->lineOfSight(int(a - ay * w), int(ay), int(b - by * w), int(by));
}

void GridSearch::begin(Cell start, Cell goal, const AStarParams& params, bool anyAngle) {
  begin(start, goal, params, anyAngle ? SearchKind::LazyTheta : SearchKind::AStar);
}

void GridSearch::begin(Cell start, Cell goal, const AStarParams& params, SearchKind kind) {
  params_ = params;
  kind_ = kind;
  costed_ = costs_ != nullptr;
  if (costed_) {
    if (costs_->width() != width_ || costs_->height() != height_)
      throw std::invalid_argument("cost map " + std::to_string(costs_->width()) + "x" + std::to_string(costs_->height()) +
                                  " does not match the " + std::to_string(width_) + "x" + std::to_string(height_) + " map");
    if (kind_ == SearchKind::JumpPoint) {  // JPS's pruning needs uniform costs: A* on its terms
      params_.connectivity = 8;
      params_.heuristic = Heuristic::Octile;
    }
    kind_ = SearchKind::AStar;
    minCost_ = costs_->minCost();
  }
  prepare(kind_);  // nothing to do unless the grid changed or prepare() was not called
  SearchRecords& rec = *records_;
  if (costed_) rec.fitCosted(rec.cells());
  if (++rec.generation > kMaxGeneration) {  // the 16-bit stamps would wrap: forget every old stamp
    for (std::uint64_t& word : rec.gs) word = packGs(gOf(word), 0);
    rec.generation = 1;
  }
  heapSize_ = 0;
  found_ = false;
  lastF_ = 0;
  startH_ = 0;
  expansions_ = 0;
  losChecks_ = 0;
  pullChecks_ = 0;
  jumpTrail_.clear();
  goalX_ = goal.x;
  goalY_ = goal.y;
  startCell_ = std::uint32_t(grid_->index(start.x, start.y));
  goalCell_ = std::uint32_t(grid_->index(goal.x, goal.y));
  reachedCell_ = goalCell_;
  rec.gs[startCell_] = packGs(0, openStamp());
  if (costed_) rec.costG[startCell_] = costKey(0.0);
  rec.parent[startCell_] = startCell_;
  if (startCell_ == goalCell_) {
    found_ = true;
    return;
  }
  std::uint64_t h, tie;
  switch (kind_ == SearchKind::JumpPoint ? Heuristic::Octile : params_.heuristic) {
    case Heuristic::Manhattan:
      h = costed_ ? costKey(costedHeuristicAt<Heuristic::Manhattan>(start.x, start.y))
                  : heuristicAt<Heuristic::Manhattan>(start.x, start.y);
      break;
    case Heuristic::Octile:
      h = costed_ ? costKey(costedHeuristicAt<Heuristic::Octile>(start.x, start.y))
                  : heuristicAt<Heuristic::Octile>(start.x, start.y);
      break;
    default:
      h = costed_ ? costKey(costedHeuristicAt<Heuristic::Euclidean>(start.x, start.y))
                  : heuristicAt<Heuristic::Euclidean>(start.x, start.y);
      break;
  }
  tie = costed_ ? costedTie(costValue(h)) : h;
  startH_ = h;
  OpenList(*this).push(h, tieOf(tie), startCell_);
}

namespace {
// A* steps' costs by move (grid_search_impl.hpp's order: 4 straight, then 4 diagonal) [cost units].
constexpr std::uint64_t kStepCost[8] = {kStraight, kStraight, kStraight, kStraight, kDiagonal, kDiagonal, kDiagonal, kDiagonal};
constexpr double kHalfSqrt2 = 0.70710678118654752440;
// Half a move's length [cells]: times the sum of the two cells' costs it is the move's cost.
constexpr double kHalfLength[8] = {0.5, 0.5, 0.5, 0.5, kHalfSqrt2, kHalfSqrt2, kHalfSqrt2, kHalfSqrt2};
}  // namespace

// Costed (fieldstar/costs.hpp): g in the records' costG as a double (costKey), a move costs its length times the
// mean of the two exact cell costs, and the goal ends the search when expanded (generating it proves nothing).
template <int Connectivity, Heuristic H, bool Report, bool Costed>
Status GridSearch::runAStar(std::int64_t budget, EventSink* sink, Algorithm tag, ExpansionTest* stopAt) {
  std::uint64_t* gs = records_->gs.data();
  std::uint64_t* costG = Costed ? records_->costG.data() : nullptr;
  const double* cellCost = Costed ? costs_->costCells().data() : nullptr;
  std::uint32_t* parents = records_->parent.data();
  std::uint32_t* heapPos = records_->heapPos.data();
  const std::uint8_t* moves = graph_->moves();
  const std::uint32_t w = std::uint32_t(width_);
  const std::int64_t iw = std::int64_t(w);
  const std::int64_t offset[8] = {-1, 1, -iw, iw, -iw - 1, -iw + 1, iw - 1, iw + 1};
  constexpr std::uint32_t moveMask = Connectivity == 4 ? 0x0fu : 0xffu;
  const std::uint16_t opened = openStamp(), closed = closedStamp();
  OpenList open(*this);
  for (std::int64_t done = 0; done < budget; ++done) {
    if (open.empty()) return Status::NoPath;
    lastF_ = open.topF();
    const std::uint32_t cur = open.pop();
    const std::uint64_t gcur = Costed ? costG[cur] : gOf(gs[cur]);  // costed: g lives in costG
    gs[cur] = packGs(Costed ? 0 : gcur, closed);
    ++expansions_;
    const std::uint32_t cyu = cur / w;
    const int cy = int(cyu), cx = int(cur - cyu * w);
    if constexpr (Report) reportExpansion(sink, tag, expansions_, cx, cy);
    if (stopAt != nullptr && stopAt->stopAt(cur)) {
      found_ = true;
      reachedCell_ = cur;
      return Status::Reached;
    }
    if (Costed && cur == goalCell_) {
      found_ = true;
      return Status::Reached;
    }
    std::uint32_t mask = moves[cur] & moveMask;
    while (mask != 0) {
      const int d = __builtin_ctz(mask);
      mask &= mask - 1;
      const std::uint32_t nb = std::uint32_t(std::int64_t(cur) + offset[d]);
      const std::uint16_t st = stampOf(gs[nb]);
      if (st == closed) continue;
      if constexpr (Costed) {
        // Doubles: g and f are keys of their bits (costKey), which order as the values do.
        const double gNew = costValue(gcur) + kHalfLength[d] * (cellCost[cur] + cellCost[nb]);
        if (st == opened && !(gNew < costValue(costG[nb]))) continue;
        const double hw = costedHeuristicAt<H>(cx + kMoveDx[d], cy + kMoveDy[d]);
        costG[nb] = costKey(gNew);
        parents[nb] = cur;
        if (st == opened) {
          open.siftUp(heapPos[nb], costKey(gNew + hw), tieOf(costedTie(hw)), nb);
        } else {
          gs[nb] = packGs(0, opened);
          open.push(costKey(gNew + hw), tieOf(costedTie(hw)), nb);
        }
        continue;
      }
      const std::uint64_t gNew = gcur + kStepCost[d];
      if (st == opened) {
        const std::uint64_t gOld = gOf(gs[nb]);
        if (gNew >= gOld) continue;
        gs[nb] = packGs(gNew, opened);
        parents[nb] = cur;
        const std::uint64_t hw = open.fAt(heapPos[nb]) - gOld;
        open.siftUp(heapPos[nb], gNew + hw, tieOf(hw), nb);
      } else {
        const std::uint64_t hw = heuristicAt<H>(cx + kMoveDx[d], cy + kMoveDy[d]);
        gs[nb] = packGs(gNew, opened);
        parents[nb] = cur;
        open.push(gNew + hw, tieOf(hw), nb);
        if (nb == goalCell_) {  // generated: no path can beat it (see the class comment)
          found_ = true;
          return Status::Reached;
        }
      }
    }
    if (expansions_ >= params_.maxExpansions) return Status::IterationLimit;
    if (stopAt != nullptr && stopAt->pause()) return Status::Running;
  }
  return Status::Running;
}

namespace {

// Lazy Theta*'s arrays, as raw pointers taken once per run() call.
struct ThetaArrays {
  std::uint64_t* gs;
  std::uint32_t* parents;
  std::uint32_t* heapPos;
  const std::uint8_t* moves;
  const SearchGraph* sight;  ///< the line-of-sight graph's bit rows
  std::uint32_t w;
  std::uint16_t opened, closed;
  std::uint64_t diagonalCost;  ///< a diagonal step at Theta*'s (Euclidean) cost [cost units]
  std::int64_t offset[8];      ///< cell index steps of the moves
};

// The move bit (grid_search_impl.hpp's order) of the step (dx, dy) in [-1, 1]^2 at index
// (dy + 1) * 3 + dx + 1; 0 for no step.
constexpr std::uint8_t kStepBit[9] = {1u << 4, 1u << 2, 1u << 5, 1u << 0, 0, 1u << 1, 1u << 6, 1u << 3, 1u << 7};

/// The parent an expanded cell (cx, cy) keeps: its own, `parent` at row `py`, when in sight (a
/// single legal move needs no test, its segment only touches free cells), else its best expanded
/// neighbour ("path 1", which exists: an expanded neighbour generated the cell). Returns the
/// cell's g; counts the tests.
FIELDSTAR_HOT_INLINE std::uint64_t settleParent(const ThetaArrays& a, std::uint32_t cur, int cx, int cy, std::uint32_t parent,
                                                std::uint32_t py, std::uint64_t g, std::int64_t& checks) {
  if (parent == cur) return g;
  const int px = int(parent - py * a.w);
  const int dx = px - cx, dy = int(py) - cy;
  if (unsigned(dx + 1) <= 2u && unsigned(dy + 1) <= 2u && (a.moves[cur] & kStepBit[(dy + 1) * 3 + dx + 1]) != 0) return g;
  ++checks;
  if (a.sight->lineOfSight(px, int(py), cx, cy)) return g;
  std::uint64_t best = std::numeric_limits<std::uint64_t>::max();
  std::uint32_t bestParent = parent;
  for (std::uint32_t mask = a.moves[cur]; mask != 0; mask &= mask - 1) {
    const int d = __builtin_ctz(mask);
    const std::uint32_t nb = std::uint32_t(std::int64_t(cur) + a.offset[d]);
    if (stampOf(a.gs[nb]) != a.closed) continue;
    const std::uint64_t cand = gOf(a.gs[nb]) + (d < 4 ? kStraight : a.diagonalCost);
    if (cand < best) best = cand, bestParent = nb;
  }
  a.parents[cur] = bestParent;
  return best;
}

/// Generates the neighbours of an expanded cell (cx, cy) with its parent `pp`, at row `ppyu`, as
/// theirs ("path 2"; the line of sight is checked when they are expanded). `heuristic(x, y)` is
/// h [cost units].
template <class Open, class HeuristicAt>
FIELDSTAR_HOT_INLINE void relaxFromParent(const ThetaArrays& a, Open& open, std::uint32_t cur, int cx, int cy, std::uint32_t pp,
                                          std::uint32_t ppyu, std::uint32_t moveMask, const HeuristicAt& heuristic) {
  const int ppx = int(pp - ppyu * a.w), ppy = int(ppyu);
  const std::uint64_t gpp = gOf(a.gs[pp]);
  for (std::uint32_t mask = a.moves[cur] & moveMask; mask != 0; mask &= mask - 1) {
    const int d = __builtin_ctz(mask);
    const std::uint32_t nb = std::uint32_t(std::int64_t(cur) + a.offset[d]);
    const std::uint64_t word = a.gs[nb];
    const std::uint16_t st = stampOf(word);
    if (st == a.closed) continue;
    const int nx = cx + kMoveDx[d], ny = cy + kMoveDy[d];
    const int ex = nx - ppx, ey = ny - ppy;
    if (st == a.opened) {
      const std::uint64_t gOld = gOf(word);
      // The distance is at least the longer axis (euclideanCost rounds to no less): most open
      // neighbours fail on that alone, without the square root.
      if (gpp + std::uint64_t(std::max(std::abs(ex), std::abs(ey))) * kStraight >= gOld) continue;
      const std::uint64_t gNew = gpp + euclideanCost(ex, ey);
      if (gNew >= gOld) continue;
      a.gs[nb] = packGs(gNew, a.opened);
      a.parents[nb] = pp;
      const std::uint64_t hw = open.fAt(a.heapPos[nb]) - gOld;
      open.siftUp(a.heapPos[nb], gNew + hw, tieOf(hw), nb);
    } else {
      const std::uint64_t gNew = gpp + euclideanCost(ex, ey);
      const std::uint64_t hw = heuristic(nx, ny);
      a.gs[nb] = packGs(gNew, a.opened);
      a.parents[nb] = pp;
      open.push(gNew + hw, tieOf(hw), nb);
    }
  }
}

}  // namespace

template <Heuristic H, bool Report>
Status GridSearch::runLazyTheta(std::int64_t budget, EventSink* sink, Algorithm tag, ExpansionTest* stopAt) {
  // Lazy Theta* (Nash, Koenig, Tovey 2010): a generated node takes its generator's parent
  // ("path 2") without checking the line of sight; the one check comes when the node is
  // expanded, and if it fails the node falls back to its best expanded neighbour ("path 1").
  const std::int64_t iw = std::int64_t(width_);
  const ThetaArrays a{records_->gs.data(),
                      records_->parent.data(),
                      records_->heapPos.data(),
                      graph_->moves(),
                      losGraph_,
                      std::uint32_t(width_),
                      openStamp(),
                      closedStamp(),
                      euclideanCost(1, 1),
                      {-1, 1, -iw, iw, -iw - 1, -iw + 1, iw - 1, iw + 1}};
  const std::uint32_t moveMask = params_.connectivity == 4 ? 0x0fu : 0xffu;
  auto heuristic = [this](int x, int y) { return heuristicAt<H>(x, y); };
  OpenList open(*this);
  const std::int64_t maxExpansions = params_.maxExpansions;
  for (std::int64_t done = 0; done < budget; ++done) {
    if (open.empty()) return Status::NoPath;
    lastF_ = open.topF();
    const std::uint32_t cur = open.pop();
    const std::uint32_t cyu = rowOf(cur);
    const int cy = int(cyu), cx = int(cur - cyu * a.w);
    const std::uint32_t parent = a.parents[cur], parentRow = rowOf(parent);
    const std::uint64_t gcur = settleParent(a, cur, cx, cy, parent, parentRow, gOf(a.gs[cur]), losChecks_);
    a.gs[cur] = packGs(gcur, a.closed);
    ++expansions_;
    if constexpr (Report) reportExpansion(sink, tag, expansions_, cx, cy);
    if (cur == goalCell_ || (stopAt != nullptr && stopAt->stopAt(cur))) {
      found_ = true;
      reachedCell_ = cur;
      pullString();
      return Status::Reached;
    }
    if (expansions_ >= maxExpansions) return Status::IterationLimit;
    const std::uint32_t pp = a.parents[cur];  // the parent, or the neighbour it fell back to
    relaxFromParent(a, open, cur, cx, cy, pp, pp == parent ? parentRow : rowOf(pp), moveMask, heuristic);
  }
  return Status::Running;
}

void GridSearch::pullString() {
  // The turning points start..end, then from each one the farthest later one in sight becomes
  // the next (checked from the far end back; the next turning point is always in sight). Only
  // shortens the path (triangle inequality); its tests are counted with the search's.
  SearchRecords& rec = *records_;
  std::vector<std::uint32_t> chainCells;
  for (std::uint32_t c = reachedCell_, guard = 0; guard <= rec.parent.size(); ++guard) {
    chainCells.push_back(c);
    if (c == startCell_) break;
    c = rec.parent[c];
  }
  std::reverse(chainCells.begin(), chainCells.end());
  const std::uint32_t w = std::uint32_t(width_);
  std::uint64_t g = 0;
  for (std::size_t i = 0; i + 1 < chainCells.size();) {
    std::size_t j = chainCells.size() - 1;
    for (; j > i + 1; --j) {
      ++losChecks_;
      ++pullChecks_;
      if (lineOfSight(chainCells[i], chainCells[j])) break;
    }
    const std::uint32_t a = chainCells[i], b = chainCells[j];
    g += euclideanCost(int(b % w) - int(a % w), int(b / w) - int(a / w));
    rec.parent[b] = a;
    rec.heapPos[b] = 0;
    rec.gs[b] = packGs(g, stampOf(rec.gs[b]));
    i = j;
  }
}

Status GridSearch::run(std::int64_t budget, EventSink* sink, Algorithm tag, ExpansionTest* stopAt) {
  if (found_) return Status::Reached;
  const bool report = sink != nullptr && sink->wantsHighVolume();
  if (kind_ == SearchKind::JumpPoint) return runJumpPointSearch(budget, sink, tag, stopAt);
  const Heuristic h = params_.heuristic;
  if (kind_ == SearchKind::LazyTheta) {
    switch (h) {
      case Heuristic::Manhattan:
        return report ? runLazyTheta<Heuristic::Manhattan, true>(budget, sink, tag, stopAt)
                      : runLazyTheta<Heuristic::Manhattan, false>(budget, sink, tag, stopAt);
      case Heuristic::Octile:
        return report ? runLazyTheta<Heuristic::Octile, true>(budget, sink, tag, stopAt)
                      : runLazyTheta<Heuristic::Octile, false>(budget, sink, tag, stopAt);
      default:
        return report ? runLazyTheta<Heuristic::Euclidean, true>(budget, sink, tag, stopAt)
                      : runLazyTheta<Heuristic::Euclidean, false>(budget, sink, tag, stopAt);
    }
  }
  return costed_ ? dispatchAStar<true>(budget, sink, tag, stopAt, report)
                 : dispatchAStar<false>(budget, sink, tag, stopAt, report);
}

template <bool Costed>
Status GridSearch::dispatchAStar(std::int64_t budget, EventSink* sink, Algorithm tag, ExpansionTest* stopAt, bool report) {
  const bool eight = params_.connectivity == 8;
  switch (params_.heuristic) {
    case Heuristic::Manhattan:
      if (eight)
        return report ? runAStar<8, Heuristic::Manhattan, true, Costed>(budget, sink, tag, stopAt)
                      : runAStar<8, Heuristic::Manhattan, false, Costed>(budget, sink, tag, stopAt);
      return report ? runAStar<4, Heuristic::Manhattan, true, Costed>(budget, sink, tag, stopAt)
                    : runAStar<4, Heuristic::Manhattan, false, Costed>(budget, sink, tag, stopAt);
    case Heuristic::Octile:
      if (eight)
        return report ? runAStar<8, Heuristic::Octile, true, Costed>(budget, sink, tag, stopAt)
                      : runAStar<8, Heuristic::Octile, false, Costed>(budget, sink, tag, stopAt);
      return report ? runAStar<4, Heuristic::Octile, true, Costed>(budget, sink, tag, stopAt)
                    : runAStar<4, Heuristic::Octile, false, Costed>(budget, sink, tag, stopAt);
    default:
      if (eight)
        return report ? runAStar<8, Heuristic::Euclidean, true, Costed>(budget, sink, tag, stopAt)
                      : runAStar<8, Heuristic::Euclidean, false, Costed>(budget, sink, tag, stopAt);
      return report ? runAStar<4, Heuristic::Euclidean, true, Costed>(budget, sink, tag, stopAt)
                    : runAStar<4, Heuristic::Euclidean, false, Costed>(budget, sink, tag, stopAt);
  }
}

std::vector<Cell> GridSearch::chain() const {
  std::vector<Cell> out;
  if (!found_) return out;
  const std::uint32_t w = std::uint32_t(width_);
  const CellArray<std::uint32_t>& parent = records_->parent;
  std::uint32_t c = reachedCell_;
  // Bounded by the cell count: parent chains cannot be longer than that.
  for (std::size_t guard = 0; guard <= parent.size(); ++guard) {
    out.push_back(Cell{int(c % w), int(c / w)});
    if (c == startCell_) break;
    c = parent[c];
  }
  std::reverse(out.begin(), out.end());
  return out;
}

void GridSearch::appendRoute(std::vector<Vec2>& out) const {
  if (!found_) return;
  const std::uint32_t w = std::uint32_t(width_);
  auto xy = [&](std::uint32_t i, int& x, int& y) {
    const std::uint32_t r = rowOf(i);
    y = int(r);
    x = int(i - r * w);
  };
  // A* links are single moves; JPS links are straight or diagonal runs, and the last one may be
  // a diagonal run followed by a straight one (the run to the goal): each is walked diagonal
  // first. Theta* links are lines of sight: only their ends. Two walks down the parent chain
  // (bounded by the cell count): one to count the points, one to write them from the back.
  const bool walkLinks = kind_ != SearchKind::LazyTheta;
  const CellArray<std::uint32_t>& parent = records_->parent;
  std::size_t count = 1;
  std::uint32_t c = reachedCell_;
  int cx, cy, px, py;
  xy(c, cx, cy);
  for (std::size_t guard = 0; c != startCell_ && guard < parent.size(); ++guard) {
    const std::uint32_t p = parent[c];
    xy(p, px, py);
    count += walkLinks ? std::size_t(std::max(std::abs(cx - px), std::abs(cy - py))) : 1;
    c = p, cx = px, cy = py;
  }
  const std::size_t base = out.size();
  out.resize(base + count);
  std::size_t end = base + count;
  c = reachedCell_;
  xy(c, cx, cy);
  for (std::size_t guard = 0; c != startCell_ && guard < parent.size(); ++guard) {
    const std::uint32_t p = parent[c];
    xy(p, px, py);
    if (!walkLinks) {
      out[--end] = Vec2(cx, cy);
    } else {
      const std::size_t steps = std::size_t(std::max(std::abs(cx - px), std::abs(cy - py)));
      end -= steps;
      int x = px, y = py;
      for (std::size_t k = 0; k < steps; ++k) {
        x += (cx > x) - (cx < x);
        y += (cy > y) - (cy < y);
        out[end + k] = Vec2(x, y);
      }
    }
    c = p, cx = px, cy = py;
  }
  out[base] = Vec2(cx, cy);
}

std::vector<Cell> GridSearch::route() const {
  std::vector<Vec2> points;
  appendRoute(points);
  std::vector<Cell> out;
  out.reserve(points.size());
  for (const Vec2& p : points) out.push_back(Cell{int(p.x()), int(p.y())});
  return out;
}

double GridSearch::routeCost() const {
  if (!found_) return std::numeric_limits<double>::infinity();
  return costed_ ? costValue(records_->costG[reachedCell_]) : unitsToCells(gOf(records_->gs[reachedCell_]));
}

bool GridSearch::expanded(std::size_t i) const {
  return records_ && i < records_->gs.size() && stampOf(records_->gs[i]) == closedStamp();
}

// ---------------------------------------------------------------------------------------------
// AStarPlanner

AStarPlanner::AStarPlanner(const OccupancyGrid& grid, const AStarParams& params, SearchWorkspace* workspace)
    : AStarPlanner(grid, params, Algorithm::AStar, SearchKind::AStar, workspace) {}

AStarPlanner::AStarPlanner(const OccupancyGrid& grid, const AStarParams& params, Algorithm tag, SearchKind kind,
                           SearchWorkspace* workspace)
    : Planner(grid, tag), params_(params), kind_(kind), search_(grid, workspace) {
  validate(params_);
  search_.prepare(kind_);  // the arrays now, not in the first query
}

ThetaStarPlanner::ThetaStarPlanner(const OccupancyGrid& grid, const AStarParams& params, SearchWorkspace* workspace)
    : AStarPlanner(grid, params, Algorithm::ThetaStar, SearchKind::LazyTheta, workspace) {}

void AStarPlanner::start(const Query& query) {
  search_.setCosts(costs_);
  search_.begin(cellOf(query.start), cellOf(query.goal), params_, kind_);
}

void AStarPlanner::advance(std::int64_t budget) {
  const Status s = search_.run(budget, sink_, algorithm());
  result_.expansions = search_.expansions();
  if (s == Status::Reached) {
    search_.appendRoute(result_.path);
    result_.segments = {Segment{algorithm(), 0, int(result_.path.size()) - 1}};
    finish(s, "goal reached");
  } else if (s == Status::NoPath) {
    finish(s, "the goal is not reachable from the start");
  } else if (s == Status::IterationLimit) {
    finish(s, "expansion bound reached");
  }
}

}  // namespace fieldstar
