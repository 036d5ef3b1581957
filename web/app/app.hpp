// fieldstar demo: the application shared by the browser build (web/main_wasm.cpp) and the desktop
// build (native/demo/main.cpp). One App::frame() per displayed frame: it reads SDL events, advances
// the planner by a budgeted step(), updates the field texture and draws the map and the Dear ImGui
// user interface. No globals and no static mutable state: everything lives in the App object.
#pragma once

#include "field_image.hpp"
#include "options.hpp"
#include "scene.hpp"

#include "fieldstar/fieldstar.hpp"

#include <SDL.h>
#include <imgui.h>

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fieldstar::app {

/// Screen <-> cell mapping of the map view: screen = origin + (cell + 0.5) * scale.
struct View {
  float scale = 1.0f;            ///< pixels per cell
  ImVec2 origin = ImVec2(0, 0);  ///< screen position of the map's top-left corner
  ImVec2 toScreen(const Vec2& p) const {
    return ImVec2(origin.x + float(p.x() + 0.5) * scale, origin.y + float(p.y() + 0.5) * scale);
  }
  Vec2 toCell(ImVec2 s) const {
    return Vec2(double((s.x - origin.x) / scale) - 0.5, double((s.y - origin.y) / scale) - 0.5);
  }
};

class App : private EventSink {
 public:
  /// `window` must have a current GL context and initialised ImGui backends (see GuiHost).
  explicit App(SDL_Window* window, AppOptions options = {});
  ~App() override;
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  /// One frame: events, planner step(budget), texture, UI, render, swap.
  void frame();
  bool quitRequested() const { return quit_; }

  // ---- JS API (the same JSON natively) ---------------------------------------------------------
  /// The demo's current state: finished, playing, scenario, algo, mode, result (as plan()), ...
  std::string stateJson() const;
  /// Plans the query described by `optionsJson` to the end (does not change the view). Result
  /// fields as the CLI's plan JSON; {"error": "..."} for bad options.
  std::string planJson(std::string_view optionsJson) const;
  /// Shows a query in the view (scenario, map, start, goal, algo, mode, parameters, speed,
  /// layers, autoplay/play, compare) and restarts the animation; returns stateJson() or {"error"}.
  std::string loadJson(std::string_view optionsJson);

  // ---- for tests and tools ---------------------------------------------------------------------
  struct Rect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    float cx() const { return 0.5f * (x0 + x1); }
    float cy() const { return 0.5f * (y0 + y1); }
  };
  /// Screen rectangle of a named control as drawn in the last frame ("play", "step", "reset",
  /// "speed-max", "scenario", "scenario:case2", "algo", "algo:hybrid", "tool:paint", "compare", ...);
  /// nullptr when it was not drawn.
  const Rect* itemRect(const std::string& name) const;
  std::vector<std::string> itemNames() const;
  /// Reads the framebuffer back at the end of the next frame (before the swap).
  void requestCapture() { captureRequested_ = true; }
  struct Capture {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  ///< top row first
  };
  const Capture& capture() const { return capture_; }

  const Scene& scene() const { return scene_; }
  const World& world() const { return *world_; }
  Algorithm algorithm() const { return algorithm_; }
  const Planner& planner() const { return *planner_; }
  const PlanResult& result() const { return planner_->result(); }
  bool finished() const { return planner_->finished(); }
  bool playing() const { return playing_; }
  const View& view() const { return view_; }
  const std::vector<std::string>& notices() const { return notices_; }
  const FieldImage& fieldImage() const { return image_; }
  long frameCount() const { return frames_; }
  /// "border" when the first A* stretch of the fused path ends at a border point, "goal" when it
  /// ends at the goal, "" when there is none.
  std::string firstAStarEnd() const;

  struct Perf {
    double frameMs = 0;      ///< last frame: events + planner + texture + UI + GL submission (before swap)
    double frameAvgMs = 0;   ///< mean of the last 120 frames (after the first 10)
    double frameMaxMs = 0;   ///< worst of the last 120 frames
    double textureMs = 0;    ///< last field texture update (heat-map compute when needed + upload)
    double fieldMs = 0;      ///< last heat-map compute
    double uploadMs = 0;     ///< texture upload in the last frame (glTex(Sub)Image2D; with a
                             ///< software rasteriser this waits until it has finished with the texture)
    double plannerMs = 0;    ///< planner time in the last frame
    double uiMs = 0;         ///< ImGui: building the windows and draw lists (CPU) in the last frame
    double renderMs = 0;     ///< GL: clear + ImGui_ImplOpenGL3_RenderDrawData (with a software
                             ///< rasteriser this includes waiting for it)
    double cpuMs = 0;        ///< texture + UI + planner + events: the frame without GL submission
    double cpuAvgMs = 0;     ///< mean of cpuMs over the last 120 frames
    double textureUiAvgMs = 0;  ///< mean of textureMs + uiMs over the last 120 frames
    double fps = 0;
    double startupMs = 0;    ///< App construction: scenario, world (distance field), planner
  };
  const Perf& perf() const { return perf_; }

 private:
  enum class Tool : std::uint8_t { Pan, Paint, Erase };
  enum class Drag : std::uint8_t { None, Pan, Paint, Erase, Start, Goal };
  struct CompareRow {
    std::string id, label;
    Algorithm algorithm = Algorithm::AStar;
    PlannerConfig config;
    Color color;
    std::unique_ptr<Planner> planner;
  };

  // EventSink: the search area and the timeline's clock.
  void onEvent(const Event& event) override;
  bool wantsHighVolume() const override { return true; }

  // scene / run
  void setScene(Scene scene);
  void loadSceneById(const std::string& id);
  void restart();
  void configChanged(bool fieldChanged);
  void selectAlgorithm(const std::string& id);
  std::string algorithmId() const;
  Query query() const;
  void stepPlanner(long budget);
  void advance();
  long workBudget();
  bool aStarPhase() const;
  void togglePlay();
  void stepOnce();
  void resetRun();
  void startCompare();
  void advanceCompare(double budgetMs);

  // input
  void processEvents();
  void onMouseDown(const SDL_MouseButtonEvent& e);
  void onMouseMove(int x, int y);
  void onMouseUp(const SDL_MouseButtonEvent& e);
  void onKey(const SDL_KeyboardEvent& e);
  void paintAt(const Vec2& from, const Vec2& to);
  void applyEdits();
  void zoomAt(ImVec2 screen, float factor);
  void fitView();
  void centreOn(const Vec2& p);

  // drawing
  void refreshFieldImage();
  void updateTexture();
  void layout();
  void drawMap();
  void drawArrows(ImDrawList* dl);
  void drawMarkers(ImDrawList* dl);
  void drawControls();
  void drawParameters();
  void drawTimeline();
  void drawTimelineBody();
  void drawCompare();
  void drawCompareBody();
  void drawStatusOverlay();
  void drawLegend();
  void drawNotices();
  void track(const std::string& name);
  void notice(std::string message);

  SDL_Window* window_;
  AppOptions options_;
  std::vector<std::string> notices_;

  // What is planned. Declared before the planners: they refer to world_, so they go first.
  Scene scene_;
  PlannerConfig baseConfig_;  // the scene's own configuration (for "defaults")
  std::unique_ptr<World> world_;
  Algorithm algorithm_ = Algorithm::Hybrid;
  std::unique_ptr<Planner> planner_;
  std::vector<CompareRow> compare_;
  bool compareActive_ = false;
  bool compareTabSelect_ = false;
  std::size_t compareCursor_ = 0;

  // animation
  bool playing_ = false;
  bool stepRequested_ = false;
  double speed_ = 4.0;
  bool speedMax_ = false;
  double workCarry_ = 0.0;
  double runPlannerMs_ = 0.0;  // time inside step() for the current run
  std::chrono::steady_clock::time_point stepStart_;
  bool inStep_ = false;
  std::vector<double> eventTimesMs_;
  int selectedEvent_ = -1;
  double selectedAtMs_ = 0.0;
  long edits_ = 0;

  // display
  Layers layers_;
  bool minimalUi_ = false;
  bool bench_ = false;
  FieldImage image_;
  bool fieldDirty_ = true;
  bool fieldComputedThisFrame_ = false;
  unsigned int texture_ = 0;
  int textureW_ = 0, textureH_ = 0;
  View view_;
  bool autoFit_ = true;
  ImVec4 mapArea_ = ImVec4(0, 0, 1, 1);  // x0, y0, x1, y1 in screen px
  ImVec2 lastArea_ = ImVec2(0, 0);
  float panelWidth_ = 330.0f, timelineHeight_ = 210.0f;

  // editing
  Tool tool_ = Tool::Pan;
  float brushRadius_ = 3.0f;
  Drag drag_ = Drag::None;
  ImVec2 mouse_ = ImVec2(-1, -1);
  bool mouseInside_ = false;
  Vec2 lastPaint_ = Vec2::Zero();
  OccupancyGrid editGrid_;
  bool gridDirty_ = false;
  bool queryDirty_ = false;

  // frame bookkeeping
  std::map<std::string, Rect> rects_, rectsNext_;
  bool captureRequested_ = false;
  Capture capture_;
  Perf perf_;
  std::vector<double> frameTimes_, cpuTimes_, textureUiTimes_;
  std::size_t frameCursor_ = 0;
  std::chrono::steady_clock::time_point lastFrame_;
  long frames_ = 0;
  bool quit_ = false;
};

}  // namespace fieldstar::app
