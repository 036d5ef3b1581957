// fieldstar demo: drawing. The map goes to ImGui's background draw list (field texture, arrows,
// the planner's own debugDraw() through a DebugDraw that maps cells to pixels, markers); the
// controls, the handoff timeline, the compare table, the legend and the status are ImGui windows.
#include "app.hpp"

#include "result_json.hpp"

#include "fieldstar/io/scenario.hpp"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace fieldstar::app {

namespace {

ImU32 toU32(Color c) { return IM_COL32(c.r, c.g, c.b, c.a); }
ImVec4 toVec4(Color c) { return ImVec4(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f); }
float dist2(ImVec2 a, ImVec2 b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }

/// DebugDraw onto an ImGui draw list. Lines get at least 3 px, points at least 6 px; runs of
/// sub-pixel segments are merged so long paths stay cheap at low zoom.
class ViewDraw : public DebugDraw {
 public:
  ViewDraw(ImDrawList* dl, const View& view, bool lines, bool points) : dl_(dl), view_(view), lines_(lines), points_(points) {}
  void line(const Vec2& a, const Vec2& b, Color color, float widthCells) override {
    if (!lines_) return;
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
    if (!points_) return;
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
  bool lines_, points_;
  bool carry_ = false;
  ImVec2 carryStart_, carryEnd_;
  ImU32 carryColor_ = 0;
  float carryWidth_ = 0;
};

/// A polyline with merged sub-pixel segments.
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
    default: return IM_COL32(200, 200, 200, 160);
  }
}

bool sameField(const FieldParams& a, const FieldParams& b) {
  return a.attractiveGain == b.attractiveGain && a.attractiveDistance == b.attractiveDistance &&
         a.repulsiveGain == b.repulsiveGain && a.influenceDistance == b.influenceDistance &&
         a.minimumDistance == b.minimumDistance && a.borderIsObstacle == b.borderIsObstacle;
}

std::string scenarioLabel(const std::string& id) { return id.rfind("map:", 0) == 0 ? "map: " + id.substr(4) : id; }

struct AlgoEntry {
  const char* id;
  const char* label;
};
constexpr AlgoEntry kAlgorithms[] = {{"astar", "A*"},
                                     {"theta", "Theta*"},
                                     {"jps", "JPS"},
                                     {"apf", "APF (traditional)"},
                                     {"modified-apf", "modified APF"},
                                     {"hybrid", "hybrid (robust)"},
                                     {"hybrid-paper", "hybrid (paper)"}};

const char* algoLabel(const std::string& id) {
  for (const AlgoEntry& a : kAlgorithms)
    if (id == a.id) return a.label;
  return "?";
}

constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                         ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                         ImGuiWindowFlags_NoBringToFrontOnFocus;
constexpr ImGuiWindowFlags kOverlayFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                           ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                                           ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
}  // namespace

// ---------------------------------------------------------------------------------------------

void App::layout() {
  const ImGuiIO& io = ImGui::GetIO();
  const float w = io.DisplaySize.x, h = io.DisplaySize.y;
  if (minimalUi_) {
    mapArea_ = ImVec4(0, 0, w, h);
  } else {
    panelWidth_ = std::clamp(w * 0.3f, 250.0f, 340.0f);
    timelineHeight_ = std::clamp(h * 0.26f, 120.0f, 220.0f);
    mapArea_ = ImVec4(panelWidth_, 0, w, h - timelineHeight_);
  }
  const ImVec2 size(mapArea_.z - mapArea_.x, mapArea_.w - mapArea_.y);
  if (autoFit_ || size.x != lastArea_.x || size.y != lastArea_.y) {
    if (autoFit_ || lastArea_.x <= 0) fitView();
    lastArea_ = size;
  }
}

