// fieldstar demo: the map editor.
#include "map_editor.hpp"

#include "map_view.hpp"

#include <algorithm>

namespace fieldstar::app {

void MapEditor::setBrushCost(float cost) { brushCost_ = std::clamp(cost, kMinBrushCost, kMaxBrushCost); }

MapEditor::Snapshot MapEditor::current() const {
  return Snapshot{edited_ ? grid_ : session_.world().grid(), costsEdited_ ? costs_ : session_.scene().costs};
}

void MapEditor::trimHistory() {
  while (historyBytes_ > kUndoBudgetBytes && !history_.empty()) {
    historyBytes_ -= history_.front().bytes();
    history_.pop_front();
  }
  while (historyBytes_ > kUndoBudgetBytes && !future_.empty()) {
    historyBytes_ -= future_.front().bytes();
    future_.pop_front();
  }
}

void MapEditor::remember() {
  for (const Snapshot& f : future_) historyBytes_ -= f.bytes();
  future_.clear();
  Snapshot s = current();
  const std::size_t bytes = s.bytes();
  if (bytes > kUndoBudgetBytes) return;  // a map too large to keep a copy of: no undo
  history_.push_back(std::move(s));
  historyBytes_ += bytes;
  trimHistory();
}

void MapEditor::restore(Snapshot s) {
  grid_ = std::move(s.grid);
  costs_ = std::move(s.costs);
  edited_ = costsEdited_ = true;
}

void MapEditor::beginStroke(const Vec2& at) {
  remember();
  strokeBlocks_ = tool_ == Tool::Paint;
  grid_ = session_.world().grid();
  if (tool_ == Tool::Cost) {
    costs_ = session_.scene().costs;
    if (costs_.empty()) costs_ = CostMap(grid_.width(), grid_.height());
  }
  last_ = at;
  paint(at, at);
}

void MapEditor::strokeTo(const Vec2& to) {
  paint(last_, to);
  last_ = to;
}

void MapEditor::paint(const Vec2& from, const Vec2& to) {
  if (tool_ == Tool::Cost) {
    if (costs_.width() != grid_.width() || costs_.height() != grid_.height()) return;  // the map changed mid-stroke
    costs_.fillSegment(from, to, double(brushRadius_), double(brushCost_));
    costsEdited_ = true;
    return;
  }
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
  if (costsEdited_) {
    costsEdited_ = false;
    session_.setCosts(costs_);
  }
  session_.applyEdits();
}

bool MapEditor::stepHistory(std::deque<Snapshot>& from, std::deque<Snapshot>& to) {
  if (from.empty()) return false;
  Snapshot now = current();
  historyBytes_ += now.bytes();
  to.push_back(std::move(now));
  Snapshot s = std::move(from.back());
  from.pop_back();
  historyBytes_ -= s.bytes();
  restore(std::move(s));
  trimHistory();
  return true;
}

bool MapEditor::undo() { return stepHistory(history_, future_); }
bool MapEditor::redo() { return stepHistory(future_, history_); }

bool MapEditor::onKey(SDL_Keycode key) {
  switch (key) {
    case SDLK_h: tool_ = Tool::Pan; return true;
    case SDLK_p: tool_ = Tool::Paint; return true;
    case SDLK_e: tool_ = Tool::Erase; return true;
    case SDLK_t: tool_ = Tool::Cost; return true;
    case SDLK_z: undo(); return true;
    case SDLK_y: redo(); return true;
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
  tool("cost##tool", Tool::Cost, "tool:cost");  // "cost" alone is the cost layer's checkbox id
  ImGui::SameLine();
  // The cost tool paints this terrain cost; 1 is open ground, so painting 1 clears costs.
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.6f);
  // Logarithmic: the range spans 1 to 255, and the interesting costs are the small ones.
  if (ImGui::SliderFloat("Cost", &brushCost_, kMinBrushCost, kMaxBrushCost, brushCost_ <= kMinBrushCost ? "1 (clears)" : "%.1f",
                         ImGuiSliderFlags_Logarithmic))
    setBrushCost(brushCost_);
  items.track("brush-cost");
  ImGui::SliderFloat("Brush", &brushRadius_, 0.5f, 25.0f, "%.1f cells");
  ImGui::BeginDisabled(history_.empty());
  if (ImGui::Button("Undo")) undo();
  ImGui::EndDisabled();
  items.track("undo");
  ImGui::SameLine();
  ImGui::BeginDisabled(future_.empty());
  if (ImGui::Button("Redo")) redo();
  ImGui::EndDisabled();
  items.track("redo");
  ImGui::SameLine();
  if (ImGui::Button("Undo all edits")) {
    try {
      remember();
      Scene original = loadScene(session_.scene().id);
      grid_ = std::move(original.grid);
      costs_ = std::move(original.costs);
      edited_ = costsEdited_ = true;
    } catch (const std::exception& e) {
      notices_.add(e.what());  // a map given through the JS API has no scenario to reload
    }
  }
  items.track("undo-edits");
  if (ImGui::Button("Clear costs")) {
    remember();
    costs_ = CostMap();  // cost 1 everywhere (walls stay in the map)
    costsEdited_ = true;
  }
  items.track("clear-costs");
  ImGui::SameLine();
  if (ImGui::Button("Fit view")) view.fit();
  items.track("fit");
  ImGui::TextDisabled("drag start / goal; right-drag pans,");
  ImGui::TextDisabled("wheel zooms; keys: space P E T H Z Y F C 0-3");
  const Cell c = view.cellUnderMouse();
  const World& world = session_.world();
  if (world.grid().inBounds(c)) {
    const CostMap* costs = session_.planningCosts();
    const PotentialField pf =
        PotentialField(world.distance(), fieldParamsFor(session_.config()), session_.query().goal).withCosts(costs);
    if (world.grid().blocked(c)) ImGui::Text("cell (%d, %d): obstacle", c.x, c.y);
    else if (costs != nullptr)
      ImGui::Text("cell (%d, %d): U = %.4g, cost %.3g", c.x, c.y, pf.potential(centreOf(c)), costs->cost(c.x, c.y));
    else ImGui::Text("cell (%d, %d): U = %.4g", c.x, c.y, pf.potential(centreOf(c)));
  } else {
    ImGui::TextDisabled("cell: -");
  }
}

}  // namespace fieldstar::app
