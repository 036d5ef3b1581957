// fieldstar: GridSearch's inline parts shared by astar.cpp (A*, Lazy Theta*) and jps.cpp (Jump
// Point Search): the move table, the integer heuristics and the open list (a binary heap with
// decrease-key). Internal to the core.
#pragma once

#include "fieldstar/astar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

// The open list's operations must be inlined into the search loops, so that its pointer and
// size stay in registers: clang (the WebAssembly build) otherwise calls them out of line.
#if defined(__GNUC__) || defined(__clang__)
#define FIELDSTAR_HOT_INLINE inline __attribute__((always_inline))
#else
#define FIELDSTAR_HOT_INLINE inline
#endif

namespace fieldstar::search_detail {

constexpr std::uint64_t kStraight = GridSearch::kStraightCost;
constexpr std::uint64_t kDiagonal = GridSearch::kDiagonalCost;
constexpr std::uint16_t kStampMask = 0xffff;
// Generations run 1..kMaxGeneration; stamps are 2*generation and 2*generation+1 in 16 bits.
constexpr std::uint32_t kMaxGeneration = 0x7fff;

// Moves by bit: 0 west, 1 east, 2 north (y-1), 3 south (y+1), 4 north-west, 5 north-east,
// 6 south-west, 7 south-east. The first four are the 4-connected moves. The order is the order
// in which a node's neighbours are generated.
constexpr int kMoveDx[8] = {-1, 1, 0, 0, -1, 1, -1, 1};
constexpr int kMoveDy[8] = {0, 0, -1, 1, -1, -1, 1, 1};

inline std::uint64_t gOf(std::uint64_t gs) { return gs >> 16; }
inline std::uint16_t stampOf(std::uint64_t gs) { return std::uint16_t(gs & kStampMask); }
inline std::uint64_t packGs(std::uint64_t g, std::uint16_t stamp) { return (g << 16) | stamp; }
inline std::uint32_t tieOf(std::uint64_t h) {
  return h < std::numeric_limits<std::uint32_t>::max() ? std::uint32_t(h) : std::numeric_limits<std::uint32_t>::max();
}

/// The exact octile distance in cost units.
inline std::uint64_t octileCost(std::uint32_t dx, std::uint32_t dy) {
  const std::uint32_t lo = std::min(dx, dy), hi = std::max(dx, dy);
  return std::uint64_t(hi) * kStraight + std::uint64_t(lo) * (kDiagonal - kStraight);
}

/// Straight-line distance in cost units (Theta*'s edge cost), rounded. Converted through a
/// signed integer (the same value, far below 2^63): x86-64 has no unsigned conversion instruction.
inline std::uint64_t euclideanCost(int dx, int dy) {
  const double d = std::sqrt(double(dx) * dx + double(dy) * dy);
  return std::uint64_t(std::int64_t(d * double(kStraight) + 0.5));
}

}  // namespace fieldstar::search_detail