void App::drawMap() {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  dl->PushClipRect(ImVec2(mapArea_.x, mapArea_.y), ImVec2(mapArea_.z, mapArea_.w), true);
  const int w = world_->grid().width(), h = world_->grid().height();
  const ImVec2 a = view_.toScreen(Vec2(-0.5, -0.5)), b = view_.toScreen(Vec2(w - 0.5, h - 0.5));
  dl->AddRectFilled(ImVec2(a.x - 2, a.y - 2), ImVec2(b.x + 2, b.y + 2), IM_COL32(90, 90, 96, 255));
  dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture_)), a, b);
  if (layers_.arrows) drawArrows(dl);

  if (compareActive_) {
    for (const CompareRow& row : compare_) {
      if (!row.planner) continue;
      const PlanResult& r = row.planner->result();
      drawPath(dl, view_, r.path, 0, int(r.path.size()) - 1, toU32(row.color), 3.0f);
    }
  } else {
    ViewDraw draw(dl, view_, layers_.path, layers_.markers);
    planner_->debugDraw(draw);
  }
  drawMarkers(dl);
  dl->PopClipRect();
}

void App::drawArrows(ImDrawList* dl) {
  const OccupancyGrid& grid = world_->grid();
  const PotentialField field(world_->distance(), scene_.config.field, query().goal);
  int k = std::max(1, int(std::ceil(26.0f / view_.scale)));
  const Vec2 c0 = view_.toCell(ImVec2(mapArea_.x, mapArea_.y)), c1 = view_.toCell(ImVec2(mapArea_.z, mapArea_.w));
  int x0 = std::max(0, int(std::floor(c0.x()))), y0 = std::max(0, int(std::floor(c0.y())));
  int x1 = std::min(grid.width() - 1, int(std::ceil(c1.x()))), y1 = std::min(grid.height() - 1, int(std::ceil(c1.y())));
  while (double((x1 - x0) / k + 1) * double((y1 - y0) / k + 1) > 2500.0) ++k;
  x0 -= x0 % k;
  y0 -= y0 % k;
  const ImDrawListFlags saved = dl->Flags;
  dl->Flags &= ~ImDrawListFlags_AntiAliasedLines;
  const ImU32 col = IM_COL32(255, 255, 255, 190);
  const float len = 0.8f * float(k) * view_.scale;
  for (int y = y0 + k / 2; y <= y1; y += k) {
    for (int x = x0 + k / 2; x <= x1; x += k) {
      if (grid.blocked(x, y)) continue;
      const Vec2 p(x, y);
      Vec2 f;
      switch (layers_.field) {
        case FieldLayer::Attractive: f = field.attractiveForce(p); break;
        case FieldLayer::Repulsive: f = field.repulsiveForce(p); break;
        default: f = field.force(p); break;
      }
      const double n = f.norm();
      if (!(n > 1e-12)) continue;
      const ImVec2 d(float(f.x() / n), float(f.y() / n));
      const ImVec2 s = view_.toScreen(p);
      const ImVec2 from(s.x - d.x * len * 0.5f, s.y - d.y * len * 0.5f), to(s.x + d.x * len * 0.5f, s.y + d.y * len * 0.5f);
      dl->AddLine(from, to, col, 1.0f);
      const float hl = len * 0.32f;
      const ImVec2 l(to.x - hl * (d.x * 0.87f - d.y * 0.5f), to.y - hl * (d.y * 0.87f + d.x * 0.5f));
      const ImVec2 r(to.x - hl * (d.x * 0.87f + d.y * 0.5f), to.y - hl * (d.y * 0.87f - d.x * 0.5f));
      dl->AddLine(to, l, col, 1.0f);
      dl->AddLine(to, r, col, 1.0f);
    }
  }
  dl->Flags = saved;
}

void App::drawMarkers(ImDrawList* dl) {
  auto marker = [&](Cell c, Color color, const char* label) {
    const ImVec2 s = view_.toScreen(centreOf(c));
    const float r = std::max(7.0f, 1.3f * view_.scale);
    dl->AddCircleFilled(s, r, toU32(color));
    dl->AddCircle(s, r, IM_COL32(255, 255, 255, 255), 0, 2.0f);
    dl->AddText(ImVec2(s.x + r + 2, s.y - r - 2), IM_COL32(255, 255, 255, 255), label);
  };
  marker(scene_.start, palette::start, "start");
  marker(scene_.goal, palette::goal, "goal");
  const auto& events = result().events;
  if (selectedEvent_ >= 0 && selectedEvent_ < int(events.size())) {
    const ImVec2 s = view_.toScreen(events[std::size_t(selectedEvent_)].at);
    const float t = float(ImGui::GetTime());
    const float r = 12.0f + 4.0f * std::sin(t * 6.0f);
    dl->AddCircle(s, r, IM_COL32(255, 255, 255, 255), 0, 2.5f);
    dl->AddLine(ImVec2(s.x - r - 6, s.y), ImVec2(s.x - r + 3, s.y), IM_COL32(255, 255, 255, 255), 2.0f);
    dl->AddLine(ImVec2(s.x + r - 3, s.y), ImVec2(s.x + r + 6, s.y), IM_COL32(255, 255, 255, 255), 2.0f);
  }
}

