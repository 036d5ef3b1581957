// fieldstar demo: the App's logic (scene, run, input, texture, JSON). Drawing is in app_ui.cpp.
#include "app.hpp"

#include "gl.hpp"
#include "result_json.hpp"

#include "fieldstar/io/json.hpp"
#include "fieldstar/io/scenario.hpp"

#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace fieldstar::app {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

/// A* expansions per frame for one unit of speed (APF steps are one unit each): A* expands many
/// cells for each cell of path, so it gets a larger share to animate at a comparable pace.
constexpr double kExpansionsPerStep = 50.0;
/// "max" speed: planner time per frame [ms]; keeps the page responsive on big maps.
constexpr double kMaxSpeedBudgetMs = 10.0;
/// Frames left out of the frame-time averages.
constexpr long kWarmUpFrames = 10;

Scene fallbackScene() {
  Scene s;
  s.id = "empty";
  s.description = "an empty 64 x 64 map (no built-in scenario could be loaded)";
  s.grid = OccupancyGrid(64, 64);
  s.start = Cell{4, 4};
  s.goal = Cell{59, 59};
  return s;
}
}  // namespace

App::App(SDL_Window* window, AppOptions options) : window_(window), options_(std::move(options)) {
  const auto t0 = Clock::now();
  notices_ = options_.notices;
  layers_ = options_.layers;
  minimalUi_ = options_.minimalUi;
  bench_ = options_.bench;
  speed_ = options_.speed;
  speedMax_ = options_.speedMax;
  if (auto a = parseAlgorithm(options_.algo)) algorithm_ = *a;
  frameTimes_.assign(120, 0.0);
  cpuTimes_.assign(120, 0.0);
  textureUiTimes_.assign(120, 0.0);
  lastFrame_ = Clock::now();

  Scene scene;
  try {
    scene = loadScene(options_.scenario);
  } catch (const std::exception& e) {
    notice(std::string("could not load scenario: ") + e.what());
    try {
      scene = loadScene("case2");
    } catch (const std::exception&) {
      scene = fallbackScene();
    }
  }
  if (!options_.mode.empty()) {
    try {
      setParameterText(scene.config, "mode", options_.mode);
    } catch (const std::exception& e) {
      notice(e.what());
    }
  }
  setScene(std::move(scene));
  playing_ = options_.autoplay;
  if (options_.compare) startCompare();
  perf_.startupMs = msSince(t0);
}

App::~App() {
  if (texture_ != 0) {
    GLuint t = texture_;
    glDeleteTextures(1, &t);
  }
}

void App::notice(std::string message) {
  if (std::find(notices_.begin(), notices_.end(), message) == notices_.end()) notices_.push_back(std::move(message));
  if (notices_.size() > 8) notices_.erase(notices_.begin());
}

// ---------------------------------------------------------------------------------------------
// scene and run

void App::setScene(Scene scene) {
  planner_.reset();
  compare_.clear();
  compareActive_ = false;
  scene_ = std::move(scene);
  baseConfig_ = scene_.config;
  world_ = std::make_unique<World>(scene_.grid, scene_.config.field);
  editGrid_ = scene_.grid;
  gridDirty_ = queryDirty_ = false;
  fieldDirty_ = true;
  autoFit_ = true;
  edits_ = 0;
  restart();
}

void App::loadSceneById(const std::string& id) {
  try {
    const bool keepPaper = algorithm_ == Algorithm::Hybrid && scene_.config.fusion.mode == FusionMode::Paper;
    Scene s = loadScene(id);
    if (keepPaper) setParameterText(s.config, "mode", "paper");
    const bool wasCompare = compareActive_;
    setScene(std::move(s));
    playing_ = true;
    if (wasCompare) startCompare();
  } catch (const std::exception& e) {
    notice(std::string("could not load ") + id + ": " + e.what());
  }
}

Query App::query() const { return Query{centreOf(scene_.start), centreOf(scene_.goal)}; }

