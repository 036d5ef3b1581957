// fieldstar: distance transform and Khatib's potential field.
#include "fieldstar/field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fieldstar {

namespace {
// Rho stored for a cell without any obstacle in reach: large but finite so differences stay 0.
constexpr float kFar = 1.0e9f;
}  // namespace

void squaredDistanceTransform(const OccupancyGrid& grid, std::vector<float>& out) {
  const int w = grid.width(), h = grid.height();
  const std::size_t uw = static_cast<std::size_t>(w);
  // "No obstacle in this column": large and finite, so sums stay exact and branch-free.
  constexpr float kNone = 1e15f;
  // Every cell is written below: no fill, and no reallocation when the size is unchanged.
  out.resize(grid.cellCount());
  if (grid.empty()) return;
  const std::uint8_t* cells = grid.cells().data();
  float* d = out.data();
  // Pass 1, along each column: distance to the nearest blocked cell in the same column, computed
  // with whole-row sweeps down and up so every access is contiguous.
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* row = cells + std::size_t(y) * uw;
    float* cur = d + std::size_t(y) * uw;
    const float* above = y > 0 ? cur - uw : nullptr;
    for (std::size_t x = 0; x < uw; ++x) cur[x] = row[x] ? 0.0f : (above ? std::min(above[x] + 1.0f, kNone) : kNone);
  }
  for (int y = h - 2; y >= 0; --y) {
    float* cur = d + std::size_t(y) * uw;
    const float* below = cur + uw;
    for (std::size_t x = 0; x < uw; ++x) cur[x] = std::min(cur[x], below[x] + 1.0f);
  }
  // Pass 2, along each row: the lower envelope of parabolas (Felzenszwalb-Huttenlocher),
  // f(q) = coldist(q)^2, D(p) = min_q (p-q)^2 + f(q). Doubles: (q^2 + f) reaches 3e7 on a
  // 4096-cell row, beyond float's exact integers.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> f(uw), z(uw + 1);
  std::vector<int> v(uw);
  for (int y = 0; y < h; ++y) {
    float* row = d + std::size_t(y) * uw;
    int k = -1;
    for (int q = 0; q < w; ++q) {
      const float c = row[q];
      if (c >= kNone) continue;  // no obstacle in this column: contributes nothing
      const double fq = double(c) * double(c);
      f[std::size_t(q)] = fq;
      double s = 0.0;
      while (k >= 0) {
        const int vk = v[std::size_t(k)];
        s = ((fq + double(q) * q) - (f[std::size_t(vk)] + double(vk) * vk)) / (2.0 * (q - vk));
        if (s > z[std::size_t(k)]) break;
        --k;
      }
      ++k;
      v[std::size_t(k)] = q;
      z[std::size_t(k)] = k == 0 ? -inf : s;
      z[std::size_t(k) + 1] = inf;
    }
    if (k < 0) {  // no obstacle anywhere that reaches this row
      for (int q = 0; q < w; ++q) row[q] = std::numeric_limits<float>::infinity();
      continue;
    }
    int j = 0;
    for (int q = 0; q < w; ++q) {
      while (z[std::size_t(j) + 1] < double(q)) ++j;
      const int vj = v[std::size_t(j)];
      const double dq = double(q - vj);
      row[q] = float(dq * dq + f[std::size_t(vj)]);
    }
  }
}

DistanceField::DistanceField(const OccupancyGrid& grid, bool borderIsObstacle, double minimumDistance) {
  build(grid, borderIsObstacle, minimumDistance);
}

void DistanceField::build(const OccupancyGrid& grid, bool borderIsObstacle, double minimumDistance) {
  (void)minimumDistance;  // clamping happens when the potential is evaluated
  width_ = grid.width();
  height_ = grid.height();
  // The squared transform goes straight into rho_ and is turned into rho in place: no scratch.
  squaredDistanceTransform(grid, rho_);
  const std::size_t uw = std::size_t(width_);
  for (int y = 0; y < height_; ++y) {
    const float by = float(std::min(y + 1, height_ - y));
    float* row = rho_.data() + std::size_t(y) * uw;
    for (int x = 0; x < width_; ++x) {
      float s = row[x];
      if (borderIsObstacle) {
        const float b = std::min(by, float(std::min(x + 1, width_ - x)));
        s = std::min(s, b * b);
      }
      // Distance from the cell centre to the nearest obstacle surface (half a cell before its centre).
      row[x] = s < 1e30f ? std::sqrt(s) - 0.5f : kFar;
    }
  }
  gradX_.resize(rho_.size());
  gradY_.resize(rho_.size());
  for (int y = 0; y < height_; ++y) {
    const int ym = std::max(y - 1, 0), yp = std::min(y + 1, height_ - 1);
    const float sy = yp - ym > 0 ? 1.0f / float(yp - ym) : 0.0f;
    const float* r = rho_.data() + std::size_t(y) * uw;
    const float* rUp = rho_.data() + std::size_t(ym) * uw;
    const float* rDown = rho_.data() + std::size_t(yp) * uw;
    float* gx = gradX_.data() + std::size_t(y) * uw;
    float* gy = gradY_.data() + std::size_t(y) * uw;
    for (int x = 0; x < width_; ++x) gy[x] = (rDown[x] - rUp[x]) * sy;
    if (width_ == 1) {
      gx[0] = 0.0f;
      continue;
    }
    gx[0] = r[1] - r[0];
    for (int x = 1; x + 1 < width_; ++x) gx[x] = 0.5f * (r[x + 1] - r[x - 1]);
    gx[width_ - 1] = r[width_ - 1] - r[width_ - 2];
  }
}