// ---------------------------------------------------------------------------------------------

void App::drawControls() {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(panelWidth_, io.DisplaySize.y), ImGuiCond_Always);
  ImGui::Begin("fieldstar", nullptr, kPanelFlags);
  ImGui::TextDisabled("APF + A* fusion path planning");
  ImGui::PushItemWidth(-90.0f);

  // Scenario: every built-in scenario and the bundled Moving AI maps.
  if (ImGui::BeginCombo("Scenario", scenarioLabel(scene_.id).c_str())) {
    if (const Rect* r = itemRect("scenario")) rectsNext_["scenario"] = *r;
    for (const std::string& id : scenarioIds()) {
      if (ImGui::Selectable(scenarioLabel(id).c_str(), id == scene_.id)) loadSceneById(id);
      track("scenario:" + id);
    }
    ImGui::EndCombo();
  } else {
    track("scenario");
  }
  if (ImGui::IsItemHovered() && !scene_.description.empty()) ImGui::SetTooltip("%s", scene_.description.c_str());

  const std::string algo = algorithmId();
  if (ImGui::BeginCombo("Algorithm", algoLabel(algo))) {
    if (const Rect* r = itemRect("algo")) rectsNext_["algo"] = *r;
    for (const AlgoEntry& a : kAlgorithms) {
      if (ImGui::Selectable(a.label, algo == a.id)) selectAlgorithm(a.id);
      track(std::string("algo:") + a.id);
    }
    ImGui::EndCombo();
  } else {
    track("algo");
  }

  // Play / pause / step / reset, speed.
  if (ImGui::Button(playing_ ? "Pause" : "Play", ImVec2(70, 0))) togglePlay();
  track("play");
  rectsNext_["pause"] = rectsNext_["play"];
  ImGui::SameLine();
  if (ImGui::Button("Step", ImVec2(60, 0))) stepOnce();
  track("step");
  ImGui::SameLine();
  if (ImGui::Button("Reset", ImVec2(60, 0))) resetRun();
  track("reset");
  float speed = float(speed_);
  ImGui::BeginDisabled(speedMax_);
  if (ImGui::SliderFloat("Speed", &speed, 0.1f, 2000.0f, "%.1f steps/frame", ImGuiSliderFlags_Logarithmic))
    speed_ = double(speed);
  track("speed");
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("APF steps per frame; A* expands %.0fx as many cells per frame", 50.0);
  ImGui::Checkbox("max speed (10 ms of planning per frame)", &speedMax_);
  track("speed-max");

  // Status of the run.
  const PlanResult& r = result();
  ImGui::Separator();
  const Color sc = r.status == Status::Reached ? Color{120, 230, 120, 255}
                   : r.status == Status::Running ? Color{230, 230, 230, 255}
                                                 : Color{255, 170, 90, 255};
  ImGui::TextColored(toVec4(sc), "%s%s", std::string(statusName(r.status)).c_str(),
                     r.status == Status::Running ? (playing_ ? "" : " (paused)") : "");
  if (const auto* f = dynamic_cast<const FusionPlanner*>(planner_.get())) {
    constexpr const char* phases[] = {"modified APF", "modified A*", "robust probe (APF)", "stretch re-plan (APF)", "done"};
    ImGui::SameLine();
    ImGui::TextDisabled("phase: %s", phases[std::min<int>(int(f->phase()), 4)]);
  }
  ImGui::Text("length %.1f cells, %d local minima", r.length, r.localMinimumCount());
  ImGui::Text("%lld APF steps, %lld expansions", (long long)r.iterations, (long long)r.expansions);
  ImGui::Text("planner time %.2f ms (field %.2f ms)", r.elapsedMs, world_->fieldBuildMs());
  if (!r.message.empty() && r.status != Status::Running) ImGui::TextWrapped("%s", r.message.c_str());

  if (ImGui::Button(compareActive_ ? "Close compare" : "Compare all algorithms")) {
    if (compareActive_) compareActive_ = false;
    else startCompare();
  }
  track("compare");

  // Layers.
  if (ImGui::CollapsingHeader("Layers", ImGuiTreeNodeFlags_DefaultOpen)) {
    const FieldLayer before = layers_.field;
    auto radio = [&](const char* label, FieldLayer l, const char* id) {
      if (ImGui::RadioButton(label, layers_.field == l)) layers_.field = l;
      track(id);
    };
    radio("total", FieldLayer::Total, "layer:total");
    ImGui::SameLine();
    radio("attractive", FieldLayer::Attractive, "layer:attractive");
    ImGui::SameLine();
    radio("repulsive", FieldLayer::Repulsive, "layer:repulsive");
    ImGui::SameLine();
    radio("none", FieldLayer::None, "layer:none");
    if (before != layers_.field) fieldDirty_ = true;
    ImGui::Checkbox("arrows", &layers_.arrows);
    track("layer:arrows");
    ImGui::SameLine();
    ImGui::Checkbox("search", &layers_.search);
    track("layer:search");
    ImGui::SameLine();
    ImGui::Checkbox("path", &layers_.path);
    track("layer:path");
    ImGui::Checkbox("markers", &layers_.markers);
    track("layer:markers");
    ImGui::SameLine();
    ImGui::Checkbox("legend", &layers_.legend);
    track("layer:legend");
  }
  image_.setShowSearch(layers_.search);

  // Editing.
  if (ImGui::CollapsingHeader("Edit the map", ImGuiTreeNodeFlags_DefaultOpen)) {
    auto tool = [&](const char* label, Tool t, const char* id) {
      if (ImGui::RadioButton(label, tool_ == t)) tool_ = t;
      track(id);
    };
    tool("pan", Tool::Pan, "tool:pan");
    ImGui::SameLine();
    tool("paint", Tool::Paint, "tool:paint");
    ImGui::SameLine();
    tool("erase", Tool::Erase, "tool:erase");
    ImGui::SliderFloat("Brush", &brushRadius_, 0.5f, 25.0f, "%.1f cells");
    if (ImGui::Button("Undo all edits")) {
      try {
        Scene fresh = loadScene(scene_.id);
        editGrid_ = fresh.grid;
        gridDirty_ = true;
      } catch (const std::exception& e) {
        notice(e.what());
      }
    }
    track("undo-edits");
    ImGui::SameLine();
    if (ImGui::Button("Fit view")) autoFit_ = true;
    track("fit");
    ImGui::TextDisabled("drag start / goal; right-drag pans,");
    ImGui::TextDisabled("wheel zooms; keys: space P E H F C 0-3");
    const Vec2 m = view_.toCell(mouse_);
    const Cell c = cellOf(m);
    if (world_->grid().inBounds(c)) {
      const PotentialField pf(world_->distance(), scene_.config.field, query().goal);
      if (world_->grid().blocked(c))
        ImGui::Text("cell (%d, %d): obstacle", c.x, c.y);
      else
        ImGui::Text("cell (%d, %d): U = %.4g", c.x, c.y, pf.potential(centreOf(c)));
    } else {
      ImGui::TextDisabled("cell: -");
    }
  }

  if (ImGui::CollapsingHeader("Parameters")) drawParameters();
  track("parameters");

  if (ImGui::CollapsingHeader("Performance")) {
    ImGui::Text("frame %.2f ms (avg %.2f, max %.2f)", perf_.frameMs, perf_.frameAvgMs, perf_.frameMaxMs);
    ImGui::Text("CPU %.2f ms (avg %.2f), GL submit %.2f ms", perf_.cpuMs, perf_.cpuAvgMs, perf_.renderMs);
    ImGui::Text("texture %.2f ms, heat map %.2f ms", perf_.textureMs, perf_.fieldMs);
    ImGui::Text("planner %.2f ms, UI %.2f ms, %.0f fps", perf_.plannerMs, perf_.uiMs, perf_.fps);
    ImGui::Text("map %d x %d, %zu searched cells", world_->grid().width(), world_->grid().height(), image_.searchedCount());
    ImGui::Checkbox("rebuild the heat map every frame", &bench_);
  }
  ImGui::PopItemWidth();
  ImGui::End();
}

