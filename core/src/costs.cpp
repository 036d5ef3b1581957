// fieldstar: terrain and inflation costs (fieldstar/costs.hpp).
#include "fieldstar/costs.hpp"

#include "fieldstar/field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace fieldstar {

CostMap::CostMap(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("cost map size " + std::to_string(width) + "x" + std::to_string(height) + " must be positive");
  cost_.assign(std::size_t(width) * std::size_t(height), 1.0);
  raw_.assign(cost_.size(), std::uint16_t(kScale));
}

std::uint16_t quantizeCost(double cost) {
  if (!(cost >= CostMap::kMinCost && cost <= CostMap::kMaxCost))
    throw std::invalid_argument("cost " + std::to_string(cost) + " is outside [1, " + std::to_string(CostMap::kMaxCost) + "]");
  return std::uint16_t(std::lround(cost * double(CostMap::kScale)));
}

void CostMap::put(std::size_t i, double cost) {
  cost_[i] = cost;
  raw_[i] = cost == 0.0 ? 0 : quantizeCost(cost);
}

void CostMap::setCost(std::size_t i, double cost) {
  const std::uint16_t r = quantizeCost(cost);  // checks the range
  cost_.at(i) = cost;
  raw_[i] = r;
  ++revision_;
}

void CostMap::setWall(std::size_t i) {
  cost_.at(i) = 0.0;
  raw_[i] = 0;
  ++revision_;
}

void CostMap::fillRect(int x0, int y0, int x1, int y1, double cost) {
  const std::uint16_t r = quantizeCost(cost);
  const int xa = std::max(0, std::min(x0, x1)), xb = std::min(width_ - 1, std::max(x0, x1));
  const int ya = std::max(0, std::min(y0, y1)), yb = std::min(height_ - 1, std::max(y0, y1));
  for (int y = ya; y <= yb; ++y)
    for (int x = xa; x <= xb; ++x) cost_[index(x, y)] = cost, raw_[index(x, y)] = r;
  ++revision_;
}

void CostMap::fillSegment(const Vec2& a, const Vec2& b, double halfWidth, double cost) {
  const std::uint16_t r = quantizeCost(cost);
  forEachCellNearSegment(width_, height_, a, b, halfWidth, [&](int x, int y) {
    cost_[index(x, y)] = cost;
    raw_[index(x, y)] = r;
  });
  ++revision_;
}

double CostMap::minCost() const {
  if (minRevision_ != revision_) {
    double m = std::numeric_limits<double>::infinity();
    for (const double c : cost_)
      if (c != 0.0) m = std::min(m, c);
    minCost_ = std::isfinite(m) ? m : 1.0;
    minRevision_ = revision_;
  }
  return minCost_;
}

CostMap CostMap::fromGrey(int width, int height, const std::vector<std::uint16_t>& grey, unsigned maxval) {
  CostMap out(width, height);
  if (grey.size() != out.cellCount()) throw std::invalid_argument("grey image size does not match its dimensions");
  if (maxval == 0 || double(maxval) > kMaxCost * kScale)
    throw std::invalid_argument("maxval " + std::to_string(maxval) + " is outside [1, 65535]");
  for (std::size_t i = 0; i < grey.size(); ++i) {
    const unsigned v = grey[i];
    if (v > maxval) throw std::invalid_argument("value " + std::to_string(v) + " exceeds maxval " + std::to_string(maxval));
    // maxval / v exactly (rounded once, to double); a very dark grey of a 16-bit image saturates
    // at kMaxCost.
    out.put(i, v == 0 ? 0.0 : std::min(double(maxval) / double(v), kMaxCost));
  }
  ++out.revision_;
  return out;
}

double inflationCost(double d, const CostParams& params, double robotRadius) {
  if (!(d < params.inflationRadius)) return 1.0;
  const double c = 1.0 + (params.maxCost - 1.0) * std::exp(-params.costScaling * (d - robotRadius));
  return std::min(c, params.maxCost);
}

