// fieldstar demo: the robot among moving obstacles. Runs the core's fieldstar::Simulation (the
// code `fieldstar simulate` runs; no second copy of it here) on the session's scene: each frame
// advances simulated time by frame time x speed in fixed ticks of dt (0.05 s), at most
// kMaxTicksPerFrame ticks and about 10 ms of work a frame; a tick whose plan does not fit runs it
// in slices over the next frames (Simulation::stepSlice: the robot and the discs hold still
// meanwhile, and the run ends as `fieldstar simulate` ends it). Draws the discs (and faintly their
// tracks), the robot's disc, its trail and the plan it drives; the user drags a disc (its whole
// polyline moves) or adds one with the "add obstacle" tool, and the run goes on from the edit.
// What restarts the run from t = 0: Reset, Play after the end, a new scene, a map edit, a moved
// start, the algorithm or the parameters. A moved goal is handed to the running simulation
// (Simulation::setGoal: it replans). docs/embedding.md, "Moving obstacles".
#pragma once

#include "map_view.hpp"
#include "notices.hpp"
#include "session.hpp"
#include "ui.hpp"

#include "fieldstar/fieldstar.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <memory>
#include <optional>
#include <vector>

namespace fieldstar::app {

class SimulationView : public SessionObserver, public MapOverlay, public MapInput {
 public:
  /// Most ticks a frame runs (5 s of simulated time at dt 0.05 s).
  static constexpr int kMaxTicksPerFrame = 100;
  /// Planner work per slice of a tick's plan: a fraction of a millisecond natively.
  static constexpr std::int64_t kSliceWork = 2048;
  /// `simulate`: the URL's choice; not given, on exactly when the scene has moving obstacles.
  SimulationView(Session& session, Notices& notices, std::optional<bool> simulate);

  bool active() const { return active_; }
  /// Switches the simulation on (a fresh run from t = 0) or off (the demo plans on the still map).
  void setActive(bool on);
  /// Rebuilds the run after a restart of the session (called before stepping and after a frame).
  void sync();
  /// One frame: when `playing`, frame time x `speed` of simulated time (`max`: kMaxTicksPerFrame
  /// ticks); a requested step is one tick. Work is bounded per frame.
  void advance(double speed, bool max, bool playing, bool stepRequested);
  /// Planner work per slice of a tick's plan [expansions or APF steps], and the most slices of a
  /// plan a frame runs (0: as many as the frame's budget allows; the tests fix it, so the frames a
  /// plan takes do not depend on the machine's speed).
  void setSlicing(std::int64_t sliceWork, int maxPlanSlicesPerFrame);
  /// True when there is no run to go on with (finished, or not active).
  bool finished() const { return sim_ == nullptr || sim_->finished(); }
  /// The run (nullptr when not active).
  const Simulation* simulation() const { return sim_.get(); }
  /// The moving obstacles as edited (what the next restart starts with).
  const std::vector<MovingDisc>& moving() const { return moving_; }

  /// The run's events as the timeline lists them, and the simulated time of each [s].
  const std::vector<Event>& events() const { return events_; }
  const std::vector<double>& eventTimes() const { return eventTimes_; }

  // ---- edits (the UI and the tests) -------------------------------------------------------------
  /// Shifts obstacle `index`'s whole polyline by `delta` [cells]; the run goes on.
  void moveDisc(std::size_t index, const Vec2& delta);
  /// Adds an obstacle at `at` [cells] (still, or going up and down: addMoving()); refused with a
  /// notice where it would overlap the robot. True when added.
  bool addDisc(const Vec2& at);
  bool addTool() const { return addTool_; }
  bool addMoving() const { return addMoving_; }

  // ---- UI --------------------------------------------------------------------------------------
  /// The "Simulate" toggle, the add-obstacle tool (run controls).
  void drawControls(ItemRects& items);
  /// The run's status and figures (run controls, in place of the still plan's).
  void drawStatus(bool playing) const;
  /// The robot's disc on screen while the simulation runs (the boxes over the map keep clear of it).
  std::optional<Rect> robotRect(const View& view) const;
  /// One line for the status overlay: status, time, replans, clearance.
  std::string statusLine() const;
  /// state().simulation: {active, status, time, replans, plans, min_clearance, length, robot,
  /// discs, moving, planning (a tick waits for its plan), held_frames, ..., result (the CLI's
  /// simulate JSON without the trajectory)}.
  nlohmann::ordered_json toJson() const;

  // MapOverlay: tracks, discs, trail, plan, robot, replans.
  void drawOnMap(const MapCanvas& canvas) const override;
  bool replacesRunPath() const override { return active_; }
  // MapInput: the add-obstacle tool's click, a drag of a disc.
  bool mapPress(const Vec2& cell, ImVec2 screen, const View& view) override;
  void mapDrag(const Vec2& cell) override;
  void mapRelease() override { dragged_ = -1; }

  // SessionObserver
  void runRestarted() override { pending_ = true; }
  void problemChanged(ProblemChange change) override;

 private:
  void rebuild();
  void collectEvents();

  Session& session_;
  Notices& notices_;
  bool active_ = false;
  bool pending_ = true;  // the session restarted: rebuild at the next sync()
  std::vector<MovingDisc> moving_;
  std::unique_ptr<Simulation> sim_;
  Cell builtStart_;
  double carry_ = 0.0;  // simulated time owed to the next frame [s]
  std::int64_t sliceWork_;
  int maxPlanSlices_ = 0;
  int heldFrames_ = 0;
  std::chrono::steady_clock::time_point lastFrame_;
  bool haveLastFrame_ = false;
  std::vector<Event> events_;
  std::vector<double> eventTimes_;
  std::vector<Vec2> trail_;
  bool addTool_ = false;
  bool addMoving_ = true;
  int dragged_ = -1;
  Vec2 dragLast_ = Vec2::Zero();
};

}  // namespace fieldstar::app
