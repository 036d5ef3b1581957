// fieldstar demo: the handoff timeline.
#include "timeline.hpp"

#include "algorithms.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fieldstar::app {

namespace {
/// Below this width [px] the table keeps its columns' widths and scrolls sideways.
constexpr float kTableMinWidth = 620.0f;

ImU32 eventColor(EventType t) {
  switch (t) {
    case EventType::LocalMinimum: return toU32(palette::localMinimum);
    case EventType::HandoffToAStar: return toU32(palette::astarPath);
    case EventType::HandoffToApf: return toU32(palette::apfPath);
    case EventType::BorderPoint: return toU32(palette::borderPoint);
    case EventType::BorderRejected: return IM_COL32(150, 150, 150, 255);
    case EventType::RepulsiveGainChanged: return IM_COL32(190, 120, 255, 255);
    case EventType::Oscillation: return IM_COL32(120, 200, 255, 255);
    case EventType::Finished: return IM_COL32(255, 255, 255, 255);
    case EventType::Replan: return IM_COL32(255, 105, 180, 255);
    default: return IM_COL32(200, 200, 200, 160);
  }
}

/// The event table's meaning of `value` and `to` for the type: the value column's tooltip.
std::string eventMeaning(EventType t) {
  const EventInfo& info = eventInfo(t);
  std::string text;
  if (!info.valueMeaning.empty()) text = "value: " + std::string(info.valueMeaning);
  if (!info.toMeaning.empty()) text += (text.empty() ? "" : "\n") + std::string("to: ") + std::string(info.toMeaning);
  return text;
}
}  // namespace

void Timeline::select(int index) {
  selected_ = index;
  view_.centreOn(events()[std::size_t(index)].at);
}

void Timeline::draw(ItemRects& items) {
  const bool simulated = this->simulated();
  ImGui::Text("%zu events", events().size());
  ImGui::SameLine();
  if (simulated)
    ImGui::TextDisabled(
        "(along simulated time; every plan's events and the replans with their reason; a replan's iteration is its tick)");
  else ImGui::TextDisabled("(iteration = APF steps + A* expansions so far; click an event to centre the view on it)");
  drawStrip(items);
  drawTable(items);
}

double Timeline::stripTotal(float& progress) const {
  const PlanResult& r = session_.result();
  if (simulated()) {  // the strip is the run's time so far [s]
    progress = 1.0f;
    return std::max(simulation_->simulation() != nullptr ? simulation_->simulation()->time() : 0.0, 1e-9);
  }
  double total = double(std::max<std::int64_t>(1, r.iterations + r.expansions));
  for (const Event& e : events()) total = std::max(total, double(e.iteration));
  progress = float(double(r.iterations + r.expansions) / total);
  return total;
}

void Timeline::drawStrip(ItemRects& items) {
  const bool simulated = this->simulated();
  const auto& events = this->events();
  // Planner time [ms] of each event; simulated time [s] while the robot is simulated.
  const auto& times = simulated ? simulation_->eventTimes() : session_.eventTimesMs();
  // The strip: one tick per event along the run's work.
  const float stripH = 26.0f;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const float stripW = std::max(50.0f, ImGui::GetContentRegionAvail().x);
  ImGui::InvisibleButton("##strip", ImVec2(stripW, stripH));
  items.track("timeline-strip");
  const bool stripHovered = ImGui::IsItemHovered();
  const bool stripClicked = ImGui::IsItemClicked();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, ImVec2(p0.x + stripW, p0.y + stripH), IM_COL32(40, 40, 46, 255), 3.0f);
  float progress = 0.0f;
  const double total = stripTotal(progress);
  dl->AddRectFilled(ImVec2(p0.x, p0.y + stripH - 4), ImVec2(p0.x + stripW * progress, p0.y + stripH),
                    IM_COL32(120, 120, 140, 255));
  if (replayIteration_ >= 0) {  // the replay's cursor
    const float x = p0.x + 4.0f + (stripW - 8.0f) * float(double(replayIteration_) / total);
    dl->AddTriangleFilled(ImVec2(x - 5, p0.y), ImVec2(x + 5, p0.y), ImVec2(x, p0.y + 7), IM_COL32(255, 255, 255, 255));
  }
  const float mouseX = ImGui::GetIO().MousePos.x;
  int hovered = -1;
  float bestDx = 6.0f;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const Event& e = events[i];
    const double along = simulated ? (i < times.size() ? times[i] : 0.0) : double(e.iteration);
    const float x = p0.x + 4.0f + (stripW - 8.0f) * float(along / total);
    const float top = eventInfo(e.type).major ? p0.y + 2.0f : p0.y + 10.0f;
    dl->AddLine(ImVec2(x, top), ImVec2(x, p0.y + stripH - 5.0f), eventColor(e.type), int(i) == selected_ ? 4.0f : 2.0f);
    if (stripHovered && std::abs(mouseX - x) < bestDx) {
      bestDx = std::abs(mouseX - x);
      hovered = int(i);
    }
  }
  if (hovered >= 0) {
    const Event& e = events[std::size_t(hovered)];
    ImGui::SetTooltip("#%d %s at (%.1f, %.1f), iteration %lld", hovered, eventLabel(e).c_str(), e.at.x(), e.at.y(),
                      (long long)e.iteration);
    if (stripClicked) select(hovered);
  }
}