void App::drawParameters() {
  PlannerConfig& c = scene_.config;
  const PlannerConfig before = c;
  bool changed = false;
  ImGui::PushID("params");
  const PlannerConfig defaults = defaultPlannerConfig();
  for (const ParameterInfo& p : parameterTable()) {
    if (p.name == "mode") continue;  // chosen with the algorithm ("hybrid (paper)")
    double v = p.get(c);
    if (p.kind == ParameterKind::Choice || p.kind == ParameterKind::Bool) {
      const std::string name(p.name);
      bool edit = false;
      double edited = v;
      if (p.kind == ParameterKind::Bool) {
        bool on = v != 0.0;
        edit = ImGui::Checkbox(name.c_str(), &on);
        edited = on ? 1.0 : 0.0;
      } else {
        int index = int(v);
        std::string items;
        for (std::string_view choice : p.choices) items.append(choice).push_back('\0');
        edit = ImGui::Combo(name.c_str(), &index, items.c_str());
        edited = double(index);
      }
      if (edit) {
        setParameter(c, p.name, edited);
        changed = true;
      }
      track("param:" + name);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(p.description).c_str());
      continue;
    }
    const double d = p.get(defaults);
    double lo = p.minimum, hi = p.maximum;
    if (hi - lo > 1e4) {
      const double centre = std::max({std::abs(v), std::abs(d), 1e-3});
      lo = std::max(lo, lo <= 0.0 ? 0.0 : centre / 100.0);
      hi = std::min(hi, std::max(centre * 100.0, lo + 1.0));
    }
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    const bool logarithmic = lo >= 0.0 && hi / std::max(lo, 1e-9) > 50.0;
    const std::string name(p.name);
    double edited = v;
    if (ImGui::SliderScalar(name.c_str(), ImGuiDataType_Double, &edited, &lo, &hi, p.kind == ParameterKind::Integer ? "%.0f" : "%.4g",
                            logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None)) {
      if (p.kind == ParameterKind::Integer) edited = std::round(edited);
      try {
        setParameter(c, p.name, edited);
        changed = true;
      } catch (const std::exception& e) {
        notice(e.what());
      }
    }
    track("param:" + name);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s [%s]\nrange %g .. %g (ctrl+click to type)", std::string(p.description).c_str(),
                        std::string(p.unit).c_str(), p.minimum, p.maximum);
  }
  if (ImGui::Button("Scenario defaults")) {
    c = baseConfig_;
    changed = true;
  }
  track("param-defaults");
  ImGui::PopID();
  if (changed) {
    try {
      validate(c);
    } catch (const std::exception& e) {
      notice(e.what());
      c = before;
      return;
    }
    configChanged(!sameField(before.field, c.field));
  }
}

