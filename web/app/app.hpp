// fieldstar demo: the application shared by the browser build (web/main_wasm.cpp) and the desktop
// build (native/demo/main.cpp). One App::frame() per displayed frame: it reads SDL events, lets the
// parts apply edits and advance the run by a budgeted step(), updates the field texture and draws
// the map and the Dear ImGui windows. No globals and no static mutable state: everything lives in
// the App object and its parts, each in its own file (after Dear ImGui's demo windows):
//
//   Session          session.hpp         scene, world, planner and the run's event clock (no drawing)
//   RunControls      run_controls.hpp    pickers, play / step / reset, speed, status line
//   MapView          map_view.hpp        view, mouse on the map, the map and its overlays
//   MapEditor        map_editor.hpp      paint / erase / cost brush / undo, "Edit the map"
//   HeatMap          heat_map.hpp        field image + texture, layers, arrows, legend
//   CompareRun       compare_run.hpp     every algorithm on the map, the table
//   Timeline         timeline.hpp        the run's events, strip and table
//   SimulationView   simulation_view.hpp the robot among moving obstacles (fieldstar::Simulation)
//   Replay           replay.hpp          the slider: the run as it was at an iteration
//   TouchInput       touch.hpp           one finger drags an end or pans, two pinch-zoom
//   ParametersPanel  parameters_panel.hpp  a control per parameter-table row
//   FrameStats       frame_stats.hpp     frame times, "Performance"
//   Notices          notices.hpp         what the user should know
// The JS API (stateJson, planJson, loadJson, permalink) is in app_api.cpp, the #s= format in
// permalink.hpp.
#pragma once

#include "compare_run.hpp"
#include "frame_stats.hpp"
#include "heat_map.hpp"
#include "map_editor.hpp"
#include "map_view.hpp"
#include "notices.hpp"
#include "options.hpp"
#include "overlays.hpp"
#include "parameters_panel.hpp"
#include "replay.hpp"
#include "run_controls.hpp"
#include "scene.hpp"
#include "session.hpp"
#include "step_layer.hpp"
#include "simulation_view.hpp"
#include "timeline.hpp"
#include "touch.hpp"
#include "ui.hpp"

#include "fieldstar/fieldstar.hpp"

#include <SDL.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace fieldstar::app {

class App {
 public:
  /// `window` must have a current GL context and initialised ImGui backends (see GuiHost).
  explicit App(SDL_Window* window, AppOptions options = {});
  App(const App&) = delete;
  App& operator=(const App&) = delete;

  /// One frame: events, edits, planner step(budget), texture, UI, render, swap.
  void frame();
  bool quitRequested() const { return quit_; }

