// fieldstar demo: the field heat map.
#include "field_image.hpp"

#include "timing.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace fieldstar::app {

namespace {
constexpr Color kFreeNoField{232, 232, 226, 255};
}  // namespace

FieldImage::FieldImage() : lut_(viridisTable()) {}

void FieldImage::compute(const World& world, const FieldParams& params, const Vec2& goal, FieldLayer layer,
                         const CostMap* planning, bool showCost, const CostMap* terrain) {
  const auto t0 = Clock::now();
  const OccupancyGrid& grid = world.grid();
  width_ = grid.width();
  height_ = grid.height();
  layer_ = layer;
  const std::size_t n = grid.cellCount();
  base_.resize(n * 4);
  if (searched_.size() != n) {  // a new map: no search area yet; the same map keeps it
    searched_.assign(n, 0);
    searchedCount_ = 0;
  }
  showsCost_ = showCost;
  if (showsCost_) {
    const CostMap uniform = planning == nullptr ? CostMap(grid.width(), grid.height()) : CostMap();
    computeCost(grid, planning != nullptr ? *planning : uniform);
    recompose();
    computeMs_ = msSince(t0);
    return;
  }
  const float hi = potentials(world, params, goal, planning);
  const auto [logLo, logTop] = logRange(grid, hi);
  colour(grid, logLo, logTop);
  if (terrain != nullptr && terrain->cellCount() == n) tintTerrain(grid, *terrain);
  recompose();
  computeMs_ = msSince(t0);
}

float FieldImage::potentials(const World& world, const FieldParams& params, const Vec2& goal, const CostMap* planning) {
  // The potential of every free cell (blocked: -1).
  const OccupancyGrid& grid = world.grid();
  const DistanceField& dist = world.distance();
  scratch_.resize(grid.cellCount());
  const auto& cells = grid.cells();
  const PotentialField field = PotentialField(dist, params, goal).withCosts(planning);
  float hi = 0.0f;
  if (layer_ != FieldLayer::None) {
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        const std::size_t i = grid.index(x, y);
        if (cells[i] != 0) {
          scratch_[i] = -1.0f;
          continue;
        }
        double u = 0.0;
        if (layer_ != FieldLayer::Repulsive) u += field.attractivePotential(Vec2(double(x), double(y)));
        if (layer_ != FieldLayer::Attractive) u += field.repulsiveForRho(dist.rhoAt(x, y));
        if (layer_ == FieldLayer::Total) u += field.costPotentialAtCell(x, y);  // 0 without costs
        const float uf = float(u);
        scratch_[i] = uf;
        if (uf > hi) hi = uf;
      }
    }
  }
  return hi > 0.0f ? hi : 1.0f;
}

std::pair<float, float> FieldImage::logRange(const OccupancyGrid& grid, float hi) {
  // Log scale. The colour range spans the 1st to the 99.5th percentile of log(U) over the free
  // cells with U > 0 (from a histogram), so neither the goal's zero nor the steep walls next to
  // obstacles flatten the rest of the map into one colour; values outside are clamped, U = 0
  // (beyond the repulsive influence distance) gets the lowest colour.
  const auto& cells = grid.cells();
  const std::size_t n = grid.cellCount();
  const float logHi = std::log(hi), logFloor = logHi - float(std::log(1e7));
  constexpr int bins = 2048;
  std::array<std::uint32_t, bins> hist{};
  std::size_t counted = 0;
  const float toBin = float(bins - 1) / (logHi - logFloor);
  if (layer_ != FieldLayer::None) {
    for (std::size_t i = 0; i < n; ++i) {
      const float u = scratch_[i];
      if (cells[i] != 0) continue;
      if (!(u > 0.0f)) {
        scratch_[i] = -std::numeric_limits<float>::infinity();
        continue;
      }
      const float l = std::max(std::log(u), logFloor);
      scratch_[i] = l;
      ++hist[std::size_t(std::clamp(int((l - logFloor) * toBin), 0, bins - 1))];
      ++counted;
    }
  }
  auto quantile = [&](double q) {
    const std::size_t want = std::size_t(q * double(counted));
    std::size_t seen = 0;
    for (int b = 0; b < bins; ++b) {
      seen += hist[std::size_t(b)];
      if (seen > want) return logFloor + float(b) / toBin;
    }
    return logHi;
  };
  float logLo = counted > 0 ? quantile(0.01) : logFloor;
  float logTop = counted > 0 ? quantile(0.995) : logHi;
  if (!(logTop > logLo + 1e-3f)) {
    logLo = std::min(logLo, logHi - 1.0f);
    logTop = logHi;
  }
  lo_ = std::exp(double(logLo));
  hi_ = std::exp(double(logTop));
  return {logLo, logTop};
}

