// fieldstar demo: the robot among moving obstacles (fieldstar::Simulation; see simulation_view.hpp).
#include "simulation_view.hpp"

#include "timing.hpp"

#include "fieldstar/io/run_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fieldstar::app {

namespace {
/// Work per frame [ms]: ticks stop there (the run's result does not depend on it, only its pace).
constexpr double kFrameBudgetMs = 10.0;
/// A frame longer than this [s] (a background tab, a breakpoint) counts as this long.
constexpr double kMaxFrameSeconds = 0.1;
/// What the "add obstacle" tool adds: a disc of this radius [cells], going up and down over this
/// many cells at this speed [cells/s] when "back and forth" is on.
constexpr double kNewDiscRadius = 1.5;
constexpr double kNewDiscTravel = 8.0;
constexpr double kNewDiscSpeed = 1.5;
/// A press this near a disc's edge grabs it [px].
constexpr float kGrabPx = 6.0f;

// The CLI's SVG colours (native/cli/src/svg.cpp): discs and tracks red, the robot in its planner's.
constexpr Color kDisc{217, 83, 79, 190};
constexpr Color kTrack{217, 83, 79, 55};
constexpr Color kPlan{235, 235, 235, 170};
constexpr Color kPrediction{240, 173, 78, 70};  // the predicted sweep of a disc, amber and faint
}  // namespace

SimulationView::SimulationView(Session& session, Notices& notices, std::optional<bool> simulate)
    : session_(session), notices_(notices), moving_(session.scene().moving), sliceWork_(kSliceWork) {
  active_ = simulate.value_or(!moving_.empty());
  sync();
}

void SimulationView::setSlicing(std::int64_t sliceWork, int maxPlanSlicesPerFrame) {
  sliceWork_ = std::max<std::int64_t>(1, sliceWork);
  maxPlanSlices_ = std::max(0, maxPlanSlicesPerFrame);
}

void SimulationView::setActive(bool on) {
  if (on == active_) return;
  active_ = on;
  pending_ = true;
  sync();
}

void SimulationView::problemChanged(ProblemChange change) {
  if (change == ProblemChange::NewScene) {
    moving_ = session_.scene().moving;
    active_ = !moving_.empty();
    addTool_ = false;
    return;
  }
  // Only the goal moved, while the robot drives: it replans toward the new goal (GoalMoved).
  if (change == ProblemChange::Ends && pending_ && sim_ != nullptr && !sim_->finished() &&
      session_.scene().start == builtStart_) {
    try {
      sim_->setGoal(centreOf(session_.scene().goal));
      pending_ = false;
    } catch (const std::exception&) {
      // not a point the robot may aim at: a fresh run says why
    }
  }
}

void SimulationView::sync() {
  if (!pending_) return;
  pending_ = false;
  rebuild();
}

void SimulationView::rebuild() {
  sim_.reset();
  events_.clear();
  eventTimes_.clear();
  trail_.clear();
  carry_ = 0.0;
  heldFrames_ = 0;
  dragged_ = -1;
  if (!active_) return;
  const Scene& scene = session_.scene();
  SimulationParams params;
  params.memoryLimitMB = kPageMemoryLimitMB;
  // As `fieldstar simulate` (native/cli/src/simulate.cpp): a planner radius (the `radius` parameter)
  // is the robot's; without one the robot keeps the scenario's.
  RobotParams robot = scene.robot;
  if (scene.config.footprint.radius > 0.0) robot.radius = scene.config.footprint.radius;
  try {
    sim_ = std::make_unique<Simulation>(scene.grid, centreOf(scene.start), centreOf(scene.goal), robot, moving_,
                                        session_.algorithm(), scene.config, params);
    if (!scene.costs.empty()) sim_->setCosts(scene.costs);  // as `fieldstar simulate` with a scenario's costs
    builtStart_ = scene.start;
  } catch (const std::exception& e) {
    notices_.add(std::string("simulation: ") + e.what());
    active_ = false;
    return;
  }
  collectEvents();
}

