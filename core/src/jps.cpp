// fieldstar: Jump Point Search inside GridSearch (Harabor & Grastien 2011, with the
// no-corner-cutting rules of their 2012 JPS+ paper and the block-based jumps of their 2014
// "Improving Jump Point Search"). See fieldstar/jps.hpp for the planner.
//
// A jump scans 64 cells at a time: the free cells are bits (1 = free) in padded rows, so one
// word of the scanned row and one of each neighbouring row tell where the run hits a wall and
// where a neighbour row opens up past a blocked cell (a forced neighbour). Vertical jumps scan a
// transposed copy. A diagonal run stops at the first cell from which one of its two straight
// scans finds a jump point; that cell is the diagonal's jump point.
#include "fieldstar/jps.hpp"

#include "fieldstar/debug_draw.hpp"

#include "grid_search_impl.hpp"

#include <cstring>

namespace fieldstar {

using namespace search_detail;

namespace {

// The bit of move (sx, sy) in the move byte (grid_search_impl.hpp: W E N S NW NE SW SE).
constexpr std::uint32_t moveBit(int sx, int sy) {
  return sy == 0 ? (sx < 0 ? 1u : 2u) : sx == 0 ? (sy < 0 ? 4u : 8u) : sy < 0 ? (sx < 0 ? 16u : 32u) : (sx < 0 ? 64u : 128u);
}

inline bool bitAt(const std::uint64_t* row, std::uint32_t p) { return (row[p >> 6] >> (p & 63)) & 1u; }

/// 64 cells of a bit row from byte `byte` on (unaligned; bit j = cell 8 * byte + j).
inline std::uint64_t load64(const std::uint64_t* row, std::ptrdiff_t byte) {
  std::uint64_t v;
  std::memcpy(&v, reinterpret_cast<const unsigned char*>(row) + byte, sizeof v);
  return v;
}

/// Scans a padded bit row from position p toward higher positions. Returns the distance to the
/// first jump point (a free cell whose neighbour row, on either side, is free there and blocked
/// one step back), or 0 when a blocked cell comes first. `row` points at the scanned row's first
/// word; the rows before and after are `stride` words away, and every row has one guard word on
/// each side. Each step reads 64 cells from a byte address and moves on 56, so the cell one step
/// back is always in the same word. The padding column is blocked, so the scan ends in the row.
inline std::uint32_t scanUp(const std::uint64_t* row, std::size_t stride, std::uint32_t p) {
  const std::uint64_t* above = row - stride;
  const std::uint64_t* below = row + stride;
  std::ptrdiff_t byte = std::ptrdiff_t(p >> 3);
  std::uint64_t keep = (~std::uint64_t(0) << (p & 7)) << 1;  // the positions after p
  for (;;) {
    const std::uint64_t c = load64(row, byte), u = load64(above, byte), d = load64(below, byte);
    const std::uint64_t stop = ((u & ~(u << 1)) | (d & ~(d << 1)) | ~c) & keep;
    if (stop != 0) {
      const int j = __builtin_ctzll(stop);
      return (c >> j) & 1u ? std::uint32_t(byte * 8 + j) - p : 0;
    }
    keep = ~std::uint64_t(0) << 8;
    byte += 7;
  }
}

/// The same toward lower positions.
inline std::uint32_t scanDown(const std::uint64_t* row, std::size_t stride, std::uint32_t p) {
  const std::uint64_t* above = row - stride;
  const std::uint64_t* below = row + stride;
  std::ptrdiff_t byte = std::ptrdiff_t(p >> 3) - 7;
  std::uint64_t keep = (std::uint64_t(1) << ((p & 7) + 56)) - 1;  // the positions before p
  for (;;) {
    const std::uint64_t c = load64(row, byte), u = load64(above, byte), d = load64(below, byte);
    const std::uint64_t stop = ((u & ~(u >> 1)) | (d & ~(d >> 1)) | ~c) & keep;
    if (stop != 0) {
      const int j = 63 - __builtin_clzll(stop);
      return (c >> j) & 1u ? p - std::uint32_t(byte * 8 + j) : 0;
    }
    keep = (std::uint64_t(1) << 56) - 1;
    byte -= 7;
  }
}

/// Free cells from p (exclusive) toward higher or lower positions before the first blocked one.
inline std::uint32_t freeRun(const std::uint64_t* row, std::uint32_t p, bool up) {
  std::uint32_t word = p >> 6;
  if (up) {
    std::uint64_t blocked = ~row[word] & ((~std::uint64_t(0) << (p & 63)) << 1);
    while (blocked == 0) blocked = ~row[++word];
    return (word << 6) + std::uint32_t(__builtin_ctzll(blocked)) - p - 1;
  }
  std::uint64_t blocked = ~row[word] & ((std::uint64_t(1) << (p & 63)) - 1);
  while (blocked == 0) blocked = ~row[--word];
  return p - ((word << 6) + 63u - std::uint32_t(__builtin_clzll(blocked))) - 1;
}

/// The bit rows and columns and the move bytes, with the jumps in each direction.
struct JumpView {
  const std::uint64_t* rows;  ///< row y + 1 starts at rows + (y + 1) * rowStride
  const std::uint64_t* cols;  ///< column x + 1 starts at cols + (x + 1) * colStride
  std::size_t rowStride, colStride;
  const std::uint8_t* moves;
  std::uint32_t width;

