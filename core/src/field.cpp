// fieldstar: distance transform and Khatib's potential field.
#include "fieldstar/field.hpp"

#include "fieldstar/costs.hpp"

#include "fieldstar/checked.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <cmath>
#include <cstdint>
#include <limits>

namespace fieldstar {

namespace {
// Rho stored for a cell without any obstacle in reach: large but finite so differences stay 0.
constexpr float kFar = 1.0e9f;
}  // namespace

namespace {

// "No obstacle in this column": large and finite, so sums stay exact and branch-free.
constexpr float kNone = 1e15f;

// Segments of a row between two blocked cells at most this long take the brute-force minimum.
constexpr int kShortSegment = 16;

// The transform into `d` (cell count floats). Pass 1 along each column: the distance to the
// nearest blocked cell in the same column, as whole-row sweeps down and up so every access is
// contiguous. Pass 2 along each row: D(x) = min over q of (x - q)^2 + f(q), f(q) = coldist(q)^2.
// A blocked cell b on the row (f(b) = 0) beats every q beyond it for every x on this side, so
// the row splits into independent segments between its blocked cells: a short one takes the
// plain minimum over its columns (a few branch-free operations a cell on cluttered maps), a long
// one the lower envelope of parabolas (Felzenszwalb-Huttenlocher) in exact integers: an
// intersection s = (F(q) - F(v)) / 2(q - v), F(q) = f(q) + q^2, is only ever compared, so the
// comparisons are cross-multiplied and need no division. Both give the exact minimum.
class RowTransform {
 public:
  explicit RowTransform(std::size_t width) : f_(width), big_(width), v_(width) {}

  void run(float* row, int w) {
    for (int q = 0; q < w; ++q) f_[std::size_t(q)] = row[q] >= kNone ? kNoColumn : std::int64_t(row[q]) * std::int64_t(row[q]);
    int a = -1;  // the blocked cell before the segment, -1 for none
    for (int b = 0; b <= w; ++b) {
      if (b < w && f_[std::size_t(b)] != 0) continue;
      if (b - a - 1 > 0) {
        if (b - a - 1 <= kShortSegment) shortSegment(row, w, a, b);
        else envelope(row, w, a, b);
      }
      if (b < w) row[b] = 0.0f;
      a = b;
    }
  }

 private:
  static constexpr std::int64_t kNoColumn = std::numeric_limits<std::int64_t>::max() / 4;

  static void write(float* row, int x, std::int64_t best) {
    row[x] = best >= kNoColumn ? std::numeric_limits<float>::infinity() : float(best);
  }

  void shortSegment(float* row, int w, int a, int b) const {
    for (int x = a + 1; x < b; ++x) {
      std::int64_t best = kNoColumn;
      if (a >= 0) best = std::int64_t(x - a) * (x - a);
      if (b < w) best = std::min(best, std::int64_t(b - x) * (b - x));
      for (int q = a + 1; q < b; ++q) best = std::min(best, std::int64_t(x - q) * (x - q) + f_[std::size_t(q)]);
      write(row, x, best);
    }
  }

  void envelope(float* row, int w, int a, int b) {
    const int lo = std::max(a, 0), hi = std::min(b, w - 1);
    int k = -1;
    for (int q = lo; q <= hi; ++q) {
      const std::int64_t fq = f_[std::size_t(q)];
      if (fq >= kNoColumn) continue;  // no obstacle in this column: contributes nothing
      const std::int64_t bq = fq + std::int64_t(q) * q;
      // Pop while the new parabola's intersection with the top one is not right of the top's
      // own left boundary (the bottom one's boundary is -infinity: never popped).
      while (k >= 1) {
        const int vk = v_[std::size_t(k)], vp = v_[std::size_t(k) - 1];
        if ((bq - big_[std::size_t(vk)]) * (vk - vp) > (big_[std::size_t(vk)] - big_[std::size_t(vp)]) * (q - vk)) break;
        --k;
      }
      v_[std::size_t(++k)] = q;
      big_[std::size_t(q)] = bq;
    }
    if (k < 0) {  // no obstacle anywhere that reaches this segment
      for (int x = a + 1; x < b; ++x) row[x] = std::numeric_limits<float>::infinity();
      return;
    }
    int j = 0;
    for (int x = a + 1; x < b; ++x) {
      // Move right while the next parabola's left boundary lies left of x.
      while (j < k) {
        const int p = v_[std::size_t(j)], n = v_[std::size_t(j) + 1];
        if (big_[std::size_t(n)] - big_[std::size_t(p)] >= 2 * std::int64_t(x) * (n - p)) break;
        ++j;
      }
      const int vj = v_[std::size_t(j)];
      write(row, x, std::int64_t(x - vj) * (x - vj) + f_[std::size_t(vj)]);
    }
  }

