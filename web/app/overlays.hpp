// fieldstar demo: where the boxes over the map go (the status line, the legend, the notices): each
// in the first corner of its list where it covers none of what must stay visible (the start, the
// goal, the robot, with their labels) and no box placed before it, stacked with the boxes already
// in that corner, and inside the map area. A box's size is the one it had when last drawn (ImGui sizes auto-resizing windows
// as they are drawn), so a box that grows moves a frame later.
#pragma once

#include "ui.hpp"

#include <map>
#include <string>
#include <vector>

namespace fieldstar::app {

class OverlayPlacer {
 public:
  enum class Corner : std::uint8_t { TopLeft, TopRight, BottomLeft, BottomRight };

  /// Starts a frame: the map area and the rectangles to keep clear [screen px].
  void beginFrame(const Rect& map, std::vector<Rect> keepClear);
  /// Sets the next window's position for the box `name`: the first corner of `order` where it
  /// covers nothing to keep clear (else the one covering the fewest), pinned by that corner; a box
  /// not measured yet is drawn off the screen (and left out of the frame's boxes) until it is.
  /// Call before ImGui::Begin().
  void place(const std::string& name, const std::vector<Corner>& order);
  /// Records the box's drawn rectangle (call between its ImGui::Begin() and End()).
  void drawn(const std::string& name);
  /// The box's rectangle when last drawn; nullptr before.
  const Rect* last(const std::string& name) const;
  /// How many keep-clear rectangles the boxes placed this frame cover (0 when all moved clear).
  int covered() const { return covered_; }
  /// The boxes drawn in this frame (between frames: the last frame's) and the rectangles kept clear.
  const std::map<std::string, Rect>& drawnThisFrame() const { return current_; }
  const std::vector<Rect>& keptClear() const { return keepClear_; }

  /// The rectangle of a `size` box in `corner` of the map, below (top corners) or above (bottom
  /// corners) the boxes already there.
  Rect candidate(Corner corner, float width, float height) const;

 private:
  int coverCount(const Rect& r) const;
  int overlapCount(const Rect& r) const;  // with the boxes placed this frame
  Rect map_;
  std::vector<Rect> keepClear_;
  std::map<std::string, Rect> last_;     // every box's rectangle when last drawn (its size)
  std::map<std::string, Rect> current_;  // the boxes drawn this frame
  std::vector<Rect> placed_;             // where place() put this frame's boxes
  std::vector<std::string> parked_;      // this frame's boxes drawn off the screen to be measured
  float stack_[4] = {0, 0, 0, 0};        // height taken in each corner this frame [px]
  int covered_ = 0;
};

/// True when the two rectangles share more than a line.
bool overlaps(const Rect& a, const Rect& b);

}  // namespace fieldstar::app