void DistanceField::sample(const Vec2& p, double& rho, Vec2& gradient) const {
  if (rho_.empty()) {
    rho = kFar;
    gradient.setZero();
    return;
  }
  const double px = std::clamp(p.x(), 0.0, double(width_ - 1));
  const double py = std::clamp(p.y(), 0.0, double(height_ - 1));
  int x0 = int(std::floor(px)), y0 = int(std::floor(py));
  x0 = std::min(x0, std::max(width_ - 2, 0));
  y0 = std::min(y0, std::max(height_ - 2, 0));
  const int x1 = std::min(x0 + 1, width_ - 1), y1 = std::min(y0 + 1, height_ - 1);
  const double fx = px - x0, fy = py - y0;
  const double w00 = (1 - fx) * (1 - fy), w10 = fx * (1 - fy), w01 = (1 - fx) * fy, w11 = fx * fy;
  const std::size_t i00 = index(x0, y0), i10 = index(x1, y0), i01 = index(x0, y1), i11 = index(x1, y1);
  rho = w00 * rho_[i00] + w10 * rho_[i10] + w01 * rho_[i01] + w11 * rho_[i11];
  gradient.x() = w00 * gradX_[i00] + w10 * gradX_[i10] + w01 * gradX_[i01] + w11 * gradX_[i11];
  gradient.y() = w00 * gradY_[i00] + w10 * gradY_[i10] + w01 * gradY_[i01] + w11 * gradY_[i11];
}

double DistanceField::rho(const Vec2& p) const {
  double r;
  Vec2 g;
  sample(p, r, g);
  return r;
}

Vec2 DistanceField::rhoGradient(const Vec2& p) const {
  double r;
  Vec2 g;
  sample(p, r, g);
  return g;
}

PotentialField::PotentialField(const DistanceField& distance, const FieldParams& params, const Vec2& goal)
    : distance_(&distance), params_(params), goal_(goal) {}

PotentialField PotentialField::withRepulsiveScale(double factor) const {
  FieldParams p = params_;
  p.repulsiveGain *= factor;
  return PotentialField(*distance_, p, goal_);
}

double PotentialField::attractivePotential(const Vec2& p) const {
  const double d = (p - goal_).norm();
  const double xi = params_.attractiveGain, ds = params_.attractiveDistance;
  return d <= ds ? 0.5 * xi * d * d : ds * xi * d - 0.5 * xi * ds * ds;
}

Vec2 PotentialField::attractiveForce(const Vec2& p) const {
  const Vec2 toGoal = goal_ - p;
  const double d = toGoal.norm();
  const double xi = params_.attractiveGain, ds = params_.attractiveDistance;
  if (d <= ds) return xi * toGoal;
  return (ds * xi / d) * toGoal;
}

double PotentialField::repulsiveForRho(double rho) const {
  const double r = std::max(rho, params_.minimumDistance);
  if (r >= params_.influenceDistance) return 0.0;
  const double t = 1.0 / r - 1.0 / params_.influenceDistance;
  return 0.5 * params_.repulsiveGain * t * t;
}

double PotentialField::repulsivePotential(const Vec2& p) const { return repulsiveForRho(distance_->rho(p)); }

Vec2 PotentialField::repulsiveForce(const Vec2& p) const {
  double rho;
  Vec2 g;
  distance_->sample(p, rho, g);
  const double r = std::max(rho, params_.minimumDistance);
  if (r >= params_.influenceDistance) return Vec2::Zero();
  // F = -dU/drho * grad(rho) = eta (1/rho - 1/rho0) / rho^2 * grad(rho): away from the obstacle.
  const double magnitude = params_.repulsiveGain * (1.0 / r - 1.0 / params_.influenceDistance) / (r * r);
  return magnitude * g;
}

}  // namespace fieldstar
