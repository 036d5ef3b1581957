// fieldstar demo: layout and item rectangles.
#include "ui.hpp"

#include <algorithm>
#include <cmath>

namespace fieldstar::app {

namespace {
/// The compact layout's sheet: a share of the window's height, leaving the map at least this [px];
/// below that the sheet takes the whole window under the bar.
constexpr float kSheetShare = 0.55f;
constexpr float kMapAboveSheetMin = 200.0f;
}  // namespace

Layout Layout::compute(ImVec2 size, bool minimal, Sheet sheet) {
  Layout l;
  l.minimal = minimal;
  l.display = Rect{0, 0, size.x, size.y};
  if (minimal) {
    l.mode = Mode::Minimal;
    l.map = l.display;
  } else if (size.x < kCompactBelowWidth) {
    l.mode = Mode::Compact;
    l.compact = true;
    l.sheet = sheet;
    l.bar = Rect{0, 0, size.x, std::min(kBarHeight, size.y)};
    l.map = Rect{0, l.bar.y1, size.x, size.y};
    if (sheet != Sheet::None) {
      const float below = size.y - l.bar.y1;
      float sheetH = std::round(below * kSheetShare);
      if (below - sheetH < kMapAboveSheetMin) sheetH = below;
      const Rect r{0, size.y - sheetH, size.x, size.y};
      (sheet == Sheet::Controls ? l.panel : l.timeline) = r;
      l.map.y1 = r.y0;
    }
  } else {
    l.panelWidth = std::clamp(size.x * 0.3f, 250.0f, 340.0f);
    l.timelineHeight = std::clamp(size.y * 0.26f, 120.0f, 220.0f);
    l.map = Rect{l.panelWidth, 0, size.x, size.y - l.timelineHeight};
    l.panel = Rect{0, 0, l.panelWidth, size.y};
    l.timeline = Rect{l.panelWidth, l.map.y1, size.x, size.y};
  }
  return l;
}

const char* layoutModeName(Layout::Mode mode) {
  switch (mode) {
    case Layout::Mode::Wide: return "wide";
    case Layout::Mode::Compact: return "compact";
    case Layout::Mode::Minimal: return "minimal";
  }
  return "?";
}

const char* sheetName(Layout::Sheet sheet) {
  switch (sheet) {
    case Layout::Sheet::None: return "none";
    case Layout::Sheet::Controls: return "controls";
    case Layout::Sheet::Timeline: return "timeline";
  }
  return "?";
}

void ItemRects::track(const std::string& name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  next_[name] = Rect{a.x, a.y, b.x, b.y};
}

void ItemRects::trackWindow(const std::string& name) {
  const ImVec2 p = ImGui::GetWindowPos(), s = ImGui::GetWindowSize();
  next_["window:" + name] = Rect{p.x, p.y, p.x + s.x, p.y + s.y};
}

void ItemRects::alias(const std::string& alias, const std::string& name) { next_[alias] = next_[name]; }

void ItemRects::keep(const std::string& name) {
  if (const Rect* r = find(name)) next_[name] = *r;
}

const Rect* ItemRects::find(const std::string& name) const {
  const auto it = last_.find(name);
  return it == last_.end() ? nullptr : &it->second;
}

std::vector<std::string> ItemRects::names() const {
  std::vector<std::string> names;
  for (const auto& kv : last_) names.push_back(kv.first);
  return names;
}

}  // namespace fieldstar::app
