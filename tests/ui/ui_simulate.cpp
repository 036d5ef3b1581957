// fieldstar UI tests: the robot among moving obstacles.
#include "ui_harness.hpp"

// ---- the robot among moving obstacles (simulation_view.hpp): fieldstar::Simulation, as the CLI runs it --

namespace {
/// The demo's simulation, which must be running.
const fieldstar::Simulation& simulationOf(const App& app) {
  const fieldstar::Simulation* sim = app.simulation().simulation();
  REQUIRE(sim != nullptr);
  return *sim;
}
}  // namespace

TEST_CASE("a scenario with moving obstacles simulates, play, pause, step and reset drive it", "[ui][simulate]") {
  Harness h("scenario=moving_corridor&autoplay=0");
  auto s = h.state()["simulation"];
  REQUIRE(s["active"] == true);
  CHECK(s["status"] == "running");
  CHECK(s["time"] == 0.0);
  CHECK(s["moving"].size() == 3);
  CHECK(s["robot"] == nlohmann::json::array({3.0, 12.0}));
  REQUIRE(h.app().itemRect("simulate") != nullptr);
  const double dt = simulationOf(h.app()).params().dt;
  CHECK(dt == 0.05);

  h.click("step");  // one tick, in the next frame's advance
  h.frames(1);
  CHECK(simulationOf(h.app()).time() == dt);
  CHECK(simulationOf(h.app()).trajectory().size() == 2);
  h.frames(5);  // paused: nothing moves
  CHECK(simulationOf(h.app()).time() == dt);

  h.click("play");
  REQUIRE(h.app().playing());
  h.frames(40);  // each frame advances frame time x speed: at least one tick over 40 frames
  const double playedTo = simulationOf(h.app()).time();
  CHECK(playedTo > dt);
  h.click("pause");
  REQUIRE_FALSE(h.app().playing());
  const double pausedAt = simulationOf(h.app()).time();
  h.frames(10);
  CHECK(simulationOf(h.app()).time() == pausedAt);

  h.click("reset");
  CHECK(simulationOf(h.app()).time() == 0.0);
  CHECK(simulationOf(h.app()).trajectory().size() == 1);
  CHECK(h.state()["simulation"]["time"] == 0.0);

  // The toggle: off plans on the still map (the state says so), on starts a fresh run.
  h.click("simulate");
  CHECK(h.state()["simulation"]["active"] == false);
  CHECK(h.app().simulation().simulation() == nullptr);
  h.click("simulate");
  CHECK(h.state()["simulation"]["active"] == true);
  CHECK(simulationOf(h.app()).time() == 0.0);
}

