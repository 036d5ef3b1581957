// fieldstar demo: the compare run.
#include "compare_run.hpp"

#include "timing.hpp"

#include "fieldstar/io/run_json.hpp"

namespace fieldstar::app {

void CompareRun::start() {
  if (!active_) tabRequest_ = true;
  rows_.clear();
  cursor_ = 0;
  active_ = true;
  auto add = [&](const char* id, const char* label, Algorithm a, PlannerConfig c, Color color) {
    Row row;
    row.id = id;
    row.label = label;
    row.algorithm = a;
    row.config = std::move(c);
    row.color = color;
    rows_.push_back(std::move(row));
  };
  const PlannerConfig& config = session_.config();
  PlannerConfig robust = config;
  robust.fusion.mode = FusionMode::Robust;
  if (robust.modifiedApf.stallIterations == 0) robust.modifiedApf.stallIterations = defaultModifiedApfParams().stallIterations;
  PlannerConfig paper = config;
  setParameterText(paper, "mode", "paper");
  PlannerConfig paperAStar = config;
  paperAStar.astar = paperAStarParams();
  // The fair baselines: the grid searches with the textbook line-of-sight post-smoothing (PS).
  PlannerConfig smoothed = config;
  smoothed.shorten.mode = Shortening::Greedy;
  add("astar", "A* (8-conn., octile)", Algorithm::AStar, config, palette::astarPath);
  add("astar-ps", "A* PS (post-smoothed)", Algorithm::AStar, smoothed, Color{120, 170, 255, 255});
  add("jps", "JPS", Algorithm::Jps, config, Color{150, 230, 90, 255});
  add("jps-ps", "JPS PS (post-smoothed)", Algorithm::Jps, smoothed, Color{210, 250, 120, 255});
  add("astar-paper", "A* (4-conn., Manhattan: the paper's)", Algorithm::AStar, paperAStar, Color{255, 150, 0, 255});
  add("theta", "Theta*", Algorithm::ThetaStar, config, palette::thetaPath);
  add("apf", "traditional APF", Algorithm::Apf, config, palette::apfPath);
  add("modified-apf", "modified APF", Algorithm::ModifiedApf, config, Color{0, 210, 230, 255});
  add("hybrid", "hybrid (robust)", Algorithm::Hybrid, robust, Color{255, 255, 255, 255});
  add("hybrid-paper", "hybrid (paper)", Algorithm::Hybrid, paper, Color{255, 105, 190, 255});
  if (admit_ && !admit_(rowsMemory())) {
    rows_.clear();
    active_ = tabRequest_ = false;
    return;
  }
  for (Row& row : rows_) {
    row.planner = makePlanner(row.algorithm, session_.world(), row.config);
    row.planner->reset(session_.query());
  }
}

MemoryEstimate CompareRun::rowsMemory() const {
  const OccupancyGrid& grid = session_.world().grid();
  const bool terrain = session_.world().terrainCosts() != nullptr;
  MemoryEstimate sum;
  for (const Row& row : rows_) {
    const MemoryEstimate e = estimateMemory(row.algorithm, grid.width(), grid.height(), row.config, terrain);
    sum.search += e.search;
    sum.path += e.path;
    sum.history += e.history;
    sum.costs += e.costs;
  }
  return sum;
}

void CompareRun::toggle() {
  if (active_) stop();
  else start();
}

void CompareRun::advance(double budgetMs) {
  if (!active_) return;
  const auto t0 = Clock::now();
  while (cursor_ < rows_.size() && msSince(t0) < budgetMs) {
    Planner& p = *rows_[cursor_].planner;
    if (p.finished()) {
      ++cursor_;
      continue;
    }
    p.step(4096);
  }
}

void CompareRun::problemChanged(ProblemChange change) {
  switch (change) {
    case ProblemChange::NewScene: {
      // The rows' planners belong to the old world: drop them; an open comparison starts again.
      const bool wasActive = active_;
      rows_.clear();
      cursor_ = 0;
      active_ = false;
      if (wasActive) start();
      break;
    }
    case ProblemChange::Grid:
      if (active_) start();
      else
        for (Row& row : rows_) row.planner.reset();  // they refer to the map as it was
      break;
    case ProblemChange::Ends:
    case ProblemChange::Parameters:
      if (active_) start();
      break;
  }
}

bool CompareRun::takeTabRequest() {
  const bool r = tabRequest_;
  tabRequest_ = false;
  return r;
}

bool CompareRun::onKey(SDL_Keycode key) {
  if (key == SDLK_c) {
    toggle();
    return true;
  }
  if (key == SDLK_ESCAPE) {
    stop();
    return true;
  }
  return false;
}

void CompareRun::drawButton(ItemRects& items) {
  if (ImGui::Button(active_ ? "Close compare" : "Compare all algorithms")) toggle();
  items.track("compare");
}

void CompareRun::drawWindow(ItemRects& items, const Layout& layout) {
  ImGui::SetNextWindowPos(ImVec2(layout.map.x0 + 10.0f, layout.map.y0 + 84.0f), ImGuiCond_Appearing);
  ImGui::SetNextWindowBgAlpha(0.9f);
  bool open = true;
  ImGui::Begin("Compare", &open, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
  drawBody(items);
  ImGui::End();
  if (!open) stop();
}

void CompareRun::drawBody(ItemRects& items) {
  const Scene& scene = session_.scene();
  const OccupancyGrid& grid = session_.world().grid();
  ImGui::Text("%s: %d x %d, start (%d, %d), goal (%d, %d)", scene.id.c_str(), grid.width(), grid.height(), scene.start.x,
              scene.start.y, scene.goal.x, scene.goal.y);
  const ImGuiTableFlags tf = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable("compare", 9, tf)) {
    for (const char* h : {"", "Algorithm", "Status", "Time [ms]", "Distance [cells]", "Cost", "Expansions", "APF steps", "Minima"})
      ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      const Row& row = rows_[i];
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
      if (r.status == Status::Running) ImGui::TextDisabled(i == cursor_ ? "running" : "waiting");
      else ImGui::TextUnformatted(std::string(statusName(r.status)).c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", r.elapsedMs);
      ImGui::TableNextColumn();
      if (r.path.empty()) ImGui::TextDisabled("-");
      else ImGui::Text("%.1f", r.length);
      ImGui::TableNextColumn();
      if (r.path.empty()) ImGui::TextDisabled("-");
      else ImGui::Text("%.1f", r.cost);
      ImGui::TableNextColumn();
      ImGui::Text("%lld", (long long)r.expansions);
      ImGui::TableNextColumn();
      ImGui::Text("%lld", (long long)r.iterations);
      ImGui::TableNextColumn();
      ImGui::Text("%d", r.localMinimumCount());
    }
    ImGui::EndTable();
  }
  ImGui::TextDisabled("time: inside step(); the distance field is built once per map (%.2f ms)", session_.world().fieldBuildMs());
  if (ImGui::Button("Run again")) start();
  items.track("compare-rerun");
  ImGui::SameLine();
  if (ImGui::Button("Close")) stop();
  items.track("compare-close");
}

void CompareRun::drawOnMap(const MapCanvas& canvas) const {
  if (!active_) return;
  for (const Row& row : rows_) {
    if (!row.planner) continue;
    const PlanResult& r = row.planner->result();
    drawPath(canvas.drawList, canvas.view, r.path, 0, int(r.path.size()) - 1, toU32(row.color), 3.0f);
  }
}

nlohmann::ordered_json CompareRun::toJson() const {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const Row& row : rows_) {
    if (!row.planner) continue;
    nlohmann::ordered_json c = io::resultJson(row.planner->result(), {false, false});
    c["id"] = row.id;
    c["label"] = row.label;
    c["finished"] = row.planner->finished();
    rows.push_back(std::move(c));
  }
  return {{"active", active_}, {"finished", finished()}, {"rows", rows}};
}

}  // namespace fieldstar::app
