// fieldstar demo: what every part of the UI shares: colours for ImGui, screen rectangles, the
// frame's layout (control panel, map, timeline) and the named item rectangles that the UI tests
// and scripts click on ("play", "algo:hybrid", "tool:paint", ...).
#pragma once

#include "fieldstar/debug_draw.hpp"

#include <imgui.h>

#include <map>
#include <string>
#include <vector>

namespace fieldstar::app {

inline ImU32 toU32(Color c) { return IM_COL32(c.r, c.g, c.b, c.a); }
inline ImVec4 toVec4(Color c) { return ImVec4(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f); }

/// A screen rectangle [px].
struct Rect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float cx() const { return 0.5f * (x0 + x1); }
  float cy() const { return 0.5f * (y0 + y1); }
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
  bool contains(ImVec2 p) const { return p.x >= x0 && p.y >= y0 && p.x <= x1 && p.y <= y1; }
  ImVec2 centre() const { return ImVec2(cx(), cy()); }
};

/// Where the windows go this frame: the control panel left, the timeline under the map (full
/// UI), or the map alone (minimal UI, for embedding).
struct Layout {
  bool minimal = false;
  float panelWidth = 0;      ///< the control panel [px]; 0 in the minimal UI
  float timelineHeight = 0;  ///< the bottom panel [px]; 0 in the minimal UI
  Rect display;              ///< the whole window
  Rect map;                  ///< the map area
  static Layout compute(ImVec2 displaySize, bool minimal);
};

/// Screen rectangles of the named controls, as drawn in the last frame.
class ItemRects {
 public:
  /// Starts collecting a frame's rectangles; endFrame() publishes them.
  void beginFrame() { next_.clear(); }
  void endFrame() { last_.swap(next_); }
  /// Names the last ImGui item.
  void track(const std::string& name);
  /// `alias` is the same rectangle as `name` this frame ("pause" is "play").
  void alias(const std::string& alias, const std::string& name);
  /// Keeps last frame's rectangle of `name` (a combo box whose popup is open is not an item).
  void keep(const std::string& name);
  /// nullptr when it was not drawn in the last frame.
  const Rect* find(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  std::map<std::string, Rect> last_, next_;
};

constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                         ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                         ImGuiWindowFlags_NoBringToFrontOnFocus;
constexpr ImGuiWindowFlags kOverlayFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                           ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                                           ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;

}  // namespace fieldstar::app