void Timeline::drawTable(ItemRects& items) {
  const auto& events = this->events();
  // Narrower than the columns need (a phone): every column keeps its width and the table scrolls
  // sideways, the row number staying in view.
  const bool narrow = ImGui::GetContentRegionAvail().x < kTableMinWidth;
  const ImGuiTableFlags tf =
      ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_Resizable |
      (narrow ? ImGuiTableFlags_ScrollX | ImGuiTableFlags_SizingFixedFit : ImGuiTableFlags_SizingStretchProp);
  const ImGuiTableColumnFlags stretch = narrow ? ImGuiTableColumnFlags_WidthFixed : ImGuiTableColumnFlags_None;
  if (!ImGui::BeginTable("events", 7, tf, ImVec2(0, ImGui::GetContentRegionAvail().y))) return;
  ImGui::TableSetupScrollFreeze(1, 1);
  ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed, 36.0f);
  ImGui::TableSetupColumn("iteration", ImGuiTableColumnFlags_WidthFixed, 70.0f);
  ImGui::TableSetupColumn(simulated() ? "time [s]" : "time [ms]", ImGuiTableColumnFlags_WidthFixed, 70.0f);
  ImGui::TableSetupColumn("event", stretch, narrow ? 190.0f : 0.0f);
  ImGui::TableSetupColumn("planner", ImGuiTableColumnFlags_WidthFixed, 95.0f);
  ImGui::TableSetupColumn("position", ImGuiTableColumnFlags_WidthFixed, 110.0f);
  ImGui::TableSetupColumn("value", stretch, narrow ? 190.0f : 0.0f);
  ImGui::TableHeadersRow();
  ImGuiListClipper clipper;
  clipper.Begin(int(events.size()));
  const bool scrollToReplay = replayScroll_ && replayRow_ >= 0 && replayRow_ < int(events.size());
  if (scrollToReplay) clipper.ForceDisplayRangeByIndices(replayRow_, replayRow_ + 1);
  replayScroll_ = false;
  while (clipper.Step())
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) drawRow(items, i, scrollToReplay && i == replayRow_);
  ImGui::EndTable();
}

void Timeline::drawRow(ItemRects& items, int i, bool scrollHere) {
  const auto& times = simulated() ? simulation_->eventTimes() : session_.eventTimesMs();
  const Event& e = events()[std::size_t(i)];
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  char id[32];
  std::snprintf(id, sizeof id, "%d", i);
  if (ImGui::Selectable(id, selected_ == i || replayRow_ == i, ImGuiSelectableFlags_SpanAllColumns)) select(i);
  if (scrollHere) ImGui::SetScrollHereY(0.5f);
  items.track(std::string("event:") + id);
  ImGui::TableNextColumn();
  ImGui::Text("%lld", (long long)e.iteration);
  ImGui::TableNextColumn();
  if (std::size_t(i) < times.size()) ImGui::Text("%.2f", times[std::size_t(i)]);
  else ImGui::TextDisabled("-");
  ImGui::TableNextColumn();
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(eventColor(e.type)), "%s", eventLabel(e).c_str());
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(std::string(algorithmLabel(e.algorithm)).c_str());
  ImGui::TableNextColumn();
  ImGui::Text("(%.1f, %.1f)", e.at.x(), e.at.y());
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(eventDetail(e).c_str());
  const std::string legend = eventMeaning(e.type);
  if (!legend.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", legend.c_str());
}

void Timeline::drawOnMap(const MapCanvas& canvas) const {
  const auto& events = this->events();
  if (selected_ < 0 || selected_ >= int(events.size())) return;
  const ImVec2 s = canvas.view.toScreen(events[std::size_t(selected_)].at);
  const float t = float(ImGui::GetTime());
  const float r = 12.0f + 4.0f * std::sin(t * 6.0f);
  ImDrawList* dl = canvas.drawList;
  dl->AddCircle(s, r, IM_COL32(255, 255, 255, 255), 0, 2.5f);
  dl->AddLine(ImVec2(s.x - r - 6, s.y), ImVec2(s.x - r + 3, s.y), IM_COL32(255, 255, 255, 255), 2.0f);
  dl->AddLine(ImVec2(s.x + r - 3, s.y), ImVec2(s.x + r + 6, s.y), IM_COL32(255, 255, 255, 255), 2.0f);
}

}  // namespace fieldstar::app