  /// Straight jump from (x, y): the distance to its jump point, or 0.
  template <int SX, int SY>
  std::uint32_t straight(int x, int y) const {
    if constexpr (SY == 0) {
      const std::uint64_t* row = rows + std::size_t(y + 1) * rowStride;
      return SX > 0 ? scanUp(row, rowStride, std::uint32_t(x + 1)) : scanDown(row, rowStride, std::uint32_t(x + 1));
    } else {
      const std::uint64_t* col = cols + std::size_t(x + 1) * colStride;
      return SY > 0 ? scanUp(col, colStride, std::uint32_t(y + 1)) : scanDown(col, colStride, std::uint32_t(y + 1));
    }
  }

  /// Diagonal jump: steps while the move is legal (bounded by the grid: the border has no legal
  /// move out); stops at the first cell from which a straight scan finds a jump point.
  template <int SX, int SY>
  std::uint32_t diagonal(int x, int y) const {
    constexpr std::uint32_t bit = moveBit(SX, SY);
    const std::uint8_t* m = moves + std::size_t(y) * width + std::size_t(x);
    const std::ptrdiff_t moveStep = SY * std::ptrdiff_t(width) + SX;
    const std::uint64_t* row = rows + std::size_t(y + 1) * rowStride;
    const std::uint64_t* col = cols + std::size_t(x + 1) * colStride;
    std::uint32_t px = std::uint32_t(x + 1), py = std::uint32_t(y + 1);
    for (std::uint32_t k = 1;; ++k) {
      if ((*m & bit) == 0) return 0;
      m += moveStep;
      row += SY * std::ptrdiff_t(rowStride);
      col += SX * std::ptrdiff_t(colStride);
      px += std::uint32_t(SX);
      py += std::uint32_t(SY);
      if ((SX > 0 ? scanUp(row, rowStride, px) : scanDown(row, rowStride, px)) != 0) return k;
      if ((SY > 0 ? scanUp(col, colStride, py) : scanDown(col, colStride, py)) != 0) return k;
    }
  }

  /// The jump from (x, y) in move direction d: the distance to its jump point, or 0. One
  /// instantiation per direction: no direction tests inside the runs.
  std::uint32_t jump(int d, int x, int y) const {
    switch (d) {
      case 0: return straight<-1, 0>(x, y);
      case 1: return straight<1, 0>(x, y);
      case 2: return straight<0, -1>(x, y);
      case 3: return straight<0, 1>(x, y);
      case 4: return diagonal<-1, -1>(x, y);
      case 5: return diagonal<1, -1>(x, y);
      case 6: return diagonal<-1, 1>(x, y);
      default: return diagonal<1, 1>(x, y);
    }
  }

  bool freeAt(int x, int y) const { return bitAt(rows + std::size_t(y + 1) * rowStride, std::uint32_t(x + 1)); }