void SimulationView::collectEvents() {
  const auto& all = sim_->events();
  for (std::size_t i = events_.size(); i < all.size(); ++i) {
    events_.push_back(all[i].event);
    eventTimes_.push_back(all[i].time);
  }
  const auto& trajectory = sim_->trajectory();
  for (std::size_t i = trail_.size(); i < trajectory.size(); ++i) trail_.push_back(trajectory[i].p);
}

void SimulationView::advance(double speed, bool max, bool playing, bool stepRequested) {
  sync();
  const auto now = Clock::now();
  const double frameSeconds = haveLastFrame_ ? std::clamp(msSince(lastFrame_) / 1000.0, 0.0, kMaxFrameSeconds) : 0.0;
  lastFrame_ = now;
  haveLastFrame_ = true;
  // A tick waiting for its plan goes on, paused or not (a step started it, or play did).
  if (sim_ == nullptr || sim_->finished() || (!playing && !stepRequested && !sim_->planning())) {
    carry_ = 0.0;
    return;
  }
  const double dt = sim_->params().dt;
  int ticks = 1;
  if (!stepRequested && playing) {
    if (max) {
      ticks = kMaxTicksPerFrame;
    } else {
      carry_ += frameSeconds * speed;
      ticks = int(std::min(std::floor(carry_ / dt), double(kMaxTicksPerFrame)));
      carry_ = ticks == kMaxTicksPerFrame ? 0.0 : carry_ - ticks * dt;  // a slow machine slows the run, never piles up
    }
  }
  if (sim_->planning()) ticks = std::max(ticks, 1);  // the waiting tick is this frame's first
  int done = 0, slices = 0;
  while (done < ticks && !sim_->finished() && msSince(now) < kFrameBudgetMs && (maxPlanSlices_ == 0 || slices < maxPlanSlices_)) {
    const bool planningBefore = sim_->planning();
    const bool complete = sim_->stepSlice(dt, sliceWork_);
    slices += planningBefore || !complete;
    done += complete;
  }
  if (sim_->planning()) {
    carry_ = 0.0;  // the world waits for the plan: no simulated time is owed meanwhile
    ++heldFrames_;
  }
  collectEvents();
}

void SimulationView::moveDisc(std::size_t index, const Vec2& delta) {
  if (index >= moving_.size()) return;
  MovingDisc d = moving_[index];
  for (Vec2& p : d.path) p += delta;
  if (sim_ != nullptr) sim_->setMovingDisc(index, d);  // the same checks as the scenario's discs
  moving_[index] = std::move(d);
}

bool SimulationView::addDisc(const Vec2& at) {
  const OccupancyGrid& grid = session_.world().grid();
  if (!(at.x() >= -0.5 && at.y() >= -0.5 && at.x() <= grid.width() - 0.5 && at.y() <= grid.height() - 0.5)) return false;
  MovingDisc d;
  d.radius = kNewDiscRadius;
  d.speed = addMoving_ ? kNewDiscSpeed : 0.0;
  const double t = sim_ != nullptr ? sim_->time() : 0.0;
  if (addMoving_) {
    // Up and down over kNewDiscTravel cells, placed so that it is where it was clicked now (the
    // polyline's phase counts from t = 0): u is how far along the way up it is at time t.
    const double period = 2.0 * kNewDiscTravel;
    double u = std::fmod(kNewDiscSpeed * t, period);
    if (u > kNewDiscTravel) u = period - u;
    d.path = {Vec2(at.x(), at.y() - u), Vec2(at.x(), at.y() - u + kNewDiscTravel)};
  } else {
    d.path = {at};
  }
  if (sim_ != nullptr) {
    if (sim_->discClearance(sim_->position(), {Disc{at, d.radius}}) < 0.0) {
      notices_.add("an obstacle there would overlap the robot; click further away");
      return false;
    }
    sim_->addMovingDisc(d);
  }
  moving_.push_back(std::move(d));
  return true;
}

