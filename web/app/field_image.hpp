// fieldstar demo: the potential field as an image, one RGBA pixel per cell: the chosen layer
// (attractive, repulsive, total) on a log colour scale, obstacles on top, and the A* search area
// blended in as NodeExpanded events arrive; or, as the cost layer, the planning costs on a log
// colour scale. Terrain costs tint the field so that painted costs show on every layer. Pure
// CPU; the app uploads it as a GL texture.
#pragma once

#include "options.hpp"

#include "fieldstar/colormap.hpp"
#include "fieldstar/field.hpp"
#include "fieldstar/world.hpp"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace fieldstar::app {

class FieldImage {
 public:
  FieldImage();
  /// The colour scale: Viridis (fieldstar/colormap.hpp), as the CLI's SVG.
  const std::array<Color, 256>& colorMap() const { return lut_; }
  /// Recomputes the whole image. `goal` is the query goal (the attractive part's centre).
  /// `planning` is the cost layer the planners use (World::planningCosts; nullptr: uniform): the
  /// total potential includes its cost term (PotentialField::withCosts), and with `showCost` the
  /// image shows it instead of the potential; otherwise `terrain` (may be nullptr) tints the
  /// cells costing more than 1.
  void compute(const World& world, const FieldParams& params, const Vec2& goal, FieldLayer layer,
               const CostMap* planning = nullptr, bool showCost = false, const CostMap* terrain = nullptr);
  /// Back to the field without the search area.
  void clearSearch();
  /// Shows or hides the search area (cells keep being recorded while hidden).
  void setShowSearch(bool show);
  /// Blends the search-area colour into cell c (once per cell). Marks the row dirty.
  void markSearched(Cell c);

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return display_.empty(); }
  const std::uint8_t* pixels() const { return display_.data(); }
  FieldLayer layer() const { return layer_; }
  /// True when the image shows the cost layer (low() .. high() is then the cost range).
  bool showsCost() const { return showsCost_; }
  /// Log-scale range of the shown potential (potential units; lo > 0) or cost (cost units).
  double low() const { return lo_; }
  double high() const { return hi_; }
  bool hasRange() const { return hi_ > lo_; }

  /// Rows changed since the last takeDirty() (inclusive); false when none.
  bool takeDirty(int& y0, int& y1);
  void markAllDirty() { fullDirty_ = true; }
  /// Time the last compute() took [ms].
  double computeMs() const { return computeMs_; }
  std::size_t searchedCount() const { return searchedCount_; }

 private:
  std::array<Color, 256> lut_;
  int width_ = 0, height_ = 0;
  FieldLayer layer_ = FieldLayer::Total;
  std::vector<std::uint8_t> base_;     // field + obstacles
  std::vector<std::uint8_t> display_;  // base + search area
  std::vector<std::uint8_t> searched_;
  std::vector<float> scratch_;
  std::size_t searchedCount_ = 0;
  bool showSearch_ = true;
  void recompose();
  void blend(std::size_t i);
  void computeCost(const OccupancyGrid& grid, const CostMap& costs);
  /// compute()'s steps for the potential: scratch_ = U per free cell, returning the largest (1 when none > 0);
  /// then scratch_ = log U with the colour range (lo_, hi_ and its logs); then base_'s colours.
  float potentials(const World& world, const FieldParams& params, const Vec2& goal, const CostMap* planning);
  std::pair<float, float> logRange(const OccupancyGrid& grid, float hi);
  void colour(const OccupancyGrid& grid, float logLo, float logTop);
  void tintTerrain(const OccupancyGrid& grid, const CostMap& terrain);
  double lo_ = 1.0, hi_ = 1.0;
  bool showsCost_ = false;
  int dirtyY0_ = 1 << 30, dirtyY1_ = -1;
  bool fullDirty_ = true;
  double computeMs_ = 0.0;
};

}  // namespace fieldstar::app