CostMap combineCosts(const CostMap* terrain, const OccupancyGrid& grid, const DistanceField* distance, const CostParams& params,
                     double robotRadius) {
  CostMap out = terrain != nullptr ? *terrain : CostMap(grid.width(), grid.height());
  if (out.width() != grid.width() || out.height() != grid.height())
    throw std::invalid_argument("cost map " + std::to_string(out.width()) + "x" + std::to_string(out.height()) +
                                " does not match the " + std::to_string(grid.width()) + "x" + std::to_string(grid.height()) +
                                " map");
  const bool inflate = params.inflationRadius > 0.0 && distance != nullptr;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      const std::size_t i = out.index(x, y);
      if (grid.blocked(x, y)) {
        out.setWall(i);
        continue;
      }
      if (out.wall(i)) out.setCost(i, 1.0);  // a wall of the terrain that the grid left free
      if (!inflate) continue;
      const double c = inflationCost(double(distance->rhoAt(x, y)), params, robotRadius);
      if (c > out.cost(i)) out.setCost(i, c);
    }
  return out;
}

void blockWalls(OccupancyGrid& grid, const CostMap& costs) {
  if (costs.width() != grid.width() || costs.height() != grid.height())
    throw std::invalid_argument("cost map " + std::to_string(costs.width()) + "x" + std::to_string(costs.height()) +
                                " does not match the " + std::to_string(grid.width()) + "x" + std::to_string(grid.height()) +
                                " map");
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      if (costs.wall(costs.index(x, y)) && !grid.blocked(x, y)) grid.setBlocked(x, y, true);
}

namespace {
double cellCost(const CostMap& costs, double px, double py) {
  const int x = int(std::floor(px + 0.5)), y = int(std::floor(py + 0.5));
  if (x < 0 || y < 0 || x >= costs.width() || y >= costs.height()) return 1.0;
  const std::size_t i = costs.index(x, y);
  return costs.wall(i) ? 1.0 : costs.cost(i);
}
}  // namespace

namespace {
// The cell edges (x = n + 0.5 on one axis) a segment crosses, as parameters t in (0, 1) in
// increasing order: e = first + k for k < count, walked up or down so that t grows.
struct EdgeCrossings {
  double from = 0.0, to = 0.0, first = 0.0;
  std::size_t count = 0, next = 0;
  bool descending = false;
  EdgeCrossings(double f, double t, double dim) : from(f), to(t) {
    if (from == to) return;
    // Only edges within the map matter: every cell beyond costs 1, so no cut is needed there.
    const double lo = std::max(std::min(from, to), -1.0), hi = std::min(std::max(from, to), dim + 1.0);
    first = std::floor(lo - 0.5) + 1.5;
    count = hi > first ? std::size_t(std::ceil(hi - first)) : 0;
    descending = to < from;
  }
  bool done() const { return next >= count; }
  double peek() const {
    const double e = first + double(descending ? count - 1 - next : next);
    return (e - from) / (to - from);
  }
};
}  // namespace

double segmentCost(const Vec2& a, const Vec2& b, const CostMap* costs) {
  const double len = (b - a).norm();
  if (!std::isfinite(len)) return 0.0;
  if (costs == nullptr || !(len > 0.0)) return len;
  // Pieces between the crossings of cell edges, each at the cost of the cell holding its
  // midpoint; the two axes' crossings merged in order, so no list is built. Bounded by the cells
  // the segment spans.
  EdgeCrossings xs(a.x(), b.x(), double(costs->width())), ys(a.y(), b.y(), double(costs->height()));
  double total = 0.0, t0 = 0.0;
  auto piece = [&](double t1) {
    if (t1 > t0) {
      const double tm = 0.5 * (t0 + t1);
      total += (t1 - t0) * len * cellCost(*costs, a.x() + tm * (b.x() - a.x()), a.y() + tm * (b.y() - a.y()));
    }
    t0 = std::max(t0, t1);
  };
  while (!xs.done() || !ys.done()) {
    EdgeCrossings& e = ys.done() || (!xs.done() && xs.peek() <= ys.peek()) ? xs : ys;
    piece(e.peek());
    ++e.next;
  }
  piece(1.0);
  return total;
}

double pathCost(const std::vector<Vec2>& path, const CostMap* costs) {
  double total = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) total += segmentCost(path[k], path[k + 1], costs);
  return total;
}

}  // namespace fieldstar