TEST_CASE("dragging a moving obstacle shifts its path and the run goes on, the tool adds obstacles", "[ui][simulate][edit]") {
  Harness h("scenario=moving_corridor&autoplay=0");
  for (int k = 0; k < 3; ++k) h.click("step");
  h.frames(1);  // the last step's tick
  const fieldstar::Simulation& sim0 = simulationOf(h.app());
  const double t = sim0.time();
  REQUIRE(t == Approx(0.15));
  const fieldstar::MovingDisc before = h.app().simulation().moving()[0];
  const Vec2 at = fieldstar::movingDiscPosition(before, t);
  const Vec2 to = at + Vec2(6.0, 2.0);
  const ImVec2 from = h.app().view().toScreen(at), dest = h.app().view().toScreen(to);
  h.drag({from, ImVec2(0.5f * (from.x + dest.x), 0.5f * (from.y + dest.y)), dest});

  const fieldstar::MovingDisc after = h.app().simulation().moving()[0];
  REQUIRE(after.path.size() == before.path.size());
  const Vec2 shift = after.path[0] - before.path[0];
  const double tolerance = 1.5 / h.app().view().scale;  // a pixel of rounding at each end of the drag
  INFO("shift (" << shift.x() << ", " << shift.y() << "), scale " << h.app().view().scale);
  CHECK(std::abs(shift.x() - 6.0) < tolerance);
  CHECK(std::abs(shift.y() - 2.0) < tolerance);
  CHECK((after.path[1] - before.path[1] - shift).norm() < 1e-9);  // the whole polyline, by the same shift
  // The running simulation has it, and went on from where it was (no restart).
  const fieldstar::Simulation& sim = simulationOf(h.app());
  CHECK(&sim == &sim0);
  CHECK(sim.time() == t);
  CHECK(sim.moving()[0].path == after.path);
  CHECK((sim.discsAt(t)[0].centre - (at + shift)).norm() < 1e-9);
  const auto discs = h.state()["simulation"]["discs"];
  CHECK(std::abs(discs[0][0].get<double>() - (at + shift).x()) < 1e-3);

  const std::size_t count = h.app().simulation().moving().size();
  REQUIRE(count == 3);
  h.click("tool:add-obstacle");
  REQUIRE(h.app().simulation().addTool());
  const Vec2 spot(50.0, 12.0);
  const ImVec2 s = h.app().view().toScreen(spot);
  h.clickAt(s.x, s.y);
  REQUIRE(h.app().simulation().moving().size() == count + 1);
  const fieldstar::MovingDisc added = h.app().simulation().moving().back();
  CHECK(added.speed > 0.0);                                                    // "back and forth" is on by default
  CHECK((fieldstar::movingDiscPosition(added, t) - spot).norm() < tolerance);  // where it was clicked, now
  CHECK(simulationOf(h.app()).moving().size() == count + 1);
  CHECK(h.state()["simulation"]["moving"].size() == count + 1);
  // Still discs when "back and forth" is off.
  h.click("add-obstacle-moving");
  REQUIRE_FALSE(h.app().simulation().addMoving());
  const ImVec2 s2 = h.app().view().toScreen(Vec2(40.0, 9.0));
  h.clickAt(s2.x, s2.y);
  REQUIRE(h.app().simulation().moving().size() == count + 2);
  CHECK(h.app().simulation().moving().back().path.size() == 1);
  CHECK(h.app().simulation().moving().back().speed == 0.0);
  // Not on the robot (once it is clear of the start marker, which a press there would grab).
  for (int k = 0; k < 8; ++k) h.click("step");
  REQUIRE((simulationOf(h.app()).position() - fieldstar::centreOf(h.app().scene().start)).norm() > 1.7);
  const ImVec2 onRobot = h.app().view().toScreen(simulationOf(h.app()).position());
  h.clickAt(onRobot.x, onRobot.y);
  CHECK(h.app().simulation().moving().size() == count + 2);
  CHECK(std::any_of(h.app().notices().begin(), h.app().notices().end(),
                    [](const std::string& n) { return n.find("overlap the robot") != std::string::npos; }));
  h.click("tool:add-obstacle");
  // Reset starts again from t = 0 with the edited obstacles.
  h.click("reset");
  CHECK(simulationOf(h.app()).time() == 0.0);
  CHECK(simulationOf(h.app()).moving().size() == count + 2);
  CHECK(simulationOf(h.app()).moving()[0].path == after.path);
  h.click("speed-max");
  h.click("play");
  REQUIRE(h.runToEnd());
  CHECK(simulationOf(h.app()).finished());
}

TEST_CASE("dragging the goal during a simulation hands it to the running robot, which replans for it", "[ui][simulate][edit]") {
  Harness h("scenario=moving_corridor&autoplay=0");
  for (int k = 0; k < 4; ++k) h.click("step");
  h.frames(1);
  REQUIRE(simulationOf(h.app()).time() > 0.0);
  const fieldstar::Cell goal = h.app().scene().goal, target{goal.x - 4, goal.y - 3};
  REQUIRE(h.app().world().grid().free(target));
  const ImVec2 from = h.app().view().toScreen(fieldstar::centreOf(goal)),
               to = h.app().view().toScreen(fieldstar::centreOf(target));
  h.drag({from, ImVec2(0.5f * (from.x + to.x), 0.5f * (from.y + to.y)), to});
  REQUIRE(h.app().scene().goal == target);
  // Driving to the new goal; that it is the same run, not one from t = 0, shows in its goal_moved
  // replan below (a fresh run's first plan is no replan).
  CHECK(simulationOf(h.app()).goal() == fieldstar::centreOf(target));
  h.click("speed-max");
  if (!h.app().playing()) h.click("play");
  REQUIRE(h.runToEnd());
  const fieldstar::Simulation& sim = simulationOf(h.app());
  CHECK(sim.status() == fieldstar::SimulationStatus::Reached);
  CHECK(sim.position() == fieldstar::centreOf(target));
  CHECK(std::any_of(sim.events().begin(), sim.events().end(), [](const fieldstar::SimulationEvent& e) {
    return e.event.type == fieldstar::EventType::Replan &&
           fieldstar::ReplanReason(int(e.event.value)) == fieldstar::ReplanReason::GoalMoved;
  }));
}

