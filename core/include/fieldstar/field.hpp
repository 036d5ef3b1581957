// fieldstar: the artificial potential field.
//
// Source: O. Khatib, "Real-time obstacle avoidance for manipulators and mobile robots",
// Int. J. Robotics Research 5(1), 1986. Attractive potential quadratic within d* of the goal and
// conic beyond (continuous, with a continuous gradient); repulsive potential
// 0.5*eta*(1/rho - 1/rho0)^2 within the influence distance rho0, zero beyond.
//
// rho comes from an exact Euclidean distance transform of the occupancy grid
// (P. Felzenszwalb, D. Huttenlocher, "Distance Transforms of Sampled Functions",
// Theory of Computing 8, 2012), linear in the number of cells.
#pragma once

#include "fieldstar/config.hpp"
#include "fieldstar/grid.hpp"
#include "fieldstar/big_alloc.hpp"
#include "fieldstar/types.hpp"

#include <algorithm>
#include <vector>

namespace fieldstar {

class CostMap;

/// A disc obstacle that is not in the grid (a moving obstacle where it is now) [cells]. With a
/// `sweep`, the capsule the disc sweeps moving from `centre` to `centre + sweep` (where a moving
/// disc will be over a prediction horizon, docs/algorithm.md "Moving obstacles").
struct Disc {
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;
  Vec2 sweep = Vec2::Zero();
};

/// The point of disc `d`'s swept segment (centre to centre + sweep) nearest to p.
Vec2 nearestCentre(const Disc& d, const Vec2& p);
/// Distance from p to the surface of `d` (its capsule with a sweep; negative inside) [cells].
inline double surfaceDistance(const Disc& d, const Vec2& p) { return (p - nearestCentre(d, p)).norm() - d.radius; }

/// Exact squared Euclidean distance transform (Felzenszwalb-Huttenlocher). For each cell, the
/// squared distance in cells from its centre to the nearest blocked cell centre; blocked cells get
/// 0; a grid with no blocked cell gets +infinity everywhere. `out` is resized to the cell count.
void squaredDistanceTransform(const OccupancyGrid& grid, std::vector<float>& out);

/// Per-map part of the field: the obstacle distance rho, one float per cell; its gradient (central
/// differences, one-sided at the map edge) is taken from the neighbouring cells when sampled.
/// Built once per map (and per border/minimum-distance setting) and shared by every query; the
/// goal and the gains are applied when the field is sampled, so changing them costs nothing.
class DistanceField {
 public:
  DistanceField() = default;
  /// Builds the field (see docs/performance.md for the cost per cell).
  DistanceField(const OccupancyGrid& grid, bool borderIsObstacle = true, double minimumDistance = 0.25);
  /// Rebuilds for `grid`, reusing the buffers (no allocation when the size is unchanged).
  void build(const OccupancyGrid& grid, bool borderIsObstacle = true, double minimumDistance = 0.25);

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return rho_.empty(); }
  /// Distance from cell centre to the nearest obstacle surface (centre distance - 0.5), clamped
  /// to minimumDistance [cells]; with discs set, the nearer of that and the nearest disc surface.
  float rhoAt(int x, int y) const {
    const float r = rho_[index(x, y)];
    return discs_ == nullptr ? r : std::min(r, float(discDistance(Vec2(x, y))));
  }
  /// Bilinear samples at a sub-cell position (clamped to the grid).
  double rho(const Vec2& p) const;
  Vec2 rhoGradient(const Vec2& p) const;
  /// rho and its gradient in one pass (the hot path of every APF step).
  void sample(const Vec2& p, double& rho, Vec2& gradient) const;
  /// rho at `p`, and its gradient into `*gradientWhenBelow` only when rho < `below` (the same
  /// values as sample()).
  double rho(const Vec2& p, Vec2* gradientWhenBelow, double below) const;

  /// Dynamic obstacles on top of the static field, without a rebuild: rho becomes the smaller of
  /// the grid's rho and the distance to the nearest disc surface (its gradient then points away
  /// from the nearest point of that disc's centre or swept segment). Not owned; nullptr (the default) switches them off. Every
  /// PotentialField on this field sees them, so every planner's repulsion does.
  void setDiscs(const std::vector<Disc>* discs) { discs_ = discs; }
  const std::vector<Disc>* discs() const { return discs_; }
  /// Distance from p to the nearest disc surface (negative inside); +infinity without discs [cells].
  double discDistance(const Vec2& p) const;

