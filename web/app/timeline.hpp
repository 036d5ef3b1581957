// fieldstar demo: the handoff timeline: every event of the run on a strip along the run's work
// and in a table (iteration, planner time, type, planner, position, value); clicking one selects
// it, centres the map on it and marks it there. While the robot is simulated, the simulation's
// events (every plan's and the replans, with their reason) along simulated time instead.
#pragma once

#include "map_view.hpp"
#include "session.hpp"
#include "simulation_view.hpp"
#include "ui.hpp"

namespace fieldstar::app {

class Timeline : public SessionObserver, public MapOverlay {
 public:
  Timeline(const Session& session, MapView& view) : session_(session), view_(view) {}
  int selected() const { return selected_; }
  /// Not owned; its events are shown while it is active.
  void setSimulation(const SimulationView* simulation) { simulation_ = simulation; }
  void draw(ItemRects& items);

  // MapOverlay: the selected event's marker.
  void drawOnMap(const MapCanvas& canvas) const override;
  void runRestarted() override { selected_ = -1; }
  /// The replay's event row (highlighted and scrolled to when it changes) and iteration (a cursor
  /// on the strip); row -1 and iteration -1 when not replaying (replay.hpp).
  void setReplay(int row, std::int64_t iteration) {
    replayScroll_ = replayScroll_ || row != replayRow_;
    replayRow_ = row;
    replayIteration_ = iteration;
  }

 private:
  void select(int index);
  /// The strip's length (iterations, or simulated seconds) and how much of it the run has done [0, 1].
  double stripTotal(float& progress) const;
  void drawStrip(ItemRects& items);
  void drawTable(ItemRects& items);
  void drawRow(ItemRects& items, int row, bool scrollHere);
  bool simulated() const { return simulation_ != nullptr && simulation_->active(); }
  const std::vector<Event>& events() const { return simulated() ? simulation_->events() : session_.result().events; }
  const Session& session_;
  const SimulationView* simulation_ = nullptr;
  MapView& view_;
  int selected_ = -1;
  int replayRow_ = -1;
  std::int64_t replayIteration_ = -1;
  bool replayScroll_ = false;
};

}  // namespace fieldstar::app
