// fieldstar demo: notices, one line per problem the user should see (a bad URL value replaced by
// its default, parameters that did not validate, a scenario that would not load), drawn over the
// map (under the status box) until dismissed; state().notices lists the same lines.
#pragma once

#include "overlays.hpp"
#include "ui.hpp"

#include <string>
#include <vector>

namespace fieldstar::app {

class Notices {
 public:
  explicit Notices(std::vector<std::string> lines = {});
  /// Adds a line (as messageLine writes it, options.hpp) unless it is already shown; keeps the last eight.
  void add(std::string message);
  void clear() { lines_.clear(); }
  const std::vector<std::string>& lines() const { return lines_; }
  /// Under the status box (`overlays` places it clear of the start, the goal and the robot),
  /// wrapped to the map's width.
  void draw(ItemRects& items, const Layout& layout, OverlayPlacer& overlays);

 private:
  std::vector<std::string> lines_;
};

}  // namespace fieldstar::app
