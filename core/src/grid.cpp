// fieldstar: occupancy grid.
#include "fieldstar/grid.hpp"

#include "fieldstar/checked.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fieldstar {

OccupancyGrid::OccupancyGrid(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("grid size " + std::to_string(width) + "x" + std::to_string(height) + " is not positive");
  cells_.assign(std::size_t(width) * std::size_t(height), 0);
}

void OccupancyGrid::setBlocked(int x, int y, bool isBlocked) {
  if (inBounds(x, y)) cells_[index(x, y)] = isBlocked ? 1 : 0;
  ++revision_;
}

void OccupancyGrid::assign(const OccupancyGrid& other) {
  const std::uint64_t next = std::max(revision_, other.revision_) + 1;
  width_ = other.width_;
  height_ = other.height_;
  cells_ = other.cells_;
  revision_ = next;
}

void OccupancyGrid::fillRect(int x0, int y0, int x1, int y1, bool isBlocked) {
  ++revision_;
  if (x0 > x1) std::swap(x0, x1);
  if (y0 > y1) std::swap(y0, y1);
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, width_ - 1), y1 = std::min(y1, height_ - 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) cells_[index(x, y)] = isBlocked ? 1 : 0;
}

void OccupancyGrid::fillCircle(double cx, double cy, double radius, bool isBlocked) {
  ++revision_;
  if (!(radius >= 0.0) || !std::isfinite(cx) || !std::isfinite(cy) || !std::isfinite(radius)) return;
  // Bounding box clamped to the grid: a huge radius covers the whole grid, never an undefined cast.
  const int x0 = clampToInt(std::floor(cx - radius), 0, width_), x1 = clampToInt(std::ceil(cx + radius), -1, width_ - 1);
  const int y0 = clampToInt(std::floor(cy - radius), 0, height_), y1 = clampToInt(std::ceil(cy + radius), -1, height_ - 1);
  const double r2 = radius * radius;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r2) cells_[index(x, y)] = isBlocked ? 1 : 0;
}

void OccupancyGrid::fillSegment(const Vec2& a, const Vec2& b, double halfWidth, bool isBlocked) {
  ++revision_;
  const std::uint8_t value = isBlocked ? 1 : 0;
  forEachCellNearSegment(width_, height_, a, b, halfWidth, [&](int x, int y) { cells_[index(x, y)] = value; });
}

std::size_t OccupancyGrid::blockedCount() const { return std::size_t(std::count(cells_.begin(), cells_.end(), std::uint8_t(1))); }

bool OccupancyGrid::pointIsFree(const Vec2& p) const {
  if (!p.allFinite()) return false;
  return free(cellOf(p));
}

bool OccupancyGrid::segmentIsFree(const Vec2& a, const Vec2& b) const {
  if (!a.allFinite() || !b.allFinite()) return false;
  // Work in "u" coordinates where cell i covers [i, i+1]; test the closed cells the segment meets,
  // one column strip at a time.
  const double ua = a.x() + 0.5, va = a.y() + 0.5, ub = b.x() + 0.5, vb = b.y() + 0.5;
  const double ulo = std::min(ua, ub), uhi = std::max(ua, ub);
  if (ulo < 0.0 || uhi > double(width_) || std::min(va, vb) < 0.0 || std::max(va, vb) > double(height_)) return false;
  const double du = ub - ua, dv = vb - va;
  const int c0 = clampToInt(std::ceil(ulo)) - 1, c1 = clampToInt(std::floor(uhi));  // in [0, width] here
  for (int c = c0; c <= c1; ++c) {
    double vlo, vhi;
    if (du == 0.0) {
      vlo = std::min(va, vb), vhi = std::max(va, vb);
    } else {
      const double s0 = std::max(ulo, double(c)), s1 = std::min(uhi, double(c + 1));
      if (s0 > s1) continue;
      const double w0 = va + (s0 - ua) / du * dv, w1 = va + (s1 - ua) / du * dv;
      vlo = std::min(w0, w1), vhi = std::max(w0, w1);
    }
    const int r0 = clampToInt(std::ceil(vlo)) - 1, r1 = clampToInt(std::floor(vhi));
    for (int r = r0; r <= r1; ++r) {
      if (c < 0 || r < 0 || c >= width_ || r >= height_) continue;  // touching the outer edge only
      if (cells_[index(c, r)] != 0) return false;
    }
  }
  return true;
}

}  // namespace fieldstar