#ifdef FIELDSTAR_CLI_PATH
namespace {
nlohmann::json cliSimulate(const std::string& args) {
  const fscli::Run r = fscli::run("simulate --format json " + args);
  INFO("fieldstar simulate " << args << " (exit " << r.code << "): " << r.err);
  REQUIRE(!r.out.empty());
  return nlohmann::json::parse(r.out);
}
}  // namespace

namespace {
/// Every field of the CLI's simulate JSON in the page's result, equal; the planner times (the
/// `_ms` fields) are numbers on both sides, never equal across two runs; the trajectory apart.
void requireSameSimulation(const nlohmann::json& page, const nlohmann::json& cli) {
  for (auto it = cli.begin(); it != cli.end(); ++it) {
    INFO("field " << it.key());
    if (it.key() == "trajectory") continue;  // compared from the run itself
    REQUIRE(page.contains(it.key()));
    const std::string& k = it.key();
    if (k.size() > 3 && k.compare(k.size() - 3, 3, "_ms") == 0) CHECK(page[k].is_number());
    else CHECK(page[k] == *it);
  }
}
}  // namespace

TEST_CASE("moving scenarios played in the demo end as `fieldstar simulate` ends them, field by field", "[ui][simulate][cli]") {
  // The URL's query and the CLI's flags for the same run (a planner radius is the robot's in both).
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"scenario=moving_corridor", "--scenario moving_corridor"},
      {"scenario=moving_door", "--scenario moving_door"},
      {"scenario=moving_corridor&radius=0.8", "--scenario moving_corridor --radius 0.8"},
  };
  for (const auto& [query, args] : runs) {
    INFO(query << " vs fieldstar simulate " << args);
    Harness h(query + "&speed=max");
    REQUIRE(h.app().notices().empty());
    REQUIRE(h.state()["simulation"]["active"] == true);
    REQUIRE(h.runToEnd());
    const nlohmann::json page = h.state()["simulation"];
    const nlohmann::json cli = cliSimulate(args);
    CHECK(page["finished"] == true);
    CHECK(page["status"] == cli["status"]);
    CHECK(page["replans"] == cli["replans"]);
    CHECK(page["time"] == cli["time"]);
    // Same core, same dt, same ticks: the same run, every field of the CLI's JSON.
    const nlohmann::json& result = page["result"];
    requireSameSimulation(result, cli);
    const fieldstar::Simulation& sim = simulationOf(h.app());
    const auto& trajectory = cli["trajectory"];
    REQUIRE(sim.trajectory().size() == trajectory.size());
    for (std::size_t k = 0; k < trajectory.size(); k += 7) {
      INFO("tick " << k);
      CHECK(std::abs(sim.trajectory()[k].p.x() - trajectory[k][1].get<double>()) < 1e-4);
      CHECK(std::abs(sim.trajectory()[k].p.y() - trajectory[k][2].get<double>()) < 1e-4);
    }
    // The replans are on the timeline with their reason.
    int replans = 0;
    for (const fieldstar::Event& e : h.app().simulation().events())
      if (e.type == fieldstar::EventType::Replan) {
        ++replans;
        CHECK(fieldstar::app::eventLabel(e).find("replan (") == 0);
      }
    CHECK(replans == cli["replans"].get<int>());
    CHECK(h.app().simulation().events().size() == cli["events"].size());
  }
}