bool SimulationView::mapPress(const Vec2& cell, ImVec2 screen, const View& view) {
  if (!active_) return false;
  if (addTool_) {
    addDisc(cell);
    return true;  // the click was the tool's, added or not
  }
  const double t = sim_ != nullptr ? sim_->time() : 0.0;
  float best = 1e30f;
  dragged_ = -1;
  for (std::size_t i = 0; i < moving_.size(); ++i) {
    const ImVec2 c = view.toScreen(movingDiscPosition(moving_[i], t));
    const float d = std::hypot(c.x - screen.x, c.y - screen.y);
    if (d <= float(moving_[i].radius) * view.scale + kGrabPx && d < best) {
      best = d;
      dragged_ = int(i);
    }
  }
  dragLast_ = cell;
  return dragged_ >= 0;
}

void SimulationView::mapDrag(const Vec2& cell) {
  if (dragged_ < 0) return;
  moveDisc(std::size_t(dragged_), cell - dragLast_);
  dragLast_ = cell;
}

// ---- UI -------------------------------------------------------------------------------------------

void SimulationView::drawControls(ItemRects& items) {
  bool on = active_;
  if (ImGui::Checkbox("Simulate (robot, moving obstacles)", &on)) setActive(on);
  items.track("simulate");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Drive a robot along the plan among the moving discs, replanning when they get in the way\n"
        "(fieldstar simulate). Speed = times real time.");
  if (!active_) return;
  if (ImGui::Checkbox("add obstacle", &addTool_)) dragged_ = -1;
  items.track("tool:add-obstacle");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Click the map to add a disc; drag a disc to move its path");
  ImGui::SameLine();
  ImGui::Checkbox("back and forth", &addMoving_);
  items.track("add-obstacle-moving");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("New discs go up and down over %.0f cells at %.1f cells/s (off: they stand still)", kNewDiscTravel,
                      kNewDiscSpeed);
}

void SimulationView::drawStatus(bool playing) const {
  if (sim_ == nullptr) {
    ImGui::TextDisabled("simulation: not running");
    return;
  }
  const Simulation& s = *sim_;
  const SimulationStatus st = s.status();
  const Color c = st == SimulationStatus::Reached   ? Color{120, 230, 120, 255}
                  : st == SimulationStatus::Running ? Color{230, 230, 230, 255}
                                                    : Color{255, 170, 90, 255};
  ImGui::TextColored(toVec4(c), "%s%s", std::string(simulationStatusName(st)).c_str(),
                     st == SimulationStatus::Running && !playing ? " (paused)" : "");
  ImGui::SameLine();
  ImGui::TextDisabled("t = %.2f s", s.time());
  ImGui::Text("%d replans (%d plans), min clearance %.2f cells", s.replans(), s.plans(), s.minClearance());
  if (s.planning()) {
    ImGui::SameLine();
    ImGui::TextDisabled("(planning over frames: %d so far)", heldFrames_);
  }
  ImGui::Text("driven %.1f cells; %zu moving obstacles", s.length(), s.moving().size());
  ImGui::Text("robot radius %.2f, speed %.1f cells/s; dt %.2f s", s.robot().radius, s.robot().speed, s.params().dt);
  if (!s.message().empty()) ImGui::TextWrapped("%s", s.message().c_str());
}

std::optional<Rect> SimulationView::robotRect(const View& view) const {
  if (!active_ || sim_ == nullptr) return std::nullopt;
  const ImVec2 c = view.toScreen(sim_->position());
  const float r = std::max(4.0f, float(sim_->robot().radius) * view.scale) + 3.0f;  // as drawOnMap draws it
  return Rect{c.x - r, c.y - r, c.x + r, c.y + r};
}

std::string SimulationView::statusLine() const {
  if (sim_ == nullptr) return "simulation not running";
  char line[160];
  std::snprintf(line, sizeof line, "%s  |  t %.2f s  |  %d replans  |  min clearance %.2f",
                std::string(simulationStatusName(sim_->status())).c_str(), sim_->time(), sim_->replans(), sim_->minClearance());
  return line;
}

