// fieldstar demo: the `steps` layer.
#include "step_layer.hpp"

#include <algorithm>

namespace fieldstar::app {

namespace {
// Light strokes over a dark halo: readable on every colour of the heat map's colormaps.
constexpr ImU32 kHalo = IM_COL32(0, 0, 0, 170);
constexpr ImU32 kDisc = IM_COL32(255, 255, 255, 220);
constexpr ImU32 kStep = IM_COL32(255, 236, 120, 255);
}  // namespace

void StepLayer::runEvent(const Event& event) {
  if (event.type == EventType::ApfStep) steps_.push_back({event.to, event.at, event.value});
}

std::size_t StepLayer::discCount() const {
  return std::size_t(std::count_if(steps_.begin(), steps_.end(), [](const Step& s) { return s.freeRadius > 0.0; }));
}

void StepLayer::drawOnMap(const MapCanvas& canvas) const {
  drawnDiscs_ = 0;
  if (!layers_.steps) return;
  ImDrawList* dl = canvas.drawList;
  for (const Step& s : steps_) {
    if (s.freeRadius <= 0.0) continue;
    const ImVec2 c = canvas.view.toScreen(s.from);
    const float r = float(s.freeRadius) * canvas.view.scale;
    dl->AddCircle(c, r, kHalo, 0, 3.0f);
    dl->AddCircle(c, r, kDisc, 0, 1.2f);
    ++drawnDiscs_;
  }
  for (const Step& s : steps_) {
    const ImVec2 a = canvas.view.toScreen(s.from), b = canvas.view.toScreen(s.to);
    dl->AddLine(a, b, kHalo, 4.0f);
    dl->AddLine(a, b, kStep, 2.0f);
    dl->AddCircleFilled(a, 2.5f, kStep);
  }
}

nlohmann::json StepLayer::toJson() const {
  double maxRadius = 0.0;
  for (const Step& s : steps_) maxRadius = std::max(maxRadius, s.freeRadius);
  return {{"shown", layers_.steps},
          {"steps", steps_.size()},
          {"discs", discCount()},
          {"drawn_discs", drawnDiscs_},
          {"max_radius", maxRadius}};
}

}  // namespace fieldstar::app
