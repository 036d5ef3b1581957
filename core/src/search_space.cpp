// fieldstar: the grid searches' per-map and per-search arrays (fieldstar/search_space.hpp).
#include "fieldstar/search_space.hpp"

#include "geometry.hpp"

#include <algorithm>
#include <cmath>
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
  const bool bits = bitsReady_, sight = sightReady_;
  width_ = grid_->width();
  height_ = grid_->height();
  revision_ = grid_->revision();
  buildMoves();
  bitsReady_ = sightReady_ = false;
  if (sight) buildSight();
  else if (bits) buildBits();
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
  rowStride_ = wordsPerLine(std::size_t(width_));
  colStride_ = wordsPerLine(std::size_t(height_));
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

double SearchGraph::bitsBytes(double width, double height) {
  auto words = [](double cells) { return std::floor((cells + 2 + 63) / 64) + 2; };  // wordsPerLine
  return double(sizeof(std::uint64_t)) * (words(width) * (height + 2) + words(height) * (width + 2));
}

void SearchGraph::buildSight() {
  buildBits();
  if (!sightReady_) buildSums();
}

void SearchGraph::buildSums() {
  const std::uint8_t* cells = grid_->cells().data();
  const std::size_t sw = std::size_t(width_) + 1;
  blockedSums_.assign(sw * (std::size_t(height_) + 1), 0);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* in = cells + std::size_t(y) * std::size_t(width_);
    const std::uint16_t* above = blockedSums_.data() + std::size_t(y) * sw;
    std::uint16_t* out = blockedSums_.data() + std::size_t(y + 1) * sw;
    std::uint16_t run = 0;
    for (int x = 0; x < width_; ++x) {
      run = std::uint16_t(run + (in[x] != 0));
      out[x + 1] = std::uint16_t(above[x + 1] + run);
    }
  }
  sightReady_ = true;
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

/// allSet for the short runs of a line-of-sight walk: up to 57 bits from one unaligned 64-bit
/// load (every row has a guard word after it), no loop and no word-boundary branch.
inline bool runSet(const std::uint64_t* row, std::uint32_t lo, std::uint32_t hi) {
  const std::uint32_t n = hi - lo + 1;
  if (n > 57) return allSet(row, lo, hi);
  std::uint64_t v;
  std::memcpy(&v, reinterpret_cast<const unsigned char*>(row) + (lo >> 3), sizeof v);
  const std::uint64_t mask = ~std::uint64_t(0) >> (64 - n);
  return ((v >> (lo & 7)) & mask) == mask;
}

/// floor((X + dy) / D) (walkRows' upper column bound) at the half-row lines X(2j + 1), j = y0,
/// y0 + 1, ...: q with remainder r; X grows by 2 dx = sq D + stepR from one line to the next.
struct HalfRowBound {
  std::int64_t q, r, sq, stepR, d;
  void advance() {
    q += sq;
    r += stepR;
    if (r >= d) r -= d, ++q;
  }
};

/// walkRows' rows in padded columns, for a segment toward higher x (Rightward) or lower x: in
/// each row from where the segment enters it to where it leaves; `rowCount` rows, then the last
/// row up to the end column `x1p`. The lower bound where it leaves is hi.q less one when hi.r is 0.
template <bool Rightward>
bool walkRowRuns(const std::uint64_t* row, std::size_t stride, HalfRowBound hi, std::int64_t x0p, std::int64_t x1p,
                 int rowCount) {
  std::int64_t entered = x0p;
  for (int k = 0; k < rowCount; ++k, row += stride) {
    const std::int64_t leaveLo = hi.q - (hi.r == 0), leaveHi = hi.q;
    hi.advance();
    if (!(Rightward ? runSet(row, std::uint32_t(entered), std::uint32_t(leaveHi))
                    : runSet(row, std::uint32_t(leaveLo), std::uint32_t(entered))))
      return false;
    entered = Rightward ? leaveLo : leaveHi;
  }
  return Rightward ? runSet(row, std::uint32_t(entered), std::uint32_t(x1p))
                   : runSet(row, std::uint32_t(x1p), std::uint32_t(entered));
}

