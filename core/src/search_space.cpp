// fieldstar: the grid searches' per-map and per-search arrays (fieldstar/search_space.hpp).
#include "fieldstar/search_space.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace fieldstar {

// ---------------------------------------------------------------------------------------------
// SearchGraph

bool SearchGraph::current() const {
  return movesReady_ && width_ == grid_->width() && height_ == grid_->height() && revision_ == grid_->revision();
}

void SearchGraph::refresh() {
  if (current()) return;
  const bool bits = bitsReady_;
  width_ = grid_->width();
  height_ = grid_->height();
  revision_ = grid_->revision();
  buildMoves();
  bitsReady_ = false;
  if (bits) buildBits();
}

void SearchGraph::buildMoves() {
  // One byte per cell: the search loops then need no bounds checks and no corner tests.
  const std::size_t n = grid_->cellCount();
  moves_.assign(n, 0);
  const std::uint8_t* cells = grid_->cells().data();
  const std::size_t w = std::size_t(width_);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* row = cells + std::size_t(y) * w;
    const std::uint8_t* above = y > 0 ? row - w : nullptr;
    const std::uint8_t* below = y + 1 < height_ ? row + w : nullptr;
    std::uint8_t* out = moves_.data() + std::size_t(y) * w;
    for (int x = 0; x < width_; ++x) {
      if (row[x] != 0) continue;
      const bool hasW = x > 0, hasE = x + 1 < width_;
      const bool west = hasW && row[x - 1] == 0, east = hasE && row[x + 1] == 0;
      const bool north = above != nullptr && above[x] == 0, south = below != nullptr && below[x] == 0;
      std::uint8_t m = std::uint8_t(west | (east << 1) | (north << 2) | (south << 3));
      if (west && north && above[x - 1] == 0) m |= 1u << 4;
      if (east && north && above[x + 1] == 0) m |= 1u << 5;
      if (west && south && below[x - 1] == 0) m |= 1u << 6;
      if (east && south && below[x + 1] == 0) m |= 1u << 7;
      out[x] = m;
    }
  }
  movesReady_ = true;
}

void SearchGraph::buildBits() {
  if (bitsReady_ && current()) return;
  if (!current()) {
    refresh();
    if (bitsReady_) return;
  }
  // Padded coordinates: cell (x, y) is bit x + 1 of row y + 1; the border rows and columns stay
  // 0 (blocked), and each row has a guard word on both sides for the scans' neighbour reads.
  const std::size_t pw = std::size_t(width_) + 2, ph = std::size_t(height_) + 2;
  rowStride_ = (pw + 63) / 64 + 2;
  colStride_ = (ph + 63) / 64 + 2;
  rowBits_.assign(rowStride_ * ph, 0);
  colBits_.assign(colStride_ * pw, 0);
  const std::uint8_t* cells = grid_->cells().data();
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* in = cells + std::size_t(y) * std::size_t(width_);
    std::uint64_t* row = rowBits_.data() + std::size_t(y + 1) * rowStride_ + 1;
    const std::size_t py = std::size_t(y) + 1;
    for (int x = 0; x < width_; ++x) {
      if (in[x] != 0) continue;
      const std::size_t px = std::size_t(x) + 1;
      row[px >> 6] |= std::uint64_t(1) << (px & 63);
      colBits_[px * colStride_ + 1 + (py >> 6)] |= std::uint64_t(1) << (py & 63);
    }
  }
  bitsReady_ = true;
}