void App::restart() {
  planner_.reset();
  try {
    validate(scene_.config);
    planner_ = makePlanner(algorithm_, *world_, scene_.config);
  } catch (const std::exception& e) {
    notice(std::string("bad parameters, back to the scenario's: ") + e.what());
    scene_.config = baseConfig_;
    planner_ = makePlanner(algorithm_, *world_, scene_.config);
  }
  planner_->setEventSink(this);
  eventTimesMs_.clear();
  selectedEvent_ = -1;
  runPlannerMs_ = 0.0;
  workCarry_ = 0.0;
  image_.clearSearch();
  planner_->reset(query());
}

void App::configChanged(bool fieldChanged) {
  world_->setFieldParams(scene_.config.field);
  if (fieldChanged) fieldDirty_ = true;
  restart();
  playing_ = true;
  if (compareActive_) startCompare();
}

std::string App::algorithmId() const {
  if (algorithm_ == Algorithm::Hybrid && scene_.config.fusion.mode == FusionMode::Paper) return "hybrid-paper";
  return std::string(algorithmName(algorithm_));
}

void App::selectAlgorithm(const std::string& id) {
  if (id == "hybrid-paper") {
    algorithm_ = Algorithm::Hybrid;
    setParameterText(scene_.config, "mode", "paper");
  } else {
    const auto a = parseAlgorithm(id);
    if (!a) return;
    algorithm_ = *a;
    if (algorithm_ == Algorithm::Hybrid && scene_.config.fusion.mode == FusionMode::Paper) {
      // Back to robust: the robust additions the paper mode switched off come back.
      scene_.config.fusion.mode = FusionMode::Robust;
      scene_.config.modifiedApf.stallIterations = baseConfig_.modifiedApf.stallIterations > 0
                                                      ? baseConfig_.modifiedApf.stallIterations
                                                      : defaultModifiedApfParams().stallIterations;
    }
  }
  restart();
  playing_ = true;
}

bool App::aStarPhase() const {
  switch (algorithm_) {
    case Algorithm::AStar:
    case Algorithm::ThetaStar:
    case Algorithm::Jps:
    case Algorithm::ModifiedAStar: return true;
    case Algorithm::Hybrid:
      if (const auto* f = dynamic_cast<const FusionPlanner*>(planner_.get()))
        return f->phase() == FusionPlanner::Phase::AStar;
      return false;
    default: return false;
  }
}

long App::workBudget() {
  workCarry_ += speed_ * (aStarPhase() ? kExpansionsPerStep : 1.0);
  const long units = long(std::floor(workCarry_));
  workCarry_ -= double(units);
  return units;
}

void App::stepPlanner(long budget) {
  stepStart_ = Clock::now();
  inStep_ = true;
  planner_->step(std::max(budget, 1L));
  inStep_ = false;
  runPlannerMs_ += msSince(stepStart_);
}

void App::advance() {
  const auto t0 = Clock::now();
  if (!planner_->finished() && (playing_ || stepRequested_)) {
    if (speedMax_ && !stepRequested_) {
      do {
        stepPlanner(aStarPhase() ? 8192 : 1024);
      } while (!planner_->finished() && msSince(t0) < kMaxSpeedBudgetMs);
    } else if (stepRequested_) {
      stepPlanner(std::max(1L, long(std::ceil(speed_ * (aStarPhase() ? kExpansionsPerStep : 1.0)))));
    } else {
      // The budget in slices, bounded in time as well: a huge speed never freezes the page.
      long units = workBudget();
      while (units > 0 && !planner_->finished() && msSince(t0) < kMaxSpeedBudgetMs) {
        const long slice = std::min(units, 8192L);
        stepPlanner(slice);
        units -= slice;
      }
    }
  }
  stepRequested_ = false;
  if (planner_->finished()) playing_ = false;
  if (compareActive_) advanceCompare(kMaxSpeedBudgetMs);
  perf_.plannerMs = msSince(t0);
}

