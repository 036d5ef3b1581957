// fieldstar demo: run and animation control. Owns how fast the session's run is animated (APF
// steps per frame, A* expansions 50x as many, or "max": a time budget per frame) and draws the
// scenario and algorithm pickers, play / step / reset, the speed and the run's status, and the
// status line over the map (with play / step / reset in the minimal UI).
#pragma once

#include "overlays.hpp"
#include "session.hpp"
#include "simulation_view.hpp"
#include "ui.hpp"

#include <SDL.h>

#include <string>
#include <vector>

namespace fieldstar::app {

class RunControls : public SessionObserver {
 public:
  /// While `simulation` is active, play / step / reset and the speed drive it too.
  RunControls(Session& session, SimulationView& simulation, double speed, bool speedMax);

  /// Advances the run by this frame's budget (bounded in time: a huge speed never freezes the page).
  void advance();
  void togglePlay();
  void stepOnce();
  void reset();
  double speed() const { return speed_; }
  bool speedMax() const { return speedMax_; }
  void setSpeed(double speed, bool max) {
    speed_ = speed;
    speedMax_ = max;
  }

  /// Scenario and algorithm pickers (the control panel's top).
  void drawPickers(ItemRects& items);
  /// Play / step / reset, speed, and the run's status.
  void drawControls(ItemRects& items);
  /// The status line over the map (placed by `overlays`); in the minimal UI with play / step /
  /// reset. Shorter lines in a narrow map.
  void drawStatusOverlay(ItemRects& items, const Layout& layout, OverlayPlacer& overlays);
  /// Small Play / Step / Reset buttons (the minimal UI's status box, the compact layout's bar).
  void drawPlayButtons(ItemRects& items);
  /// The status box's height as it will be drawn [px] (within a frame: it measures the text), so
  /// Fit view leaves the right room from the first frame on.
  float statusBoxHeight(const Layout& layout) const;
  /// Space, right arrow / period, R.
  bool onKey(SDL_Keycode key);

  void runRestarted() override { workCarry_ = 0.0; }

 private:
  std::int64_t workBudget();
  /// The status box's lines: scenario, algorithm and status; the figures (shorter in a narrow map).
  std::vector<std::string> statusLines(const Layout& layout) const;
  /// Where its text wraps [px]: the map's width less the margins.
  static float statusTextWidth(const Layout& layout);
  /// Nothing left to play: the run (and the simulation, when active) finished.
  bool done() const { return session_.finished() && (!simulation_.active() || simulation_.finished()); }
  Session& session_;
  SimulationView& simulation_;
  double speed_;
  bool speedMax_;
  bool stepRequested_ = false;
  double workCarry_ = 0.0;  // fractional work units carried to the next frame
};

/// "map: arena" for "map:arena"; other ids as they are.
std::string scenarioLabel(const std::string& id);

}  // namespace fieldstar::app