void App::drawTimeline() {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(panelWidth_, io.DisplaySize.y - timelineHeight_), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x - panelWidth_, timelineHeight_), ImGuiCond_Always);
  ImGui::Begin("##bottom", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar);
  if (ImGui::BeginTabBar("bottom-tabs")) {
    if (ImGui::BeginTabItem("Handoff timeline")) {
      drawTimelineBody();
      ImGui::EndTabItem();
    }
    track("tab:timeline");
    if (compareActive_) {
      const ImGuiTabItemFlags flags = compareTabSelect_ ? ImGuiTabItemFlags_SetSelected : ImGuiTabItemFlags_None;
      compareTabSelect_ = false;
      if (ImGui::BeginTabItem("Compare", nullptr, flags)) {
        drawCompareBody();
        ImGui::EndTabItem();
      }
      track("tab:compare");
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

void App::drawTimelineBody() {
  const ImGuiIO& io = ImGui::GetIO();
  const PlanResult& r = result();
  const auto& events = r.events;
  ImGui::Text("%zu events", events.size());
  ImGui::SameLine();
  ImGui::TextDisabled("(iteration = APF steps + A* expansions so far; click an event to centre the view on it)");

  // The strip: one tick per event along the run's work.
  const float stripH = 26.0f;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const float stripW = std::max(50.0f, ImGui::GetContentRegionAvail().x);
  ImGui::InvisibleButton("##strip", ImVec2(stripW, stripH));
  track("timeline-strip");
  const bool stripHovered = ImGui::IsItemHovered();
  const bool stripClicked = ImGui::IsItemClicked();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, ImVec2(p0.x + stripW, p0.y + stripH), IM_COL32(40, 40, 46, 255), 3.0f);
  double total = double(std::max<std::int64_t>(1, r.iterations + r.expansions));
  for (const Event& e : events) total = std::max(total, double(e.iteration));
  const float progress = float(double(r.iterations + r.expansions) / total);
  dl->AddRectFilled(ImVec2(p0.x, p0.y + stripH - 4), ImVec2(p0.x + stripW * progress, p0.y + stripH), IM_COL32(120, 120, 140, 255));
  int hovered = -1;
  float bestDx = 6.0f;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const Event& e = events[i];
    const float x = p0.x + 4.0f + (stripW - 8.0f) * float(double(e.iteration) / total);
    const bool major = e.type == EventType::LocalMinimum || e.type == EventType::HandoffToAStar ||
                       e.type == EventType::HandoffToApf || e.type == EventType::BorderPoint || e.type == EventType::Finished;
    const float top = major ? p0.y + 2.0f : p0.y + 10.0f;
    dl->AddLine(ImVec2(x, top), ImVec2(x, p0.y + stripH - 5.0f), eventColor(e.type), int(i) == selectedEvent_ ? 4.0f : 2.0f);
    if (stripHovered && std::abs(io.MousePos.x - x) < bestDx) {
      bestDx = std::abs(io.MousePos.x - x);
      hovered = int(i);
    }
  }
  if (hovered >= 0) {
    const Event& e = events[std::size_t(hovered)];
    ImGui::SetTooltip("#%d %s at (%.1f, %.1f), iteration %lld", hovered, eventLabel(e).c_str(), e.at.x(), e.at.y(), (long long)e.iteration);
    if (stripClicked) {
      selectedEvent_ = hovered;
      centreOn(e.at);
    }
  }

  const ImGuiTableFlags tf = ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                             ImGuiTableFlags_Resizable | ImGuiTableFlags_SizingStretchProp;
  if (ImGui::BeginTable("events", 7, tf, ImVec2(0, ImGui::GetContentRegionAvail().y))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed, 36.0f);
    ImGui::TableSetupColumn("iteration", ImGuiTableColumnFlags_WidthFixed, 70.0f);
    ImGui::TableSetupColumn("time [ms]", ImGuiTableColumnFlags_WidthFixed, 70.0f);
    ImGui::TableSetupColumn("event");
    ImGui::TableSetupColumn("planner", ImGuiTableColumnFlags_WidthFixed, 95.0f);
    ImGui::TableSetupColumn("position", ImGuiTableColumnFlags_WidthFixed, 110.0f);
    ImGui::TableSetupColumn("value");
    ImGui::TableHeadersRow();
    ImGuiListClipper clipper;
    clipper.Begin(int(events.size()));
    while (clipper.Step()) {
      for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
        const Event& e = events[std::size_t(i)];
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        char id[32];
        std::snprintf(id, sizeof id, "%d", i);
        if (ImGui::Selectable(id, selectedEvent_ == i, ImGuiSelectableFlags_SpanAllColumns)) {
          selectedEvent_ = i;
          selectedAtMs_ = ImGui::GetTime();
          centreOn(e.at);
        }
        track(std::string("event:") + id);
        ImGui::TableNextColumn();
        ImGui::Text("%lld", (long long)e.iteration);
        ImGui::TableNextColumn();
        if (std::size_t(i) < eventTimesMs_.size()) ImGui::Text("%.2f", eventTimesMs_[std::size_t(i)]);
        else ImGui::TextDisabled("-");
        ImGui::TableNextColumn();
        ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(eventColor(e.type)), "%s", eventLabel(e).c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(std::string(algorithmLabel(e.algorithm)).c_str());
        ImGui::TableNextColumn();
        ImGui::Text("(%.1f, %.1f)", e.at.x(), e.at.y());
        ImGui::TableNextColumn();
        switch (e.type) {
          case EventType::LocalMinimum: ImGui::Text("force ratio %.3f", e.value); break;
          case EventType::Oscillation: ImGui::Text("angle %.1f deg", e.value); break;
          case EventType::RepulsiveGainChanged: ImGui::Text("gain %.4g", e.value); break;
          case EventType::BorderPoint: ImGui::Text("minimum (%.1f, %.1f)", e.to.x(), e.to.y()); break;
          case EventType::BorderRejected: ImGui::Text("probe ended (%.1f, %.1f)", e.to.x(), e.to.y()); break;
          case EventType::SegmentJoined: ImGui::Text("from path index %d", int(e.value)); break;
          case EventType::Finished: ImGui::Text("%s", std::string(statusName(Status(int(e.value)))).c_str()); break;
          case EventType::HandoffToAStar: ImGui::Text("toward the goal (%.0f, %.0f)", e.to.x(), e.to.y()); break;
          default: break;
        }
      }
    }
    ImGui::EndTable();
  }
}