TEST_CASE("a big map's plans run in slices over frames, and the run ends as `fieldstar simulate` ends it",
          "[ui][simulate][cli][slicing]") {
  // moving_hall: 160x100 with walls and doors; its first plan is some 50 units of work (JPS
  // expansions and long APF steps). 8 units a frame stand for the budget a slow page would hit.
  constexpr std::int64_t kSliceWork = 8;
  Harness h("scenario=moving_hall&autoplay=0&speed=max");
  REQUIRE(h.state()["simulation"]["active"] == true);
  h.app().simulation().setSlicing(kSliceWork, 1);
  h.click("play");
  REQUIRE(h.app().playing());
  // While a tick waits for its plan, nothing moves: the time and the robot stay where they were.
  int held = 0, longest = 0, run = 0;
  double lastTime = 0.0;
  fieldstar::Vec2 lastRobot = simulationOf(h.app()).position();
  for (int frame = 0; frame < 20000 && !simulationOf(h.app()).finished(); ++frame) {
    h.frames(1);
    const fieldstar::Simulation& sim = simulationOf(h.app());
    if (sim.planning()) {
      ++held;
      run += 1;
      longest = std::max(longest, run);
      if (run > 1) {  // a frame that began planning may have run whole ticks before it
        CHECK(sim.time() == lastTime);
        CHECK(sim.position() == lastRobot);
      }
      CHECK(h.state()["simulation"]["planning"] == true);
    } else {
      run = 0;
    }
    lastTime = sim.time();
    lastRobot = sim.position();
  }
  REQUIRE(simulationOf(h.app()).finished());
  const nlohmann::json page = h.state()["simulation"];
  CHECK(page["held_frames"] == held);
  const nlohmann::json cli = cliSimulate("--scenario moving_hall");
  INFO("held frames " << held << ", the longest plan over " << longest + 1 << " frames; first plan " << cli["plan_expansions"]
                      << " expansions");
  // The first plan alone spans several frames.
  CHECK(longest + 1 >= 5);
  CHECK(page["status"] == cli["status"]);
  CHECK(page["time"] == cli["time"]);
  requireSameSimulation(page["result"], cli);
  const auto& trajectory = cli["trajectory"];
  const fieldstar::Simulation& sim = simulationOf(h.app());
  REQUIRE(sim.trajectory().size() == trajectory.size());
  for (std::size_t k = 0; k < trajectory.size(); k += 7) {
    INFO("tick " << k);
    CHECK(std::abs(sim.trajectory()[k].p.x() - trajectory[k][1].get<double>()) < 1e-4);
    CHECK(std::abs(sim.trajectory()[k].p.y() - trajectory[k][2].get<double>()) < 1e-4);
  }
}

TEST_CASE("load({scenario, simulate}) switches the simulation and state().simulation reports it", "[ui][simulate][api]") {
  Harness h("scenario=case2&autoplay=0");
  CHECK(h.state()["simulation"]["active"] == false);  // no moving obstacles: plans on the still map
  auto s = nlohmann::json::parse(h.app().loadJson(R"({"scenario":"moving_door","simulate":false})"));
  CHECK(s["simulation"]["active"] == false);
  CHECK(s["simulation"]["moving"].size() > 0);
  s = nlohmann::json::parse(h.app().loadJson(R"({"scenario":"moving_corridor","simulate":true,"speed":"max"})"));
  REQUIRE(s["simulation"]["active"] == true);
  CHECK(s["simulation"]["time"] == 0.0);
  for (const char* f : {"status", "time", "replans", "min_clearance", "robot", "discs", "moving", "result"})
    CHECK(s["simulation"].contains(f));
  REQUIRE(h.runToEnd());
  const auto cli = cliSimulate("--scenario moving_corridor");
  CHECK(h.state()["simulation"]["status"] == cli["status"]);
  CHECK(h.state()["simulation"]["replans"] == cli["replans"]);
  CHECK(h.state()["simulation"]["time"] == cli["time"]);
  CHECK(nlohmann::json::parse(h.app().loadJson(R"({"simulate":"maybe"})")).contains("error"));
}
#endif
