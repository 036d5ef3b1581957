// fieldstar: D* Lite (see dstar_lite.hpp; Koenig & Likhachev 2002, Fig. 4).
#include "fieldstar/dstar_lite.hpp"

#include "fieldstar/astar.hpp"

#include <algorithm>
#include <limits>

namespace fieldstar {

namespace {
constexpr std::uint64_t kInfinity = std::numeric_limits<std::uint64_t>::max() / 4;
constexpr std::uint32_t kNotQueued = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint64_t kStraight = GridSearch::kStraightCost, kDiagonal = GridSearch::kDiagonalCost;
// Moves: 4 straight ones first, then the 4 diagonals.
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
// More changed cells than this share of the map: a fresh search is cheaper than the repair.
constexpr std::size_t kRepairShare = 4;

std::uint64_t add(std::uint64_t a, std::uint64_t b) { return a >= kInfinity || b >= kInfinity ? kInfinity : a + b; }
}  // namespace

DStarLitePlanner::DStarLitePlanner(const OccupancyGrid& grid, const AStarParams& params)
    : Planner(grid, Algorithm::AStar), params_(params) {
  validate(params_);
}

bool DStarLitePlanner::before(const HeapItem& a, const HeapItem& b) {
  if (a.key.k1 != b.key.k1) return a.key.k1 < b.key.k1;
  if (a.key.k2 != b.key.k2) return a.key.k2 < b.key.k2;
  return a.cell < b.cell;  // deterministic ties
}

std::uint64_t DStarLitePlanner::heuristic(std::uint32_t a, std::uint32_t b) const {
  const auto w = std::uint32_t(width_);
  const std::uint64_t dx = std::uint64_t(std::abs(int(a % w) - int(b % w)));
  const std::uint64_t dy = std::uint64_t(std::abs(int(a / w) - int(b / w)));
  if (params_.connectivity == 4) return kStraight * (dx + dy);
  return kDiagonal * std::min(dx, dy) + kStraight * (std::max(dx, dy) - std::min(dx, dy));
}

DStarLitePlanner::Key DStarLitePlanner::keyOf(std::uint32_t s) const {
  const std::uint64_t m = std::min(g_[s], rhs_[s]);
  return Key{add(add(m, heuristic(start_, s)), km_), m};
}

bool DStarLitePlanner::moveCost(std::uint32_t from, int d, std::uint32_t& to, std::uint64_t& cost) const {
  const int x = int(from % std::uint32_t(width_)), y = int(from / std::uint32_t(width_));
  const int nx = x + kDx[d], ny = y + kDy[d];
  const OccupancyGrid& grid = *grid_;
  if (grid.blocked(x, y) || grid.blocked(nx, ny)) return false;              // blocked() is true outside the map
  if (d >= 4 && (grid.blocked(nx, y) || grid.blocked(x, ny))) return false;  // no corner cutting
  to = std::uint32_t(ny) * std::uint32_t(width_) + std::uint32_t(nx);
  cost = d >= 4 ? kDiagonal : kStraight;
  return true;
}

std::uint64_t DStarLitePlanner::bestSuccessor(std::uint32_t s, std::uint32_t* argmin) const {
  std::uint64_t best = kInfinity;
  const int moves = params_.connectivity == 4 ? 4 : 8;
  for (int d = 0; d < moves; ++d) {
    std::uint32_t t;
    std::uint64_t c;
    if (!moveCost(s, d, t, c)) continue;
    const std::uint64_t v = add(c, g_[t]);
    if (v < best) {
      best = v;
      if (argmin != nullptr) *argmin = t;
    }
  }
  return best;
}

void DStarLitePlanner::updateVertex(std::uint32_t s) {
  const bool queued = heapPos_[s] != kNotQueued;
  if (g_[s] != rhs_[s]) {
    if (queued) heapUpdate(heapPos_[s], keyOf(s));
    else heapPush(HeapItem{keyOf(s), s});
  } else if (queued) {
    heapRemove(heapPos_[s]);
  }
}

void DStarLitePlanner::initialize() {
  const std::size_t cells = grid_->cellCount();
  width_ = grid_->width();
  height_ = grid_->height();
  g_.assign(cells, kInfinity);
  rhs_.assign(cells, kInfinity);
  heapPos_.assign(cells, kNotQueued);
  seen_.resize(cells);
  for (std::size_t i = 0; i < cells; ++i) seen_[i] = grid_->blocked(int(i % std::size_t(width_)), int(i / std::size_t(width_)));
  heap_.clear();
  km_ = 0;
  rhs_[goal_] = 0;
  heapPush(HeapItem{Key{heuristic(start_, goal_), 0}, goal_});
  ready_ = true;
}

void DStarLitePlanner::repair() {
  std::vector<std::uint32_t> changed;
  const std::size_t cells = seen_.size();
  for (std::size_t i = 0; i < cells; ++i) {
    const std::uint8_t now = grid_->blocked(int(i % std::size_t(width_)), int(i / std::size_t(width_)));
    if (now == seen_[i]) continue;
    seen_[i] = now;
    changed.push_back(std::uint32_t(i));
  }
  changed_ = changed.size();
  km_ = add(km_, heuristic(lastStart_, start_));
  // Every move into, out of or past a changed cell has both ends in its 3x3 neighbourhood.
  for (const std::uint32_t c : changed) {
    const int x = int(c % std::uint32_t(width_)), y = int(c / std::uint32_t(width_));
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
        const auto u = std::uint32_t(ny) * std::uint32_t(width_) + std::uint32_t(nx);
        if (u != goal_) rhs_[u] = bestSuccessor(u);
        updateVertex(u);
      }
  }
}

