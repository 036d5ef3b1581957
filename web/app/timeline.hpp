// fieldstar demo: the handoff timeline: every event of the run on a strip along the run's work
// and in a table (iteration, planner time, type, planner, position, value); clicking one selects
// it, centres the map on it and marks it there.
#pragma once

#include "map_view.hpp"
#include "session.hpp"
#include "ui.hpp"

namespace fieldstar::app {

class Timeline : public SessionObserver, public MapOverlay {
 public:
  Timeline(const Session& session, MapView& view) : session_(session), view_(view) {}
  int selected() const { return selected_; }
  void draw(ItemRects& items);

  // MapOverlay: the selected event's marker.
  void drawOnMap(const MapCanvas& canvas) const override;
  void runRestarted() override { selected_ = -1; }

 private:
  void select(int index);
  const Session& session_;
  MapView& view_;
  int selected_ = -1;
};

}  // namespace fieldstar::app