  // ---- JS API (the same JSON natively; app_api.cpp) ---------------------------------------------
  /// The demo's current state: finished, playing, scenario, algo, mode, result (as plan()), ...
  std::string stateJson() const;
  /// Plans the query described by `optionsJson` to the end (does not change the view). Result
  /// fields as the CLI's plan JSON (fieldstar::io::planJson); {"error": "..."} for bad options.
  std::string planJson(std::string_view optionsJson) const;
  /// Shows a query in the view (scenario, map, start, goal, algo, mode, parameters, speed,
  /// layers, autoplay/play, compare, ui) and restarts the animation; returns stateJson() or {"error"}.
  std::string loadJson(std::string_view optionsJson);
  /// The URL that opens this state again: the page's URL, `?ui=minimal` when minimal, and the
  /// hash `#s=...` (permalink.hpp).
  std::string permalink() const;
  /// The HTML that embeds this state in another page (fieldstar-embed.js and <fieldstar-view>).
  std::string embedCode() const;
  /// The run on screen as plan() writes it (state().result).
  std::string resultJson() const;
  /// The run's SVG figure, as `fieldstar plan --format svg` draws it (fieldstar/io/svg.hpp).
  std::string svgFigure() const;
  /// Shows the run as it was at iteration `k` (replay.hpp; the run is finished first); k < 0 or
  /// past the end: the run as it ended. Returns stateJson().
  std::string replayJson(std::int64_t k);
  /// Loads a file dropped on the page or the window (.map, .pgm, .png, scenario .json): on
  /// success the map is shown and played; otherwise a notice names the file and the problem.
  /// Returns false on failure.
  bool loadFile(const std::string& name, std::string_view bytes);
  /// The host stopped calling frame() (the page is far out of view) or started again; state().paused.
  void setPaused(bool paused) { paused_ = paused; }
  bool paused() const { return paused_; }
  /// The compact layout's sheet (the "Menu" and "Timeline" buttons), for tests.
  void openSheet(Layout::Sheet sheet) { sheet_ = sheet; }
  /// The guide's URL (the site's explained/, when it has one): a button in the control panel opens it.
  void setGuideUrl(std::string url) { guideUrl_ = std::move(url); }
  /// What opening a link hands the URL to (the page navigates); natively SDL_OpenURL.
  void setLinkHandler(std::function<void(const std::string&)> handler) { linkHandler_ = std::move(handler); }
  /// The page's URL without query and hash ("https://host/demo/index.html"); natively "index.html".
  void setPageUrl(std::string url) { pageUrl_ = std::move(url); }
  /// What "Copy link" / "Copy embed code" hand the text to (the browser's clipboard, SDL's).
  void setCopyHandler(std::function<void(const std::string&)> handler) { copyHandler_ = std::move(handler); }
  /// What "Save PNG" / "Save SVG" / "Save JSON" hand over: ("png", "") after the frame is drawn
  /// (the host reads its canvas or framebuffer), ("svg", svgFigure()) and ("json", the run as
  /// state().result) at once. Natively, without
  /// a handler, the buttons only record lastExport().
  void setExportHandler(std::function<void(const std::string& kind, const std::string& text)> handler) {
    exportHandler_ = std::move(handler);
  }
  /// The last export ("png", "svg", "json"; "" before any) and its count.
  const std::string& lastExport() const { return lastExport_; }
  // ---- the graphics context ----------------------------------------------------------------
  /// The GL context is gone (the browser's webglcontextlost): frames stop drawing (no GL call at
  /// all) and everything else goes on: the run, the simulation, the JS API, the map and its edits.
  void onGraphicsLost();
  /// A working GL context again (webglcontextrestored; natively SDL_RENDER_DEVICE_RESET): every GL
  /// object the app made in the old one is forgotten and made again by the next frame (Dear
  /// ImGui's shaders, buffers and font texture, the heat map's texture), which draws again.
  void onGraphicsRestored();
  /// The last text a copy button produced ("" before any), and which one ("link", "embed").
  const std::string& lastCopy() const { return lastCopy_; }
  const std::string& lastCopyKind() const { return lastCopyKind_; }

  // ---- for tests and tools ---------------------------------------------------------------------
  using Rect = app::Rect;
  /// Screen rectangle of a named control as drawn in the last frame ("play", "step", "reset",
  /// "speed-max", "scenario", "scenario:case2", "algo", "algo:hybrid", "tool:paint", "compare", ...);
  /// nullptr when it was not drawn.
  const Rect* itemRect(const std::string& name) const { return items_.find(name); }
  /// Reads the framebuffer back at the end of the next frame (before the swap).
  void requestCapture() { captureRequested_ = true; }
  struct Capture {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  ///< top row first
  };
  const Capture& capture() const { return capture_; }

  const Scene& scene() const { return session_.scene(); }
  const World& world() const { return session_.world(); }
  Algorithm algorithm() const { return session_.algorithm(); }
  const Planner& planner() const { return session_.planner(); }
  const PlanResult& result() const { return session_.result(); }
  bool finished() const { return session_.finished(); }
  bool playing() const { return session_.playing(); }
  const View& view() const { return map_.view(); }
  const std::vector<std::string>& notices() const { return notices_.lines(); }
  const FieldImage& fieldImage() const { return heatMap_.image(); }
  /// The `steps` layer: the run's APF steps as drawn (the live run's, or the replayed run's).
  const StepLayer& stepLayer() const { return steps_; }
  /// The map editor (tool, brush cost, undo), for tests that set what a slider would.
  MapEditor& editor() { return editor_; }
  std::int64_t frameCount() const { return stats_.frames(); }
  /// "border" when the first A* stretch of the fused path ends at a border point, "goal" when it
  /// ends at the goal, "" when there is none.
  std::string firstAStarEnd() const { return session_.firstAStarEnd(); }
  using Perf = app::Perf;
  const Perf& perf() const { return stats_.perf(); }
  /// The robot among moving obstacles (its Simulation is nullptr while it is off).
  const SimulationView& simulation() const { return simulation_; }
  /// The same, for tests that fix what the frame budget would (SimulationView::setSlicing).
  SimulationView& simulation() { return simulation_; }

