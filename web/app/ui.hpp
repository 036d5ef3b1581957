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

/// Where the windows go this frame. Wide (full UI, at least kCompactBelowWidth px wide): the
/// control panel left, the timeline under the map. Compact (full UI on a phone or in a narrow
/// column): the map takes the width under a bar of buttons, and the control panel or the timeline
/// opens as a sheet over the bottom of the window, the map shrinking above it (or, in a window too
/// low for both, in place of it). Minimal (embedding): the map alone. Nothing here overlaps.
struct Layout {
  enum class Mode : std::uint8_t { Wide, Compact, Minimal };
  /// What the compact layout's sheet shows.
  enum class Sheet : std::uint8_t { None, Controls, Timeline };
  static constexpr float kCompactBelowWidth = 700.0f;  ///< [px]
  static constexpr float kBarHeight = 32.0f;           ///< the compact layout's button bar [px]

  Mode mode = Mode::Wide;
  Sheet sheet = Sheet::None;
  bool minimal = false;
  bool compact = false;      ///< mode == Compact
  float panelWidth = 0;      ///< the wide layout's control panel [px]; 0 otherwise
  float timelineHeight = 0;  ///< the wide layout's bottom panel [px]; 0 otherwise
  Rect display;              ///< the whole window
  Rect map;                  ///< the map area (empty while a compact sheet takes the whole window)
  Rect panel;                ///< the control panel (wide: the left column; compact: the open sheet)
  Rect timeline;             ///< the timeline panel (wide: under the map; compact: the open sheet)
  Rect bar;                  ///< the compact layout's button bar; empty otherwise
  static Layout compute(ImVec2 displaySize, bool minimal, Sheet sheet = Sheet::None);
};

/// "wide", "compact", "minimal"; "none", "controls", "timeline".
const char* layoutModeName(Layout::Mode mode);
const char* sheetName(Layout::Sheet sheet);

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
  /// Names the current ImGui window "window:NAME" (call between its Begin() and End()).
  void trackWindow(const std::string& name);

 private:
  std::map<std::string, Rect> last_, next_;
};

constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                         ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
constexpr ImGuiWindowFlags kOverlayFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                           ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                                           ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;

}  // namespace fieldstar::app