void DStarLitePlanner::start(const Query& query) {
  const std::uint32_t w = std::uint32_t(grid_->width());
  const Cell s = cellOf(query.start), g = cellOf(query.goal);
  start_ = std::uint32_t(s.y) * w + std::uint32_t(s.x);
  const std::uint32_t goal = std::uint32_t(g.y) * w + std::uint32_t(g.x);
  rekeyed_ = 0;
  repaired_ = ready_ && goal == goal_ && width_ == grid_->width() && height_ == grid_->height();
  changed_ = 0;
  if (repaired_) {
    repair();
    if (changed_ * kRepairShare > seen_.size()) repaired_ = false;
  }
  if (!repaired_) {
    goal_ = goal;
    initialize();
  }
  lastStart_ = start_;
}

bool DStarLitePlanner::done() const {
  if (heap_.empty()) return true;
  const Key top = heap_.front().key, key = keyOf(start_);
  const bool topFirst = top.k1 < key.k1 || (top.k1 == key.k1 && top.k2 < key.k2);
  return !topFirst && rhs_[start_] <= g_[start_];  // the paper's loop: TopKey < key(start) or rhs(start) > g(start)
}

void DStarLitePlanner::advance(std::int64_t budget) {
  const int moves = params_.connectivity == 4 ? 4 : 8;
  for (std::int64_t n = 0; n < budget; ++n) {
    if (done()) {
      extractPath();
      return;
    }
    if (result_.expansions >= params_.maxExpansions) {
      finish(Status::IterationLimit, "expansion bound reached");
      return;
    }
    const std::uint32_t u = heap_.front().cell;
    const Key old = heap_.front().key, fresh = keyOf(u);
    if (old.k1 < fresh.k1 || (old.k1 == fresh.k1 && old.k2 < fresh.k2)) {
      heapUpdate(0, fresh);  // a key made before km grew: re-queued, not expanded (it counts as work)
      ++rekeyed_;
      continue;
    }
    ++result_.expansions;
    if (sinkWantsHighVolume()) emit(EventType::NodeExpanded, Vec2(u % std::uint32_t(width_), u / std::uint32_t(width_)));
    // The moves are symmetric: the predecessors of u are its successors.
    if (g_[u] > rhs_[u]) {
      g_[u] = rhs_[u];
      heapRemove(0);
      for (int d = 0; d < moves; ++d) {
        std::uint32_t s;
        std::uint64_t c;
        if (!moveCost(u, d, s, c) || s == goal_) continue;
        rhs_[s] = std::min(rhs_[s], add(c, g_[u]));
        updateVertex(s);
      }
    } else {
      const std::uint64_t before = g_[u];
      g_[u] = kInfinity;
      if (u != goal_) rhs_[u] = bestSuccessor(u);
      updateVertex(u);
      for (int d = 0; d < moves; ++d) {
        std::uint32_t s;
        std::uint64_t c;
        if (!moveCost(u, d, s, c) || s == goal_) continue;
        if (rhs_[s] == add(c, before)) rhs_[s] = bestSuccessor(s);
        updateVertex(s);
      }
    }
  }
}

