// fieldstar demo: the session, what every part of the app looks at: the scene (map, start, goal,
// parameters), the world (map + distance field), the algorithm and the planner whose run is
// animated, with the planner time at which each event came. Parts that must follow it (heat map,
// compare run, timeline, editor, map view) are SessionObservers. No drawing here.
#pragma once

#include "notices.hpp"
#include "scene.hpp"

#include "fieldstar/fieldstar.hpp"

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace fieldstar::app {

/// What changed in the problem being planned.
enum class ProblemChange : std::uint8_t {
  NewScene,    ///< another map: the world was replaced
  Grid,        ///< the map was edited
  Ends,        ///< the start or the goal moved
  Parameters,  ///< the planner parameters (or the whole query, from the JS API)
};

/// Hears what happens in the session. Every method has an empty default.
class SessionObserver {
 public:
  virtual ~SessionObserver() = default;
  /// A new run starts; called before its first event.
  virtual void runRestarted() {}
  /// Every event of the run, the high-volume ones (NodeExpanded, ApfStep) included.
  virtual void runEvent(const Event&) {}
  /// The potential changed (map, goal or field parameters): the heat map is stale.
  virtual void fieldChanged() {}
  /// The map, the ends or the parameters changed (after the session restarted its run).
  virtual void problemChanged(ProblemChange) {}
};

class Session : private EventSink {
 public:
  /// Starts on `scene` with `algorithm`; problems (bad parameters) go to `notices`.
  Session(Notices& notices, Scene scene, Algorithm algorithm);
  ~Session() override;
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  /// Observers are not owned and must outlive the session; notified in the order added.
  void addObserver(SessionObserver* observer) { observers_.push_back(observer); }

  // ---- what is planned -------------------------------------------------------------------------
  const Scene& scene() const { return scene_; }
  const PlannerConfig& config() const { return scene_.config; }
  /// The scene's own parameters (the "Scenario defaults" button).
  const PlannerConfig& baseConfig() const { return baseConfig_; }
  const World& world() const { return *world_; }
  Query query() const { return Query{centreOf(scene_.start), centreOf(scene_.goal)}; }
  Algorithm algorithm() const { return algorithm_; }
  /// The algorithmEntries() id: "hybrid-paper" for the hybrid in paper mode, else algorithmName().
  std::string algorithmId() const;
  /// Map edits since the scene was loaded.
  long edits() const { return edits_; }

  /// Another scene (the world is rebuilt); restarts the run, with `algorithm` when given.
  void setScene(Scene scene);
  void setScene(Scene scene, Algorithm algorithm);
  /// Loads a scene by id (the picker): the hybrid stays in paper mode; starts playing. A failure
  /// leaves a notice and the scene as it was.
  void loadScene(const std::string& id);
  /// Picks an algorithmEntries() entry; restarts and plays.
  void selectAlgorithm(const std::string& id);
  /// The JS API's load() on the same map: start, goal and parameters at once, and the terrain
  /// costs when given (load({costs}): its map with the cost map's walls); restarts.
  void setQuery(Cell start, Cell goal, const PlannerConfig& config, Algorithm algorithm);
  void setQuery(Cell start, Cell goal, const PlannerConfig& config, Algorithm algorithm, const OccupancyGrid& grid,
                const CostMap& costs);
  /// New (validated) parameters; restarts and plays.
  void setConfig(const PlannerConfig& config);
  /// Live edits, applied by applyEdits() once per frame (re-planning is not per mouse event).
  void moveStart(Cell c);
  void moveGoal(Cell c);
  void setGrid(const OccupancyGrid& grid);
  /// The cost brush's terrain (same size as the map); counts as a map edit, applied the same way.
  void setCosts(const CostMap& costs);
  /// The cost layer the current parameters plan with (World::planningCosts); nullptr when uniform.
  const CostMap* planningCosts() const { return world_->planningCosts(scene_.config); }
  /// Restarts and plays when the map or the ends were edited since the last call.
  void applyEdits();

  // ---- the run ---------------------------------------------------------------------------------
  /// A fresh run of the current algorithm and parameters (back to the scene's parameters, with a
  /// notice, if they do not validate).
  void restart();
  const Planner& planner() const { return *planner_; }
  const PlanResult& result() const { return planner_->result(); }
  bool finished() const { return planner_->finished(); }
  bool playing() const { return playing_; }
  void setPlaying(bool playing) { playing_ = playing; }
  /// One planner step() of `budget` units (at least 1), timed for the event clock.
  void step(std::int64_t budget);
  /// True while the work is A* expansions (A*, Theta*, the hybrid's escape, hedge and certify phases).
  bool aStarPhase() const;
  /// The hybrid's phase ("apf", "astar", "stretch", "hedge", "certify", "done"); empty for the others.
  std::string phaseName() const;
  /// Planner time [ms] at which each low-volume event of the run came (the timeline's clock).
  const std::vector<double>& eventTimesMs() const { return eventTimesMs_; }
  /// "border" when the first A* stretch of the fused path ends at a border point, "goal" when it
  /// ends at the goal, "" when there is none.
  std::string firstAStarEnd() const;

 private:
  void onEvent(const Event& event) override;
  bool wantsHighVolume() const override { return true; }
  void notifyProblem(ProblemChange change);
  void notifyField();

  Notices& notices_;
  std::vector<SessionObserver*> observers_;
  // Declared before the planner: the planner refers to the world, so it goes first.
  Scene scene_;
  PlannerConfig baseConfig_;
  std::unique_ptr<World> world_;
  Algorithm algorithm_;
  std::unique_ptr<Planner> planner_;
  bool playing_ = false;
  bool endsMoved_ = false, gridEdited_ = false;
  long edits_ = 0;
  // The event clock: planner time inside step() for the current run.
  double runPlannerMs_ = 0.0;
  std::chrono::steady_clock::time_point stepStart_;
  bool inStep_ = false;
  std::vector<double> eventTimesMs_;
};

}  // namespace fieldstar::app