void App::togglePlay() {
  if (playing_) {
    playing_ = false;
    return;
  }
  if (planner_->finished()) restart();
  playing_ = true;
}

void App::stepOnce() {
  if (planner_->finished()) restart();
  playing_ = false;
  stepRequested_ = true;
}

void App::resetRun() {
  restart();
  playing_ = false;
}

void App::onEvent(const Event& e) {
  if (e.type == EventType::NodeExpanded) {
    image_.markSearched(cellOf(e.at));
    return;
  }
  if (isHighVolume(e.type)) return;
  eventTimesMs_.push_back(runPlannerMs_ + (inStep_ ? msSince(stepStart_) : 0.0));
}

std::string App::firstAStarEnd() const { return std::string(fieldstar::firstAStarEnd(result())); }

// ---------------------------------------------------------------------------------------------
// compare mode

void App::startCompare() {
  if (!compareActive_) compareTabSelect_ = true;
  compare_.clear();
  compareCursor_ = 0;
  compareActive_ = true;
  auto add = [&](const char* id, const char* label, Algorithm a, PlannerConfig c, Color color) {
    CompareRow row;
    row.id = id;
    row.label = label;
    row.algorithm = a;
    row.config = std::move(c);
    row.color = color;
    compare_.push_back(std::move(row));
  };
  PlannerConfig robust = scene_.config;
  robust.fusion.mode = FusionMode::Robust;
  if (robust.modifiedApf.stallIterations == 0) robust.modifiedApf.stallIterations = defaultModifiedApfParams().stallIterations;
  PlannerConfig paper = scene_.config;
  setParameterText(paper, "mode", "paper");
  PlannerConfig paperAStar = scene_.config;
  paperAStar.astar = paperAStarParams();
  add("astar", "A* (8-conn., octile)", Algorithm::AStar, scene_.config, palette::astarPath);
  add("astar-paper", "A* (4-conn., Manhattan: the paper's)", Algorithm::AStar, paperAStar, Color{255, 150, 0, 255});
  add("theta", "Theta*", Algorithm::ThetaStar, scene_.config, palette::thetaPath);
  add("apf", "traditional APF", Algorithm::Apf, scene_.config, palette::apfPath);
  add("modified-apf", "modified APF", Algorithm::ModifiedApf, scene_.config, Color{0, 210, 230, 255});
  add("hybrid", "hybrid (robust)", Algorithm::Hybrid, robust, Color{255, 255, 255, 255});
  add("hybrid-paper", "hybrid (paper)", Algorithm::Hybrid, paper, Color{255, 105, 190, 255});
  for (CompareRow& row : compare_) {
    row.planner = makePlanner(row.algorithm, *world_, row.config);
    row.planner->reset(query());
  }
}

void App::advanceCompare(double budgetMs) {
  const auto t0 = Clock::now();
  while (compareCursor_ < compare_.size() && msSince(t0) < budgetMs) {
    Planner& p = *compare_[compareCursor_].planner;
    if (p.finished()) {
      ++compareCursor_;
      continue;
    }
    p.step(4096);
  }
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
        if (ev.window.event == SDL_WINDOWEVENT_LEAVE) mouseInside_ = false;
        break;
      case SDL_MOUSEBUTTONDOWN:
        mouseInside_ = true;
        onMouseDown(ev.button);
        break;
      case SDL_MOUSEBUTTONUP: onMouseUp(ev.button); break;
      case SDL_MOUSEMOTION:
        mouseInside_ = true;
        onMouseMove(ev.motion.x, ev.motion.y);
        break;
      case SDL_MOUSEWHEEL:
        if (!ImGui::GetIO().WantCaptureMouse && ev.wheel.y != 0) zoomAt(mouse_, std::pow(1.2f, float(ev.wheel.y)));
        break;
      case SDL_KEYDOWN: onKey(ev.key); break;
      default: break;
    }
  }
}

