// fieldstar demo: the replay slider. Scrubbing to iteration k (APF steps + A* expansions, the
// timeline's clock) shows the run as it was at k: its path, markers and search area. The planners
// are deterministic and run in budgeted steps, so the state at k is the same planner (the core's,
// made by makePlanner) run again from the start to exactly k units of counted work; scrubbing
// forward continues that run, scrubbing back starts it again. The session's own run is finished
// first, so the status line shows the final figures (status, length, time, expansions) at once.
// Per frame the work is bounded (kUnitsPerFrame); the JS API's replay(k) goes there at once.
#pragma once

#include "map_view.hpp"
#include "options.hpp"
#include "session.hpp"
#include "ui.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>

namespace fieldstar::app {

class Replay : public SessionObserver, public MapOverlay, private EventSink {
 public:
  /// `searchArea` hears the replayed run's NodeExpanded events (and runRestarted() before them):
  /// the heat map, whose search area then shows the run at k; `steps` its ApfStep events (the
  /// `steps` layer).
  Replay(Session& session, SessionObserver& searchArea, SessionObserver& steps, const Layers& layers)
      : session_(session), searchArea_(searchArea), steps_(steps), layers_(layers) {}

  /// Scrubs to iteration `k` (clamped to the run; at the end the replay ends and the live run shows).
  void scrub(std::int64_t k);
  /// Leaves the replay: the run as it ended.
  void stop();
  /// This frame's work towards the iteration scrubbed to (bounded); before the planner's frame work.
  void advance() { work(kUnitsPerFrame); }
  /// scrub(k) and all its work now (the JS API).
  void seek(std::int64_t k);

  /// True while the map shows the run at an earlier iteration than its end.
  bool active() const { return target_ >= 0; }
  /// The iteration scrubbed to (the run's end when not replaying).
  std::int64_t iteration() const;
  /// The run's work so far (its end once finished): the slider's range.
  std::int64_t iterations() const;
  /// The iteration the replayed run has reached (equals iteration() once there).
  std::int64_t reached() const;
  /// The last event of the run at or before iteration() (an index into result().events), -1 when none.
  int eventRow() const;
  /// state().replay: {active, iteration, iterations, reached, event, path_points}.
  nlohmann::json toJson() const;

  /// The slider (control panel), item "replay"; "replay-end" leaves the replay.
  void draw(ItemRects& items);

  // MapOverlay: the replayed run's path and markers in place of the live run's.
  void drawOnMap(const MapCanvas& canvas) const override;
  bool replacesRunPath() const override { return active() && planner_ != nullptr; }
  // SessionObserver: a new run, another map or field ends the replay.
  void runRestarted() override { reset(); }
  void fieldChanged() override { reset(); }

  /// Units of planner work per frame for finishing the run and replaying it (about 10 ms).
  static constexpr std::int64_t kUnitsPerFrame = 1 << 17;

 private:
  void reset();
  void work(std::int64_t units);
  void onEvent(const Event& event) override;
  bool wantsHighVolume() const override { return true; }

  Session& session_;
  SessionObserver& searchArea_;
  SessionObserver& steps_;
  const Layers& layers_;
  std::int64_t target_ = -1;          // the iteration scrubbed to; -1: not replaying
  std::unique_ptr<Planner> planner_;  // the replayed run, at reached() (null until needed)
  bool searchReplayed_ = false;       // the search area and the steps show planner_'s, not the session's
};

}  // namespace fieldstar::app