 private:
  void processEvents();
  void onKey(const SDL_KeyboardEvent& e);
  void drawPanels(const Layout& layout);
  void drawBar(const Layout& layout);
  void drawControlPanel(const Layout& layout);
  void drawBottomPanel(const Layout& layout);
  /// The status line, the legend and the notices over the map, clear of the start, goal and robot.
  void drawOverlays(const Layout& layout);
  /// The room Fit view leaves for them.
  void reserveRoomForOverlays(const Layout& layout);
  void readFramebuffer(int width, int height);
  void drawShareButtons();
  void copy(const std::string& kind, std::string text);
  void onDropFile(const char* path);
  /// state().layout: the mode, the sheet, the map, panel, timeline and bar rectangles, the boxes
  /// over the map and what they keep clear [CSS px].
  nlohmann::ordered_json layoutJson() const;
  /// The map shows either the replayed run or the compare run's paths: the one opened last wins.
  void keepReplayAndCompareApart();
  /// What the page holds by the core's estimates [bytes]: the run on screen, its replay, the
  /// compare rows (unless `withCompare` is false) and the page's own parts (scene.hpp).
  std::uint64_t memoryHeldBytes(bool withCompare = true) const;
  /// Compare's rows only start when they fit the page's budget beside what it holds; else a notice.
  bool admitCompare(const MemoryEstimate& rows);

  std::chrono::steady_clock::time_point startedAt_;  // for the start-up time
  SDL_Window* window_;
  bool minimalUi_;
  Layout::Sheet sheet_ = Layout::Sheet::None;  // the compact layout's open sheet
  Layout layout_;                              // this frame's (state().layout)
  OverlayPlacer overlays_;
  bool paused_ = false;  // the host stopped the frames (setPaused)
  ItemRects items_;
  Notices notices_;
  // The parts. The session goes first: the others refer to it.
  Session session_;
  SimulationView simulation_;
  RunControls run_;
  MapEditor editor_;
  MapView map_;
  HeatMap heatMap_;
  StepLayer steps_;  // the `steps` layer; before the replay, which feeds it its run's steps
  CompareRun compare_;
  Timeline timeline_;
  Replay replay_;
  bool replayWasActive_ = false;   // replay_.active() when keepReplayAndCompareApart() last ran
  bool compareWasActive_ = false;  // compare_.active() then
  TouchInput touch_;
  ParametersPanel parameters_;
  FrameStats stats_;
  /// The GL context's losses and restores (state().graphics).
  struct Graphics {
    bool lost = false;
    int losses = 0, restores = 0;
  } graphics_;
  /// The frame's GL part: clear, ImGui's draw data, the PNG export and the capture, the swap.
  void drawWithGl(Perf& figures);
  bool captureRequested_ = false;
  Capture capture_;
  bool quit_ = false;
  std::string pageUrl_ = "index.html";
  std::function<void(const std::string&)> copyHandler_;
  std::function<void(const std::string&)> linkHandler_;
  std::string guideUrl_, lastLink_;
  void openLink(const std::string& url);
  std::string lastCopy_, lastCopyKind_;
  std::int64_t copiedAtFrame_ = 0;
  std::function<void(const std::string&, const std::string&)> exportHandler_;
  std::string lastExport_;
  int exports_ = 0;
  bool pngRequested_ = false;
  void exportRun(const std::string& kind, const std::string& text);
};

}  // namespace fieldstar::app
