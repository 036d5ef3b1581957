// fieldstar demo: layout and item rectangles.
#include "ui.hpp"

#include <algorithm>

namespace fieldstar::app {

Layout Layout::compute(ImVec2 size, bool minimal) {
  Layout l;
  l.minimal = minimal;
  l.display = Rect{0, 0, size.x, size.y};
  if (minimal) {
    l.map = l.display;
  } else {
    l.panelWidth = std::clamp(size.x * 0.3f, 250.0f, 340.0f);
    l.timelineHeight = std::clamp(size.y * 0.26f, 120.0f, 220.0f);
    l.map = Rect{l.panelWidth, 0, size.x, size.y - l.timelineHeight};
  }
  return l;
}

void ItemRects::track(const std::string& name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  next_[name] = Rect{a.x, a.y, b.x, b.y};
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
