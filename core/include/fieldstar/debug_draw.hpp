// fieldstar: the small drawing interface the demo implements (the recastnavigation duDebugDraw
// idea) and the palette the CLI's SVG shares with it. The core never draws itself; it has no GUI,
// GL or file-system dependency.
#pragma once

#include "fieldstar/types.hpp"

#include <cstdint>

namespace fieldstar {

/// RGBA colour, 0..255 each.
struct Color {
  std::uint8_t r = 255, g = 255, b = 255, a = 255;
};

/// Palette shared by the CLI's SVG and the demo so the same segment has the same colour.
namespace palette {
constexpr Color apfPath{40, 110, 240, 255};      // blue: APF segments
constexpr Color astarPath{235, 60, 50, 255};     // red: A* segments
constexpr Color thetaPath{150, 60, 200, 255};    // purple: Theta*
constexpr Color searchArea{250, 170, 150, 150};  // light red: A* expanded cells
constexpr Color localMinimum{255, 200, 0, 255};  // amber
constexpr Color borderPoint{20, 200, 90, 255};   // green
constexpr Color jumpPoint{255, 120, 0, 255};     // orange: JPS jump points
constexpr Color basin{90, 220, 230, 110};        // translucent cyan: a local minimum's basin
constexpr Color rawPath{235, 235, 235, 200};     // light grey: the path before shortening
constexpr Color footprint{60, 140, 255, 45};     // faint blue: the robot disc swept along the path
constexpr Color start{0, 170, 0, 255};
constexpr Color goal{200, 0, 160, 255};
constexpr Color obstacle{40, 40, 40, 255};
constexpr Color terrain{140, 90, 40, 255};  // brown: terrain dearer than 1 (colormap.hpp tint)
}  // namespace palette

/// Colour of a path segment by the algorithm that made it.
Color colorFor(Algorithm a);

/// Minimal immediate-mode drawing interface (the recastnavigation duDebugDraw idea). Coordinates
/// are in cells; the implementer maps them to pixels.
/// What a planner draws, so that a viewer can switch parts off (the demo's layers).
enum class DebugLayer : std::uint8_t {
  Path,     ///< the path and its segments, the live sub-planner's path
  Markers,  ///< local minima, border points
  Basin,    ///< the hybrid's escape: the cells of the current minimum's basin it expanded
  RawPath,  ///< the hybrid's path before shortening (when shortening changed it)
};

class DebugDraw {
 public:
  virtual ~DebugDraw() = default;
  /// False: the planner skips that part (the default draws everything).
  virtual bool wants(DebugLayer) const { return true; }
  virtual void line(const Vec2& a, const Vec2& b, Color color, float widthCells) = 0;
  virtual void point(const Vec2& p, float radiusCells, Color color) = 0;
  virtual void cell(Cell c, Color color) = 0;
};

}  // namespace fieldstar
