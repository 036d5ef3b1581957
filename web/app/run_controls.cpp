// fieldstar demo: run and animation control.
#include "run_controls.hpp"

#include "algorithms.hpp"
#include "timing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <utility>

namespace fieldstar::app {

namespace {

/// A* expansions per frame for one unit of speed (APF steps are one unit each): A* expands many
/// cells for each cell of path, so it gets a larger share to animate at a comparable pace.
constexpr double kExpansionsPerStep = 50.0;
/// "max" speed: planner time per frame [ms]; keeps the page responsive on big maps.
constexpr double kMaxSpeedBudgetMs = 10.0;
/// Work units per step() call: slices keep the time bound checked often.
constexpr std::int64_t kSlice = 8192;
/// Below this map width [px] the status box shows shorter lines.
constexpr float kNarrowMapWidth = 520.0f;

/// A phase name (Planner::phaseName) for people.
const char* phaseLabel(std::string_view phase) {
  static constexpr std::pair<std::string_view, const char*> kLabels[] = {
      {"apf", "modified APF"},
      {"astar", "modified A* (escape)"},
      {"stretch", "stretch re-plan (APF)"},
      {"hedge", "A* from the start (hedge)"},
      {"certify", "certifying the length (A*)"},
      {"done", "done"},
  };
  for (const auto& [name, label] : kLabels)
    if (name == phase) return label;
  return "?";
}

}  // namespace

std::string scenarioLabel(const std::string& id) { return id.rfind("map:", 0) == 0 ? "map: " + id.substr(4) : id; }

RunControls::RunControls(Session& session, SimulationView& simulation, double speed, bool speedMax)
    : session_(session), simulation_(simulation), speed_(speed), speedMax_(speedMax) {}

std::int64_t RunControls::workBudget() {
  workCarry_ += speed_ * (session_.aStarPhase() ? kExpansionsPerStep : 1.0);
  const auto units = std::int64_t(std::floor(workCarry_));
  workCarry_ -= double(units);
  return units;
}

void RunControls::advance() {
  const auto t0 = Clock::now();
  if (!session_.finished() && (session_.playing() || stepRequested_)) {
    if (speedMax_ && !stepRequested_) {
      do {
        session_.step(session_.aStarPhase() ? kSlice : 1024);
      } while (!session_.finished() && msSince(t0) < kMaxSpeedBudgetMs);
    } else if (stepRequested_) {
      session_.step(
          std::max<std::int64_t>(1, std::int64_t(std::ceil(speed_ * (session_.aStarPhase() ? kExpansionsPerStep : 1.0)))));
    } else {
      std::int64_t units = workBudget();
      while (units > 0 && !session_.finished() && msSince(t0) < kMaxSpeedBudgetMs) {
        const std::int64_t slice = std::min(units, kSlice);
        session_.step(slice);
        units -= slice;
      }
    }
  }
  if (simulation_.active()) simulation_.advance(speed_, speedMax_, session_.playing(), stepRequested_);
  stepRequested_ = false;
  if (done()) session_.setPlaying(false);
}

void RunControls::togglePlay() {
  if (session_.playing()) {
    session_.setPlaying(false);
    return;
  }
  if (done()) session_.restart();
  session_.setPlaying(true);
}

void RunControls::stepOnce() {
  if (done()) session_.restart();
  session_.setPlaying(false);
  stepRequested_ = true;
}

void RunControls::reset() {
  session_.restart();
  session_.setPlaying(false);
}

bool RunControls::onKey(SDL_Keycode key) {
  switch (key) {
    case SDLK_SPACE: togglePlay(); return true;
    case SDLK_PERIOD:
    case SDLK_RIGHT: stepOnce(); return true;
    case SDLK_r: reset(); return true;
    default: return false;
  }
}

void RunControls::drawPickers(ItemRects& items) {
  // Scenario: every built-in scenario and the bundled Moving AI maps.
  const Scene& scene = session_.scene();
  if (ImGui::BeginCombo("Scenario", scenarioLabel(scene.id).c_str())) {
    items.keep("scenario");
    for (const std::string& id : scenarioIds()) {
      if (ImGui::Selectable(scenarioLabel(id).c_str(), id == session_.scene().id)) session_.loadScene(id);
      items.track("scenario:" + id);
    }
    ImGui::EndCombo();
  } else {
    items.track("scenario");
  }
  if (ImGui::IsItemHovered() && !scene.description.empty()) ImGui::SetTooltip("%s", scene.description.c_str());

  const std::string algo = session_.algorithmId();
  if (ImGui::BeginCombo("Algorithm", algorithmEntryLabel(algo))) {
    items.keep("algo");
    for (const AlgorithmEntry& a : algorithmEntries()) {
      if (ImGui::Selectable(a.label.c_str(), algo == a.id)) session_.selectAlgorithm(a.id);
      items.track(std::string("algo:") + a.id);
    }
    ImGui::EndCombo();
  } else {
    items.track("algo");
  }
}

void RunControls::drawControls(ItemRects& items) {
  if (ImGui::Button(session_.playing() ? "Pause" : "Play", ImVec2(70, 0))) togglePlay();
  items.track("play");
  items.alias("pause", "play");
  ImGui::SameLine();
  if (ImGui::Button("Step", ImVec2(60, 0))) stepOnce();
  items.track("step");
  ImGui::SameLine();
  if (ImGui::Button("Reset", ImVec2(60, 0))) reset();
  items.track("reset");
  float speed = float(speed_);
  ImGui::BeginDisabled(speedMax_);
  if (ImGui::SliderFloat("Speed", &speed, 0.1f, 2000.0f, simulation_.active() ? "%.1fx real time" : "%.1f steps/frame",
                         ImGuiSliderFlags_Logarithmic))
    speed_ = double(speed);
  items.track("speed");
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("APF steps per frame; A* expands %.0fx as many cells per frame", kExpansionsPerStep);
  ImGui::Checkbox("max speed (10 ms of planning per frame)", &speedMax_);
  items.track("speed-max");
  simulation_.drawControls(items);

  // The status of the run.
  const PlanResult& r = session_.result();
  ImGui::Separator();
  if (simulation_.active()) {
    simulation_.drawStatus(session_.playing());
    return;
  }
  const Color sc = r.status == Status::Reached   ? Color{120, 230, 120, 255}
                   : r.status == Status::Running ? Color{230, 230, 230, 255}
                                                 : Color{255, 170, 90, 255};
  ImGui::TextColored(toVec4(sc), "%s%s", std::string(statusName(r.status)).c_str(),
                     r.status == Status::Running ? (session_.playing() ? "" : " (paused)") : "");
  if (session_.planner().hasPhases()) {
    ImGui::SameLine();
    ImGui::TextDisabled("phase: %s", phaseLabel(session_.planner().phaseName()));
  }
  // cost: the path's line integral of the planning costs [cost x cells]; the length without costs.
  ImGui::Text("length %.1f cells, cost %.1f, %d local minima", r.length, r.cost, r.localMinimumCount());
  ImGui::Text("%lld APF steps, %lld expansions", (long long)r.iterations, (long long)r.expansions);
  ImGui::Text("planner time %.2f ms (field %.2f ms)", r.elapsedMs, session_.world().fieldBuildMs());
  if (!r.message.empty() && r.status != Status::Running) ImGui::TextWrapped("%s", r.message.c_str());
}

void RunControls::drawPlayButtons(ItemRects& items) {
  if (ImGui::SmallButton(session_.playing() ? "Pause" : "Play")) togglePlay();
  items.track("play");
  items.alias("pause", "play");
  ImGui::SameLine();
  if (ImGui::SmallButton("Step")) stepOnce();
  items.track("step");
  ImGui::SameLine();
  if (ImGui::SmallButton("Reset")) reset();
  items.track("reset");
}

std::vector<std::string> RunControls::statusLines(const Layout& layout) const {
  // Narrow maps (a phone, a docs column): the figures that matter most.
  const bool narrow = layout.map.width() < kNarrowMapWidth;
  const PlanResult& r = session_.result();
  const std::string status(statusName(r.status));
  char line[256];
  std::vector<std::string> lines;
  if (narrow) std::snprintf(line, sizeof line, "%s  |  %s", algorithmEntryLabel(session_.algorithmId()), status.c_str());
  else
    std::snprintf(line, sizeof line, "%s  |  %s  |  %s", scenarioLabel(session_.scene().id).c_str(),
                  algorithmEntryLabel(session_.algorithmId()), status.c_str());
  lines.emplace_back(line);
  if (simulation_.active()) lines.push_back(simulation_.statusLine());
  else if (narrow)
    std::snprintf(line, sizeof line, "length %.1f  |  %d minima  |  %lld exp.", r.length, r.localMinimumCount(),
                  (long long)r.expansions);
  else
    std::snprintf(line, sizeof line, "length %.1f  |  cost %.1f  |  %d local minima  |  %lld expansions  |  %.2f ms", r.length,
                  r.cost, r.localMinimumCount(), (long long)r.expansions, r.elapsedMs);
  if (!simulation_.active()) lines.emplace_back(line);
  return lines;
}

float RunControls::statusTextWidth(const Layout& layout) { return std::max(120.0f, layout.map.width() - 40.0f); }

float RunControls::statusBoxHeight(const Layout& layout) const {
  const ImGuiStyle& style = ImGui::GetStyle();
  float h = 2.0f * style.WindowPadding.y;
  int rows = 0;
  for (const std::string& line : statusLines(layout)) {
    h += ImGui::CalcTextSize(line.c_str(), nullptr, false, statusTextWidth(layout)).y;
    ++rows;
  }
  if (layout.minimal) {  // the buttons' row: small buttons are a text line high
    h += ImGui::GetTextLineHeight();
    ++rows;
  }
  return h + float(rows - 1) * style.ItemSpacing.y;
}

void RunControls::drawStatusOverlay(ItemRects& items, const Layout& layout, OverlayPlacer& overlays) {
  using Corner = OverlayPlacer::Corner;
  overlays.place("status", {Corner::TopLeft, Corner::TopRight, Corner::BottomLeft, Corner::BottomRight});
  ImGui::SetNextWindowBgAlpha(0.78f);
  ImGui::Begin("##status", nullptr, kOverlayFlags);
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + statusTextWidth(layout));
  for (const std::string& line : statusLines(layout)) ImGui::TextUnformatted(line.c_str());
  ImGui::PopTextWrapPos();
  if (layout.minimal) drawPlayButtons(items);
  items.trackWindow("status");
  overlays.drawn("status");
  ImGui::End();
}

}  // namespace fieldstar::app