nlohmann::ordered_json SimulationView::toJson() const {
  using json = nlohmann::ordered_json;
  json moving = json::array();
  for (const MovingDisc& d : moving_) {
    json path = json::array();
    for (const Vec2& p : d.path) path.push_back(io::pointJson(p));
    moving.push_back({{"radius", d.radius}, {"speed", d.speed}, {"path", std::move(path)}});
  }
  json j = {{"active", active_}, {"moving", std::move(moving)}};
  if (sim_ == nullptr) return j;
  const Simulation& s = *sim_;
  j["status"] = std::string(simulationStatusName(s.status()));
  j["finished"] = s.finished();
  j["time"] = io::roundTo(s.time(), 6);
  j["ticks"] = s.trajectory().size() - 1;
  j["replans"] = s.replans();
  j["plans"] = s.plans();
  j["min_clearance"] = io::roundTo(s.minClearance(), 4);
  j["length"] = s.length();
  j["robot"] = io::pointJson(s.position());
  json discs = json::array();
  for (const Disc& d : s.discsAt(s.time()))
    discs.push_back({io::roundTo(d.centre.x(), 4), io::roundTo(d.centre.y(), 4), d.radius});
  j["discs"] = std::move(discs);
  j["plan_points"] = s.plan().size();
  j["planning"] = s.planning();
  j["held_frames"] = heldFrames_;
  j["message"] = s.message();
  // The CLI's `simulate --format json` object (one serialiser), without the per-tick trajectory.
  const Scene& scene = session_.scene();
  io::RunInfo info = runInfoOf(scene, s.algorithm());
  info.goal = cellOf(s.goal());  // the simulation's goal, which a drag may have moved
  j["result"] = io::simulationJson(info, s, {false, true});
  return j;
}

void SimulationView::drawOnMap(const MapCanvas& canvas) const {
  if (!active_) return;
  ImDrawList* dl = canvas.drawList;
  const View& v = canvas.view;
  const double t = sim_ != nullptr ? sim_->time() : 0.0;
  // Tracks: each polyline as wide as its disc, faint.
  for (const MovingDisc& d : moving_)
    if (d.path.size() > 1)
      drawPath(dl, v, d.path, 0, int(d.path.size()) - 1, toU32(kTrack), std::max(2.0f, float(2.0 * d.radius) * v.scale));
  if (sim_ != nullptr) {
    const Simulation& s = *sim_;
    const ImU32 robot = toU32(colorFor(s.algorithm()));
    // Where the robot expects each disc over the prediction horizon (the capsule it plans round).
    for (const Disc& d : s.predicted())
      if (d.sweep.norm() > 0.0) {
        const std::vector<Vec2> sweep = {d.centre, d.centre + d.sweep};
        drawPath(dl, v, sweep, 0, 1, toU32(kPrediction), std::max(2.0f, float(2.0 * d.radius) * v.scale));
      }
    // The plan being driven (redrawn at each replan), then the trail driven so far.
    if (s.plan().size() > 1) drawPath(dl, v, s.plan(), 0, int(s.plan().size()) - 1, toU32(kPlan), 2.0f);
    if (trail_.size() > 1) {
      drawPath(dl, v, trail_, 0, int(trail_.size()) - 1, IM_COL32(255, 255, 255, 200), 5.0f);
      drawPath(dl, v, trail_, 0, int(trail_.size()) - 1, robot, 2.5f);
    }
    for (std::size_t i = 0; i < events_.size(); ++i)
      if (events_[i].type == EventType::Replan) {
        const ImVec2 p = v.toScreen(events_[i].at);
        const float r = 5.0f;
        dl->AddQuadFilled(ImVec2(p.x, p.y - r), ImVec2(p.x + r, p.y), ImVec2(p.x, p.y + r), ImVec2(p.x - r, p.y),
                          toU32(palette::borderPoint));
      }
    const ImVec2 c = v.toScreen(s.position());
    const float rr = std::max(4.0f, float(s.robot().radius) * v.scale);
    dl->AddCircleFilled(c, rr, robot);
    dl->AddCircle(c, rr, IM_COL32(255, 255, 255, 255), 0, 2.0f);
  }
  for (const MovingDisc& d : moving_) {
    const ImVec2 c = v.toScreen(movingDiscPosition(d, t));
    const float r = std::max(3.0f, float(d.radius) * v.scale);
    dl->AddCircleFilled(c, r, toU32(kDisc));
    dl->AddCircle(c, r, IM_COL32(0, 0, 0, 220), 0, 1.5f);
  }
}

}  // namespace fieldstar::app