namespace fieldstar {

template <Heuristic H>
FIELDSTAR_HOT_INLINE std::uint64_t GridSearch::heuristicAt(int x, int y) const {
  using namespace search_detail;
  const std::uint32_t dx = std::uint32_t(std::abs(x - goalX_)), dy = std::uint32_t(std::abs(y - goalY_));
  std::uint64_t h;
  if constexpr (H == Heuristic::Octile) {
    h = octileCost(dx, dy);
  } else if constexpr (H == Heuristic::Manhattan) {
    h = std::uint64_t(dx + dy) * kStraight;
  } else {
    // Rounded down: never above the octile cost, so it stays consistent with the step costs.
    h = std::uint64_t(std::int64_t(std::sqrt(double(dx) * dx + double(dy) * dy) * double(kStraight)));
  }
  if (params_.heuristicWeight != 1.0) h = std::uint64_t(double(h) * params_.heuristicWeight);
  return h;
}

template <Heuristic H>
FIELDSTAR_HOT_INLINE double GridSearch::costedHeuristicAt(int x, int y) const {
  const double dx = double(std::abs(x - goalX_)), dy = double(std::abs(y - goalY_));
  double h;
  if constexpr (H == Heuristic::Octile) {
    h = std::max(dx, dy) + (1.41421356237309504880 - 1.0) * std::min(dx, dy);
  } else if constexpr (H == Heuristic::Manhattan) {
    h = dx + dy;
  } else {
    h = std::sqrt(dx * dx + dy * dy);
  }
  // Every move costs at least its length times the cheapest cell (both ends count half).
  return h * minCost_ * params_.heuristicWeight;
}

// a goes before b: smaller f, then smaller tie (= larger g). Written with & and | so that the
// compiler can make it branch-free (the heap's child choice is unpredictable).
FIELDSTAR_HOT_INLINE bool goesBefore(std::uint64_t fa, std::uint32_t ta, std::uint64_t fb, std::uint32_t tb) {
  return (fa < fb) | ((fa == fb) & (ta < tb));
}

// The open list: a binary heap with decrease-key (each node records its heap position). Made
// on the stack for one run() call so that the compiler keeps its pointer and size in registers;
// the size goes back to the GridSearch when it is destroyed.
/// Tells a sink that wants every expansion about the one at cell (cx, cy).
inline void reportExpansion(EventSink* sink, Algorithm tag, std::int64_t iteration, int cx, int cy) {
  Event e;
  e.type = EventType::NodeExpanded;
  e.algorithm = tag;
  e.iteration = iteration;
  e.at = Vec2(cx, cy);
  sink->onEvent(e);
}

struct GridSearch::OpenList {
  GridSearch& search;
  HeapItem* h;
  std::uint32_t size;
  std::uint32_t capacity;
  std::uint32_t* positions;

  explicit OpenList(GridSearch& s)
      : search(s),
        h(s.records_->heap.data()),
        size(s.heapSize_),
        capacity(std::uint32_t(s.records_->heap.size())),
        positions(s.records_->heapPos.data()) {}
  ~OpenList() { search.heapSize_ = size; }
  OpenList(const OpenList&) = delete;
  OpenList& operator=(const OpenList&) = delete;

  bool empty() const { return size == 0; }
  std::uint64_t fAt(std::uint32_t pos) const { return h[pos].f; }
  std::uint64_t topF() const { return h[0].f; }

  FIELDSTAR_HOT_INLINE void siftUp(std::uint32_t pos, std::uint64_t f, std::uint32_t tie, std::uint32_t node) {
    while (pos > 0) {
      const std::uint32_t parent = (pos - 1) >> 1;
      const HeapItem p = h[parent];
      if (!goesBefore(f, tie, p.f, p.tie)) break;
      h[pos] = p;
      positions[p.node] = pos;
      pos = parent;
    }
    h[pos].f = f;
    h[pos].tie = tie;
    h[pos].node = node;
    positions[node] = pos;
  }

  FIELDSTAR_HOT_INLINE void push(std::uint64_t f, std::uint32_t tie, std::uint32_t node) {
    if (size == capacity) grow();
    siftUp(size++, f, tie, node);
  }

  void grow() {
    // No duplicates: the heap never holds more items than there are cells.
    std::vector<HeapItem>& storage = search.records_->heap;
    storage.resize(std::max<std::size_t>(1024, std::size_t(capacity) * 2));
    h = storage.data();
    capacity = std::uint32_t(std::min<std::size_t>(storage.size(), std::numeric_limits<std::uint32_t>::max()));
  }

  /// Removes the best item and returns its node. Floyd's bottom-up pop: walk the hole down along
  /// the better child (one branch-free comparison a level), then sift the last item up.
  FIELDSTAR_HOT_INLINE std::uint32_t pop() {
    const std::uint32_t top = h[0].node;
    const HeapItem last = h[--size];
    const std::uint32_t n = size;
    if (n == 0) return top;
    std::uint32_t hole = 0;
    std::uint32_t child = 1;
    while (child + 1 < n) {
      child += goesBefore(h[child + 1].f, h[child + 1].tie, h[child].f, h[child].tie) ? 1u : 0u;
      const HeapItem c = h[child];
      h[hole] = c;
      positions[c.node] = hole;
      hole = child;
      child = 2 * hole + 1;
    }
    if (child < n) {
      const HeapItem c = h[child];
      h[hole] = c;
      positions[c.node] = hole;
      hole = child;
    }
    siftUp(hole, last.f, last.tie, last.node);
    return top;
  }
};

}  // namespace fieldstar
