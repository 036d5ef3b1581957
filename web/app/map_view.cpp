// fieldstar demo: the map view.
#include "map_view.hpp"

#include "map_editor.hpp"

#include <algorithm>
#include <cmath>

namespace fieldstar::app {

namespace {

float dist2(ImVec2 a, ImVec2 b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }

/// DebugDraw onto an ImGui draw list. Lines get at least 3 px, points at least 6 px; runs of
/// sub-pixel segments are merged so long paths stay cheap at low zoom.
class ViewDraw : public DebugDraw {
 public:
  ViewDraw(ImDrawList* dl, const View& view, const Layers& layers) : dl_(dl), view_(view), layers_(layers) {}
  bool wants(DebugLayer layer) const override {
    switch (layer) {
      case DebugLayer::Path: return layers_.path;
      case DebugLayer::Markers: return layers_.markers;
      case DebugLayer::Basin: return layers_.basin;
      case DebugLayer::RawPath: return layers_.raw;
    }
    return true;
  }
  void line(const Vec2& a, const Vec2& b, Color color, float widthCells) override {
    ImVec2 sa = view_.toScreen(a);
    const ImVec2 sb = view_.toScreen(b);
    const ImU32 col = toU32(color);
    const float t = std::max(3.0f, widthCells * view_.scale);
    if (carry_ && col == carryColor_ && t == carryWidth_ && dist2(sa, carryEnd_) < 0.01f) sa = carryStart_;
    if (dist2(sa, sb) < 2.25f) {
      carry_ = true;
      carryStart_ = sa;
      carryEnd_ = sb;
      carryColor_ = col;
      carryWidth_ = t;
      return;
    }
    carry_ = false;
    dl_->AddLine(sa, sb, col, t);
  }
  void point(const Vec2& p, float radiusCells, Color color) override {
    const ImVec2 s = view_.toScreen(p);
    const float r = std::max(6.0f, radiusCells * view_.scale);
    dl_->AddCircleFilled(s, r, toU32(color));
    dl_->AddCircle(s, r, IM_COL32(0, 0, 0, 220), 0, 1.5f);
  }
  void cell(Cell c, Color color) override {
    dl_->AddRectFilled(view_.toScreen(Vec2(c.x - 0.5, c.y - 0.5)), view_.toScreen(Vec2(c.x + 0.5, c.y + 0.5)), toU32(color));
  }