 private:
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width_) + std::size_t(x); }
  int width_ = 0;
  int height_ = 0;
  /// The bilinear corners and weights of a point (clamped to the grid).
  struct Corners {
    int x0, y0, x1, y1;
    double w00, w10, w01, w11;
  };
  Corners cornersOf(const Vec2& p) const;
  double rhoAt(const Corners& c) const;
  Vec2 gradientAt(const Corners& c) const;
  /// Lowers `rho` to the nearest disc surface when nearer (and sets *gradient, when given, to the
  /// unit vector away from that disc's centre); true when a disc was nearer.
  bool nearestDisc(const Vec2& p, double& rho, Vec2* gradient) const;
  /// The gradient stored at cell (x, y) by central differences (the bilinear corners of sample()).
  float gradientX(int x, int y) const;
  float gradientY(int x, int y) const;
  std::vector<float, detail::BigAllocator<float>> rho_;
  const std::vector<Disc>* discs_ = nullptr;
};

/// The field at one point, from one sample of the distance field (and of the cost layer).
struct FieldSample {
  double potential = 0.0;
  Vec2 force = Vec2::Zero();
  double rho = 0.0;  ///< the obstacle distance there (DistanceField::rho) [cells]
};

/// A view of the total field for one goal and one set of gains. Cheap to copy; refers to the
/// DistanceField, which must outlive it.
class PotentialField {
 public:
  PotentialField(const DistanceField& distance, const FieldParams& params, const Vec2& goal);

  const FieldParams& params() const { return params_; }
  const Vec2& goal() const { return goal_; }
  const DistanceField& distance() const { return *distance_; }
  /// The same field with another goal (the fusion manager re-plans toward a local minimum).
  PotentialField withGoal(const Vec2& goal) const { return PotentialField(*distance_, params_, goal); }
  /// The same field with the repulsive gain multiplied by `factor`.
  PotentialField withRepulsiveScale(double factor) const;
  /// The same field with terrain costs (not owned; nullptr = none): the cost potential
  /// k_c (c - 1), docs/algorithm.md "Terrain costs". Grid size must match the distance field's.
  PotentialField withCosts(const CostMap* costs) const;
  const CostMap* costs() const { return costs_; }

  double attractivePotential(const Vec2& p) const;
  double repulsivePotential(const Vec2& p) const;
  /// k_c (c(p) - 1), c sampled bilinearly between cell centres (a wall corner takes the dearest
  /// free corner's cost, so walls add no slope of their own); 0 without costs.
  double costPotential(const Vec2& p) const;
  double potential(const Vec2& p) const { return attractivePotential(p) + repulsivePotential(p) + costPotential(p); }
  /// The potential at the centre of cell (x, y), with rho and the cost read at the cell itself
  /// (no interpolation): the basin labels and the heat map use it.
  double potentialAtCell(int x, int y) const;
  /// Forces are minus the gradients.
  Vec2 attractiveForce(const Vec2& p) const;
  Vec2 repulsiveForce(const Vec2& p) const;
  Vec2 costForce(const Vec2& p) const;
  Vec2 force(const Vec2& p) const {
    const Vec2 f = attractiveForce(p) + repulsiveForce(p);
    return hasCostTerm() ? Vec2(f + costForce(p)) : f;
  }
  /// True when the field has terrain costs with a positive cost gain.
  bool hasCostTerm() const { return costs_ != nullptr && params_.costGain > 0.0; }
  /// potential(p), force(p) and the distance field's rho at p in one pass (the same values).
  FieldSample sample(const Vec2& p) const;

  /// Repulsive potential for a given rho (the heat map evaluates it per cell).
  double repulsiveForRho(double rho) const;
  /// The cost potential of one cell: k_c (c - 1), 0 for a wall or without costs.
  double costPotentialAtCell(int x, int y) const;

 private:
  /// The bilinear cost sample at p and its gradient (walls as described at costPotential).
  double sampleCost(const Vec2& p, Vec2* gradient) const;
  const DistanceField* distance_;
  FieldParams params_;
  Vec2 goal_;
  const CostMap* costs_ = nullptr;
};

}  // namespace fieldstar
