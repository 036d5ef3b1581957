// fieldstar demo: the compare run.
#include "compare_run.hpp"

#include "timing.hpp"

#include "fieldstar/io/run_json.hpp"
#include "fieldstar/registry.hpp"

#include <cstdint>
#include <string_view>
#include <utility>

namespace fieldstar::app {

namespace {

/// A row beside a planner's own, with another configuration.
enum class Variant : std::uint8_t { PostSmoothed, PaperAStar, PaperMode };
struct VariantRow {
  Algorithm algorithm;
  const char* id;
  const char* label;
  Variant variant;
  Color color;
};
// The fair baselines: the grid searches with the textbook line-of-sight post-smoothing (PS); the
// paper's own A* and the hybrid's paper mode.
constexpr VariantRow kVariants[] = {
    {Algorithm::AStar, "astar-ps", "A* PS (post-smoothed)", Variant::PostSmoothed, Color{120, 170, 255, 255}},
    {Algorithm::AStar, "astar-paper", "A* (4-conn., Manhattan: the paper's)", Variant::PaperAStar, Color{255, 150, 0, 255}},
    {Algorithm::Jps, "jps-ps", "JPS PS (post-smoothed)", Variant::PostSmoothed, Color{210, 250, 120, 255}},
    {Algorithm::Hybrid, "hybrid-paper", "hybrid (paper)", Variant::PaperMode, Color{255, 105, 190, 255}},
};
// The table's colours where planners share a segment colour (the others draw in colorFor's).
constexpr std::pair<Algorithm, Color> kRowColors[] = {
    {Algorithm::Jps, Color{150, 230, 90, 255}},
    {Algorithm::ModifiedApf, Color{0, 210, 230, 255}},
    {Algorithm::Hybrid, Color{255, 255, 255, 255}},
};

Color rowColor(const PlannerInfo& p) {
  for (const auto& [a, c] : kRowColors)
    if (a == p.algorithm) return c;
  return p.color;
}

PlannerConfig variantConfig(const PlannerConfig& config, Variant v) {
  PlannerConfig c = config;
  if (v == Variant::PostSmoothed) c.shorten.mode = Shortening::Greedy;
  if (v == Variant::PaperAStar) c.astar = paperAStarParams();
  if (v == Variant::PaperMode) setParameterText(c, "mode", "paper");
  return c;
}

}  // namespace

void CompareRun::start() {
  if (!active_) tabRequest_ = true;
  rows_.clear();
  cursor_ = 0;
  active_ = true;
  auto add = [&](std::string_view id, std::string_view label, Algorithm a, PlannerConfig c, Color color) {
    Row row;
    row.id = std::string(id);
    row.label = std::string(label);
    row.algorithm = a;
    row.config = std::move(c);
    row.color = color;
    rows_.push_back(std::move(row));
  };
  const PlannerConfig& config = session_.config();
  PlannerConfig robust = config;
  robust.fusion.mode = FusionMode::Robust;
  if (robust.modifiedApf.stallIterations == 0) robust.modifiedApf.stallIterations = defaultModifiedApfParams().stallIterations;
  // Every listed planner as the page has it configured (the hybrid in robust mode), then its variants.
  for (const PlannerInfo& p : planners()) {
    if (!p.listed) continue;
    add(p.id, p.label, p.algorithm, p.algorithm == Algorithm::Hybrid ? robust : config, rowColor(p));
    for (const VariantRow& v : kVariants)
      if (v.algorithm == p.algorithm) add(v.id, v.label, v.algorithm, variantConfig(config, v.variant), v.color);
  }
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
    for (const char* h :
         {"", "Algorithm", "Status", "Time [ms]", "Distance [cells]", "Cost", "Expansions", "APF steps", "Minima"})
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