 private:
  ImDrawList* dl_;
  const View& view_;
  const Layers& layers_;
  bool carry_ = false;
  ImVec2 carryStart_, carryEnd_;
  ImU32 carryColor_ = 0;
  float carryWidth_ = 0;
};

}  // namespace

void drawPath(ImDrawList* dl, const View& view, const std::vector<Vec2>& path, int first, int last, ImU32 col, float width) {
  if (path.empty()) return;
  first = std::max(first, 0);
  last = std::min(last, int(path.size()) - 1);
  ImVec2 prev = view.toScreen(path[std::size_t(first)]);
  for (int i = first + 1; i <= last; ++i) {
    const ImVec2 s = view.toScreen(path[std::size_t(i)]);
    if (dist2(prev, s) < 2.25f && i != last) continue;
    dl->AddLine(prev, s, col, width);
    prev = s;
  }
}

void drawRun(const MapCanvas& canvas, const Planner& planner, const Layers& layers) {
  ViewDraw draw(canvas.drawList, canvas.view, layers);
  planner.debugDraw(draw);
}

MapView::MapView(Session& session, MapEditor& editor) : session_(session), editor_(editor) {}

void MapView::addOverlay(MapOverlay* overlay, MapOverlay::Depth depth) { overlays_[int(depth)].push_back(overlay); }

void MapView::layout(const Layout& layout) {
  area_ = layout.map;
  minimal_ = layout.minimal;
  const ImVec2 size(area_.width(), area_.height());
  if (autoFit_ || size.x != lastSize_.x || size.y != lastSize_.y) {
    if (autoFit_ || lastSize_.x <= 0) fitView();
    lastSize_ = size;
  }
}

void MapView::fitView() {
  // Below the status overlay (two lines of text; three in the minimal UI, before its height is
  // known), 8 px margins elsewhere.
  const float top = topReserve_ > 0.0f ? topReserve_ : minimal_ ? 80.0f : 58.0f;
  const float aw = std::max(1.0f, area_.width() - 16.0f);
  const float ah = std::max(1.0f, area_.height() - top - std::max(8.0f, bottomReserve_));
  const OccupancyGrid& grid = session_.world().grid();
  const int w = std::max(1, grid.width()), h = std::max(1, grid.height());
  view_.scale = std::min(aw / float(w), ah / float(h));
  view_.origin.x = area_.cx() - 0.5f * float(w) * view_.scale;
  view_.origin.y = area_.y0 + top + 0.5f * (ah - float(h) * view_.scale);
}

void MapView::zoomAt(ImVec2 s, float factor) {
  const float next = std::clamp(view_.scale * factor, 0.05f, 200.0f);
  factor = next / view_.scale;
  view_.origin.x = s.x - (s.x - view_.origin.x) * factor;
  view_.origin.y = s.y - (s.y - view_.origin.y) * factor;
  view_.scale = next;
  autoFit_ = false;
}

void MapView::centreOn(const Vec2& p) {
  const ImVec2 s = view_.toScreen(p);
  view_.origin.x += area_.cx() - s.x;
  view_.origin.y += area_.cy() - s.y;
  autoFit_ = false;
}

void MapView::draw(const Layers& layers) const {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  dl->PushClipRect(ImVec2(area_.x0, area_.y0), ImVec2(area_.x1, area_.y1), true);
  const OccupancyGrid& grid = session_.world().grid();
  const ImVec2 a = view_.toScreen(Vec2(-0.5, -0.5)), b = view_.toScreen(Vec2(grid.width() - 0.5, grid.height() - 0.5));
  dl->AddRectFilled(ImVec2(a.x - 2, a.y - 2), ImVec2(b.x + 2, b.y + 2), IM_COL32(90, 90, 96, 255));
  const MapCanvas canvas{dl, view_, area_};
  for (const MapOverlay* o : overlays_[int(MapOverlay::Depth::Field)]) o->drawOnMap(canvas);
  const auto& paths = overlays_[int(MapOverlay::Depth::Paths)];
  if (std::none_of(paths.begin(), paths.end(), [](const MapOverlay* o) { return o->replacesRunPath(); }))
    drawRun(canvas, session_.planner(), layers);
  for (const MapOverlay* o : paths) o->drawOnMap(canvas);
  drawMarkers(dl);
  for (const MapOverlay* o : overlays_[int(MapOverlay::Depth::Top)]) o->drawOnMap(canvas);
  dl->PopClipRect();
}

namespace {
float markerRadius(const View& view) { return std::max(7.0f, 1.3f * view.scale); }
}  // namespace

std::vector<Rect> MapView::markerRects() const {
  std::vector<Rect> out;
  const float r = markerRadius(view_);
  for (const auto& [cell, label] : {std::pair{session_.scene().start, "start"}, std::pair{session_.scene().goal, "goal"}}) {
    const ImVec2 s = view_.toScreen(centreOf(cell));
    const float labelW = ImGui::CalcTextSize(label).x;
    out.push_back(Rect{s.x - r - 2, s.y - r - 4, s.x + r + 4 + labelW, s.y + r + 2});
  }
  return out;
}

void MapView::drawMarkers(ImDrawList* dl) const {
  auto marker = [&](Cell c, Color color, const char* label) {
    const ImVec2 s = view_.toScreen(centreOf(c));
    const float r = markerRadius(view_);
    dl->AddCircleFilled(s, r, toU32(color));
    dl->AddCircle(s, r, IM_COL32(255, 255, 255, 255), 0, 2.0f);
    dl->AddText(ImVec2(s.x + r + 2, s.y - r - 2), IM_COL32(255, 255, 255, 255), label);
  };
  marker(session_.scene().start, palette::start, "start");
  marker(session_.scene().goal, palette::goal, "goal");
}

void MapView::onMouseDown(const SDL_MouseButtonEvent& e) {
  mouseInside_ = true;
  mouse_ = ImVec2(float(e.x), float(e.y));
  if (drag_ != Drag::None || ImGui::GetIO().WantCaptureMouse || !area_.contains(mouse_)) return;
  if (e.button == SDL_BUTTON_LEFT) {
    const char end = endAt(mouse_);
    if (end == 'g') {
      drag_ = Drag::Goal;
    } else if (end == 's') {
      drag_ = Drag::Start;
    } else if (input_ != nullptr && input_->mapPress(view_.toCell(mouse_), mouse_, view_)) {
      drag_ = Drag::Input;
    } else if (!editor_.painting()) {
      drag_ = Drag::Pan;
    } else {
      drag_ = Drag::Stroke;
      editor_.beginStroke(view_.toCell(mouse_));
    }
  } else if (e.button == SDL_BUTTON_RIGHT || e.button == SDL_BUTTON_MIDDLE) {
    drag_ = Drag::Pan;
  }
}

void MapView::onMouseMove(int x, int y) {
  mouseInside_ = true;
  const ImVec2 now{float(x), float(y)};
  const ImVec2 delta(now.x - mouse_.x, now.y - mouse_.y);
  mouse_ = now;
  switch (drag_) {
    case Drag::Pan: panBy(delta); break;
    case Drag::Stroke: editor_.strokeTo(view_.toCell(now)); break;
    case Drag::Input: input_->mapDrag(view_.toCell(now)); break;
    case Drag::Start:
    case Drag::Goal: dragEndTo(drag_ == Drag::Start ? 's' : 'g', now); break;
    case Drag::None: break;
  }
}

char MapView::endAt(ImVec2 p) const {
  const float grab = std::max(10.0f, view_.scale * 1.6f);
  auto near = [&](Cell c) {
    const ImVec2 s = view_.toScreen(centreOf(c));
    return std::hypot(s.x - p.x, s.y - p.y) <= grab;
  };
  if (near(session_.scene().goal)) return 'g';
  if (near(session_.scene().start)) return 's';
  return 0;
}

void MapView::dragEndTo(char end, ImVec2 p) {
  const Cell c = cellOf(view_.toCell(p));
  const Scene& scene = session_.scene();
  const Cell target = end == 's' ? scene.start : scene.goal;
  const Cell other = end == 's' ? scene.goal : scene.start;
  if (!session_.world().grid().free(c) || c == target || c == other) return;
  if (end == 's') session_.moveStart(c);
  else session_.moveGoal(c);
}

void MapView::panBy(ImVec2 delta) {
  view_.origin.x += delta.x;
  view_.origin.y += delta.y;
  autoFit_ = false;
}

void MapView::onMouseUp(const SDL_MouseButtonEvent& e) {
  mouse_ = ImVec2(float(e.x), float(e.y));
  if (drag_ == Drag::Input) input_->mapRelease();
  drag_ = Drag::None;
}

void MapView::onWheel(const SDL_MouseWheelEvent& e) {
  if (!ImGui::GetIO().WantCaptureMouse && e.y != 0) zoomAt(mouse_, std::pow(1.2f, float(e.y)));
}

bool MapView::onKey(SDL_Keycode key) {
  switch (key) {
    case SDLK_f: autoFit_ = true; return true;
    case SDLK_PLUS:
    case SDLK_EQUALS:
    case SDLK_KP_PLUS: zoomAt(area_.centre(), 1.25f); return true;
    case SDLK_MINUS:
    case SDLK_KP_MINUS: zoomAt(area_.centre(), 0.8f); return true;
    default: return false;
  }
}

}  // namespace fieldstar::app
