// fieldstar: memoised steepest-descent basins of the potential field.
#include "fieldstar/basins.hpp"

#include <cmath>

namespace fieldstar {

namespace {
constexpr double kInvSqrt2 = 0.70710678118654752;
}  // namespace

BasinMap::BasinMap(const OccupancyGrid& grid, SearchWorkspace* workspace)
    : grid_(&grid), workspace_(workspace), width_(grid.width()) {}

void BasinMap::prepare() {
  const std::size_t n = grid_->cellCount();
  if (!records_) records_ = workspace_ != nullptr ? workspace_->basinRecords(n) : RecordsLease<BasinRecords>(new BasinRecords);
  records_->fit(n);
  width_ = grid_->width();
}

void BasinMap::reset(const PotentialField& field) {
  field_ = field;
  prepare();
  BasinRecords& r = *records_;
  if (++r.generation == 0) {  // wrapped after four billion resets: clear once
    std::fill(r.stamp.begin(), r.stamp.end(), 0u);
    r.generation = 1;
  }
  labelled_ = 0;
}

double BasinMap::potentialAt(std::uint32_t cell) const {
  return field_->potentialAtCell(int(cell % std::uint32_t(width_)), int(cell / std::uint32_t(width_)));
}

std::uint32_t BasinMap::downhill(std::uint32_t cell) const {
  const std::uint8_t* cells = grid_->cells().data();
  const int w = width_, h = grid_->height();
  const std::uint32_t uw = std::uint32_t(w);
  const int x = int(cell % uw), y = int(cell / uw);
  const double u = potentialAt(cell);
  std::uint32_t best = cell;
  double bestSlope = 0.0;  // only strictly lower neighbours count
  auto consider = [&](std::uint32_t n, double inverseLength) {
    const double slope = (u - potentialAt(n)) * inverseLength;
    if (slope > bestSlope) {
      bestSlope = slope;
      best = n;
    }
  };
  const bool left = x > 0 && !cells[cell - 1], right = x + 1 < w && !cells[cell + 1];
  const bool up = y > 0 && !cells[cell - uw], down = y + 1 < h && !cells[cell + uw];
  if (left) consider(cell - 1, 1.0);
  if (right) consider(cell + 1, 1.0);
  if (up) consider(cell - uw, 1.0);
  if (down) consider(cell + uw, 1.0);
  if (left && up && !cells[cell - uw - 1]) consider(cell - uw - 1, kInvSqrt2);
  if (right && up && !cells[cell - uw + 1]) consider(cell - uw + 1, kInvSqrt2);
  if (left && down && !cells[cell + uw - 1]) consider(cell + uw - 1, kInvSqrt2);
  if (right && down && !cells[cell + uw + 1]) consider(cell + uw + 1, kInvSqrt2);
  return best;
}

std::uint32_t BasinMap::sinkOf(std::uint32_t cell) {
  if (!field_ || !records_ || cell >= records_->sink.size() || grid_->cells()[cell] != 0) return kNone;
  BasinRecords& r = *records_;
  r.walk.clear();
  std::uint32_t c = cell;
  std::uint32_t sink = kNone;
  // Each step goes strictly down, so a walk never revisits a cell: at most cellCount() steps.
  for (std::size_t guard = 0; guard <= r.sink.size(); ++guard) {
    if (r.stamp[c] == r.generation) {
      sink = r.sink[c];
      break;
    }
    r.walk.push_back(c);
    const std::uint32_t next = downhill(c);
    if (next == c) {
      sink = c;
      break;
    }
    c = next;
  }
  for (std::uint32_t w : r.walk) {
    r.sink[w] = sink;
    r.stamp[w] = r.generation;
  }
  labelled_ += r.walk.size();
  return sink;
}

std::vector<Cell> BasinMap::descent(Cell from) {
  std::vector<Cell> out;
  if (!grid_->inBounds(from) || grid_->blocked(from) || !field_) return out;
  std::uint32_t c = index(from);
  for (std::size_t guard = 0; guard <= grid_->cellCount(); ++guard) {
    out.push_back(cellAt(c));
    const std::uint32_t next = downhill(c);
    if (next == c) break;
    c = next;
  }
  return out;
}

}  // namespace fieldstar
