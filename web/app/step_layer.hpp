// fieldstar demo: the `steps` layer: the modified APF's long steps (docs/algorithm.md "Long
// steps") of the run on the map. Each step is drawn as the segment from its start to its end and
// the disc around its start that the distance field proved free (a circle outline, the radius the
// step's ApfStep event carries). The steps come from the run's ApfStep events: the session's for
// the live run, the replay's for the run at an iteration (Replay forwards its planner's), so the
// layer shows what the planner did without the core keeping a radius per step.
#pragma once

#include "map_view.hpp"
#include "options.hpp"
#include "session.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace fieldstar::app {

class StepLayer : public SessionObserver, public MapOverlay {
 public:
  /// One APF step: from its start to its end [cells], the radius proved free around the start
  /// [cells] (0 for the paper's fixed steps: they prove nothing).
  struct Step {
    Vec2 from, to;
    double freeRadius = 0.0;
  };
  explicit StepLayer(const Layers& layers) : layers_(layers) {}

  const std::vector<Step>& steps() const { return steps_; }
  /// Steps with a proved-free disc (radius > 0): what the layer draws a circle for.
  std::size_t discCount() const;
  /// state().steps: {shown, steps, discs, drawn_discs, max_radius}; drawn_discs counts the circles
  /// of the last frame's map (0 while the layer is off).
  nlohmann::json toJson() const;

  // SessionObserver (and the replay's run): a run starts empty, its ApfStep events add steps.
  void runRestarted() override { steps_.clear(); }
  void runEvent(const Event& event) override;
  // MapOverlay: over the path, when the `steps` layer is on.
  void drawOnMap(const MapCanvas& canvas) const override;

 private:
  const Layers& layers_;
  std::vector<Step> steps_;
  mutable std::size_t drawnDiscs_ = 0;  // circles in the last drawOnMap()
};

}  // namespace fieldstar::app