void App::onMouseDown(const SDL_MouseButtonEvent& e) {
  mouse_ = ImVec2(float(e.x), float(e.y));
  if (drag_ != Drag::None || ImGui::GetIO().WantCaptureMouse) return;
  if (mouse_.x < mapArea_.x || mouse_.y < mapArea_.y || mouse_.x > mapArea_.z || mouse_.y > mapArea_.w) return;
  if (e.button == SDL_BUTTON_LEFT) {
    const float grab = std::max(10.0f, view_.scale * 1.6f);
    auto near = [&](Cell c) {
      const ImVec2 s = view_.toScreen(centreOf(c));
      return std::hypot(s.x - mouse_.x, s.y - mouse_.y) <= grab;
    };
    if (near(scene_.goal)) {
      drag_ = Drag::Goal;
    } else if (near(scene_.start)) {
      drag_ = Drag::Start;
    } else if (tool_ == Tool::Pan) {
      drag_ = Drag::Pan;
    } else {
      drag_ = tool_ == Tool::Paint ? Drag::Paint : Drag::Erase;
      editGrid_ = world_->grid();
      lastPaint_ = view_.toCell(mouse_);
      paintAt(lastPaint_, lastPaint_);
    }
  } else if (e.button == SDL_BUTTON_RIGHT || e.button == SDL_BUTTON_MIDDLE) {
    drag_ = Drag::Pan;
  }
}

void App::onMouseMove(int x, int y) {
  const ImVec2 now{float(x), float(y)};
  const ImVec2 delta(now.x - mouse_.x, now.y - mouse_.y);
  mouse_ = now;
  switch (drag_) {
    case Drag::Pan:
      view_.origin.x += delta.x;
      view_.origin.y += delta.y;
      autoFit_ = false;
      break;
    case Drag::Paint:
    case Drag::Erase: {
      const Vec2 p = view_.toCell(now);
      paintAt(lastPaint_, p);
      lastPaint_ = p;
      break;
    }
    case Drag::Start:
    case Drag::Goal: {
      const Cell c = cellOf(view_.toCell(now));
      Cell& target = drag_ == Drag::Start ? scene_.start : scene_.goal;
      const Cell other = drag_ == Drag::Start ? scene_.goal : scene_.start;
      if (world_->grid().free(c) && c != target && c != other) {
        target = c;
        queryDirty_ = true;
        if (drag_ == Drag::Goal) fieldDirty_ = true;  // the attractive part is centred on the goal
      }
      break;
    }
    case Drag::None: break;
  }
}

void App::onMouseUp(const SDL_MouseButtonEvent& e) {
  mouse_ = ImVec2(float(e.x), float(e.y));
  drag_ = Drag::None;
}

void App::paintAt(const Vec2& from, const Vec2& to) {
  const bool block = drag_ == Drag::Paint;
  editGrid_.fillSegment(from, to, double(brushRadius_), block);
  if (block) {  // never bury the start or the goal
    editGrid_.setBlocked(scene_.start.x, scene_.start.y, false);
    editGrid_.setBlocked(scene_.goal.x, scene_.goal.y, false);
  }
  gridDirty_ = true;
}

void App::applyEdits() {
  if (gridDirty_) {
    gridDirty_ = false;
    if (!(editGrid_ == world_->grid())) {
      planner_.reset();
      for (CompareRow& row : compare_) row.planner.reset();
      scene_.grid = editGrid_;
      world_->setGrid(editGrid_);
      fieldDirty_ = true;
      ++edits_;
      queryDirty_ = true;
    }
  }
  if (queryDirty_) {
    queryDirty_ = false;
    restart();
    playing_ = true;  // live re-planning
    if (compareActive_) startCompare();
  }
}

