// fieldstar demo: the map editor.
#include "map_editor.hpp"

#include "map_view.hpp"

namespace fieldstar::app {

void MapEditor::beginStroke(const Vec2& at) {
  strokeBlocks_ = tool_ == Tool::Paint;
  grid_ = session_.world().grid();
  last_ = at;
  paint(at, at);
}

void MapEditor::strokeTo(const Vec2& to) {
  paint(last_, to);
  last_ = to;
}

void MapEditor::paint(const Vec2& from, const Vec2& to) {
  grid_.fillSegment(from, to, double(brushRadius_), strokeBlocks_);
  if (strokeBlocks_) {  // never bury the start or the goal
    const Scene& s = session_.scene();
    grid_.setBlocked(s.start.x, s.start.y, false);
    grid_.setBlocked(s.goal.x, s.goal.y, false);
  }
  edited_ = true;
}

void MapEditor::apply() {
  if (edited_) {
    edited_ = false;
    session_.setGrid(grid_);
  }
  session_.applyEdits();
}

bool MapEditor::onKey(SDL_Keycode key) {
  switch (key) {
    case SDLK_h: tool_ = Tool::Pan; return true;
    case SDLK_p: tool_ = Tool::Paint; return true;
    case SDLK_e: tool_ = Tool::Erase; return true;
    default: return false;
  }
}

void MapEditor::draw(ItemRects& items, MapView& view) {
  auto tool = [&](const char* label, Tool t, const char* id) {
    if (ImGui::RadioButton(label, tool_ == t)) tool_ = t;
    items.track(id);
  };
  tool("pan", Tool::Pan, "tool:pan");
  ImGui::SameLine();
  tool("paint", Tool::Paint, "tool:paint");
  ImGui::SameLine();
  tool("erase", Tool::Erase, "tool:erase");
  ImGui::SliderFloat("Brush", &brushRadius_, 0.5f, 25.0f, "%.1f cells");
  if (ImGui::Button("Undo all edits")) {
    try {
      grid_ = loadScene(session_.scene().id).grid;
      edited_ = true;
    } catch (const std::exception& e) {
      notices_.add(e.what());  // a map given through the JS API has no scenario to reload
    }
  }
  items.track("undo-edits");
  ImGui::SameLine();
  if (ImGui::Button("Fit view")) view.fit();
  items.track("fit");
  ImGui::TextDisabled("drag start / goal; right-drag pans,");
  ImGui::TextDisabled("wheel zooms; keys: space P E H F C 0-3");
  const Cell c = view.cellUnderMouse();
  const World& world = session_.world();
  if (world.grid().inBounds(c)) {
    const PotentialField pf(world.distance(), session_.config().field, session_.query().goal);
    if (world.grid().blocked(c))
      ImGui::Text("cell (%d, %d): obstacle", c.x, c.y);
    else
      ImGui::Text("cell (%d, %d): U = %.4g", c.x, c.y, pf.potential(centreOf(c)));
  } else {
    ImGui::TextDisabled("cell: -");
  }
}

}  // namespace fieldstar::app
