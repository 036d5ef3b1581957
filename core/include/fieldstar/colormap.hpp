// fieldstar: the heat-map colour scale shared by the CLI's SVG and the demo's field image:
// Viridis (matplotlib's perceptually uniform map, dark blue -> green -> yellow), which keeps the
// path colours of the palette (debug_draw.hpp) readable on top of it. No GUI dependency.
#pragma once

#include "fieldstar/debug_draw.hpp"

#include <array>

namespace fieldstar {

/// A colour with unrounded channels in [0, 255] (for blending before rounding).
struct ColorF {
  double r = 0, g = 0, b = 0;
};

/// Viridis at t in [0, 1] (clamped; not finite counts as 1), linear between nine stops.
ColorF viridisF(double t);
/// The same, rounded to 8 bits, opaque.
Color viridis(double t);
/// 256 entries of viridis(i / 255): a lookup table for images.
std::array<Color, 256> viridisTable();

/// How strongly terrain of `cost` tints the field drawn under it (palette::terrain), in [0, 255]:
/// 0 at cost 1 and below, then on a log scale up to kTerrainTintMaxAlpha at kTerrainTintFullCost
/// and above, so cost 2 already shows and cost 200 does not hide the field.
constexpr double kTerrainTintFullCost = 20.0;  // [cost units]
constexpr double kTerrainTintMaxAlpha = 170.0;
double terrainTintAlpha(double cost);
/// `under` with terrain of `cost` blended over it.
Color tintForTerrain(Color under, double cost);

}  // namespace fieldstar