void App::drawCompare() {
  // The minimal UI has no bottom panel: the table floats.
  ImGui::SetNextWindowPos(ImVec2(mapArea_.x + 10.0f, mapArea_.y + 84.0f), ImGuiCond_Appearing);
  ImGui::SetNextWindowBgAlpha(0.9f);
  bool open = true;
  ImGui::Begin("Compare", &open, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
  drawCompareBody();
  ImGui::End();
  if (!open) compareActive_ = false;
}

void App::drawCompareBody() {
  ImGui::Text("%s: %d x %d, start (%d, %d), goal (%d, %d)", scene_.id.c_str(), world_->grid().width(),
              world_->grid().height(), scene_.start.x, scene_.start.y, scene_.goal.x, scene_.goal.y);
  const ImGuiTableFlags tf = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable("compare", 8, tf)) {
    for (const char* h : {"", "Algorithm", "Status", "Time [ms]", "Distance [cells]", "Expansions", "APF steps", "Minima"})
      ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < compare_.size(); ++i) {
      const CompareRow& row = compare_[i];
      if (!row.planner) continue;
      const PlanResult& r = row.planner->result();
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      const ImVec2 p = ImGui::GetCursorScreenPos();
      ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(p.x, p.y + 3), ImVec2(p.x + 18, p.y + 11), toU32(row.color));
      ImGui::Dummy(ImVec2(18, 12));
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(row.label.c_str());
      ImGui::TableNextColumn();
      if (r.status == Status::Running) ImGui::TextDisabled(i == compareCursor_ ? "running" : "waiting");
      else ImGui::TextUnformatted(std::string(statusName(r.status)).c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", r.elapsedMs);
      ImGui::TableNextColumn();
      if (r.path.empty()) ImGui::TextDisabled("-");
      else ImGui::Text("%.1f", r.length);
      ImGui::TableNextColumn();
      ImGui::Text("%lld", (long long)r.expansions);
      ImGui::TableNextColumn();
      ImGui::Text("%lld", (long long)r.iterations);
      ImGui::TableNextColumn();
      ImGui::Text("%d", r.localMinimumCount());
    }
    ImGui::EndTable();
  }
  ImGui::TextDisabled("time: inside step(); the distance field is built once per map (%.2f ms)", world_->fieldBuildMs());
  if (ImGui::Button("Run again")) startCompare();
  track("compare-rerun");
  ImGui::SameLine();
  if (ImGui::Button("Close")) compareActive_ = false;
  track("compare-close");
}