void App::onKey(const SDL_KeyboardEvent& e) {
  if (ImGui::GetIO().WantCaptureKeyboard || e.repeat != 0) return;
  switch (e.keysym.sym) {
    case SDLK_SPACE: togglePlay(); break;
    case SDLK_PERIOD:
    case SDLK_RIGHT: stepOnce(); break;
    case SDLK_r: resetRun(); break;
    case SDLK_f: autoFit_ = true; break;
    case SDLK_c:
      if (compareActive_) compareActive_ = false;
      else startCompare();
      break;
    case SDLK_ESCAPE: compareActive_ = false; break;
    case SDLK_0: layers_.field = FieldLayer::None; fieldDirty_ = true; break;
    case SDLK_1: layers_.field = FieldLayer::Total; fieldDirty_ = true; break;
    case SDLK_2: layers_.field = FieldLayer::Attractive; fieldDirty_ = true; break;
    case SDLK_3: layers_.field = FieldLayer::Repulsive; fieldDirty_ = true; break;
    case SDLK_a: layers_.arrows = !layers_.arrows; break;
    case SDLK_h: tool_ = Tool::Pan; break;
    case SDLK_p: tool_ = Tool::Paint; break;
    case SDLK_e: tool_ = Tool::Erase; break;
    case SDLK_PLUS:
    case SDLK_EQUALS:
    case SDLK_KP_PLUS: zoomAt(ImVec2(0.5f * (mapArea_.x + mapArea_.z), 0.5f * (mapArea_.y + mapArea_.w)), 1.25f); break;
    case SDLK_MINUS:
    case SDLK_KP_MINUS: zoomAt(ImVec2(0.5f * (mapArea_.x + mapArea_.z), 0.5f * (mapArea_.y + mapArea_.w)), 0.8f); break;
    default: break;
  }
}

void App::zoomAt(ImVec2 s, float factor) {
  const float next = std::clamp(view_.scale * factor, 0.05f, 200.0f);
  factor = next / view_.scale;
  view_.origin.x = s.x - (s.x - view_.origin.x) * factor;
  view_.origin.y = s.y - (s.y - view_.origin.y) * factor;
  view_.scale = next;
  autoFit_ = false;
}

void App::fitView() {
  // Below the status overlay (two lines of text; three in the minimal UI), 8 px margins elsewhere.
  const float top = minimalUi_ ? 80.0f : 58.0f;
  const float aw = std::max(1.0f, mapArea_.z - mapArea_.x - 16.0f);
  const float ah = std::max(1.0f, mapArea_.w - mapArea_.y - top - 8.0f);
  const int w = std::max(1, world_->grid().width()), h = std::max(1, world_->grid().height());
  view_.scale = std::min(aw / float(w), ah / float(h));
  view_.origin.x = 0.5f * (mapArea_.x + mapArea_.z) - 0.5f * float(w) * view_.scale;
  view_.origin.y = mapArea_.y + top + 0.5f * (ah - float(h) * view_.scale);
}

void App::centreOn(const Vec2& p) {
  const ImVec2 s = view_.toScreen(p);
  view_.origin.x += 0.5f * (mapArea_.x + mapArea_.z) - s.x;
  view_.origin.y += 0.5f * (mapArea_.y + mapArea_.w) - s.y;
  autoFit_ = false;
}

// ---------------------------------------------------------------------------------------------
// the field texture

void App::refreshFieldImage() {
  if (fieldDirty_ || (bench_ && !fieldComputedThisFrame_) || image_.empty() || image_.width() != world_->grid().width() ||
      image_.height() != world_->grid().height()) {
    image_.compute(*world_, scene_.config.field, query().goal, layers_.field);
    fieldDirty_ = false;
    perf_.fieldMs = image_.computeMs();
    fieldComputedThisFrame_ = true;
  }
}