  std::vector<std::int64_t> f_;    // f(q) of the row, kNoColumn where the column has no obstacle
  std::vector<std::int64_t> big_;  // F(q) of the columns in the envelope
  std::vector<int> v_;             // the envelope's parabolas, left to right
};

void transformInto(const OccupancyGrid& grid, float* d) {
  const int w = grid.width(), h = grid.height();
  const std::size_t uw = static_cast<std::size_t>(w);
  const std::uint8_t* cells = grid.cells().data();
  for (std::size_t x = 0; x < uw; ++x) d[x] = cells[x] ? 0.0f : kNone;
  for (int y = 1; y < h; ++y) {
    const std::uint8_t* row = cells + std::size_t(y) * uw;
    float* cur = d + std::size_t(y) * uw;
    const float* above = cur - uw;
    // Branch-free (vectorises): 0 on a blocked cell, else one more than above.
    for (std::size_t x = 0; x < uw; ++x) cur[x] = std::min(above[x] + 1.0f, kNone) * float(row[x] == 0);
  }
  for (int y = h - 2; y >= 0; --y) {
    float* cur = d + std::size_t(y) * uw;
    const float* below = cur + uw;
    for (std::size_t x = 0; x < uw; ++x) cur[x] = std::min(cur[x], below[x] + 1.0f);
  }
  RowTransform rows(uw);
  for (int y = 0; y < h; ++y) rows.run(d + std::size_t(y) * uw, w);
}

}  // namespace

void squaredDistanceTransform(const OccupancyGrid& grid, std::vector<float>& out) {
  // Every cell is written: no fill, and no reallocation when the size is unchanged.
  out.resize(grid.cellCount());
  if (!grid.empty()) transformInto(grid, out.data());
}

DistanceField::DistanceField(const OccupancyGrid& grid, bool borderIsObstacle, double minimumDistance) {
  build(grid, borderIsObstacle, minimumDistance);
}

void DistanceField::build(const OccupancyGrid& grid, bool borderIsObstacle, double minimumDistance) {
  (void)minimumDistance;  // clamping happens when the potential is evaluated
  width_ = grid.width();
  height_ = grid.height();
  // The squared transform goes straight into rho_ and is turned into rho in place: no scratch.
  rho_.resize(grid.cellCount());
  if (grid.empty()) return;
  transformInto(grid, rho_.data());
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
}

float DistanceField::gradientX(int x, int y) const {
  // The same float operations the stored gradient used, so samples do not change.
  const float* r = rho_.data() + std::size_t(y) * std::size_t(width_);
  if (width_ == 1) return 0.0f;
  if (x == 0) return r[1] - r[0];
  if (x == width_ - 1) return r[width_ - 1] - r[width_ - 2];
  return 0.5f * (r[x + 1] - r[x - 1]);
}

float DistanceField::gradientY(int x, int y) const {
  const int ym = std::max(y - 1, 0), yp = std::min(y + 1, height_ - 1);
  const float sy = yp - ym > 0 ? 1.0f / float(yp - ym) : 0.0f;
  return (rho_[index(x, yp)] - rho_[index(x, ym)]) * sy;
}

DistanceField::Corners DistanceField::cornersOf(const Vec2& p) const {
  const double px = std::clamp(p.x(), 0.0, double(width_ - 1));
  const double py = std::clamp(p.y(), 0.0, double(height_ - 1));
  Corners c;
  c.x0 = clampToInt(std::floor(px), 0, width_ - 1);  // NaN: 0
  c.y0 = clampToInt(std::floor(py), 0, height_ - 1);
  c.x0 = std::min(c.x0, std::max(width_ - 2, 0));
  c.y0 = std::min(c.y0, std::max(height_ - 2, 0));
  c.x1 = std::min(c.x0 + 1, width_ - 1);
  c.y1 = std::min(c.y0 + 1, height_ - 1);
  const double fx = px - c.x0, fy = py - c.y0;
  c.w00 = (1 - fx) * (1 - fy);
  c.w10 = fx * (1 - fy);
  c.w01 = (1 - fx) * fy;
  c.w11 = fx * fy;
  return c;
}

double DistanceField::rhoAt(const Corners& c) const {
  return c.w00 * rho_[index(c.x0, c.y0)] + c.w10 * rho_[index(c.x1, c.y0)] + c.w01 * rho_[index(c.x0, c.y1)] +
         c.w11 * rho_[index(c.x1, c.y1)];
}

Vec2 DistanceField::gradientAt(const Corners& c) const {
  return Vec2(c.w00 * gradientX(c.x0, c.y0) + c.w10 * gradientX(c.x1, c.y0) + c.w01 * gradientX(c.x0, c.y1) +
                  c.w11 * gradientX(c.x1, c.y1),
              c.w00 * gradientY(c.x0, c.y0) + c.w10 * gradientY(c.x1, c.y0) + c.w01 * gradientY(c.x0, c.y1) +
                  c.w11 * gradientY(c.x1, c.y1));
}

void DistanceField::sample(const Vec2& p, double& rho, Vec2& gradient) const {
  if (rho_.empty()) {
    rho = kFar;
    gradient.setZero();
    return;
  }
  const Corners c = cornersOf(p);
  rho = rhoAt(c);
  gradient = gradientAt(c);
  nearestDisc(p, rho, &gradient);
}

Vec2 nearestCentre(const Disc& d, const Vec2& p) {
  const double l2 = d.sweep.squaredNorm();
  if (!(l2 > 0.0)) return d.centre;
  const double u = std::clamp((p - d.centre).dot(d.sweep) / l2, 0.0, 1.0);
  return d.centre + u * d.sweep;
}

double DistanceField::discDistance(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  if (discs_ != nullptr)
    for (const Disc& d : *discs_) best = std::min(best, surfaceDistance(d, p));
  return best;
}

bool DistanceField::nearestDisc(const Vec2& p, double& rho, Vec2* gradient) const {
  if (discs_ == nullptr) return false;
  // The nearest disc, analytically: its surface distance and the unit vector from its centre.
  bool nearer = false;
  for (const Disc& d : *discs_) {
    const Vec2 away = p - nearestCentre(d, p);
    const double centreDistance = away.norm();
    if (centreDistance - d.radius < rho) {
      rho = centreDistance - d.radius;
      if (gradient != nullptr) *gradient = centreDistance > 0.0 ? Vec2(away / centreDistance) : Vec2::Zero();
      nearer = true;
    }
  }
  return nearer;
}

double DistanceField::rho(const Vec2& p) const {
  // Only rho: the gradient's central differences cost three times the interpolation.
  if (rho_.empty()) return kFar;
  double r = rhoAt(cornersOf(p));
  nearestDisc(p, r, nullptr);
  return r;
}

double DistanceField::rho(const Vec2& p, Vec2* gradientWhenBelow, double below) const {
  if (rho_.empty()) return kFar;
  const Corners c = cornersOf(p);
  double r = rhoAt(c);
  Vec2 discGradient = Vec2::Zero();
  if (nearestDisc(p, r, &discGradient)) {
    if (r < below) *gradientWhenBelow = discGradient;
  } else if (r < below) {
    *gradientWhenBelow = gradientAt(c);
  }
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
  return PotentialField(*distance_, p, goal_).withCosts(costs_);
}

PotentialField PotentialField::withCosts(const CostMap* costs) const {
  if (costs != nullptr && (costs->width() != distance_->width() || costs->height() != distance_->height()))
    throw std::invalid_argument("PotentialField::withCosts: the cost layer is " + std::to_string(costs->width()) + "x" +
                                std::to_string(costs->height()) + ", the field " + std::to_string(distance_->width()) + "x" +
                                std::to_string(distance_->height()));
  PotentialField f = *this;
  f.costs_ = costs;
  return f;
}

double PotentialField::sampleCost(const Vec2& p, Vec2* gradient) const {
  const int w = costs_->width(), h = costs_->height();
  const double px = std::clamp(p.x(), 0.0, double(w - 1)), py = std::clamp(p.y(), 0.0, double(h - 1));
  const int x0 = std::min(clampToInt(std::floor(px), 0, w - 1), std::max(w - 2, 0));
  const int y0 = std::min(clampToInt(std::floor(py), 0, h - 1), std::max(h - 2, 0));
  const int x1 = std::min(x0 + 1, w - 1), y1 = std::min(y0 + 1, h - 1);
  const double fx = px - x0, fy = py - y0;
  double c[4] = {costs_->cost(x0, y0), costs_->cost(x1, y0), costs_->cost(x0, y1), costs_->cost(x1, y1)};
  double dearest = 0.0;
  for (double v : c) dearest = std::max(dearest, v);
  if (dearest == 0.0) dearest = 1.0;  // all four corners walls: no slope
  for (double& v : c)
    if (v == 0.0) v = dearest;
  if (gradient != nullptr) {
    // The exact derivative of the bilinear patch (zero along an axis the map is one cell wide in).
    *gradient = Vec2(x1 > x0 ? (1 - fy) * (c[1] - c[0]) + fy * (c[3] - c[2]) : 0.0,
                     y1 > y0 ? (1 - fx) * (c[2] - c[0]) + fx * (c[3] - c[1]) : 0.0);
  }
  return (1 - fx) * (1 - fy) * c[0] + fx * (1 - fy) * c[1] + (1 - fx) * fy * c[2] + fx * fy * c[3];
}

double PotentialField::costPotential(const Vec2& p) const {
  return hasCostTerm() ? params_.costGain * (sampleCost(p, nullptr) - 1.0) : 0.0;
}

Vec2 PotentialField::costForce(const Vec2& p) const {
  if (!hasCostTerm()) return Vec2::Zero();
  Vec2 g = Vec2::Zero();
  sampleCost(p, &g);
  return -params_.costGain * g;
}

double PotentialField::costPotentialAtCell(int x, int y) const {
  if (!hasCostTerm()) return 0.0;
  const double c = costs_->cost(x, y);
  return c > 0.0 ? params_.costGain * (c - 1.0) : 0.0;
}

double PotentialField::potentialAtCell(int x, int y) const {
  return attractivePotential(Vec2(double(x), double(y))) + repulsiveForRho(distance_->rhoAt(x, y)) + costPotentialAtCell(x, y);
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
  const double r = std::max(rho - params_.footprintRadius, params_.minimumDistance);
  if (r >= params_.influenceDistance) return 0.0;
  const double t = 1.0 / r - 1.0 / params_.influenceDistance;
  return 0.5 * params_.repulsiveGain * t * t;
}

FieldSample PotentialField::sample(const Vec2& p) const {
  FieldSample s;
  Vec2 g = Vec2::Zero();
  s.rho = distance_->rho(p, &g, params_.influenceDistance + params_.footprintRadius);
  s.potential = attractivePotential(p);
  s.force = attractiveForce(p);
  const double r = std::max(s.rho - params_.footprintRadius, params_.minimumDistance);
  if (r < params_.influenceDistance) {
    const double t = 1.0 / r - 1.0 / params_.influenceDistance;
    s.potential += 0.5 * params_.repulsiveGain * t * t;
    s.force += (params_.repulsiveGain * t / (r * r)) * g;
  }
  if (hasCostTerm()) {
    Vec2 costGradient = Vec2::Zero();
    s.potential += params_.costGain * (sampleCost(p, &costGradient) - 1.0);
    s.force -= params_.costGain * costGradient;
  }
  return s;
}

double PotentialField::repulsivePotential(const Vec2& p) const { return repulsiveForRho(distance_->rho(p)); }

Vec2 PotentialField::repulsiveForce(const Vec2& p) const {
  // The gradient only where the force is not zero (rho below the influence distance).
  Vec2 g = Vec2::Zero();
  const double rho = distance_->rho(p, &g, params_.influenceDistance + params_.footprintRadius);
  const double r = std::max(rho - params_.footprintRadius, params_.minimumDistance);
  if (r >= params_.influenceDistance) return Vec2::Zero();
  // F = -dU/drho * grad(rho) = eta (1/rho - 1/rho0) / rho^2 * grad(rho): away from the obstacle.
  const double magnitude = params_.repulsiveGain * (1.0 / r - 1.0 / params_.influenceDistance) / (r * r);
  return magnitude * g;
}

}  // namespace fieldstar
