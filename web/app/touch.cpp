// fieldstar demo: touch on the map.
#include "touch.hpp"

#include <imgui_internal.h>  // the windows' rectangles: where a finger lands

#include <algorithm>
#include <cmath>

namespace fieldstar::app {

namespace {
ImVec2 mid(ImVec2 a, ImVec2 b) { return ImVec2(0.5f * (a.x + b.x), 0.5f * (a.y + b.y)); }
float span(ImVec2 a, ImVec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }
/// True when `p` is on a Dear ImGui window (a panel, the status line, the notices, the legend) as
/// drawn in the last frame. ImGui's WantCaptureMouse says where the mouse was, not the finger.
bool onWindow(ImVec2 p) {
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  for (int i = 0; i < g.Windows.Size; ++i) {
    const ImGuiWindow* w = g.Windows[i];
    if (w->WasActive && !w->Hidden && (w->Flags & ImGuiWindowFlags_NoInputs) == 0 && w->Rect().Contains(p)) return true;
  }
  return false;
}
/// Below this finger distance [px] a pinch does not zoom (the ratio would be noise).
constexpr float kMinPinchSpan = 8.0f;
}  // namespace

TouchInput::Finger* TouchInput::find(SDL_FingerID id) {
  for (Finger& f : fingers_)
    if (f.id == id) return &f;
  return nullptr;
}

void TouchInput::onFinger(const SDL_TouchFingerEvent& e, ImVec2 windowSize) {
  const ImVec2 p(e.x * windowSize.x, e.y * windowSize.y);
  switch (e.type) {
    case SDL_FINGERDOWN: {
      if (find(e.fingerId) != nullptr || fingers_.size() >= 2) return;
      if (fingers_.empty()) {
        // A first finger on the controls belongs to Dear ImGui (through SDL's mouse emulation).
        if (!map_.area().contains(p) || onWindow(p)) return;
        fingers_.push_back({e.fingerId, p});
        const char end = map_.endAt(p);
        gesture_ = end == 'g' ? Gesture::Goal : end == 's' ? Gesture::Start : Gesture::Pan;
      } else {
        fingers_.push_back({e.fingerId, p});
        gesture_ = Gesture::Pinch;  // a dragged end stays where it was moved to
        ++pinches_;
      }
      break;
    }
    case SDL_FINGERMOTION: {
      Finger* f = find(e.fingerId);
      if (f == nullptr) return;
      if (gesture_ == Gesture::Pinch && fingers_.size() == 2) {
        const ImVec2 midBefore = mid(fingers_[0].at, fingers_[1].at);
        const float spanBefore = span(fingers_[0].at, fingers_[1].at);
        f->at = p;
        const ImVec2 midNow = mid(fingers_[0].at, fingers_[1].at);
        const float spanNow = span(fingers_[0].at, fingers_[1].at);
        map_.panBy(ImVec2(midNow.x - midBefore.x, midNow.y - midBefore.y));
        if (spanBefore >= kMinPinchSpan && spanNow >= kMinPinchSpan) map_.zoomAt(midNow, spanNow / spanBefore);
        return;
      }
      const ImVec2 delta(p.x - f->at.x, p.y - f->at.y);
      f->at = p;
      if (gesture_ == Gesture::Pan) map_.panBy(delta);
      else if (gesture_ == Gesture::Start || gesture_ == Gesture::Goal) map_.dragEndTo(gesture_ == Gesture::Start ? 's' : 'g', p);
      break;
    }
    case SDL_FINGERUP: {
      const auto it = std::find_if(fingers_.begin(), fingers_.end(), [&](const Finger& f) { return f.id == e.fingerId; });
      if (it == fingers_.end()) return;
      fingers_.erase(it);
      // The finger left after a pinch pans on from where it is (no jump).
      gesture_ = fingers_.empty() ? Gesture::None : Gesture::Pan;
      break;
    }
    default: break;
  }
}

nlohmann::json TouchInput::toJson() const {
  static constexpr const char* kNames[] = {"none", "pan", "start", "goal", "pinch"};
  return {{"fingers", fingers_.size()}, {"gesture", kNames[int(gesture_)]}, {"pinches", pinches_}};
}

}  // namespace fieldstar::app