void App::updateTexture() {
  const auto t0 = Clock::now();
  refreshFieldImage();  // a layer switched in the UI of the last frame
  const int w = image_.width(), h = image_.height();
  if (texture_ == 0) {
    GLuint t = 0;
    glGenTextures(1, &t);
    texture_ = t;
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    textureW_ = textureH_ = 0;
  }
  glBindTexture(GL_TEXTURE_2D, GLuint(texture_));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  int y0 = 0, y1 = -1;
  const auto tUpload = Clock::now();
  if (w != textureW_ || h != textureH_) {
    image_.takeDirty(y0, y1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, image_.pixels());
    textureW_ = w;
    textureH_ = h;
  } else if (image_.takeDirty(y0, y1)) {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, y0, w, y1 - y0 + 1, GL_RGBA, GL_UNSIGNED_BYTE,
                    image_.pixels() + std::size_t(y0) * std::size_t(w) * 4);
  }
  perf_.uploadMs = msSince(tUpload);
  perf_.textureMs = msSince(t0) + (fieldComputedThisFrame_ ? perf_.fieldMs : 0.0);
  fieldComputedThisFrame_ = false;
}

// ---------------------------------------------------------------------------------------------
// the frame

void App::frame() {
  const auto t0 = Clock::now();
  rectsNext_.clear();
  processEvents();
  applyEdits();
  refreshFieldImage();  // before the planner runs: its NodeExpanded events paint into the image
  advance();
  updateTexture();

  const auto tUi = Clock::now();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame(window_);
  {
    // ImGui 1.86's SDL backend polls the mouse only while SDL reports mouse or keyboard focus
    // for the window; drivers without focus tracking (offscreen, used by the UI tests) report
    // none. Then the last position seen in mouse events stands in.
    ImGuiIO& io = ImGui::GetIO();
    if (mouseInside_ && io.MousePos.x <= -FLT_MAX * 0.5f) io.MousePos = mouse_;
  }
  ImGui::NewFrame();
  layout();
  drawMap();
  if (!minimalUi_) {
    drawControls();
    drawTimeline();
  }
  if (compareActive_ && minimalUi_) drawCompare();
  drawStatusOverlay();
  if (layers_.legend) drawLegend();
  drawNotices();
  ImGui::Render();
  perf_.uiMs = msSince(tUi);

  const auto tGl = Clock::now();
  int fbw = 0, fbh = 0;
  SDL_GL_GetDrawableSize(window_, &fbw, &fbh);
  glViewport(0, 0, fbw, fbh);
  glClearColor(0.11f, 0.11f, 0.13f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  perf_.renderMs = msSince(tGl);

  if (captureRequested_) {
    captureRequested_ = false;
    capture_.width = fbw;
    capture_.height = fbh;
    std::vector<std::uint8_t> raw(std::size_t(fbw) * std::size_t(fbh) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, fbw, fbh, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
    capture_.rgba.resize(raw.size());
    const std::size_t row = std::size_t(fbw) * 4;
    for (int y = 0; y < fbh; ++y)
      std::copy_n(raw.data() + std::size_t(fbh - 1 - y) * row, row, capture_.rgba.data() + std::size_t(y) * row);
  }

  rects_.swap(rectsNext_);
  perf_.frameMs = msSince(t0);
  perf_.cpuMs = perf_.frameMs - perf_.renderMs;
  ++frames_;
  if (frames_ > kWarmUpFrames) {  // the first frames build fonts, shaders, textures and the heat map
    frameTimes_[frameCursor_] = perf_.frameMs;
    cpuTimes_[frameCursor_] = perf_.cpuMs;
    textureUiTimes_[frameCursor_] = perf_.textureMs + perf_.uiMs;
    frameCursor_ = (frameCursor_ + 1) % frameTimes_.size();
  }
  const std::size_t n =
      std::max<std::size_t>(1, std::min<std::size_t>(std::size_t(std::max(0L, frames_ - kWarmUpFrames)), frameTimes_.size()));
  double sum = 0.0, mx = 0.0, cpu = 0.0, texUi = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += frameTimes_[i];
    cpu += cpuTimes_[i];
    texUi += textureUiTimes_[i];
    mx = std::max(mx, frameTimes_[i]);
  }
  perf_.frameAvgMs = sum / double(n);
  perf_.cpuAvgMs = cpu / double(n);
  perf_.textureUiAvgMs = texUi / double(n);
  perf_.frameMaxMs = mx;
  const double dt = msSince(lastFrame_);
  lastFrame_ = Clock::now();
  if (dt > 0.0) perf_.fps = perf_.fps <= 0.0 ? 1000.0 / dt : 0.9 * perf_.fps + 0.1 * (1000.0 / dt);
  SDL_GL_SwapWindow(window_);
}

const App::Rect* App::itemRect(const std::string& name) const {
  const auto it = rects_.find(name);
  return it == rects_.end() ? nullptr : &it->second;
}

std::vector<std::string> App::itemNames() const {
  std::vector<std::string> names;
  for (const auto& kv : rects_) names.push_back(kv.first);
  return names;
}

void App::track(const std::string& name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  rectsNext_[name] = Rect{a.x, a.y, b.x, b.y};
}

// ---------------------------------------------------------------------------------------------
// JSON API

std::string App::stateJson() const {
  const PlanResult& r = result();
  json j;
  j["finished"] = planner_->finished();
  j["playing"] = playing_;
  j["scenario"] = scene_.id;
  j["description"] = scene_.description;
  j["algo"] = std::string(algorithmName(algorithm_));
  j["algo_id"] = algorithmId();
  j["mode"] = std::string(fusionModeName(scene_.config.fusion.mode));
  j["status"] = std::string(statusName(r.status));
  j["reached"] = r.status == Status::Reached;
  j["local_minima"] = r.localMinimumCount();
  if (const auto* f = dynamic_cast<const FusionPlanner*>(planner_.get())) {
    constexpr const char* phases[] = {"apf", "astar", "probe", "stretch", "done"};
    j["phase"] = phases[std::min<int>(int(f->phase()), 4)];
    j["known_minima"] = f->knownMinima().size();
  }
  j["first_astar_ends_at"] = firstAStarEnd();
  j["result"] = resultJson(r);
  if (speedMax_) j["speed"] = "max";
  else j["speed"] = speed_;
  j["ui"] = minimalUi_ ? "minimal" : "full";
  j["layers"] = layersToString(layers_);
  j["notices"] = notices_;
  j["map"] = {{"width", world_->grid().width()},
              {"height", world_->grid().height()},
              {"blocked", world_->grid().blockedCount()},
              {"edits", edits_},
              {"field_ms", world_->fieldBuildMs()}};
  j["start"] = {scene_.start.x, scene_.start.y};
  j["goal"] = {scene_.goal.x, scene_.goal.y};
  j["searched_cells"] = image_.searchedCount();
  // Screen (CSS px) = origin + (cell + 0.5) * scale; for scripts that point at the map.
  j["view"] = {{"scale", view_.scale},
               {"origin", {view_.origin.x, view_.origin.y}},
               {"map_area", {mapArea_.x, mapArea_.y, mapArea_.z, mapArea_.w}}};
  j["frames"] = frames_;
  j["perf"] = {{"frame_ms", perf_.frameMs},     {"frame_avg_ms", perf_.frameAvgMs}, {"frame_max_ms", perf_.frameMaxMs},
               {"cpu_ms", perf_.cpuMs},         {"cpu_avg_ms", perf_.cpuAvgMs},     {"texture_ms", perf_.textureMs},
               {"texture_ui_avg_ms", perf_.textureUiAvgMs}, {"upload_ms", perf_.uploadMs},
               {"field_image_ms", perf_.fieldMs}, {"planner_ms", perf_.plannerMs},  {"ui_ms", perf_.uiMs},
               {"render_ms", perf_.renderMs},   {"startup_ms", perf_.startupMs},   {"fps", perf_.fps},                 {"bench", bench_}};
  json rows = json::array();
  for (const CompareRow& row : compare_) {
    if (!row.planner) continue;
    json c = resultJson(row.planner->result(), false, false);
    c["id"] = row.id;
    c["label"] = row.label;
    c["finished"] = row.planner->finished();
    rows.push_back(std::move(c));
  }
  j["compare"] = {{"active", compareActive_}, {"finished", compareCursor_ >= compare_.size()}, {"rows", rows}};
  return j.dump();
}

std::string App::planJson(std::string_view optionsJson) const {
  try {
    const json o = optionsJson.empty() ? json::object() : io::parseJson(optionsJson, "options");
    Request req = resolveRequest(o, &scene_, algorithm_);
    World world(req.scene.grid, req.scene.config.field);
    auto planner = makePlanner(req.algorithm, world, req.scene.config);
    const PlanResult& r = planner->plan(Query{centreOf(req.scene.start), centreOf(req.scene.goal)});
    const bool withPath = !o.contains("path") || !o["path"].is_boolean() || o["path"].get<bool>();
    const bool withEvents = !o.contains("events") || !o["events"].is_boolean() || o["events"].get<bool>();
    json j = resultJson(r, withPath, withEvents);
    j["field_ms"] = world.fieldBuildMs();
    j["scenario"] = req.scene.id;
    j["mode"] = std::string(fusionModeName(req.scene.config.fusion.mode));
    j["map"] = {{"width", world.grid().width()}, {"height", world.grid().height()}};
    j["start"] = {req.scene.start.x, req.scene.start.y};
    j["goal"] = {req.scene.goal.x, req.scene.goal.y};
    return j.dump();
  } catch (const std::exception& e) {
    return json{{"error", e.what()}}.dump();
  }
}

std::string App::loadJson(std::string_view optionsJson) {
  try {
    const json o = optionsJson.empty() ? json::object() : io::parseJson(optionsJson, "options");
    Request req = resolveRequest(o, &scene_, algorithm_);
    // Validate the display options before changing anything.
    Layers layers = layers_;
    if (o.contains("layers")) {
      if (!o["layers"].is_string()) throw std::invalid_argument("layers: not a string");
      AppOptions parsed = parseQuery("layers=" + o["layers"].get<std::string>());
      if (!parsed.notices.empty()) throw std::invalid_argument(parsed.notices.front());
      layers = parsed.layers;
    }
    double speed = speed_;
    bool speedMax = speedMax_;
    if (o.contains("speed")) {
      const json& s = o["speed"];
      if (s.is_string() && s.get<std::string>() == "max") {
        speedMax = true;
      } else if (s.is_number() && s.get<double>() > 0.0 && s.get<double>() <= 1e7) {
        speed = s.get<double>();
        speedMax = false;
      } else {
        throw std::invalid_argument("speed: " + s.dump() + " is not a positive number or \"max\"");
      }
    }
    const bool wasCompare = compareActive_;
    algorithm_ = req.algorithm;
    if (req.sceneChanged) {
      setScene(std::move(req.scene));
    } else {
      scene_.start = req.scene.start;
      scene_.goal = req.scene.goal;
      scene_.config = req.scene.config;
      world_->setFieldParams(scene_.config.field);
      fieldDirty_ = true;  // goal or field gains may have changed
      restart();
    }
    if (layers.field != layers_.field) fieldDirty_ = true;
    layers_ = layers;
    speed_ = speed;
    speedMax_ = speedMax;
    playing_ = true;
    for (const char* k : {"autoplay", "play"})
      if (o.contains(k) && o[k].is_boolean()) playing_ = o[k].get<bool>();
    if (o.contains("compare") && o["compare"].is_boolean() ? o["compare"].get<bool>() : wasCompare) startCompare();
    else compareActive_ = false;
    return stateJson();
  } catch (const std::exception& e) {
    return json{{"error", e.what()}}.dump();
  }
}

}  // namespace fieldstar::app
