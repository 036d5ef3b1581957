// fieldstar: the Viridis colour scale.
#include "fieldstar/colormap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fieldstar {

namespace {
// Viridis at nine evenly spaced stops [0..255 per channel].
constexpr double kViridis[9][3] = {{68, 1, 84},    {71, 44, 122}, {59, 81, 139},  {44, 113, 142}, {33, 144, 141},
                                   {39, 173, 129}, {92, 200, 99}, {170, 220, 50}, {253, 231, 37}};
std::uint8_t channel(double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 255.0))); }
}  // namespace

ColorF viridisF(double t) {
  t = std::clamp(std::isfinite(t) ? t : 1.0, 0.0, 1.0);
  const double f = t * 8.0;
  const int i = std::min(7, int(f));
  const double w = f - i;
  auto mix = [&](int k) { return kViridis[i][k] * (1.0 - w) + kViridis[i + 1][k] * w; };
  return ColorF{mix(0), mix(1), mix(2)};
}

Color viridis(double t) {
  const ColorF c = viridisF(t);
  return Color{channel(c.r), channel(c.g), channel(c.b), 255};
}

std::array<Color, 256> viridisTable() {
  std::array<Color, 256> table{};
  for (std::size_t i = 0; i < table.size(); ++i) table[i] = viridis(double(i) / 255.0);
  return table;
}

double terrainTintAlpha(double cost) {
  if (!(cost > 1.0)) return 0.0;
  return std::min(kTerrainTintMaxAlpha, std::log(cost) * (kTerrainTintMaxAlpha / std::log(kTerrainTintFullCost)));
}

Color tintForTerrain(Color under, double cost) {
  const unsigned a = unsigned(terrainTintAlpha(cost)), ia = 255u - a;
  auto mix = [&](std::uint8_t u, std::uint8_t t) { return std::uint8_t((unsigned(u) * ia + unsigned(t) * a) / 255u); };
  return Color{mix(under.r, palette::terrain.r), mix(under.g, palette::terrain.g), mix(under.b, palette::terrain.b), under.a};
}

}  // namespace fieldstar