namespace {

/// True when bits lo..hi (inclusive, lo <= hi) of a bit row are all set.
inline bool allSet(const std::uint64_t* row, std::uint32_t lo, std::uint32_t hi) {
  const std::uint32_t wlo = lo >> 6, whi = hi >> 6;
  const std::uint64_t first = ~std::uint64_t(0) << (lo & 63);
  const std::uint64_t last = ~std::uint64_t(0) >> (63 - (hi & 63));
  if (wlo == whi) return (row[wlo] & first & last) == (first & last);
  if ((row[wlo] & first) != first) return false;
  for (std::uint32_t w = wlo + 1; w < whi; ++w)
    if (row[w] != ~std::uint64_t(0)) return false;
  return (row[whi] & last) == last;
}

/// floor(n / d) for d > 0, kept up to date while n grows by a fixed step (no division per row).
struct SteppedFloor {
  std::int64_t q, r;    // n = q d + r, 0 <= r < d
  std::int64_t d, sq, sr;  // the step = sq d + sr, 0 <= sr < d
  SteppedFloor(std::int64_t n, std::int64_t divisor, std::int64_t step) : d(divisor) {
    q = n / d, r = n % d;
    if (r < 0) r += d, --q;
    sq = step / d, sr = step % d;
    if (sr < 0) sr += d, --sq;
  }
  void advance() {
    q += sq;
    r += sr;
    if (r >= d) r -= d, ++q;
  }
};

/// The closed cells a segment between cell centres touches, walked row by row: (x0, y0) ->
/// (x1, y1) with 0 < y1 - y0 <= |x1 - x0|. In row j the segment spans y in [j - 1/2, j + 1/2]
/// (the first and last rows only half of it); scaled by D = 2 (y1 - y0), its x there runs
/// between X(2j - 1) and X(2j + 1) with X(Y2) = D x0 + (Y2 - 2 y0) dx, and it touches the columns
/// from ceil((Xlo - dy) / D) to floor((Xhi + dy) / D). `rows` is the padded bit rows (or columns).
bool walkRows(const std::uint64_t* rows, std::size_t stride, int x0, int y0, int x1, int y1) {
  const std::int64_t dx = x1 - x0, dy = y1 - y0, d = 2 * dy;
  const std::int64_t start = d * x0;
  // Floors of (X + dy) / D (upper column bound) and (X + dy - 1) / D (lower: the ceiling of
  // (X - dy) / D), at the half-row lines X(2j + 1), j = y0, y0 + 1, ...
  SteppedFloor hiAt(start + dx + dy, d, 2 * dx);
  SteppedFloor loAt(start + dx + dy - 1, d, 2 * dx);
  std::int64_t prevLo = x0, prevHi = x0;  // the start point's own column
  for (int j = y0; j <= y1; ++j) {
    std::int64_t nextLo, nextHi;  // the bounds from where the segment leaves row j
    if (j == y1) {
      nextLo = nextHi = x1;
    } else {
      nextLo = loAt.q, nextHi = hiAt.q;
      loAt.advance();
      hiAt.advance();
    }
    const std::int64_t lo = dx >= 0 ? prevLo : nextLo, hi = dx >= 0 ? nextHi : prevHi;
    if (!allSet(rows + std::size_t(j + 1) * stride, std::uint32_t(lo + 1), std::uint32_t(hi + 1))) return false;
    prevLo = nextLo, prevHi = nextHi;
  }
  return true;
}

}  // namespace

bool SearchGraph::lineOfSight(int x0, int y0, int x1, int y1) const {
  const int adx = std::abs(x1 - x0), ady = std::abs(y1 - y0);
  if (ady <= adx) {
    if (ady == 0) {
      const int lo = std::min(x0, x1), hi = std::max(x0, x1);
      return allSet(rowBits() + std::size_t(y0 + 1) * rowStride_, std::uint32_t(lo + 1), std::uint32_t(hi + 1));
    }
    return y0 < y1 ? walkRows(rowBits(), rowStride_, x0, y0, x1, y1) : walkRows(rowBits(), rowStride_, x1, y1, x0, y0);
  }
  // Steeper than 45 degrees: the same walk over the columns (the transposed grid).
  if (adx == 0) {
    const int lo = std::min(y0, y1), hi = std::max(y0, y1);
    return allSet(colBits() + std::size_t(x0 + 1) * colStride_, std::uint32_t(lo + 1), std::uint32_t(hi + 1));
  }
  return x0 < x1 ? walkRows(colBits(), colStride_, y0, x0, y1, x1) : walkRows(colBits(), colStride_, y1, x1, y0, x0);
}