void App::drawStatusOverlay() {
  ImGui::SetNextWindowPos(ImVec2(mapArea_.x + 10.0f, mapArea_.y + 10.0f), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.78f);
  ImGui::Begin("##status", nullptr, kOverlayFlags);
  const PlanResult& r = result();
  ImGui::Text("%s  |  %s  |  %s", scenarioLabel(scene_.id).c_str(), algoLabel(algorithmId()),
              std::string(statusName(r.status)).c_str());
  ImGui::Text("length %.1f  |  %d local minima  |  %lld expansions  |  %.2f ms", r.length, r.localMinimumCount(),
              (long long)r.expansions, r.elapsedMs);
  if (minimalUi_) {
    if (ImGui::SmallButton(playing_ ? "Pause" : "Play")) togglePlay();
    track("play");
    rectsNext_["pause"] = rectsNext_["play"];
    ImGui::SameLine();
    if (ImGui::SmallButton("Step")) stepOnce();
    track("step");
    ImGui::SameLine();
    if (ImGui::SmallButton("Reset")) resetRun();
    track("reset");
  }
  ImGui::End();
}

void App::drawLegend() {
  ImGui::SetNextWindowPos(ImVec2(mapArea_.z - 10.0f, mapArea_.w - 10.0f), ImGuiCond_Always, ImVec2(1, 1));
  ImGui::SetNextWindowBgAlpha(0.78f);
  ImGui::Begin("##legend", nullptr, kOverlayFlags);
  if (layers_.field != FieldLayer::None && image_.hasRange()) {
    ImGui::Text("%s potential, log scale", std::string(fieldLayerName(layers_.field)).c_str());
    const float w = 220.0f, h = 12.0f;
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(w, h));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const auto& lut = image_.colorMap();
    constexpr int pieces = 32;
    for (int i = 0; i < pieces; ++i) {
      const ImU32 c0 = toU32(lut[std::size_t(i * 255 / pieces)]), c1 = toU32(lut[std::size_t((i + 1) * 255 / pieces)]);
      const float x0 = p.x + w * float(i) / pieces, x1 = p.x + w * float(i + 1) / pieces;
      dl->AddRectFilledMultiColor(ImVec2(x0, p.y), ImVec2(x1, p.y + h), c0, c1, c1, c0);
    }
    // Decade ticks.
    const double l0 = std::log10(image_.low()), l1 = std::log10(image_.high());
    for (double d = std::ceil(l0); d <= l1; d += 1.0) {
      const float x = p.x + w * float((d - l0) / (l1 - l0));
      dl->AddLine(ImVec2(x, p.y + h - 4), ImVec2(x, p.y + h), IM_COL32(0, 0, 0, 255), 1.0f);
    }
    ImGui::Text("%.2g", image_.low());
    char hiText[32];
    std::snprintf(hiText, sizeof hiText, "%.3g", image_.high());
    ImGui::SameLine(w - ImGui::CalcTextSize(hiText).x + ImGui::GetStyle().WindowPadding.x);
    ImGui::TextUnformatted(hiText);
  }
  auto key = [&](Color c, const char* label, bool dot) {
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    if (dot) dl->AddCircleFilled(ImVec2(p.x + 9, p.y + 7), 5.0f, toU32(c));
    else dl->AddLine(ImVec2(p.x, p.y + 7), ImVec2(p.x + 18, p.y + 7), toU32(c), 3.0f);
    ImGui::Dummy(ImVec2(20, 13));
    ImGui::SameLine();
    ImGui::TextUnformatted(label);
  };
  if (minimalUi_) {  // the embedded view: the colour bar only
    ImGui::End();
    return;
  }
  if (!compareActive_) {
    key(palette::apfPath, "APF segment", false);
    ImGui::SameLine();
    key(palette::astarPath, "A* segment", false);
    key(Color{250, 170, 150, 255}, "A* search area", false);
    ImGui::SameLine();
    key(palette::thetaPath, "Theta*", false);
    key(palette::localMinimum, "local minimum", true);
    ImGui::SameLine();
    key(palette::borderPoint, "border point", true);
  }
  key(palette::start, "start", true);
  ImGui::SameLine();
  key(palette::goal, "goal", true);
  ImGui::End();
}

void App::drawNotices() {
  if (notices_.empty()) return;
  ImGui::SetNextWindowPos(ImVec2(mapArea_.x + 10.0f, mapArea_.y + (minimalUi_ ? 84.0f : 62.0f)), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.35f, 0.25f, 0.02f, 0.95f));
  ImGui::Begin("##notices", nullptr, kOverlayFlags);
  for (const std::string& n : notices_) ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.3f, 1.0f), "notice: %s", n.c_str());
  if (ImGui::SmallButton("dismiss")) notices_.clear();
  track("notice-dismiss");
  ImGui::End();
  ImGui::PopStyleColor();
}

}  // namespace fieldstar::app
