// fieldstar demo: the boxes over the map.
#include "overlays.hpp"

#include <algorithm>
#include <limits>

namespace fieldstar::app {

namespace {
constexpr float kMargin = 10.0f;  // from the map area's edge [px]
constexpr float kGap = 4.0f;      // between boxes stacked in one corner [px]
constexpr float kParked = 1e5f;   // a box being measured is this far off the screen [px]
}  // namespace

bool overlaps(const Rect& a, const Rect& b) { return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1; }

void OverlayPlacer::beginFrame(const Rect& map, std::vector<Rect> keepClear) {
  map_ = map;
  keepClear_ = std::move(keepClear);
  current_.clear();
  placed_.clear();
  parked_.clear();
  std::fill(std::begin(stack_), std::end(stack_), 0.0f);
  covered_ = 0;
}

Rect OverlayPlacer::candidate(Corner corner, float width, float height) const {
  const float taken = stack_[int(corner)];
  const bool left = corner == Corner::TopLeft || corner == Corner::BottomLeft;
  const bool top = corner == Corner::TopLeft || corner == Corner::TopRight;
  const float x0 = left ? map_.x0 + kMargin : map_.x1 - kMargin - width;
  const float y0 = top ? map_.y0 + kMargin + taken : map_.y1 - kMargin - taken - height;
  return Rect{x0, y0, x0 + width, y0 + height};
}

int OverlayPlacer::coverCount(const Rect& r) const {
  int n = 0;
  for (const Rect& k : keepClear_) n += overlaps(r, k) ? 1 : 0;
  return n;
}

int OverlayPlacer::overlapCount(const Rect& r) const {
  int n = 0;
  for (const Rect& p : placed_) n += overlaps(r, p) ? 1 : 0;
  return n;
}

void OverlayPlacer::place(const std::string& name, const std::vector<Corner>& order) {
  if (order.empty()) return;
  const Rect* before = last(name);
  if (before == nullptr) {  // its size is not known yet: drawn off the screen once, to measure it
    parked_.push_back(name);
    ImGui::SetNextWindowPos(ImVec2(-kParked, -kParked), ImGuiCond_Always);
    return;
  }
  const float w = before->width(), h = before->height();
  // A corner where the box lies over another box scores worse than any where it covers a marker.
  constexpr int kOverBox = 1000;
  Corner best = order.front();
  int bestScore = std::numeric_limits<int>::max();
  for (const Corner c : order) {
    const Rect r = candidate(c, w, h);
    const int score = coverCount(r) + kOverBox * overlapCount(r);
    if (score < bestScore) {
      best = c;
      bestScore = score;
    }
    if (score == 0) break;
  }
  const Rect r = candidate(best, w, h);
  stack_[int(best)] += h + kGap;
  placed_.push_back(r);
  covered_ += coverCount(r);
  // Pinned by its corner (the pivot), so a box whose size changed since the last frame (its
  // content grew) still ends at the map's margin, not past it.
  const bool left = best == Corner::TopLeft || best == Corner::BottomLeft;
  const bool top = best == Corner::TopLeft || best == Corner::TopRight;
  ImGui::SetNextWindowPos(ImVec2(left ? r.x0 : r.x1, top ? r.y0 : r.y1), ImGuiCond_Always,
                          ImVec2(left ? 0.0f : 1.0f, top ? 0.0f : 1.0f));
}

void OverlayPlacer::drawn(const std::string& name) {
  const ImVec2 p = ImGui::GetWindowPos(), s = ImGui::GetWindowSize();
  const Rect r{p.x, p.y, p.x + s.x, p.y + s.y};
  if (std::find(parked_.begin(), parked_.end(), name) == parked_.end()) current_[name] = r;
  // Not the size of a window that (re)appears: for a new one it is ImGui's 32x32 guess.
  if (!ImGui::IsWindowAppearing()) last_[name] = r;
}

const Rect* OverlayPlacer::last(const std::string& name) const {
  const auto it = last_.find(name);
  return it == last_.end() ? nullptr : &it->second;
}

}  // namespace fieldstar::app