  /// Successor directions of (cx, cy) reached from (px, py): the natural ones of the travel
  /// direction and the forced ones (a neighbour that opens past a blocked cell behind), then
  /// only the legal moves. Every direction from the start (`fromStart`).
  std::uint32_t successorDirections(int cx, int cy, int px, int py, bool fromStart) const {
    std::uint32_t dirs = 0xffu;
    if (!fromStart) {
      const int tx = (cx > px) - (cx < px), ty = (cy > py) - (cy < py);
      if (tx != 0 && ty != 0) {
        dirs = moveBit(tx, 0) | moveBit(0, ty) | moveBit(tx, ty);
      } else if (ty == 0) {
        dirs = moveBit(tx, 0);
        if (freeAt(cx, cy - 1) && !freeAt(cx - tx, cy - 1)) dirs |= moveBit(0, -1) | moveBit(tx, -1);
        if (freeAt(cx, cy + 1) && !freeAt(cx - tx, cy + 1)) dirs |= moveBit(0, 1) | moveBit(tx, 1);
      } else {
        dirs = moveBit(0, ty);
        if (freeAt(cx - 1, cy) && !freeAt(cx - 1, cy - ty)) dirs |= moveBit(-1, 0) | moveBit(-1, ty);
        if (freeAt(cx + 1, cy) && !freeAt(cx + 1, cy - ty)) dirs |= moveBit(1, 0) | moveBit(1, ty);
      }
    }
    return dirs & moves[std::size_t(cy) * width + std::size_t(cx)];
  }