// ---------------------------------------------------------------------------------------------
// Records

void SearchRecords::fit(std::size_t cells) {
  if (gs.size() == cells) return;
  gs.assign(cells, 0);  // stamp 0: untouched
  parent.resize(cells);
  heapPos.resize(cells);
  std::memset(parent.data(), 0, cells * sizeof(std::uint32_t));  // the page faults now, not in a query
  std::memset(heapPos.data(), 0, cells * sizeof(std::uint32_t));
  costG.clear();
  generation = 0;
  // The open list of a typical query stays far below the map's size; it grows when it must.
  heap.resize(std::max<std::size_t>(1024, std::min(cells / kHeapCellsPerItem, kMaxReservedHeap)));
}

void SearchRecords::fitCosted(std::size_t cells) {
  if (costG.size() == cells) return;
  costG.resize(cells);  // written before read
  std::memset(costG.data(), 0, cells * sizeof(std::uint64_t));
}

void BasinRecords::fit(std::size_t cells) {
  if (sink.size() == cells) return;
  sink.assign(cells, 0xffffffffu);
  stamp.assign(cells, 0);
  walk.clear();
  generation = 0;
}

// ---------------------------------------------------------------------------------------------
// SearchWorkspace

SearchGraph& SearchWorkspace::graph(const OccupancyGrid& grid, bool bits) {
  std::lock_guard<std::mutex> lock(mutex_);
  SearchGraph* g = nullptr;
  for (const auto& candidate : graphs_)
    if (&candidate->grid() == &grid) g = candidate.get();
  if (g == nullptr) {
    graphs_.push_back(std::make_unique<SearchGraph>(grid));
    g = graphs_.back().get();
  }
  g->refresh();
  if (bits) g->buildBits();
  return *g;
}

namespace {
template <class Records>
RecordsLease<Records> lend(std::vector<std::unique_ptr<Records>>& idle, std::mutex& mutex, SearchWorkspace* pool,
                           std::size_t cells) {
  std::unique_ptr<Records> r;
  {
    std::lock_guard<std::mutex> lock(mutex);
    // Records of the right size first (no allocation), else any (resized below).
    auto it = std::find_if(idle.begin(), idle.end(), [&](const auto& p) { return p->cells() == cells; });
    if (it == idle.end() && !idle.empty()) it = idle.begin();
    if (it != idle.end()) {
      r = std::move(*it);
      idle.erase(it);
    }
  }
  if (!r) r = std::make_unique<Records>();
  r->fit(cells);  // outside the lock: it may touch megabytes
  return RecordsLease<Records>(r.release(), RecordsReturn<Records>{pool});
}
}  // namespace

RecordsLease<SearchRecords> SearchWorkspace::searchRecords(std::size_t cells) {
  return lend(idleSearch_, mutex_, this, cells);
}

RecordsLease<BasinRecords> SearchWorkspace::basinRecords(std::size_t cells) {
  return lend(idleBasin_, mutex_, this, cells);
}

void SearchWorkspace::giveBack(SearchRecords* r) {
  std::unique_ptr<SearchRecords> owned(r);
  std::lock_guard<std::mutex> lock(mutex_);
  if (idleSearch_.size() < kMaxIdleSearch) idleSearch_.push_back(std::move(owned));
}

void SearchWorkspace::giveBack(BasinRecords* r) {
  std::unique_ptr<BasinRecords> owned(r);
  std::lock_guard<std::mutex> lock(mutex_);
  if (idleBasin_.size() < kMaxIdleBasin) idleBasin_.push_back(std::move(owned));
}

std::size_t SearchWorkspace::idleRecords() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return idleSearch_.size() + idleBasin_.size();
}

}  // namespace fieldstar