/// The closed cells a segment between cell centres touches, walked row by row: (x0, y0) ->
/// (x1, y1) with 0 < y1 - y0 <= |x1 - x0|. In row j the segment spans y in [j - 1/2, j + 1/2]
/// (the first and last rows only half of it); scaled by D = 2 (y1 - y0), its x there runs
/// between X(2j - 1) and X(2j + 1) with X(Y2) = D x0 + (Y2 - 2 y0) dx, and it touches the columns
/// from ceil((Xlo - dy) / D) to floor((Xhi + dy) / D). `rows` is the padded bit rows (or columns).
bool walkRows(const std::uint64_t* rows, std::size_t stride, int x0, int y0, int x1, int y1) {
  const std::int32_t dx = x1 - x0, dy = y1 - y0;
  // The one division: dx = sq dy + sr with 0 <= sr < dy, so 2 dx = sq D + 2 sr.
  std::int32_t sq = dx / dy, sr = dx % dy;
  if (sr < 0) sr += dy, --sq;
  // At X(2 y0 + 1) = D x0 + dx the bound is x0 + q with dx + dy = (sq + 1) dy + sr = q D + r:
  // q = floor((sq + 1) / 2), r = sr plus dy when sq + 1 is odd. Padded columns: one more.
  const std::int64_t sq1 = std::int64_t(sq) + 1;
  const HalfRowBound hi{x0 + 1 + (sq1 >= 0 ? sq1 / 2 : -((1 - sq1) / 2)), (sq1 & 1) * std::int64_t(dy) + sr, sq,
                        2 * std::int64_t(sr), 2 * std::int64_t(dy)};
  const std::uint64_t* row = rows + std::size_t(y0 + 1) * stride;
  return dx >= 0 ? walkRowRuns<true>(row, stride, hi, x0 + 1, x1 + 1, dy)
                 : walkRowRuns<false>(row, stride, hi, x0 + 1, x1 + 1, dy);
}

}  // namespace

bool SearchGraph::boxFree(int x0, int y0, int x1, int y1) const {
  const std::size_t sw = std::size_t(width_) + 1;
  const std::size_t xa = std::size_t(std::min(x0, x1)), xb = std::size_t(std::max(x0, x1)) + 1;
  const std::uint16_t* top = blockedSums_.data() + std::size_t(std::min(y0, y1)) * sw;
  const std::uint16_t* bottom = blockedSums_.data() + (std::size_t(std::max(y0, y1)) + 1) * sw;
  return std::uint16_t(bottom[xb] - bottom[xa] - top[xb] + top[xa]) == 0;
}