  /// The goal (gx, gy) seen from (x, y) along a diagonal run then a straight one (the
  /// octile-shortest way there).
  bool goalInSight(int x, int y, int gx, int gy) const {
    const int dx = gx - x, dy = gy - y;
    const int sx = (dx > 0) - (dx < 0), sy = (dy > 0) - (dy < 0);
    const int diagonal = std::min(std::abs(dx), std::abs(dy));
    const std::uint32_t bit = moveBit(sx, sy);
    for (int i = 0; i < diagonal; ++i) {
      if ((moves[std::size_t(y) * width + std::size_t(x)] & bit) == 0) return false;
      x += sx;
      y += sy;
    }
    if (x != gx)
      return freeRun(rows + std::size_t(y + 1) * rowStride, std::uint32_t(x + 1), sx > 0) >= std::uint32_t(std::abs(gx - x));
    if (y != gy)
      return freeRun(cols + std::size_t(x + 1) * colStride, std::uint32_t(y + 1), sy > 0) >= std::uint32_t(std::abs(gy - y));
    return true;
  }
};

/// JPS's arrays, as raw pointers taken once per run() call.
struct JumpRecords {
  std::uint64_t* gs;
  std::uint32_t* parents;
  std::uint32_t* heapPos;
  std::uint16_t opened, closed;
};

/// Jumps from the expanded cell (cx, cy) in each direction of `dirs` and relaxes the jump points
/// found. `heuristic(x, y)` is the octile h [cost units].
template <class Open, class HeuristicAt>
FIELDSTAR_HOT_INLINE void relaxJumps(const JumpView& view, const JumpRecords& r, Open& open, std::uint32_t cur, int cx, int cy,
                                     std::uint64_t gcur, std::uint32_t dirs, const HeuristicAt& heuristic) {
  while (dirs != 0) {
    const int d = __builtin_ctz(dirs);
    dirs &= dirs - 1;
    const std::uint32_t k = view.jump(d, cx, cy);
    if (k == 0) continue;
    const int jx = cx + int(k) * kMoveDx[d], jy = cy + int(k) * kMoveDy[d];
    const std::uint32_t nb = std::uint32_t(jy) * view.width + std::uint32_t(jx);
    const std::uint64_t word = r.gs[nb];
    const std::uint16_t st = stampOf(word);
    if (st == r.closed) continue;
    const std::uint64_t gNew = gcur + std::uint64_t(k) * (d < 4 ? kStraight : kDiagonal);
    if (st == r.opened) {
      const std::uint64_t gOld = gOf(word);
      if (gNew >= gOld) continue;
      r.gs[nb] = packGs(gNew, r.opened);
      r.parents[nb] = cur;
      const std::uint64_t hw = open.fAt(r.heapPos[nb]) - gOld;
      open.siftUp(r.heapPos[nb], gNew + hw, tieOf(hw), nb);
    } else {
      const std::uint64_t hw = heuristic(jx, jy);
      r.gs[nb] = packGs(gNew, r.opened);
      r.parents[nb] = cur;
      open.push(gNew + hw, tieOf(hw), nb);
    }
  }
}

}  // namespace

template <bool Report>
Status GridSearch::runJumpPoint(std::int64_t budget, EventSink* sink, Algorithm tag, ExpansionTest* stopAt) {
  const std::uint32_t w = std::uint32_t(width_);
  const JumpRecords r{records_->gs.data(), records_->parent.data(), records_->heapPos.data(), openStamp(), closedStamp()};
  const JumpView view{graph_->rowBits(), graph_->colBits(), graph_->rowStride(), graph_->colStride(), graph_->moves(), w};
  const std::int64_t maxExpansions = params_.maxExpansions;
  auto heuristic = [this](int x, int y) { return heuristicAt<Heuristic::Octile>(x, y); };
  OpenList open(*this);
  for (std::int64_t done = 0; done < budget; ++done) {
    if (open.empty()) return Status::NoPath;
    lastF_ = open.topF();
    const std::uint32_t cur = open.pop();
    if (cur == goalCell_) {  // only if a jump landed on the goal before it was in sight
      found_ = true;
      return Status::Reached;
    }
    const std::uint64_t gcur = gOf(r.gs[cur]);
    r.gs[cur] = packGs(gcur, r.closed);
    ++expansions_;
    jumpTrail_.push_back(cur);
    const int cy = int(cur / w), cx = int(cur - std::uint32_t(cy) * w);
    if constexpr (Report) reportExpansion(sink, tag, expansions_, cx, cy);
    if (stopAt != nullptr && stopAt->stopAt(cur)) {
      found_ = true;
      reachedCell_ = cur;
      return Status::Reached;
    }
    const std::uint32_t parent = r.parents[cur];
    const int py = int(parent / w), px = int(parent - std::uint32_t(py) * w);
    const std::uint32_t dirs = view.successorDirections(cx, cy, px, py, parent == cur);
    // The goal in a successor direction and in sight: the run to it is an octile-shortest path
    // from here, and its cost is exactly the f of this node, the smallest on the open list.
    const int dx = goalX_ - cx, dy = goalY_ - cy;
    if ((dirs & moveBit((dx > 0) - (dx < 0), (dy > 0) - (dy < 0))) != 0 && view.goalInSight(cx, cy, goalX_, goalY_)) {
      r.gs[goalCell_] = packGs(gcur + octileCost(std::uint32_t(std::abs(dx)), std::uint32_t(std::abs(dy))), r.opened);
      r.parents[goalCell_] = cur;
      found_ = true;
      return Status::Reached;
    }
    relaxJumps(view, r, open, cur, cx, cy, gcur, dirs, heuristic);
    if (expansions_ >= maxExpansions) return Status::IterationLimit;
    if (stopAt != nullptr && stopAt->pause()) return Status::Running;
  }
  return Status::Running;
}

Status GridSearch::runJumpPointSearch(std::int64_t budget, EventSink* sink, Algorithm tag, ExpansionTest* stopAt) {
  return sink != nullptr && sink->wantsHighVolume() ? runJumpPoint<true>(budget, sink, tag, stopAt)
                                                    : runJumpPoint<false>(budget, sink, tag, stopAt);
}

// ---------------------------------------------------------------------------------------------
// JpsPlanner

JpsPlanner::JpsPlanner(const OccupancyGrid& grid, const AStarParams& params, SearchWorkspace* workspace)
    : AStarPlanner(grid, params, Algorithm::Jps, SearchKind::JumpPoint, workspace) {}

void JpsPlanner::debugDraw(DebugDraw& draw) const {
  Planner::debugDraw(draw);
  // The most recent jump points only: a frame draws at most this many.
  constexpr std::size_t kMaxDrawn = 20000;
  const std::vector<std::uint32_t>& trail = search().expandedJumpPoints();
  const std::uint32_t w = std::uint32_t(grid().width());
  for (std::size_t i = trail.size() > kMaxDrawn ? trail.size() - kMaxDrawn : 0; i < trail.size(); ++i)
    draw.point(Vec2(double(trail[i] % w), double(trail[i] / w)), 0.3f, palette::jumpPoint);
  if (result().status == Status::Reached)
    for (const Cell& c : jumpPoints()) draw.point(centreOf(c), 0.6f, palette::jumpPoint);
}

}  // namespace fieldstar
