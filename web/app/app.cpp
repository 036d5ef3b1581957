// fieldstar demo: the App: its parts, the one frame function and the SDL input routing.
#include "app.hpp"

#include "algorithms.hpp"
#include "gl.hpp"
#include "host.hpp"
#include "timing.hpp"

#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>

#include <algorithm>
#include <limits>
#include <cfloat>

namespace fieldstar::app {

namespace {

/// The compare rows' planner time per frame [ms] (as the run's "max" speed).
constexpr double kCompareBudgetMs = 10.0;
/// How long "link copied" shows under the copy buttons [frames]: about two seconds.
constexpr std::int64_t kCopiedShownFrames = 120;

Algorithm startAlgorithm(const AppOptions& options) {
  const AlgorithmEntry* a = findAlgorithm(options.algo);
  return a != nullptr ? a->algorithm : Algorithm::Hybrid;
}

Scene startScene(const AppOptions& options, Notices& notices) {
  std::vector<std::string> problems;
  Scene scene = startupScene(options, problems);
  for (std::string& p : problems) notices.add(std::move(p));
  return scene;
}
}  // namespace

App::App(SDL_Window* window, AppOptions options)
    : startedAt_(Clock::now()),
      window_(window),
      minimalUi_(options.minimalUi),
      notices_(options.notices),
      session_(notices_, startScene(options, notices_), startAlgorithm(options)),
      simulation_(session_, notices_, options.has("simulate") ? std::optional<bool>(options.simulate) : std::nullopt),
      run_(session_, simulation_, options.speed, options.speedMax),
      editor_(session_, notices_),
      map_(session_, editor_),
      heatMap_(session_, options.layers, options.bench),
      steps_(heatMap_.layers()),
      compare_(session_),
      timeline_(session_, map_),
      replay_(session_, heatMap_, steps_, heatMap_.layers()),
      touch_(map_),
      parameters_(session_, notices_) {
  for (SessionObserver* o : std::initializer_list<SessionObserver*>{&run_, &editor_, &map_, &heatMap_, &steps_, &compare_,
                                                                    &timeline_, &simulation_, &replay_})
    session_.addObserver(o);
  map_.addOverlay(&heatMap_, MapOverlay::Depth::Field);
  map_.addOverlay(&compare_, MapOverlay::Depth::Paths);
  map_.addOverlay(&replay_, MapOverlay::Depth::Paths);
  map_.addOverlay(&steps_, MapOverlay::Depth::Paths);
  map_.addOverlay(&timeline_, MapOverlay::Depth::Top);
  map_.addOverlay(&simulation_, MapOverlay::Depth::Paths);
  map_.setInput(&simulation_);
  timeline_.setSimulation(&simulation_);
  session_.setPlaying(options.autoplay);
  compare_.setAdmission([this](const MemoryEstimate& rows) { return admitCompare(rows); });
  if (options.compare) compare_.start();
  stats_.setStartupMs(msSince(startedAt_));
}

// ---------------------------------------------------------------------------------------------
// input

void App::processEvents() {
  SDL_Event ev;
  while (SDL_PollEvent(&ev)) {
    ImGui_ImplSDL2_ProcessEvent(&ev);
    switch (ev.type) {
      case SDL_QUIT: quit_ = true; break;
      case SDL_WINDOWEVENT:
        if (ev.window.event == SDL_WINDOWEVENT_CLOSE) quit_ = true;
        if (ev.window.event == SDL_WINDOWEVENT_LEAVE) map_.onLeave();
        break;
      // SDL's mouse events made from a finger are for ImGui only: the map has the finger's own.
      case SDL_MOUSEBUTTONDOWN:
        if (ev.button.which != SDL_TOUCH_MOUSEID) map_.onMouseDown(ev.button);
        break;
      case SDL_MOUSEBUTTONUP:
        if (ev.button.which != SDL_TOUCH_MOUSEID) map_.onMouseUp(ev.button);
        break;
      case SDL_MOUSEMOTION:
        if (ev.motion.which != SDL_TOUCH_MOUSEID) map_.onMouseMove(ev.motion.x, ev.motion.y);
        break;
      case SDL_FINGERDOWN:
      case SDL_FINGERMOTION:
      case SDL_FINGERUP: {
        int w = 0, h = 0;
        SDL_GetWindowSize(window_, &w, &h);
        touch_.onFinger(ev.tfinger, ImVec2(float(w), float(h)));
        break;
      }
      // The renderer's device was reset and its objects are gone (SDL reports it for its own
      // renderers; a GL context lost and made again is the same for the app's GL objects).
      case SDL_RENDER_DEVICE_RESET:
        onGraphicsLost();
        onGraphicsRestored();
        break;
      case SDL_DROPFILE:
        onDropFile(ev.drop.file);
        SDL_free(ev.drop.file);
        break;
      case SDL_MOUSEWHEEL: map_.onWheel(ev.wheel); break;
      case SDL_KEYDOWN: onKey(ev.key); break;
      default: break;
    }
  }
}

void App::onKey(const SDL_KeyboardEvent& e) {
  if (ImGui::GetIO().WantCaptureKeyboard || e.repeat != 0) return;
  const SDL_Keycode key = e.keysym.sym;
  // Each part takes its own keys (listed in its onKey()).
  if (!run_.onKey(key) && !map_.onKey(key) && !editor_.onKey(key) && !heatMap_.onKey(key)) compare_.onKey(key);
}

// ---------------------------------------------------------------------------------------------
// the frame

void App::frame() {
  const auto t0 = Clock::now();
  Perf figures;
  items_.beginFrame();
  processEvents();
  keepReplayAndCompareApart();  // last frame's controls and this frame's keys, before the map draws
  editor_.apply();              // this frame's strokes and moved ends: the session re-plans once per frame
  heatMap_.refresh();           // before the planner runs: its NodeExpanded events paint into the image
  const auto tPlanner = Clock::now();
  run_.advance();
  replay_.advance();
  timeline_.setReplay(replay_.active() ? replay_.eventRow() : -1, replay_.active() ? replay_.iteration() : -1);
  compare_.advance(kCompareBudgetMs);
  figures.plannerMs = msSince(tPlanner);
  if (!graphics_.lost) {  // the texture waits for a context: the image keeps what changed meanwhile
    heatMap_.updateTexture();
    figures.textureMs = heatMap_.textureMs();
    figures.fieldMs = heatMap_.computeMs();
    figures.uploadMs = heatMap_.uploadMs();
  }

  const auto tUi = Clock::now();
  if (!graphics_.lost) ImGui_ImplOpenGL3_NewFrame();  // makes the backend's GL objects when they are missing
  ImGui_ImplSDL2_NewFrame(window_);
  {
    // ImGui 1.86's SDL backend polls the mouse only while SDL reports mouse or keyboard focus
    // for the window; drivers without focus tracking (offscreen, used by the UI tests) report
    // none. Then the last position seen in mouse events stands in.
    ImGuiIO& io = ImGui::GetIO();
    if (map_.mouseInside() && io.MousePos.x <= -FLT_MAX * 0.5f) io.MousePos = map_.mouse();
  }
  ImGui::NewFrame();
  layout_ = Layout::compute(ImGui::GetIO().DisplaySize, minimalUi_, sheet_);
  const Layout& layout = layout_;
  reserveRoomForOverlays(layout);
  map_.layout(layout);
  if (layout.map.height() > 0) map_.draw(heatMap_.layers());
  drawPanels(layout);
  if (compare_.active() && minimalUi_) compare_.drawWindow(items_, layout);
  drawOverlays(layout);
  simulation_.sync();  // a restart from this frame's controls shows in state() at once
  ImGui::Render();
  figures.uiMs = msSince(tUi);
  if (!graphics_.lost) drawWithGl(figures);  // else a PNG export or a capture waits for the context
  items_.endFrame();
  figures.frameMs = msSince(t0);
  stats_.endFrame(figures);
  if (!graphics_.lost) SDL_GL_SwapWindow(window_);
}

void App::drawWithGl(Perf& figures) {
  const auto tGl = Clock::now();
  int fbw = 0, fbh = 0;
  SDL_GL_GetDrawableSize(window_, &fbw, &fbh);
  glViewport(0, 0, fbw, fbh);
  glClearColor(0.11f, 0.11f, 0.13f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  figures.renderMs = msSince(tGl);
  if (pngRequested_) {  // the drawing is complete and not yet swapped: the canvas can be read
    pngRequested_ = false;
    exportRun("png", "");
  }
  if (captureRequested_) {
    captureRequested_ = false;
    readFramebuffer(fbw, fbh);
  }
}

void App::onGraphicsLost() {
  if (graphics_.lost) return;
  graphics_.lost = true;
  ++graphics_.losses;
}

void App::onGraphicsRestored() {
  graphics_.lost = false;
  ++graphics_.restores;
  // The names of the old context's objects mean nothing in the new one (natively a new object
  // may even get the same name): drop them all before anything is made, so that deleting an old
  // name cannot delete a new object. The next frame makes them again.
  heatMap_.releaseTexture();
  restartGlBackend();
}

void App::keepReplayAndCompareApart() {
  const bool compareOpened = compare_.active() && !compareWasActive_;
  const bool replayOpened = replay_.active() && !replayWasActive_;
  // seek to the end, not stop(): stop() restores the search area over several frames, still drawn.
  if (compareOpened && replay_.active()) replay_.seek(std::numeric_limits<std::int64_t>::max());
  else if (replayOpened && compare_.active()) compare_.stop();
  replayWasActive_ = replay_.active();
  compareWasActive_ = compare_.active();
}

std::uint64_t App::memoryHeldBytes(bool withCompare) const {
  const OccupancyGrid& g = session_.world().grid();
  const MemoryEstimate run =
      estimateMemory(session_.algorithm(), g.width(), g.height(), session_.config(), session_.world().terrainCosts() != nullptr);
  std::uint64_t held = run.total() + pageOwnMemory(g.width(), g.height()).total();
  if (replay_.active()) held += run.total() - run.grid - run.field;  // a second planner on the same world
  return held + (withCompare ? compare_.memoryBytes() : 0);
}

bool App::admitCompare(const MemoryEstimate& rows) {
  const OccupancyGrid& g = session_.world().grid();
  try {
    requirePageMemory(rows, memoryHeldBytes(false),
                      "compare on a " + std::to_string(g.width()) + "x" + std::to_string(g.height()) + " map");
    return true;
  } catch (const MemoryLimitError& e) {
    notices_.add(e.what());
    return false;
  }
}

void App::readFramebuffer(int width, int height) {
  capture_.width = width;
  capture_.height = height;
  std::vector<std::uint8_t> raw(std::size_t(width) * std::size_t(height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  capture_.rgba.resize(raw.size());
  const std::size_t row = std::size_t(width) * 4;
  for (int y = 0; y < height; ++y)  // GL's first row is the bottom one
    std::copy_n(raw.data() + std::size_t(height - 1 - y) * row, row, capture_.rgba.data() + std::size_t(y) * row);
}

void App::drawPanels(const Layout& layout) {
  if (layout.compact) drawBar(layout);
  if (layout.panel.height() > 0) drawControlPanel(layout);
  if (layout.timeline.height() > 0) drawBottomPanel(layout);
}

void App::drawBar(const Layout& layout) {
  ImGui::SetNextWindowPos(ImVec2(layout.bar.x0, layout.bar.y0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(layout.bar.width(), layout.bar.height()), ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 5));
  ImGui::Begin("##bar", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  items_.trackWindow("bar");
  auto sheetButton = [&](const char* label, Layout::Sheet sheet, const char* item) {
    const bool open = sheet_ == sheet;
    if (open) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button(label)) sheet_ = open ? Layout::Sheet::None : sheet;
    if (open) ImGui::PopStyleColor();
    items_.track(item);
  };
  sheetButton(sheet_ == Layout::Sheet::Controls ? "Close menu" : "Menu", Layout::Sheet::Controls, "menu");
  ImGui::SameLine();
  sheetButton("Timeline", Layout::Sheet::Timeline, "sheet:timeline");
  ImGui::SameLine();
  run_.drawPlayButtons(items_);
  ImGui::End();
  ImGui::PopStyleVar();
}

void App::reserveRoomForOverlays(const Layout& layout) {
  // Fit puts the map under the status box and, in the minimal and compact UIs (whose legend is a
  // colour bar of a line or two), over the legend: at Fit view no box covers the map there. The
  // wide UI's legend, with its key, would cost too much of the map: it moves instead.
  // Both heights are computed from the text they will hold, not read from last frame's windows,
  // so the view is the same from the first frame on (auto-sized windows settle a frame or two late).
  const bool legendBelow = heatMap_.layers().legend && (layout.minimal || layout.compact);
  map_.setReserve(run_.statusBoxHeight(layout) + 14.0f, legendBelow ? heatMap_.barLegendHeight(layout) + 14.0f : 0.0f);
}

void App::drawOverlays(const Layout& layout) {
  std::vector<Rect> keepClear = map_.markerRects();
  if (const auto robot = simulation_.robotRect(map_.view())) keepClear.push_back(*robot);
  overlays_.beginFrame(layout.map, std::move(keepClear));
  if (layout.map.height() <= 0) return;  // a compact sheet takes the window
  run_.drawStatusOverlay(items_, layout, overlays_);
  if (heatMap_.layers().legend) heatMap_.drawLegend(layout, !compare_.active(), overlays_);
  notices_.draw(items_, layout, overlays_);
}

void App::drawControlPanel(const Layout& layout) {
  ImGui::SetNextWindowPos(ImVec2(layout.panel.x0, layout.panel.y0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(layout.panel.width(), layout.panel.height()), ImGuiCond_Always);
  ImGui::Begin("fieldstar", nullptr, kPanelFlags);
  items_.trackWindow("panel");
  ImGui::TextDisabled("APF + A* fusion path planning");
  if (!guideUrl_.empty()) {
    ImGui::SameLine();
    if (ImGui::SmallButton("the paper, explained")) openLink(guideUrl_);
    items_.track("guide");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The guide: the paper's ideas one at a time, each with a live view");
  }
  ImGui::PushItemWidth(-90.0f);
  run_.drawPickers(items_);
  run_.drawControls(items_);
  replay_.draw(items_);
  compare_.drawButton(items_);
  drawShareButtons();
  if (ImGui::CollapsingHeader("Layers", ImGuiTreeNodeFlags_DefaultOpen)) heatMap_.drawLayers(items_);
  if (ImGui::CollapsingHeader("Edit the map", ImGuiTreeNodeFlags_DefaultOpen)) editor_.draw(items_, map_);
  if (ImGui::CollapsingHeader("Parameters")) parameters_.draw(items_);
  items_.track("parameters");
  if (ImGui::CollapsingHeader("Performance")) {
    bool bench = heatMap_.bench();
    const OccupancyGrid& grid = session_.world().grid();
    stats_.draw(grid.width(), grid.height(), heatMap_.image().searchedCount(), bench);
    heatMap_.setBench(bench);
  }
  ImGui::PopItemWidth();
  ImGui::End();
}

void App::drawShareButtons() {
  if (ImGui::Button("Copy link")) copy("link", permalink());
  items_.track("copy-link");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("A URL that opens this map, its edits, start, goal, algorithm and parameters");
  ImGui::SameLine();
  if (ImGui::Button("Copy embed code")) copy("embed", embedCode());
  items_.track("copy-embed");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("HTML for another page: <fieldstar-view> showing this state");
  if (ImGui::Button("Save PNG")) pngRequested_ = true;  // handed over once the frame is drawn
  items_.track("save-png");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The picture as shown, as a PNG file");
  ImGui::SameLine();
  if (ImGui::Button("Save SVG")) exportRun("svg", svgFigure());
  items_.track("save-svg");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The run's figure as fieldstar plan --format svg draws it");
  ImGui::SameLine();
  if (ImGui::Button("Save JSON")) exportRun("json", resultJson());
  items_.track("save-json");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The run as fieldstar plan --format json writes it");
  if (!lastCopyKind_.empty() && stats_.frames() - copiedAtFrame_ < kCopiedShownFrames)
    ImGui::TextDisabled(lastCopyKind_ == "link" ? "link copied" : "embed code copied");
}

void App::openLink(const std::string& url) {
  if (linkHandler_) linkHandler_(url);
  else SDL_OpenURL(url.c_str());
  lastLink_ = url;
}

void App::exportRun(const std::string& kind, const std::string& text) {
  if (exportHandler_) exportHandler_(kind, text);
  lastExport_ = kind;
  ++exports_;
}

void App::copy(const std::string& kind, std::string text) {
  if (copyHandler_) copyHandler_(text);
  else SDL_SetClipboardText(text.c_str());
  lastCopyKind_ = kind;
  lastCopy_ = std::move(text);
  copiedAtFrame_ = stats_.frames();
}

void App::drawBottomPanel(const Layout& layout) {
  ImGui::SetNextWindowPos(ImVec2(layout.timeline.x0, layout.timeline.y0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(layout.timeline.width(), layout.timeline.height()), ImGuiCond_Always);
  ImGui::Begin("##bottom", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar);
  items_.trackWindow("timeline");
  if (ImGui::BeginTabBar("bottom-tabs")) {
    if (ImGui::BeginTabItem("Handoff timeline")) {
      timeline_.draw(items_);
      ImGui::EndTabItem();
    }
    items_.track("tab:timeline");
    if (compare_.active()) {
      const ImGuiTabItemFlags flags = compare_.takeTabRequest() ? ImGuiTabItemFlags_SetSelected : ImGuiTabItemFlags_None;
      if (ImGui::BeginTabItem("Compare", nullptr, flags)) {
        compare_.drawBody(items_);
        ImGui::EndTabItem();
      }
      items_.track("tab:compare");
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

}  // namespace fieldstar::app