void FieldImage::colour(const OccupancyGrid& grid, float logLo, float logTop) {
  // Colours through the colour map.
  const auto& cells = grid.cells();
  const std::size_t n = grid.cellCount();
  const auto& lut = lut_;
  const float invRange = 255.0f / (logTop - logLo);
  const Color obstacle = palette::obstacle;
  std::uint8_t* out = base_.data();
  for (std::size_t i = 0; i < n; ++i, out += 4) {
    Color c;
    if (cells[i] != 0) {
      c = obstacle;
    } else if (layer_ == FieldLayer::None) {
      c = kFreeNoField;
    } else {
      const float t = (scratch_[i] - logLo) * invRange;  // -inf for U = 0
      c = lut[std::size_t(t <= 0.0f ? 0 : t >= 255.0f ? 255 : int(t))];
    }
    out[0] = c.r;
    out[1] = c.g;
    out[2] = c.b;
    out[3] = 255;
  }
}

void FieldImage::computeCost(const OccupancyGrid& grid, const CostMap& costs) {
  // Log scale from cost 1 (the lowest colour) to the largest cost of a free cell.
  const auto& cells = grid.cells();
  const std::size_t n = grid.cellCount();
  double top = CostMap::kMinCost;
  for (std::size_t i = 0; i < n; ++i)
    if (cells[i] == 0 && !costs.wall(i)) top = std::max(top, costs.cost(i));
  lo_ = CostMap::kMinCost;
  hi_ = top;
  const double scale = top > CostMap::kMinCost ? 255.0 / std::log(top) : 0.0;
  std::uint8_t* out = base_.data();
  for (std::size_t i = 0; i < n; ++i, out += 4) {
    Color c = palette::obstacle;
    if (cells[i] == 0) {
      const double cost = costs.wall(i) ? CostMap::kMinCost : costs.cost(i);
      c = lut_[std::size_t(std::clamp(int(std::lround(std::log(cost) * scale)), 0, 255))];
    }
    out[0] = c.r;
    out[1] = c.g;
    out[2] = c.b;
    out[3] = 255;
  }
}

void FieldImage::tintTerrain(const OccupancyGrid& grid, const CostMap& terrain) {
  for (std::size_t i = 0; i < terrain.cellCount(); ++i) {
    if (grid.cells()[i] != 0 || terrain.raw(i) <= CostMap::kScale) continue;  // obstacles and cost 1 stay
    std::uint8_t* p = base_.data() + i * 4;
    const Color c = tintForTerrain(Color{p[0], p[1], p[2], p[3]}, terrain.cost(i));
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }
}

void FieldImage::clearSearch() {
  if (display_.empty()) return;
  if (searchedCount_ > 0) {
    std::memcpy(display_.data(), base_.data(), base_.size());
    std::fill(searched_.begin(), searched_.end(), std::uint8_t(0));
    fullDirty_ = true;
  }
  searchedCount_ = 0;
}

void FieldImage::recompose() {
  display_ = base_;
  if (showSearch_ && searchedCount_ > 0)
    for (std::size_t i = 0; i < searched_.size(); ++i)
      if (searched_[i] != 0) blend(i);
  dirtyY0_ = 1 << 30;
  dirtyY1_ = -1;
  fullDirty_ = true;
}

void FieldImage::setShowSearch(bool show) {
  if (show == showSearch_) return;
  showSearch_ = show;
  if (!display_.empty()) recompose();
}

void FieldImage::markSearched(Cell c) {
  if (c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_) return;
  const std::size_t i = std::size_t(c.y) * std::size_t(width_) + std::size_t(c.x);
  if (searched_[i] != 0) return;
  searched_[i] = 1;
  ++searchedCount_;
  if (!showSearch_) return;
  blend(i);
  dirtyY0_ = std::min(dirtyY0_, c.y);
  dirtyY1_ = std::max(dirtyY1_, c.y);
}

void FieldImage::blend(std::size_t i) {
  const Color s = palette::searchArea;
  const unsigned a = s.a, ia = 255u - a;
  std::uint8_t* p = display_.data() + i * 4;
  p[0] = std::uint8_t((unsigned(p[0]) * ia + unsigned(s.r) * a) / 255u);
  p[1] = std::uint8_t((unsigned(p[1]) * ia + unsigned(s.g) * a) / 255u);
  p[2] = std::uint8_t((unsigned(p[2]) * ia + unsigned(s.b) * a) / 255u);
}

bool FieldImage::takeDirty(int& y0, int& y1) {
  if (fullDirty_) {
    y0 = 0;
    y1 = height_ - 1;
  } else if (dirtyY1_ >= dirtyY0_) {
    y0 = dirtyY0_;
    y1 = dirtyY1_;
  } else {
    return false;
  }
  fullDirty_ = false;
  dirtyY0_ = 1 << 30;
  dirtyY1_ = -1;
  return height_ > 0;
}

}  // namespace fieldstar::app