void DStarLitePlanner::extractPath() {
  // The start itself need not have been expanded: its cost to the goal is rhs, its successors' g
  // lead on (the paper's "move to argmin c(s_start, s') + g(s')").
  if (rhs_[start_] >= kInfinity) {
    finish(Status::NoPath, "the goal is not reachable from the start");
    return;
  }
  // Down the cost to go: each step lowers it by its own cost (consistent cells), so the walk ends
  // at the goal within the cell count; a step that does not meets a stale cell, and a fresh
  // search runs (the expansions so far stay counted).
  const auto w = std::uint32_t(width_);
  std::uint32_t s = start_;
  std::uint64_t toGo = rhs_[start_];
  result_.path.assign(1, Vec2(s % w, s / w));
  for (std::size_t k = 0; s != goal_ && k < seen_.size(); ++k) {
    std::uint32_t next = s;
    const std::uint64_t via = bestSuccessor(s, &next);
    if (via >= kInfinity || next == s || via != toGo || !(g_[next] < toGo) || (next != goal_ && g_[next] != rhs_[next])) {
      result_.path.clear();
      repaired_ = false;
      initialize();
      return;
    }
    s = next;
    toGo = g_[s];
    result_.path.emplace_back(s % w, s / w);
  }
  if (s != goal_) {
    finish(Status::NoPath, "the goal is not reachable from the start");
    return;
  }
  result_.segments = {Segment{algorithm(), 0, int(result_.path.size()) - 1}};
  finish(Status::Reached, "goal reached");
}

// ---- the queue ----------------------------------------------------------------------------------

void DStarLitePlanner::heapPush(const HeapItem& item) {
  heap_.push_back(item);
  heapPos_[item.cell] = std::uint32_t(heap_.size() - 1);
  siftUp(std::uint32_t(heap_.size() - 1));
}

void DStarLitePlanner::heapRemove(std::uint32_t pos) {
  heapPos_[heap_[pos].cell] = kNotQueued;
  const auto last = std::uint32_t(heap_.size() - 1);
  if (pos != last) {
    heap_[pos] = heap_[last];
    heapPos_[heap_[pos].cell] = pos;
  }
  heap_.pop_back();
  if (pos < heap_.size()) {
    const std::uint32_t moved = heap_[pos].cell;
    siftUp(pos);
    siftDown(heapPos_[moved]);
  }
}

void DStarLitePlanner::heapUpdate(std::uint32_t pos, const Key& key) {
  heap_[pos].key = key;
  const std::uint32_t cell = heap_[pos].cell;
  siftUp(pos);
  siftDown(heapPos_[cell]);
}

void DStarLitePlanner::siftUp(std::uint32_t pos) {
  const HeapItem item = heap_[pos];
  while (pos > 0) {  // at most log2(size) levels
    const std::uint32_t parent = (pos - 1) / 2;
    if (!before(item, heap_[parent])) break;
    heap_[pos] = heap_[parent];
    heapPos_[heap_[pos].cell] = pos;
    pos = parent;
  }
  heap_[pos] = item;
  heapPos_[item.cell] = pos;
}

void DStarLitePlanner::siftDown(std::uint32_t pos) {
  const HeapItem item = heap_[pos];
  const auto size = std::uint32_t(heap_.size());
  for (;;) {  // at most log2(size) levels
    std::uint32_t child = 2 * pos + 1;
    if (child >= size) break;
    if (child + 1 < size && before(heap_[child + 1], heap_[child])) ++child;
    if (!before(heap_[child], item)) break;
    heap_[pos] = heap_[child];
    heapPos_[heap_[pos].cell] = pos;
    pos = child;
  }
  heap_[pos] = item;
  heapPos_[item.cell] = pos;
}

}  // namespace fieldstar