bool SearchGraph::lineOfSight(int x0, int y0, int x1, int y1) const {
  const int adx = std::abs(x1 - x0), ady = std::abs(y1 - y0);
  // Every cell the segment touches lies in its ends' bounding box: a free box answers at once.
  if (sightReady_ && std::int64_t(adx + 1) * (ady + 1) < 0x10000 && boxFree(x0, y0, x1, y1)) return true;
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

namespace {

// Rounding room for the candidate cells: a cell at exactly the clearance is still looked at.
constexpr double kSlack = 1e-9;

/// The blocked cells among bits lo..hi of a padded bit row (1 = free), lowest first: calls
/// `f(position)` for each until it returns true; returns whether one did.
template <class F>
bool anyBlocked(const std::uint64_t* row, std::int64_t lo, std::int64_t hi, F&& f) {
  for (std::int64_t w = lo >> 6; w <= hi >> 6; ++w) {
    std::uint64_t blocked = ~row[w];
    if (w == lo >> 6) blocked &= ~std::uint64_t(0) << (lo & 63);
    if (w == hi >> 6) blocked &= ~std::uint64_t(0) >> (63 - (hi & 63));
    while (blocked != 0) {
      if (f(w * 64 + __builtin_ctzll(blocked))) return true;
      blocked &= blocked - 1;
    }
  }
  return false;
}

/// The segment's coordinate `u` over the part where its other coordinate `v` lies in [v0, v1]
/// (clamped to the segment), as [lo, hi].
void spanOver(double ua, double va, double ub, double vb, double v0, double v1, double& lo, double& hi) {
  if (std::abs(vb - va) < 1e-12) {
    lo = std::min(ua, ub), hi = std::max(ua, ub);
    return;
  }
  const double t0 = std::clamp((v0 - va) / (vb - va), 0.0, 1.0), t1 = std::clamp((v1 - va) / (vb - va), 0.0, 1.0);
  const double u0 = ua + t0 * (ub - ua), u1 = ua + t1 * (ub - ua);
  lo = std::min(u0, u1), hi = std::max(u0, u1);
}

}  // namespace

bool SearchGraph::segmentClear(const Vec2& a, const Vec2& b, double clearance) const {
  if (!a.allFinite() || !b.allFinite() || !(clearance >= 0.0) || !std::isfinite(clearance)) return false;
  const double w = width_, h = height_;
  if (std::min(a.x(), b.x()) < -0.5 || std::max(a.x(), b.x()) > w - 0.5 || std::min(a.y(), b.y()) < -0.5 ||
      std::max(a.y(), b.y()) > h - 0.5)
    return false;
  // Walk the lines of cells across the segment's shorter extent: rows when it is flatter than 45
  // degrees, else columns (the transposed bits). In coordinates (u along the line, v across).
  const bool flat = std::abs(b.y() - a.y()) <= std::abs(b.x() - a.x());
  const double ua = flat ? a.x() : a.y(), va = flat ? a.y() : a.x(), ub = flat ? b.x() : b.y(), vb = flat ? b.y() : b.x();
  const std::uint64_t* lines = flat ? rowBits() : colBits();
  const std::size_t stride = flat ? rowStride_ : colStride_;
  const std::int64_t uCount = flat ? width_ : height_, vCount = flat ? height_ : width_;
  // Outside cells (the padding ring) are obstacles only when a clearance is asked for.
  const std::int64_t ring = clearance > 0.0 ? 1 : 0;
  const double reach = clearance + 0.5 + kSlack;
  const std::int64_t v0 = std::max<std::int64_t>(-ring, std::int64_t(std::ceil(std::min(va, vb) - reach)));
  const std::int64_t v1 = std::min<std::int64_t>(vCount - 1 + ring, std::int64_t(std::floor(std::max(va, vb) + reach)));
  auto tooClose = [&](std::int64_t u, std::int64_t v) {
    const int cx = int(flat ? u : v), cy = int(flat ? v : u);
    return clearance > 0.0 ? geometry::segmentToSquare(a, b, cx, cy) < clearance : geometry::segmentMeetsSquare(a, b, cx, cy);
  };
  for (std::int64_t v = v0; v <= v1; ++v) {
    double lo, hi;
    spanOver(ua, va, ub, vb, double(v) - reach, double(v) + reach, lo, hi);
    const std::int64_t u0 = std::max<std::int64_t>(-ring, std::int64_t(std::ceil(lo - reach)));
    const std::int64_t u1 = std::min<std::int64_t>(uCount - 1 + ring, std::int64_t(std::floor(hi + reach)));
    if (u0 > u1) continue;
    const std::uint64_t* line = lines + std::size_t(v + 1) * stride;
    if (anyBlocked(line, u0 + 1, u1 + 1, [&](std::int64_t bit) { return tooClose(bit - 1, v); })) return false;
  }
  return true;
}

double SearchGraph::pointClearance(const Vec2& p, double limit) const {
  if (!p.allFinite() || !grid_->pointIsFree(p)) return 0.0;
  double best =
      std::min(limit, std::min({p.x() + 0.5, double(width_) - 0.5 - p.x(), p.y() + 0.5, double(height_) - 0.5 - p.y()}));
  const double reach = best + 0.5 + kSlack;
  const std::int64_t y0 = std::max<std::int64_t>(0, std::int64_t(std::ceil(p.y() - reach)));
  const std::int64_t y1 = std::min<std::int64_t>(height_ - 1, std::int64_t(std::floor(p.y() + reach)));
  const std::int64_t x0 = std::max<std::int64_t>(0, std::int64_t(std::ceil(p.x() - reach)));
  const std::int64_t x1 = std::min<std::int64_t>(width_ - 1, std::int64_t(std::floor(p.x() + reach)));
  for (std::int64_t y = y0; y <= y1 && x0 <= x1; ++y)
    anyBlocked(rowBits() + std::size_t(y + 1) * rowStride_, x0 + 1, x1 + 1, [&](std::int64_t bit) {
      best = std::min(best, geometry::pointToSquare(p, int(bit - 1), int(y)));
      return false;
    });
  return best;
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

namespace {
void build(SearchGraph& g, GraphParts parts) {
  g.refresh();
  if (parts == GraphParts::Sight) g.buildSight();
  else if (parts == GraphParts::Bits) g.buildBits();
}
}  // namespace

SearchGraph& SearchWorkspace::graph(const OccupancyGrid& grid, GraphParts parts) {
  std::lock_guard<std::mutex> lock(mutex_);
  SearchGraph* g = nullptr;
  for (const auto& candidate : graphs_)
    if (&candidate->grid() == &grid) g = candidate.get();
  if (g == nullptr) {
    graphs_.push_back(std::make_unique<SearchGraph>(grid));
    g = graphs_.back().get();
  }
  build(*g, parts);
  return *g;
}

SearchGraph* graphFor(const OccupancyGrid& grid, SearchWorkspace* workspace, GraphParts parts,
                      std::unique_ptr<SearchGraph>& own) {
  if (workspace != nullptr) return &workspace->graph(grid, parts);
  if (!own || &own->grid() != &grid) own = std::make_unique<SearchGraph>(grid);
  build(*own, parts);
  return own.get();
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

RecordsLease<SearchRecords> SearchWorkspace::searchRecords(std::size_t cells) { return lend(idleSearch_, mutex_, this, cells); }

RecordsLease<BasinRecords> SearchWorkspace::basinRecords(std::size_t cells) { return lend(idleBasin_, mutex_, this, cells); }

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
