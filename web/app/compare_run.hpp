// fieldstar demo: the compare run: every algorithm on the current map (edits included), one after
// another within a time budget per frame, the paths overlaid on the map and a table in the paper's
// Table 6 layout (time, distance, status, expansions, APF steps, minima).
#pragma once

#include "map_view.hpp"
#include "session.hpp"
#include "ui.hpp"

#include <SDL.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace fieldstar::app {

class CompareRun : public SessionObserver, public MapOverlay {
 public:
  explicit CompareRun(const Session& session) : session_(session) {}

  bool active() const { return active_; }
  bool finished() const { return cursor_ >= rows_.size(); }
  /// (Re)starts every row on the session's current problem, when the admission check (if any)
  /// lets the rows' memory in; else the comparison stays closed.
  void start();
  /// Asked by start() with the rows' estimate (their searches, paths and histories: the grid and
  /// the distance field are the session's); false keeps the comparison closed.
  void setAdmission(std::function<bool(const MemoryEstimate&)> admit) { admit_ = std::move(admit); }
  /// What the rows hold by the core's estimates (none while closed) [bytes].
  std::uint64_t memoryBytes() const { return active_ ? rowsMemory().total() : 0; }
  void stop() { active_ = false; }
  void toggle();
  /// Runs rows for up to `budgetMs` of planner time.
  void advance(double budgetMs);

  /// The bottom panel selects the Compare tab once after the comparison opened.
  bool takeTabRequest();
  /// The table, "Run again" and "Close".
  void drawBody(ItemRects& items);
  /// The toggle button of the control panel.
  void drawButton(ItemRects& items);
  /// The minimal UI has no bottom panel: the table floats over the map.
  void drawWindow(ItemRects& items, const Layout& layout);
  /// C toggles, Escape closes.
  bool onKey(SDL_Keycode key);
  /// {active, finished, rows: [{id, label, finished, and the run's JSON without path and events}]}
  nlohmann::ordered_json toJson() const;

  // MapOverlay: every row's path, in place of the run's.
  void drawOnMap(const MapCanvas& canvas) const override;
  bool replacesRunPath() const override { return active_; }
  // SessionObserver: rows follow the problem.
  void problemChanged(ProblemChange change) override;

 private:
  struct Row {
    std::string id, label;
    Algorithm algorithm = Algorithm::AStar;
    PlannerConfig config;
    Color color;
    std::unique_ptr<Planner> planner;
  };
  MemoryEstimate rowsMemory() const;
  const Session& session_;
  std::function<bool(const MemoryEstimate&)> admit_;
  std::vector<Row> rows_;
  bool active_ = false;
  bool tabRequest_ = false;
  std::size_t cursor_ = 0;  // the row being run
};

}  // namespace fieldstar::app
