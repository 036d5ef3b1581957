// UI tests of the demo App: a real window and GLES context under SDL_VIDEODRIVER=offscreen, the
// App driven through App::frame() with synthetic SDL events (clicks on the controls, a paint
// stroke, a drag of the goal), then checked through the App's state and a framebuffer read-back.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "algorithms.hpp"
#include "app.hpp"
#include "host.hpp"
#include "options.hpp"
#include "permalink.hpp"

#include "fieldstar/assets.hpp"
#include "fieldstar/io/svg.hpp"
#include "fieldstar/path.hpp"

#include <nlohmann/json.hpp>

#ifdef FIELDSTAR_CLI_PATH
#include "../cli/cli_run.hpp"  // runs the built `fieldstar` (the one CLI runner of the tests)
#endif

#include <dlfcn.h>
#include <link.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <tuple>

using fieldstar::Vec2;
using fieldstar::app::App;
using fieldstar::app::AppOptions;
using fieldstar::app::GuiHost;
using fieldstar::app::parseQuery;

namespace {

/// Keeps the GL driver libraries (Mesa's EGL/GLX vendor libraries, the DRI driver, LLVM) loaded
/// until exit. Mesa keeps allocations for the life of the process, referenced from its globals;
/// when SDL_Quit unloads the driver those references vanish and LeakSanitizer (the
/// FIELDSTAR_SANITIZE build) reports Mesa's memory as leaked from an unknown module. Pinned,
/// it stays reachable, and leak checking stays meaningful for our own code.
void pinGlDrivers() {
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) -> int {
        const char* name = info->dlpi_name;
        if (name != nullptr && (std::strstr(name, "/dri/") != nullptr || std::strstr(name, "mesa") != nullptr ||
                                std::strstr(name, "LLVM") != nullptr || std::strstr(name, "gallium") != nullptr ||
                                std::strstr(name, "glapi") != nullptr))
          dlopen(name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
        return 0;
      },
      nullptr);
}

/// A window, the App, and synthetic input.
class Harness {
 public:
  explicit Harness(const std::string& query, int width = 1280, int height = 800, int firstFrames = 3)
      : Harness(parseQuery(query), width, height, firstFrames) {}
  explicit Harness(AppOptions options, int width = 1280, int height = 800, int firstFrames = 3)
      : host_(std::make_unique<GuiHost>(hostOptions(width, height))), app_(host_->window(), std::move(options)) {
    pinGlDrivers();
    frames(firstFrames);  // fonts, textures, first layout
  }
  App& app() { return app_; }
  SDL_Window* window() { return host_->window(); }
  /// A new GL context for the window: what a lost context or a device reset leaves the app.
  void recreateContext() { host_->recreateContext(); }

  void frames(int n) {
    for (int i = 0; i < n; ++i) app_.frame();
  }
  void moveTo(float x, float y) {
    SDL_WarpMouseInWindow(window(), int(std::lround(x)), int(std::lround(y)));
  }
  /// A key pressed and released over the window, then one frame.
  void key(SDL_Keycode code) {
    for (Uint32 type : {Uint32(SDL_KEYDOWN), Uint32(SDL_KEYUP)}) {
      SDL_Event e{};
      e.type = type;
      e.key.windowID = SDL_GetWindowID(window());
      e.key.state = type == SDL_KEYDOWN ? SDL_PRESSED : SDL_RELEASED;
      e.key.keysym.sym = code;
      e.key.keysym.scancode = SDL_GetScancodeFromKey(code);
      SDL_PushEvent(&e);
    }
    frames(1);
  }
  void button(Uint32 type, float x, float y, Uint8 which = SDL_BUTTON_LEFT) {
    SDL_Event e{};
    e.type = type;
    e.button.windowID = SDL_GetWindowID(window());
    e.button.button = which;
    e.button.state = type == SDL_MOUSEBUTTONDOWN ? SDL_PRESSED : SDL_RELEASED;
    e.button.clicks = 1;
    e.button.x = int(std::lround(x));
    e.button.y = int(std::lround(y));
    SDL_PushEvent(&e);
  }
  void motion(float x, float y, Uint32 buttons) {
    moveTo(x, y);  // SDL's own mouse state (what ImGui polls) and a motion event
    SDL_Event e{};
    e.type = SDL_MOUSEMOTION;
    e.motion.windowID = SDL_GetWindowID(window());
    e.motion.state = buttons;
    e.motion.x = int(std::lround(x));
    e.motion.y = int(std::lround(y));
    SDL_PushEvent(&e);
  }
  /// Moves over (x, y), presses and releases the left button, one frame each.
  void clickAt(float x, float y) {
    moveTo(x, y);
    app_.frame();
    button(SDL_MOUSEBUTTONDOWN, x, y);
    app_.frame();
    button(SDL_MOUSEBUTTONUP, x, y);
    app_.frame();
  }
  /// Clicks a control by its name (App::itemRect), as drawn in the last frame.
  void click(const std::string& name) {
    const App::Rect* r = app_.itemRect(name);
    INFO("control " << name);
    REQUIRE(r != nullptr);
    clickAt(r->cx(), r->cy());
  }
  /// Opens a combo and picks an entry.
  void choose(const std::string& combo, const std::string& entry) {
    click(combo);
    frames(2);  // the popup appears and is laid out
    click(entry);
    frames(1);
  }
  /// Runs frames until the run has finished (bounded).
  bool runToEnd(int maxFrames = 20000) {
    for (int i = 0; i < maxFrames; ++i) {
      if (app_.finished() && !app_.playing()) return true;
      app_.frame();
    }
    return app_.finished();
  }
  /// A left-button drag through the given screen points, one frame per point.
  void drag(const std::vector<ImVec2>& points) {
    moveTo(points.front().x, points.front().y);
    app_.frame();
    button(SDL_MOUSEBUTTONDOWN, points.front().x, points.front().y);
    app_.frame();
    for (std::size_t i = 1; i < points.size(); ++i) {
      motion(points[i].x, points[i].y, SDL_BUTTON_LMASK);
      app_.frame();
    }
    button(SDL_MOUSEBUTTONUP, points.back().x, points.back().y);
    app_.frame();
  }
  nlohmann::json state() const { return nlohmann::json::parse(app_.stateJson()); }

 private:
  static fieldstar::app::HostOptions hostOptions(int width, int height) {
    setenv("SDL_VIDEODRIVER", "offscreen", 0);
    fieldstar::app::HostOptions o;
    o.width = width;
    o.height = height;
    o.preferGles = true;
    o.swapInterval = 0;
    return o;
  }
  std::unique_ptr<GuiHost> host_;
  App app_;
};

int near(const App::Capture& c, fieldstar::Color want, int tol) {
  int n = 0;
  for (std::size_t i = 0; i + 3 < c.rgba.size(); i += 4)
    if (std::abs(int(c.rgba[i]) - want.r) <= tol && std::abs(int(c.rgba[i + 1]) - want.g) <= tol &&
        std::abs(int(c.rgba[i + 2]) - want.b) <= tol)
      ++n;
  return n;
}

}  // namespace

TEST_CASE("URL options: bad values fall back to the defaults with one notice each", "[ui][options]") {
  const AppOptions good = parseQuery("?scenario=case1&algo=apf&mode=paper&autoplay=0&speed=12.5&ui=minimal&layers=repulsive,arrows");
  CHECK(good.notices.empty());
  CHECK(good.scenario == "case1");
  CHECK(good.algo == "apf");
  CHECK(good.mode == "paper");
  CHECK_FALSE(good.autoplay);
  CHECK(good.speed == 12.5);
  CHECK(good.minimalUi);
  CHECK(good.layers.field == fieldstar::app::FieldLayer::Repulsive);
  CHECK(good.layers.arrows);
  CHECK_FALSE(good.layers.search);
  CHECK_FALSE(good.layers.basin);
  const AppOptions hybridLayers = parseQuery("layers=none,basin,raw");
  CHECK(hybridLayers.layers.basin);
  CHECK(hybridLayers.layers.raw);
  CHECK_FALSE(hybridLayers.layers.path);
  CHECK(fieldstar::app::layersToString(hybridLayers.layers) == "none,basin,raw");
  CHECK(fieldstar::app::layersToString(AppOptions().layers) == "total,search,path,markers,basin,raw,legend");
  CHECK(parseQuery("speed=max").speedMax);
  CHECK(parseQuery("scenario=64room_000").scenario == "map:64room_000");
  CHECK(parseQuery("scenario=map%3Aarena").scenario == "map:arena");

  const AppOptions bad = parseQuery("scenario=nope&algo=dijkstra&mode=fast&autoplay=maybe&speed=-3&ui=tiny&layers=bogus&zoom=2");
  const AppOptions defaults;
  CHECK(bad.scenario == defaults.scenario);
  CHECK(bad.algo == defaults.algo);
  CHECK(bad.mode.empty());
  CHECK(bad.autoplay == defaults.autoplay);
  CHECK(bad.speed == defaults.speed);
  CHECK_FALSE(bad.speedMax);
  CHECK_FALSE(bad.minimalUi);
  CHECK(bad.notices.size() == 8);
  CHECK(fieldstar::app::parseArguments({"--scenario", "case1", "--speed=max", "algo=astar"}).algo == "astar");
}

TEST_CASE("choose Case II, play to the end: the goal is reached through two local minima", "[ui]") {
  Harness h("scenario=case1&algo=apf&autoplay=0");
  REQUIRE(h.app().scene().id == "case1");
  h.choose("scenario", "scenario:case2");
  REQUIRE(h.app().scene().id == "case2");
  h.choose("algo", "algo:hybrid");
  REQUIRE(h.app().algorithm() == fieldstar::Algorithm::Hybrid);
  h.click("speed-max");
  if (!h.app().playing()) h.click("play");
  REQUIRE(h.runToEnd());

  const auto& r = h.app().result();
  CHECK(r.status == fieldstar::Status::Reached);
  CHECK(r.localMinimumCount() >= 2);
  CHECK(h.app().firstAStarEnd() == "border");
  const auto s = h.state();
  CHECK(s["finished"] == true);
  CHECK(s["scenario"] == "case2");
  CHECK(s["algo"] == "hybrid");
  CHECK(s["result"]["status"] == "reached");
  CHECK(s["result"]["local_minima"].get<int>() >= 2);
  CHECK(s["known_minima"].get<int>() >= 2);
  CHECK(h.app().fieldImage().searchedCount() > 0);  // the A* search area was painted
  const auto check = fieldstar::validatePath(h.app().world().grid(), r.path, fieldstar::centreOf(h.app().scene().start),
                                             fieldstar::centreOf(h.app().scene().goal));
  CHECK(check.valid);
}

TEST_CASE("a paint stroke changes the map and the plan", "[ui][edit]") {
  Harness h("scenario=case2&algo=hybrid&speed=max");
  REQUIRE(h.runToEnd());
  const std::vector<Vec2> before = h.app().result().path;
  const std::size_t blockedBefore = h.app().world().grid().blockedCount();
  REQUIRE(before.size() >= 2);

  h.click("tool:paint");
  // A stroke across the path, a third of the way along it (by length: the shortened path has
  // few points).
  double toGo = fieldstar::pathLength(before) / 3.0;
  std::size_t i = 1;
  while (i + 1 < before.size() && (before[i] - before[i - 1]).norm() < toGo) toGo -= (before[i] - before[i - 1]).norm(), ++i;
  Vec2 d = before[i] - before[i - 1];
  d.normalize();
  const Vec2 p = before[i - 1] + d * toGo;
  const Vec2 n(-d.y(), d.x());
  std::vector<ImVec2> stroke;
  for (int k = -6; k <= 6; ++k) stroke.push_back(h.app().view().toScreen(p + n * (2.5 * k)));
  h.drag(stroke);

  CHECK(h.app().world().grid().blockedCount() > blockedBefore);
  CHECK(h.state()["map"]["edits"].get<int>() >= 1);
  CHECK(h.app().world().grid().blocked(fieldstar::cellOf(p)));
  REQUIRE(h.runToEnd());
  const auto& after = h.app().result();
  CHECK(after.status == fieldstar::Status::Reached);
  CHECK(after.path != before);
  CHECK(fieldstar::validatePath(h.app().world().grid(), after.path, fieldstar::centreOf(h.app().scene().start),
                                fieldstar::centreOf(h.app().scene().goal))
            .valid);
}

TEST_CASE("dragging the goal re-plans to the new goal", "[ui][edit]") {
  Harness h("scenario=case1&algo=astar&speed=max");
  REQUIRE(h.runToEnd());
  const fieldstar::Cell goal = h.app().scene().goal;
  const ImVec2 from = h.app().view().toScreen(fieldstar::centreOf(goal));
  const fieldstar::Cell target{goal.x - 40, goal.y + 30};
  REQUIRE(h.app().world().grid().free(target));
  const ImVec2 to = h.app().view().toScreen(fieldstar::centreOf(target));
  h.drag({from, ImVec2(0.5f * (from.x + to.x), 0.5f * (from.y + to.y)), to});
  CHECK(std::abs(h.app().scene().goal.x - target.x) <= 1);
  CHECK(std::abs(h.app().scene().goal.y - target.y) <= 1);
  REQUIRE(h.runToEnd());
  CHECK(h.app().result().status == fieldstar::Status::Reached);
  CHECK((h.app().result().path.back() - fieldstar::centreOf(h.app().scene().goal)).norm() < 1e-9);
}

TEST_CASE("the framebuffer shows the field and the path colours", "[ui][pixels]") {
  Harness h("scenario=case2&algo=hybrid&speed=max");
  REQUIRE(h.runToEnd());
  h.app().requestCapture();
  h.frames(1);
  const App::Capture& c = h.app().capture();
  REQUIRE(c.width > 0);
  REQUIRE(c.rgba.size() == std::size_t(c.width) * std::size_t(c.height) * 4);
  const int apf = near(c, fieldstar::palette::apfPath, 12);
  const int astar = near(c, fieldstar::palette::astarPath, 12);
  int field = 0;
  const auto& lut = h.app().fieldImage().colorMap();
  for (std::size_t k = 0; k < lut.size(); k += 16) field += near(c, lut[k], 2);
  INFO("apf " << apf << ", astar " << astar << ", field " << field);
  CHECK(apf > 200);
  CHECK(astar > 40);
  CHECK(field > 5000);
  CHECK(near(c, fieldstar::palette::obstacle, 2) > 1000);  // the obstacles
}

TEST_CASE("timeline: clicking an event centres the view on it", "[ui][timeline]") {
  Harness h("scenario=case2&algo=hybrid&speed=max");
  REQUIRE(h.runToEnd());
  const auto& events = h.app().result().events;
  REQUIRE(events.size() > 3);
  h.frames(1);
  h.click("event:3");
  const Vec2 at = events[3].at;
  const ImVec2 s = h.app().view().toScreen(at);
  const App::Rect* map = h.app().itemRect("timeline-strip");
  REQUIRE(map != nullptr);
  // The map area is right of the controls and above the timeline; its centre is where `at` is now.
  CHECK(s.y < map->y0);
  CHECK(h.state()["result"]["events"].size() == events.size());
  // Centred: the event is at the middle of the map area (x between the panel and the window edge).
  int w = 0, hgt = 0;
  SDL_GetWindowSize(h.window(), &w, &hgt);
  CHECK(std::abs(s.x - 0.5f * (map->x0 + float(w))) < 40.0f);
}

TEST_CASE("compare mode runs every algorithm and fills the table", "[ui][compare]") {
  Harness h("scenario=case2&algo=hybrid&autoplay=0");
  h.click("compare");
  nlohmann::json s;
  for (int i = 0; i < 5000; ++i) {
    h.frames(1);
    s = h.state();
    if (s["compare"]["finished"] == true) break;
  }
  REQUIRE(s["compare"]["finished"] == true);
  const auto& rows = s["compare"]["rows"];
  REQUIRE(rows.size() == 10);
  std::map<std::string, std::string> status;
  std::map<std::string, double> length;
  for (const auto& row : rows) {
    status[row["id"].get<std::string>()] = row["status"].get<std::string>();
    length[row["id"].get<std::string>()] = row["length"].get<double>();
  }
  // The post-smoothed baselines beside the hybrid: JPS is as short as A*, smoothing shortens both.
  for (const char* id : {"astar-ps", "jps", "jps-ps"}) CHECK(status[id] == "reached");
  CHECK(length["jps"] == Approx(length["astar"]).epsilon(1e-9));
  CHECK(length["astar-ps"] < length["astar"]);
  CHECK(length["jps-ps"] < length["jps"]);
  CHECK(status["astar"] == "reached");
  CHECK(status["theta"] == "reached");
  CHECK(status["apf"] == "local_minimum");
  CHECK(status["hybrid"] == "reached");
  for (const auto& row : rows)
    for (const char* f : {"algo", "status", "length", "time_ms", "expansions"}) CHECK(row.contains(f));
}

TEST_CASE("the JSON API answers natively: plan() and load()", "[ui][api]") {
  Harness h("scenario=case2&autoplay=0");
  const auto r = nlohmann::json::parse(h.app().planJson(R"({"scenario":"case1","algo":"apf"})"));
  for (const char* f : {"algo", "status", "length", "time_ms", "expansions", "path", "segments", "events"}) CHECK(r.contains(f));
  CHECK(r["algo"] == "apf");
  CHECK(r["path"].size() > 1);
  CHECK(h.app().scene().id == "case2");  // plan() leaves the view alone
  const auto bad = nlohmann::json::parse(h.app().planJson(R"({"algo":"nope"})"));
  CHECK(bad.contains("error"));
  // Options nested 100000 deep are refused by the bounded parser (no stack overflow), for both calls.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  for (const std::string& answer : {h.app().planJson(deep), h.app().loadJson(deep)})
    CHECK(nlohmann::json::parse(answer)["error"].get<std::string>().find("nested deeper than 64") != std::string::npos);
  // The CLI's checks: ends inside the map and free, map size within the page's budget, a deadline.
  const auto errorOf = [&](const std::string& options) {
    const auto answer = nlohmann::json::parse(h.app().planJson(options));
    return answer.contains("error") ? answer["error"].get<std::string>() : std::string("(no error)");
  };
  CHECK_THAT(errorOf(R"({"scenario":"case1","start":[5000,3]})"), Catch::Contains("start (5000, 3) is outside the"));
  CHECK_THAT(errorOf(R"({"scenario":"case1","goal":[250,240]})"), Catch::Contains("goal (250, 240) is on an obstacle"));
  CHECK_THAT(errorOf(R"({"map":{"width":40,"height":30,"obstacles":[{"rect":[0,0,10,10]}]},"start":[3,3],"goal":[36,3]})"),
             Catch::Contains("start [3,3] is outside the map or on an obstacle"));
  CHECK_THAT(errorOf(R"({"map":"type octile\nheight 16384\nwidth 16384\nmap\n","start":[1,1],"goal":[2,2]})"),
             Catch::Contains("limit 1024 MB"));
  CHECK_THAT(errorOf(R"({"scenario":"map:64room_000","algo":"astar","time_limit_ms":0.001})"), Catch::Contains("time_limit_ms"));
  CHECK_THAT(errorOf(R"({"time_limit_ms":-1})"), Catch::Contains("time_limit_ms -1 is not"));
  const auto onScreen = nlohmann::json::parse(h.app().planJson(R"({"algo":"astar"})"));  // the map on screen
  CHECK(onScreen["scenario"] == "case2");
  CHECK(onScreen["status"] == "reached");
  const auto loaded = nlohmann::json::parse(h.app().loadJson(R"({"scenario":"case1","algo":"astar","speed":"max"})"));
  CHECK(loaded["scenario"] == "case1");
  CHECK(loaded["algo"] == "astar");
  REQUIRE(h.runToEnd());
  CHECK(h.app().result().status == fieldstar::Status::Reached);
}

// ---- one options parser: the URL and the JS API take the same keys and values ------------------

TEST_CASE("URL options: start, goal and every planner parameter by its CLI flag name", "[ui][options]") {
  const AppOptions o = parseQuery("scenario=case1&start=60,300&goal=390,60&repulsive-gain=1000&connectivity=4"
                                  "&heuristic=manhattan&mode=paper&border-is-obstacle=false&max-expansions=4000000000");
  INFO((o.notices.empty() ? std::string() : o.notices.front()));
  CHECK(o.notices.empty());
  REQUIRE(o.start.has_value());
  REQUIRE(o.goal.has_value());
  CHECK(o.start->x == 60);
  CHECK(o.start->y == 300);
  CHECK(o.goal->x == 390);
  CHECK(o.mode == "paper");
  fieldstar::PlannerConfig c = fieldstar::defaultPlannerConfig();
  fieldstar::app::applyParameters(c, o);
  CHECK(c.field.repulsiveGain == 1000.0);
  CHECK(c.astar.connectivity == 4);
  CHECK(c.astar.heuristic == fieldstar::Heuristic::Manhattan);
  CHECK(c.fusion.mode == fieldstar::FusionMode::Paper);
  CHECK_FALSE(c.field.borderIsObstacle);
  CHECK(c.astar.maxExpansions == 4000000000LL);  // 64-bit counters
  // mode comes first whatever the order: a parameter given with mode=paper overrides it
  fieldstar::PlannerConfig p = fieldstar::defaultPlannerConfig();
  fieldstar::app::applyParameters(p, parseQuery("modified-stall-iterations=25&mode=paper"));
  CHECK(p.modifiedApf.stallIterations == 25);

  // Bad values: validated like the CLI's flags, one notice each, the scenario's value kept.
  const AppOptions bad = parseQuery("repulsive-gain=-5&connectivity=6&heuristic=chebyshev&border-is-obstacle=maybe"
                                    "&step=nan&max-iterations=1.5&start=a,b&goal=1.5,2");
  CHECK(bad.notices.size() == 8);
  CHECK(bad.parameters.empty());
  CHECK_FALSE(bad.start.has_value());
  CHECK_FALSE(bad.goal.has_value());
  for (const char* name : {"repulsive-gain", "connectivity", "heuristic", "border-is-obstacle", "step", "max-iterations", "start", "goal"}) {
    INFO(name);
    CHECK(std::any_of(bad.notices.begin(), bad.notices.end(), [&](const std::string& n) { return n.find(name) != std::string::npos; }));
  }
}

TEST_CASE("URL start, goal and parameters that do not fit the map or each other fall back with a notice", "[ui][options]") {
  std::vector<std::string> notices;
  const fieldstar::app::Scene plain = fieldstar::app::loadScene("case2");
  fieldstar::Cell blocked{-1, -1};
  for (int y = 0; y < plain.grid.height() && blocked.x < 0; ++y)
    for (int x = 0; x < plain.grid.width() && blocked.x < 0; ++x)
      if (plain.grid.blocked(x, y)) blocked = fieldstar::Cell{x, y};
  REQUIRE(blocked.x >= 0);
  const std::string query = "scenario=case2&start=" + std::to_string(blocked.x) + "," + std::to_string(blocked.y) +
                            "&goal=100000,3&minimum-distance=9&influence=8";
  const AppOptions o = parseQuery(query);
  CHECK(o.notices.empty());  // each value is in its range; the map and the rule between them are checked next
  const fieldstar::app::Scene s = fieldstar::app::startupScene(o, notices);
  CHECK(notices.size() == 3);
  CHECK(s.start == plain.start);
  CHECK(s.goal == plain.goal);
  CHECK(s.config.field.influenceDistance == plain.config.field.influenceDistance);
  CHECK(s.config.field.minimumDistance == plain.config.field.minimumDistance);
}

TEST_CASE("the JS API's options are the URL's: same keys, same values, errors instead of notices", "[ui][options]") {
  using fieldstar::app::parseOptionsJson;
  const AppOptions fromUrl = parseQuery("scenario=case1&algo=hybrid-paper&start=60,300&goal=390,60&repulsive-gain=1000"
                                        "&connectivity=4&speed=max&layers=repulsive,arrows&autoplay=0&compare=1");
  const AppOptions fromJson = parseOptionsJson(
      R"({"scenario":"case1","algo":"hybrid-paper","start":[60,300],"goal":"390,60","parameters":{"repulsive-gain":1000},
          "connectivity":4,"speed":"max","layers":"repulsive,arrows","autoplay":false,"compare":true})");
  CHECK(fromUrl.notices.empty());
  CHECK(fromJson.scenario == fromUrl.scenario);
  CHECK(fromJson.algo == fromUrl.algo);
  CHECK(fromJson.mode == fromUrl.mode);
  CHECK(fromJson.mode == "paper");
  CHECK(fromJson.start->x == fromUrl.start->x);
  CHECK(fromJson.goal->y == fromUrl.goal->y);
  CHECK(fromJson.speedMax == fromUrl.speedMax);
  CHECK(fromJson.layers.field == fromUrl.layers.field);
  CHECK(fromJson.layers.arrows == fromUrl.layers.arrows);
  CHECK(fromJson.autoplay == fromUrl.autoplay);
  CHECK(fromJson.compare == fromUrl.compare);
  CHECK(fromJson.given == fromUrl.given);
  fieldstar::PlannerConfig a = fieldstar::defaultPlannerConfig(), b = a;
  fieldstar::app::applyParameters(a, fromUrl);
  fieldstar::app::applyParameters(b, fromJson);
  for (const fieldstar::ParameterInfo& p : fieldstar::parameterTable()) CHECK(p.text(a) == p.text(b));

  // A bad value: the URL gives a notice, the JS API throws with the same words.
  const AppOptions urlBad = parseQuery("repulsive-gain=-5");
  REQUIRE(urlBad.notices.size() == 1);
  try {
    parseOptionsJson(R"({"parameters":{"repulsive-gain":-5}})");
    FAIL("no error");
  } catch (const std::invalid_argument& e) {
    CHECK(urlBad.notices.front().rfind(e.what(), 0) == 0);
  }
  for (const char* badJson : {R"({"layers":"total,bogus"})", R"({"speed":-1})", R"({"zoom":2})", R"({"start":[1]})",
                              R"({"algo":"dijkstra"})", R"({"mode":"fast"})", R"({"autoplay":"maybe"})", R"([1,2])", "{"}) {
    INFO(badJson);
    CHECK_THROWS_AS(parseOptionsJson(badJson), std::invalid_argument);
  }
}

// ---- one serialiser: the page's plan() and state().result are the CLI's plan JSON ---------------

#ifdef FIELDSTAR_CLI_PATH
namespace {

nlohmann::json cliPlan(const std::string& args) {
  const fscli::Run r = fscli::run("plan --format json " + args);
  INFO("fieldstar plan " << args << " (exit " << r.code << "): " << r.err);
  REQUIRE(!r.out.empty());
  return nlohmann::json::parse(r.out);
}

/// Every field the CLI prints is in the page's answer with the same value (times excepted: they
/// are measured); the page adds only its "map": {width, height}.
void requireSameRun(const nlohmann::json& page, const nlohmann::json& cli) {
  REQUIRE(!page.contains("error"));
  for (auto it = cli.begin(); it != cli.end(); ++it) {
    INFO("field " << it.key());
    REQUIRE(page.contains(it.key()));
    if (it.key() == "time_ms" || it.key() == "field_ms") {
      CHECK(page[it.key()].is_number());
      continue;
    }
    if (it.key() == "events") {  // field by field, event by event
      REQUIRE(page["events"].size() == it->size());
      for (std::size_t k = 0; k < it->size(); ++k) {
        INFO("event " << k);
        CHECK(page["events"][k] == (*it)[k]);
      }
      continue;
    }
    CHECK(page[it.key()] == *it);
  }
  for (auto it = page.begin(); it != page.end(); ++it) {
    INFO("page field " << it.key());
    CHECK((cli.contains(it.key()) || it.key() == "map"));
  }
}

}  // namespace

TEST_CASE("plan() and the CLI give the same JSON for the same query, field by field", "[ui][api][cli]") {
  Harness h("scenario=case2&autoplay=0");
  const std::vector<std::pair<std::string, std::string>> queries = {
      {R"({"scenario":"case2","algo":"hybrid"})", "--scenario case2 --algo hybrid"},
      {R"({"scenario":"case2","algo":"hybrid","mode":"paper"})", "--scenario case2 --algo hybrid --mode paper"},
      {R"({"scenario":"case1","algo":"theta"})", "--scenario case1 --algo theta"},
      {R"({"scenario":"case2","algo":"apf"})", "--scenario case2 --algo apf"},
      {R"({"scenario":"case2","algo":"modified-apf","parameters":{"repulsive-gain":1000,"oscillation-angle":30}})",
       "--scenario case2 --algo modified-apf --repulsive-gain 1000 --oscillation-angle 30"},
      {R"({"scenario":"case1","algo":"astar","start":[60,300],"goal":[390,60],"connectivity":4,"heuristic":"manhattan"})",
       "--scenario case1 --algo astar --start 60,300 --goal 390,60 --connectivity 4 --heuristic manhattan"},
  };
  for (const auto& [options, args] : queries) {
    INFO("plan(" << options << ") vs fieldstar plan " << args);
    const nlohmann::json page = nlohmann::json::parse(h.app().planJson(options));
    const nlohmann::json cli = cliPlan(args);
    requireSameRun(page, cli);
  }
  // Theta* segments carry the core's segment name, as in the CLI.
  CHECK(nlohmann::json::parse(h.app().planJson(R"({"scenario":"case1","algo":"theta"})"))["segments"][0]["algo"] == "theta");
}

TEST_CASE("a run set up by URL parameters ends as the CLI's run with the same flags", "[ui][api][cli]") {
  Harness h("scenario=case1&algo=astar&start=60,300&goal=390,60&connectivity=4&heuristic=manhattan&speed=max");
  REQUIRE(h.app().notices().empty());
  REQUIRE(h.runToEnd());
  const auto s = h.state();
  CHECK(s["start"] == nlohmann::json::array({60, 300}));
  CHECK(s["parameters"]["connectivity"] == "4");
  CHECK(s["parameters"]["heuristic"] == "manhattan");
  requireSameRun(s["result"], cliPlan("--scenario case1 --algo astar --start 60,300 --goal 390,60 --connectivity 4 --heuristic manhattan"));
}
#endif

namespace {
/// The part of a run a permalink must reproduce: status, length and the events (type, iteration,
/// place; times left out).
nlohmann::json runOutcome(const nlohmann::json& result) {
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : result["events"]) events.push_back({e["type"], e["iteration"], e["at"]});
  return {{"status", result["status"]}, {"length", result["length"]}, {"events", events}};
}
}  // namespace

TEST_CASE("Copy link after a map edit, a moved goal and a parameter change: the link opens the same run", "[ui][permalink]") {
  // One window per process (GuiHost): the first App closes before the link is opened.
  std::string link;
  nlohmann::json before;
  fieldstar::OccupancyGrid grid;
  {
  Harness h("scenario=case2&algo=hybrid&speed=max");
  REQUIRE(h.runToEnd());
  // An edit: a wall across the path a third of the way along it.
  const std::vector<Vec2> path = h.app().result().path;
  const Vec2 p = path[path.size() / 3];
  h.click("tool:paint");
  std::vector<ImVec2> stroke;
  for (int k = -4; k <= 4; ++k) stroke.push_back(h.app().view().toScreen(p + Vec2(2.0 * k, 0.0)));
  h.drag(stroke);
  REQUIRE(h.state()["map"]["edits"].get<int>() >= 1);
  // The goal moved, a parameter and the layers changed (through load(), as a script would).
  const fieldstar::Cell goal{h.app().scene().goal.x - 30, h.app().scene().goal.y - 20};
  REQUIRE(h.app().world().grid().free(goal));
  const auto loaded = nlohmann::json::parse(h.app().loadJson(
      nlohmann::json{{"goal", {goal.x, goal.y}}, {"repulsive-gain", 1234.5}, {"layers", "repulsive,arrows,path"}, {"speed", "max"}}.dump()));
  REQUIRE_FALSE(loaded.contains("error"));
  REQUIRE(h.runToEnd());
  before = h.state();

  h.click("copy-link");
  link = h.app().lastCopy();
  CHECK(h.app().lastCopyKind() == "link");
  CHECK(h.state()["last_copy"]["text"] == link);
  REQUIRE(link.rfind("index.html#s=", 0) == 0);
  CHECK(link.size() < 400);  // compact: a few edits and one parameter, not the whole map
  h.click("copy-embed");
  CHECK(h.app().lastCopyKind() == "embed");
  CHECK(h.app().lastCopy().find("<fieldstar-view src=\"" + link + "\"") != std::string::npos);
  CHECK(h.app().lastCopy().find("fieldstar-embed.js") != std::string::npos);
  grid = h.app().world().grid();
  }

  AppOptions o = fieldstar::app::parseStartup("speed=max", link.substr(link.find('#')));
  CHECK(o.notices.empty());
  Harness again(std::move(o));
  REQUIRE(again.runToEnd());
  const nlohmann::json after = again.state();
  CHECK(after["notices"].empty());
  CHECK(after["scenario"] == "case2");
  CHECK(after["goal"] == before["goal"]);
  CHECK(after["start"] == before["start"]);
  CHECK(after["parameters"] == before["parameters"]);
  CHECK(after["layers"] == "repulsive,arrows,path");
  CHECK(after["map"]["blocked"] == before["map"]["blocked"]);
  CHECK(again.app().world().grid() == grid);
  CHECK(runOutcome(after["result"]) == runOutcome(before["result"]));
  CHECK(after["result"]["events"] == before["result"]["events"]);
}

TEST_CASE("a permalink of a map given to the API (no scenario) opens the same map and run", "[ui][permalink]") {
  std::string link;
  nlohmann::json before;
  fieldstar::OccupancyGrid grid;
  {
    Harness h("scenario=case1&speed=max");
    const auto loaded = nlohmann::json::parse(h.app().loadJson(
        R"({"map": {"width": 40, "height": 30, "obstacles": [{"rect": [18, 0, 21, 22]}]}, "start": [3, 3], "goal": [36, 3], "algo": "astar", "connectivity": 4})"));
    REQUIRE_FALSE(loaded.contains("error"));
    REQUIRE(h.runToEnd());
    link = h.app().permalink();
    before = h.state();
    grid = h.app().world().grid();
  }
  Harness again(fieldstar::app::parseStartup("", link.substr(link.find('#'))));
  REQUIRE(again.runToEnd());
  CHECK(again.app().notices().empty());
  CHECK(again.app().world().grid() == grid);
  CHECK(again.state()["algo"] == "astar");
  CHECK(again.state()["parameters"]["connectivity"] == "4");
  CHECK(again.state()["scenario"] == "custom");
  CHECK(runOutcome(again.state()["result"]) == runOutcome(before["result"]));
}

TEST_CASE("bad permalinks: a notice naming the problem and the defaults, never a crash", "[ui][permalink]") {
  using fieldstar::app::decodePermalink;
  using fieldstar::app::parseStartup;
  // A valid link to start from: case1 with one cell painted.
  fieldstar::app::Scene scene = fieldstar::app::loadScene("case1");
  scene.grid.setBlocked(10, 10, !scene.grid.blocked(10, 10));
  const std::string good = fieldstar::app::encodePermalink(scene, fieldstar::Algorithm::AStar, fieldstar::app::Layers{});
  const auto decoded = decodePermalink(good);
  REQUIRE(decoded.grid.has_value());
  CHECK(decoded.grid->runs.size() == 3);  // unchanged, one flipped, unchanged
  CHECK(decoded.query.find("scenario=case1") != std::string::npos);

  const std::vector<std::pair<std::string, std::string>> bad = {
      {"s=", "empty"},
      {"s=!!!!", "not base64url"},
      {"s=A", "truncated"},
      {"s=" + good.substr(2, good.size() / 2), ""},  // cut in the middle
      {"s=AgAA", "unknown version"},
      {"s=" + std::string(fieldstar::app::kMaxPermalinkChars + 4, 'A'), "more than"},
      {good + "AAAA", "extra bytes"},
  };
  for (const auto& [hash, words] : bad) {
    INFO(hash.substr(0, 60));
    CHECK_THROWS_WITH(decodePermalink(hash), Catch::Contains("permalink") && Catch::Contains(words));
    const AppOptions o = parseStartup("scenario=case2", hash);
    REQUIRE(o.notices.size() == 1);
    CHECK(o.notices[0].find("permalink") != std::string::npos);
    CHECK(o.scenario == "case2");  // the URL's query stands
    CHECK_FALSE(o.gridDiff.has_value());
  }
  // Edits for a map of another size: the map is shown unedited, with a notice.
  fieldstar::app::Scene other = fieldstar::app::loadScene("case2");
  other.grid.setBlocked(5, 5, !other.grid.blocked(5, 5));
  AppOptions mixed = parseStartup("", fieldstar::app::encodePermalink(other, fieldstar::Algorithm::Hybrid, {}));
  REQUIRE(mixed.gridDiff.has_value());
  mixed.gridDiff->width += 1;
  std::vector<std::string> notices;
  const fieldstar::app::Scene shown = fieldstar::app::startupScene(mixed, notices);
  REQUIRE(notices.size() == 1);
  CHECK(notices[0].find("unedited") != std::string::npos);
  CHECK(shown.grid == fieldstar::app::loadScene("case2").grid);
  // A hash that is not a permalink is not read at all.
  CHECK(parseStartup("scenario=case1", "#section-2").notices.empty());
}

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
  CHECK(added.speed > 0.0);  // "back and forth" is on by default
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
  const ImVec2 from = h.app().view().toScreen(fieldstar::centreOf(goal)), to = h.app().view().toScreen(fieldstar::centreOf(target));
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
    return e.event.type == fieldstar::EventType::Replan && fieldstar::ReplanReason(int(e.event.value)) == fieldstar::ReplanReason::GoalMoved;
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

TEST_CASE("a big map's plans run in slices over frames, and the run ends as `fieldstar simulate` ends it", "[ui][simulate][cli][slicing]") {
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
  INFO("held frames " << held << ", the longest plan over " << longest + 1 << " frames; first plan "
                      << cli["plan_expansions"] << " expansions");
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
  for (const char* f : {"status", "time", "replans", "min_clearance", "robot", "discs", "moving", "result"}) CHECK(s["simulation"].contains(f));
  REQUIRE(h.runToEnd());
  const auto cli = cliSimulate("--scenario moving_corridor");
  CHECK(h.state()["simulation"]["status"] == cli["status"]);
  CHECK(h.state()["simulation"]["replans"] == cli["replans"]);
  CHECK(h.state()["simulation"]["time"] == cli["time"]);
  CHECK(nlohmann::json::parse(h.app().loadJson(R"({"simulate":"maybe"})")).contains("error"));
}
#endif
// ---- replay, SVG export, touch, dropped files ----------------------------------------------------

namespace {
/// Counted work of a run (the replay's and the timeline's iteration).
std::int64_t workOf(const fieldstar::PlanResult& r) { return r.iterations + r.expansions; }

/// The core's planner for the App's query, stepped to exactly `k` units of counted work.
std::unique_ptr<fieldstar::Planner> plannerAt(const App& app, std::int64_t k) {
  auto p = fieldstar::makePlanner(app.algorithm(), app.world(), app.scene().config);
  p->reset({fieldstar::centreOf(app.scene().start), fieldstar::centreOf(app.scene().goal)});
  for (int guard = 0; guard < 1000000 && !p->finished() && workOf(p->result()) < k; ++guard)
    p->step(k - workOf(p->result()));
  return p;
}

/// A synthetic SDL finger event at screen point `p` of the 1280 x 800 harness window.
void finger(Uint32 type, SDL_FingerID id, ImVec2 p) {
  SDL_Event e{};
  e.type = type;
  e.tfinger.touchId = 1;
  e.tfinger.fingerId = id;
  e.tfinger.x = p.x / 1280.0f;
  e.tfinger.y = p.y / 800.0f;
  SDL_PushEvent(&e);
}
}  // namespace

TEST_CASE("replay: scrubbing shows the run at an iteration, the final figures and the event's row", "[ui][replay]") {
  Harness h("scenario=case2&algo=hybrid&speed=max");
  REQUIRE(h.runToEnd());
  const fieldstar::PlanResult final = h.app().result();
  const nlohmann::json end = h.state();
  const std::int64_t total = workOf(final);
  REQUIRE(end["replay"]["active"] == false);
  REQUIRE(end["replay"]["iterations"] == total);
  const std::size_t finalSearched = end["searched_cells"];
  REQUIRE(finalSearched > 0);

  // At the first hand-off to A*: the path ends there, nothing searched yet; the row is that event's.
  const auto& events = final.events;
  const auto handoff = std::find_if(events.begin(), events.end(), [](const fieldstar::Event& e) {
    return e.type == fieldstar::EventType::HandoffToAStar;
  });
  REQUIRE(handoff != events.end());
  const std::int64_t k = handoff->iteration;
  nlohmann::json s = nlohmann::json::parse(h.app().replayJson(k));
  CHECK(s["replay"]["active"] == true);
  CHECK(s["replay"]["iteration"] == k);
  CHECK(s["replay"]["reached"] == k);
  int row = -1;
  for (std::size_t i = 0; i < events.size(); ++i)
    if (events[i].iteration <= k) row = int(i);
  CHECK(s["replay"]["event"] == row);
  CHECK(events[std::size_t(row)].iteration == k);
  const auto at = plannerAt(h.app(), k);
  CHECK(s["replay"]["path_points"] == at->result().path.size());
  CHECK(s["replay"]["path_points"] != final.path.size());
  const std::vector<double> pathEnd = s["replay"]["path_end"];
  CHECK(std::hypot(pathEnd[0] - handoff->at.x(), pathEnd[1] - handoff->at.y()) < 1.5);
  const std::size_t searchedAtHandoff = s["searched_cells"];
  CHECK(searchedAtHandoff < finalSearched);
  // The final figures at once: status, length, expansions of the whole run.
  CHECK(s["status"] == "reached");
  CHECK(s["result"]["length"] == end["result"]["length"]);
  CHECK(s["result"]["expansions"] == final.expansions);

  // Later in the A* search: more cells searched, the same planner state as the core's run to k.
  const std::int64_t k2 = k + std::min<std::int64_t>(1000, final.expansions / 2);
  s = nlohmann::json::parse(h.app().replayJson(k2));
  const auto at2 = plannerAt(h.app(), k2);
  CHECK(s["replay"]["reached"] == workOf(at2->result()));
  CHECK(s["replay"]["path_points"] == at2->result().path.size());
  CHECK(s["searched_cells"] > searchedAtHandoff);
  CHECK(s["searched_cells"] < finalSearched);

  // The slider: a click three quarters along scrubs there, bounded work per frame.
  h.frames(2);
  const App::Rect* slider = h.app().itemRect("replay");
  REQUIRE(slider != nullptr);
  h.clickAt(slider->x0 + 0.75f * slider->width(), slider->cy());
  h.frames(3);
  s = h.state();
  INFO(s["replay"].dump());
  CHECK(s["replay"]["active"] == true);
  const std::int64_t scrubbed = s["replay"]["iteration"];
  CHECK(scrubbed > total / 2);
  CHECK(scrubbed < total);
  // The first state at or after the iteration: the hybrid counts a hedge search's expansions when
  // it takes them, so its work can jump past an iteration.
  CHECK(s["replay"]["reached"] == workOf(plannerAt(h.app(), scrubbed)->result()));
  CHECK(s["replay"]["reached"] >= scrubbed);
  // Back to the end: the live run, its whole search area.
  s = nlohmann::json::parse(h.app().replayJson(-1));
  CHECK(s["replay"]["active"] == false);
  CHECK(s["searched_cells"] == finalSearched);
  // A new run ends the replay.
  h.app().replayJson(k);
  h.click("reset");
  CHECK(h.state()["replay"]["active"] == false);
}

/// The ApfStep events of the core's own run of the app's query, to `k` units of work (all: the whole run).
std::vector<fieldstar::Event> coreSteps(const App& app, std::int64_t k = std::int64_t(1) << 62) {
  struct Recorder : fieldstar::EventSink {
    std::vector<fieldstar::Event> steps;
    void onEvent(const fieldstar::Event& e) override {
      if (e.type == fieldstar::EventType::ApfStep) steps.push_back(e);
    }
    bool wantsHighVolume() const override { return true; }
  } recorder;
  auto p = fieldstar::makePlanner(app.algorithm(), app.world(), app.scene().config);
  p->setEventSink(&recorder);
  p->reset({fieldstar::centreOf(app.scene().start), fieldstar::centreOf(app.scene().goal)});
  for (int guard = 0; guard < 1000000 && !p->finished() && workOf(p->result()) < k; ++guard)
    p->step(k - workOf(p->result()));
  return recorder.steps;
}

/// The steps layer holds exactly `want`: same starts, ends and proved radii.
void checkSameSteps(const App& app, const std::vector<fieldstar::Event>& want) {
  const auto& shown = app.stepLayer().steps();
  REQUIRE(shown.size() == want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    INFO("step " << i);
    CHECK(shown[i].from == want[i].to);
    CHECK(shown[i].to == want[i].at);
    CHECK(shown[i].freeRadius == want[i].value);
  }
}

TEST_CASE("the steps layer draws each long step's proved-free disc, and paper mode's fixed steps draw none", "[ui][steps]") {
  std::string link;
  std::size_t discs = 0;
  {
    Harness h("scenario=case1&algo=hybrid&mode=robust&layers=total,path,steps&speed=max");
    REQUIRE(h.runToEnd());
    h.frames(2);
    const auto want = coreSteps(h.app());
    checkSameSteps(h.app(), want);
    // Long steps: some are longer than a cell, and their discs are the radii the field proved.
    REQUIRE_FALSE(want.empty());
    discs = std::size_t(std::count_if(want.begin(), want.end(), [](const fieldstar::Event& e) { return e.value > 0.0; }));
    CHECK(discs > want.size() / 2);
    CHECK(std::any_of(want.begin(), want.end(), [](const fieldstar::Event& e) { return (e.at - e.to).norm() > 2.0; }));
    nlohmann::json s = h.state();
    INFO(s["steps"].dump());
    CHECK(s["steps"]["shown"] == true);
    CHECK(s["steps"]["steps"] == want.size());
    CHECK(s["steps"]["discs"] == discs);
    CHECK(s["steps"]["drawn_discs"] == discs);
    CHECK(s["layers"] == "total,path,steps");

    // Replay: the layer shows the run at k, then the whole run again at the end.
    const std::int64_t k = want[want.size() / 2].iteration;
    h.app().replayJson(k);
    checkSameSteps(h.app(), coreSteps(h.app(), k));
    CHECK(h.app().stepLayer().steps().size() < want.size());
    h.app().replayJson(-1);
    checkSameSteps(h.app(), want);

    // The Layers panel's checkbox switches it off (nothing drawn, not in the list) and on again.
    h.click("layer:steps");
    h.frames(1);
    CHECK(h.state()["steps"]["drawn_discs"] == 0);
    CHECK(h.state()["layers"] == "total,path");
    h.click("layer:steps");
    h.frames(1);
    CHECK(h.state()["steps"]["drawn_discs"] == discs);
    h.click("copy-link");
    link = h.app().lastCopy();
  }
  // The permalink opens it with the layer on; the `layers` list round-trips.
  const fieldstar::app::Layers parsed = fieldstar::app::parseLayers("none,steps");
  CHECK(parsed.steps);
  CHECK_FALSE(parsed.path);
  CHECK(fieldstar::app::layersToString(parsed) == "none,steps");
  CHECK_FALSE(fieldstar::app::parseLayers("total,path").steps);
  {
    AppOptions o = fieldstar::app::parseStartup("speed=max", link.substr(link.find('#')));
    CHECK(o.notices.empty());
    Harness again(std::move(o));
    REQUIRE(again.runToEnd());
    again.frames(2);
    CHECK(again.state()["layers"] == "total,path,steps");
    CHECK(again.state()["steps"]["drawn_discs"] == discs);
  }
  // Paper mode's fixed steps prove no disc: the steps are there, no circle is drawn.
  Harness paper("scenario=case1&algo=hybrid&mode=paper&layers=total,path,steps&speed=max");
  REQUIRE(paper.runToEnd());
  paper.frames(2);
  const auto fixed = coreSteps(paper.app());
  checkSameSteps(paper.app(), fixed);
  REQUIRE_FALSE(fixed.empty());
  const nlohmann::json s = paper.state();
  CHECK(s["steps"]["steps"] == fixed.size());
  CHECK(s["steps"]["discs"] == 0);
  CHECK(s["steps"]["drawn_discs"] == 0);
}

TEST_CASE("replay during a run finishes it first: the final figures show at once", "[ui][replay]") {
  Harness h("scenario=case1&algo=astar&speed=1&autoplay=1");
  h.frames(3);
  REQUIRE(!h.app().finished());
  const nlohmann::json s = nlohmann::json::parse(h.app().replayJson(10));
  CHECK(h.app().finished());
  CHECK(s["status"] == "reached");
  CHECK(s["replay"]["iteration"] == 10);
  CHECK(s["replay"]["reached"] == 10);
  CHECK(s["replay"]["iterations"] == workOf(h.app().result()));
}

TEST_CASE("Save SVG hands over the CLI's figure of the run", "[ui][export]") {
  Harness h("scenario=case2&algo=hybrid&speed=max");
  std::string kind, text;
  h.app().setExportHandler([&](const std::string& k, const std::string& t) {
    kind = k;
    text = t;
  });
  REQUIRE(h.runToEnd());
  h.click("save-svg");
  CHECK(kind == "svg");
  CHECK(h.app().lastExport() == "svg");
  REQUIRE(text.rfind("<?xml", 0) == 0);
  CHECK(text.find("case2: hybrid (robust mode), reached") != std::string::npos);
  CHECK(text.find("data:image/png;base64,") != std::string::npos);
#ifdef FIELDSTAR_CLI_PATH
  // The same bytes as `fieldstar plan --format svg` but for the measured time in the subtitle.
  const std::string cli = fscli::run("plan --scenario case2 --algo hybrid --format svg").out;
  auto withoutTime = [](std::string svg) {  // the subtitle is in the <desc> and in a <text>
    int found = 0;
    for (std::size_t at = svg.find(" APF steps, "); at != std::string::npos; at = svg.find(" APF steps, ", at + 1)) {
      const std::size_t ms = svg.find(" ms;", at);
      if (ms == std::string::npos) break;
      svg.erase(at, ms - at);
      ++found;
    }
    CHECK(found == 2);
    return svg;
  };
  CHECK(withoutTime(text) == withoutTime(cli));
#endif
}

TEST_CASE("touch: one finger drags the goal or pans (once), two fingers pinch-zoom", "[ui][touch]") {
  Harness h("scenario=case1&algo=astar&speed=max");
  REQUIRE(h.runToEnd());
  const fieldstar::Cell goal = h.app().scene().goal;
  const fieldstar::Cell target{goal.x - 40, goal.y + 30};
  REQUIRE(h.app().world().grid().free(target));
  const ImVec2 from = h.app().view().toScreen(fieldstar::centreOf(goal));
  const ImVec2 to = h.app().view().toScreen(fieldstar::centreOf(target));
  h.moveTo(from.x, from.y);  // the mouse over the map, not over a control
  h.frames(1);
  finger(SDL_FINGERDOWN, 7, from);
  h.frames(1);
  CHECK(h.state()["touch"]["gesture"] == "goal");
  for (int i = 1; i <= 4; ++i) {
    finger(SDL_FINGERMOTION, 7, ImVec2(from.x + (to.x - from.x) * float(i) / 4, from.y + (to.y - from.y) * float(i) / 4));
    h.frames(1);
  }
  finger(SDL_FINGERUP, 7, to);
  h.frames(1);
  CHECK(std::abs(h.app().scene().goal.x - target.x) <= 1);
  CHECK(std::abs(h.app().scene().goal.y - target.y) <= 1);
  REQUIRE(h.runToEnd());

  // One finger on free map: a pan by exactly the finger's way.
  const App::Rect area{h.state()["view"]["map_area"][0], h.state()["view"]["map_area"][1],
                       h.state()["view"]["map_area"][2], h.state()["view"]["map_area"][3]};
  const ImVec2 p(area.cx(), area.cy());
  REQUIRE(h.state()["touch"]["gesture"] == "none");
  const ImVec2 origin = h.app().view().origin;
  finger(SDL_FINGERDOWN, 8, p);
  h.frames(1);
  CHECK(h.state()["touch"]["gesture"] == "pan");
  finger(SDL_FINGERMOTION, 8, ImVec2(p.x + 20, p.y + 10));
  h.frames(1);
  finger(SDL_FINGERMOTION, 8, ImVec2(p.x + 40, p.y + 25));
  h.frames(1);
  finger(SDL_FINGERUP, 8, ImVec2(p.x + 40, p.y + 25));
  h.frames(1);
  CHECK(h.app().view().origin.x == Approx(origin.x + 40).margin(0.01));
  CHECK(h.app().view().origin.y == Approx(origin.y + 25).margin(0.01));

  // SDL's mouse events made from a finger (SDL_TOUCH_MOUSEID) do not move the map a second time.
  const ImVec2 origin2 = h.app().view().origin;
  SDL_Event e{};
  e.type = SDL_MOUSEBUTTONDOWN;
  e.button.which = SDL_TOUCH_MOUSEID;
  e.button.button = SDL_BUTTON_LEFT;
  e.button.state = SDL_PRESSED;
  e.button.x = int(p.x);
  e.button.y = int(p.y);
  SDL_PushEvent(&e);
  SDL_Event m{};
  m.type = SDL_MOUSEMOTION;
  m.motion.which = SDL_TOUCH_MOUSEID;
  m.motion.state = SDL_BUTTON_LMASK;
  m.motion.x = int(p.x) + 30;
  m.motion.y = int(p.y) + 30;
  SDL_PushEvent(&m);
  h.frames(1);
  e.type = SDL_MOUSEBUTTONUP;
  e.button.state = SDL_RELEASED;
  SDL_PushEvent(&e);
  h.frames(1);
  CHECK(h.app().view().origin.x == origin2.x);
  CHECK(h.app().view().origin.y == origin2.y);

  // Two fingers 100 px apart spreading to 200 px: twice the scale, the point between them stays.
  const float scale = h.app().view().scale;
  const Vec2 under = h.app().view().toCell(p);
  finger(SDL_FINGERDOWN, 9, ImVec2(p.x - 50, p.y));
  h.frames(1);
  finger(SDL_FINGERDOWN, 10, ImVec2(p.x + 50, p.y));
  h.frames(1);
  CHECK(h.state()["touch"]["gesture"] == "pinch");
  for (int i = 1; i <= 5; ++i) {
    finger(SDL_FINGERMOTION, 9, ImVec2(p.x - 50 - 10.0f * float(i), p.y));
    finger(SDL_FINGERMOTION, 10, ImVec2(p.x + 50 + 10.0f * float(i), p.y));
    h.frames(1);
  }
  finger(SDL_FINGERUP, 9, ImVec2(p.x - 100, p.y));
  finger(SDL_FINGERUP, 10, ImVec2(p.x + 100, p.y));
  h.frames(1);
  CHECK(h.app().view().scale == Approx(2.0f * scale).epsilon(1e-3));
  const Vec2 still = h.app().view().toCell(p);
  CHECK((still - under).norm() < 0.05);
  CHECK(h.state()["touch"]["pinches"] == 1);
  CHECK(h.app().scene().goal.x == h.state()["goal"][0].get<int>());
}

TEST_CASE("a dropped .map, .pgm, .png or scenario .json loads, a bad file leaves a notice naming it", "[ui][drop]") {
  Harness h("scenario=case2&speed=max");
  // A Moving AI map dropped on the window (SDL_DROPFILE, the desktop app).
  const std::string path = "/tmp/fieldstar-ui-drop-" + std::to_string(::getpid()) + ".map";
  {
    FILE* f = std::fopen(path.c_str(), "w");
    REQUIRE(f != nullptr);
    std::fputs("type octile\nheight 4\nwidth 6\nmap\n......\n.@@@@.\n......\n......\n", f);
    std::fclose(f);
  }
  SDL_Event e{};
  e.type = SDL_DROPFILE;
  e.drop.file = SDL_strdup(path.c_str());
  SDL_PushEvent(&e);
  h.frames(2);
  std::remove(path.c_str());
  nlohmann::json s = h.state();
  CHECK(s["scenario"] == "custom");
  CHECK(s["map"]["width"] == 6);
  CHECK(s["map"]["height"] == 4);
  CHECK(s["map"]["blocked"] == 4);
  CHECK(s["notices"].empty());
  REQUIRE(h.runToEnd());
  CHECK(h.app().result().status == fieldstar::Status::Reached);

  // A PGM (dark = blocked) and a scenario file with an inline map.
  CHECK(h.app().loadFile("room.pgm", std::string("P2\n3 2\n255\n255 0 255\n255 255 255\n")));
  CHECK(h.app().world().grid().width() == 3);
  CHECK(h.app().world().grid().blockedCount() == 1);
  CHECK(h.app().loadFile("wall.JSON", R"({"name": "wall", "map": {"width": 40, "height": 30, "obstacles": [{"rect": [18, 0, 21, 22]}]},
                                          "start": [3, 3], "goal": [36, 3], "parameters": {"repulsive-gain": 250}})"));
  s = h.state();
  CHECK(s["map"]["width"] == 40);
  CHECK(s["start"] == nlohmann::json::array({3, 3}));
  CHECK(s["goal"] == nlohmann::json::array({36, 3}));
  CHECK(s["parameters"]["repulsive-gain"] == "250");
  // A PNG: 4 x 2 pixels, one black (blocked), the others white.
  {
    const std::vector<std::uint8_t> pixels = {255, 255, 255, 0, 0, 0, 255, 255, 255, 255, 255, 255,
                                              255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255};
    const std::string b64 = fieldstar::io::encodePngBase64(4, 2, 3, pixels);
    std::string png;  // base64 back to bytes
    unsigned acc = 0;
    int bits = 0;
    for (char c : b64) {
      const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
      const char* at = std::strchr(abc, c);
      if (c == '=' || at == nullptr) break;
      acc = (acc << 6) | unsigned(at - abc);
      bits += 6;
      if (bits >= 8) {
        bits -= 8;
        png += char((acc >> bits) & 0xff);
      }
    }
    CHECK(h.app().loadFile("tiny.png", png));
    CHECK(h.app().world().grid().width() == 4);
    CHECK(h.app().world().grid().height() == 2);
    CHECK(h.app().world().grid().blockedCount() == 1);
    CHECK(h.app().world().grid().blocked(1, 0));
  }
  REQUIRE(h.state()["notices"].empty());
  // Bad files: a notice naming the file and the problem; the map stays.
  CHECK_FALSE(h.app().loadFile("broken.map", "type octile\nheight 2\nwidth 3\nmap\n..\n"));
  CHECK_FALSE(h.app().loadFile("photo.png", "not a png at all"));
  CHECK_FALSE(h.app().loadFile("notes.txt", "hello"));
  s = h.state();
  REQUIRE(s["notices"].size() == 3);
  CHECK(s["notices"][0].get<std::string>().find("broken.map") != std::string::npos);
  CHECK(s["notices"][1].get<std::string>().find("could not load photo.png: photo.png") != std::string::npos);
  CHECK(s["notices"][1].get<std::string>().find("not a PNG file (bad signature)") != std::string::npos);  // the cost-map reader's check
  CHECK(s["notices"][2].get<std::string>().find("notes.txt: not a .map, .pgm, .png or scenario .json file") != std::string::npos);
  CHECK(h.app().world().grid().width() == 4);
}

// ---- terrain costs: the cost brush, the cost layer, undo, permalinks, load({costs}) -----------

namespace {
/// A band of cost strokes across the run's path at its middle, `halfLength` cells to either side,
/// painted with the cost tool (its button, then a drag).
void paintCostAcrossPath(Harness& h, double cost, double halfLength) {
  const std::vector<Vec2> path = h.app().result().path;
  REQUIRE(path.size() >= 2);
  double toGo = fieldstar::pathLength(path) / 2.0;
  std::size_t i = 1;
  while (i + 1 < path.size() && (path[i] - path[i - 1]).norm() < toGo) toGo -= (path[i] - path[i - 1]).norm(), ++i;
  Vec2 d = path[i] - path[i - 1];
  d.normalize();
  const Vec2 p = path[i - 1] + d * toGo;
  const Vec2 n(-d.y(), d.x());
  h.click("tool:cost");
  REQUIRE(h.app().editor().tool() == fieldstar::app::MapEditor::Tool::Cost);
  h.app().editor().setBrushCost(float(cost));  // what the "Cost" slider sets
  std::vector<ImVec2> stroke;
  for (double k = -halfLength; k <= halfLength; k += 2.0) stroke.push_back(h.app().view().toScreen(p + n * k));
  h.drag(stroke);
}

/// The largest terrain cost along a polyline, sampled every 0.1 cells.
double largestCostAlong(const std::vector<Vec2>& path, const fieldstar::CostMap& costs) {
  double top = 1.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1], b = path[i];
    const int steps = std::max(1, int(std::ceil((b - a).norm() / 0.1)));
    for (int s = 0; s <= steps; ++s) {
      const fieldstar::Cell c = fieldstar::cellOf(a + (b - a) * (double(s) / steps));
      if (c.x >= 0 && c.y >= 0 && c.x < costs.width() && c.y < costs.height()) top = std::max(top, costs.cost(c.x, c.y));
    }
  }
  return top;
}
}  // namespace

TEST_CASE("the cost brush paints terrain cost: A* goes around it, and undo takes the stroke back", "[ui][edit][costs]") {
  Harness h("scenario=case1&algo=astar&speed=max");
  REQUIRE(h.runToEnd());
  const fieldstar::PlanResult before = h.app().result();
  REQUIRE(before.status == fieldstar::Status::Reached);
  CHECK(before.cost == Approx(before.length));  // no costs: cost is the length
  REQUIRE(h.app().scene().costs.empty());

  paintCostAcrossPath(h, 15.0, 40.0);
  const fieldstar::CostMap& costs = h.app().scene().costs;
  REQUIRE_FALSE(costs.empty());
  CHECK(h.state()["map"]["edits"].get<int>() >= 1);
  CHECK(h.state()["map"]["costed"].get<int>() > 100);
  CHECK(h.app().world().grid().blockedCount() == 10766);  // the brush paints costs, never walls
  CHECK(largestCostAlong(before.path, costs) == 15.0);   // the band lies across the old route
  REQUIRE(h.runToEnd());
  const fieldstar::PlanResult after = h.app().result();
  REQUIRE(after.status == fieldstar::Status::Reached);
  // Around the band: cheaper than the old route through it, and the new route stays on cost 1.
  const double straightThrough = fieldstar::pathCost(before.path, &costs);
  INFO("before: length " << before.length << "; through the band: cost " << straightThrough << "; after: length "
                         << after.length << ", cost " << after.cost);
  CHECK(after.cost < straightThrough);
  // An 80-cell band: no route of the old length avoids it (a 28-cell one still leaves an equally
  // long octile route), so going around is longer, yet cheaper than crossing.
  CHECK(after.length > before.length);
  CHECK(after.cost == Approx(after.length));
  CHECK(largestCostAlong(after.path, costs) == 1.0);
  CHECK(after.path != before.path);
  CHECK(h.state()["cost"].get<double>() == after.cost);
  CHECK(h.state()["result"]["cost"].get<double>() == after.cost);

  // Undo: the terrain and the plan are as before the stroke.
  REQUIRE(h.app().editor().undoDepth() == 1);
  h.click("undo");
  h.frames(1);
  REQUIRE(h.runToEnd());
  CHECK(h.state()["map"]["costed"] == 0);
  CHECK(h.app().result().path == before.path);
  CHECK(h.app().result().cost == before.cost);
  CHECK(h.app().editor().undoDepth() == 0);

  // Redo: the stroke and its plan come back; a new edit after an undo forgets the redo step.
  REQUIRE(h.app().editor().redoDepth() == 1);
  h.click("redo");
  h.frames(1);
  REQUIRE(h.runToEnd());
  CHECK(h.app().scene().costs == costs);
  CHECK(h.app().result().path == after.path);
  CHECK(h.app().result().cost == after.cost);
  CHECK(h.app().editor().undoDepth() == 1);
  CHECK(h.app().editor().redoDepth() == 0);
  h.key(SDLK_z);
  h.frames(1);
  CHECK(h.state()["map"]["costed"] == 0);
  CHECK(h.app().editor().redoDepth() == 1);
  paintCostAcrossPath(h, 4.0, 10.0);
  CHECK(h.app().editor().redoDepth() == 0);
  CHECK(h.app().editor().undoDepth() == 1);
  // The slider's range: 1 to 255.
  h.app().editor().setBrushCost(300.0f);
  CHECK(h.app().editor().brushCost() == 255.0f);
}

TEST_CASE("the cost layer draws the planning costs instead of the potential, with its legend", "[ui][pixels][costs]") {
  Harness h("scenario=case1&algo=astar&speed=max");
  REQUIRE(h.runToEnd());
  paintCostAcrossPath(h, 15.0, 14.0);
  REQUIRE(h.runToEnd());
  const std::vector<std::uint8_t> fieldPixels(h.app().fieldImage().pixels(),
                                              h.app().fieldImage().pixels() + std::size_t(460 * 360 * 4));
  h.app().requestCapture();
  h.frames(1);
  const App::Capture off = h.app().capture();
  CHECK_FALSE(h.app().fieldImage().showsCost());

  const auto loaded = nlohmann::json::parse(h.app().loadJson(R"({"layers":"total,path,legend,cost","autoplay":false})"));
  REQUIRE_FALSE(loaded.contains("error"));
  CHECK(loaded["layers"] == "total,path,legend,cost");
  h.frames(2);
  const fieldstar::app::FieldImage& image = h.app().fieldImage();
  REQUIRE(image.showsCost());
  CHECK(image.low() == 1.0);
  CHECK(image.high() == 15.0);  // the brush's cost, the largest on the map
  const std::vector<std::uint8_t> costPixels(image.pixels(), image.pixels() + std::size_t(460 * 360 * 4));
  CHECK(costPixels != fieldPixels);
  // A painted cell has the top colour, an open one the bottom colour of the scale.
  const fieldstar::CostMap& costs = h.app().scene().costs;
  std::size_t painted = 0, open = 0;
  for (std::size_t i = 0; i < costs.cellCount(); ++i) {
    if (h.app().world().grid().cells()[i] != 0) continue;
    const fieldstar::Color want = image.colorMap()[costs.cost(i) == 15.0 ? 255 : 0];
    const bool same = costPixels[i * 4] == want.r && costPixels[i * 4 + 1] == want.g && costPixels[i * 4 + 2] == want.b;
    if (costs.cost(i) == 15.0) painted += same ? 1 : 0;
    else open += same ? 1 : 0;
  }
  CHECK(painted == std::size_t(h.state()["map"]["costed"].get<int>()));
  CHECK(open > 100000);
  h.app().requestCapture();
  h.frames(1);
  const App::Capture on = h.app().capture();
  REQUIRE(on.rgba.size() == off.rgba.size());
  CHECK(on.rgba != off.rgba);
  // Most of the map costs 1: the scale's lowest colour covers far more of the picture.
  CHECK(near(on, image.colorMap()[0], 2) > near(off, image.colorMap()[0], 2) + 10000);
}

TEST_CASE("Copy link after cost strokes: the link opens the same costs and the same run", "[ui][permalink][costs]") {
  std::string link;
  nlohmann::json before;
  fieldstar::CostMap costs;
  {
    Harness h("scenario=case1&algo=astar&speed=max");
    REQUIRE(h.runToEnd());
    paintCostAcrossPath(h, 15.0, 14.0);
    REQUIRE(h.runToEnd());
    h.app().editor().setBrushCost(3.5f);
    const Vec2 at = h.app().result().path[h.app().result().path.size() / 4];
    h.drag({h.app().view().toScreen(at), h.app().view().toScreen(at + Vec2(6.0, 3.0))});
    REQUIRE(h.runToEnd());
    before = h.state();
    costs = h.app().scene().costs;
    h.click("copy-link");
    link = h.app().lastCopy();
    REQUIRE(link.rfind("index.html#s=", 0) == 0);
    CHECK(link.size() < 600);  // runs of equal costs, not a value per cell
  }
  AppOptions o = fieldstar::app::parseStartup("speed=max", link.substr(link.find('#')));
  CHECK(o.notices.empty());
  REQUIRE(o.costRuns.has_value());
  Harness again(std::move(o));
  REQUIRE(again.runToEnd());
  const nlohmann::json after = again.state();
  CHECK(after["notices"].empty());
  CHECK(again.app().scene().costs == costs);
  CHECK(after["map"]["costed"] == before["map"]["costed"]);
  CHECK(after["cost"] == before["cost"]);
  CHECK(after["result"]["status"] == before["result"]["status"]);
  CHECK(after["result"]["length"] == before["result"]["length"]);
  CHECK(after["result"]["path"] == before["result"]["path"]);
}

TEST_CASE("a permalink from before costs still opens, bad cost sections say what is wrong", "[ui][permalink][costs]") {
  // The fixed link of tests/ui/CMakeLists.txt (case1, A*, three cells flipped): no cost section.
  const auto old = fieldstar::app::decodePermalink(
      "#s=AVNzY2VuYXJpbz1jYXNlMSZhbGdvPWFzdGFyJnN0YXJ0PTYwLDMwMCZnb2FsPTM5MCw2MCZsYXllcnM9dG90YWwscGF0aCZjb25uZWN0aXZpdHk9NAHMA-gCA_joAgPlpAc");
  CHECK(old.grid.has_value());
  CHECK_FALSE(old.costs.has_value());
  // A cost section of a 2x1 map with a cost below 1 (raw 10), then an unknown section.
  auto link = [](const std::string& tail) {
    std::string payload = std::string(1, '\x01') + '\x00' + '\x00' + tail;  // version 1, empty query, no map edits
    const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";
    std::string out = "s=";
    for (std::size_t i = 0; i < payload.size(); i += 3) {
      std::uint32_t v = std::uint32_t(std::uint8_t(payload[i])) << 16;
      if (i + 1 < payload.size()) v |= std::uint32_t(std::uint8_t(payload[i + 1])) << 8;
      if (i + 2 < payload.size()) v |= std::uint32_t(std::uint8_t(payload[i + 2]));
      out += abc[(v >> 18) & 63];
      out += abc[(v >> 12) & 63];
      if (i + 1 < payload.size()) out += abc[(v >> 6) & 63];
      if (i + 2 < payload.size()) out += abc[v & 63];
    }
    return out;
  };
  const std::string belowOne{'\x01', '\x02', '\x01', '\x01', '\x02', '\x0a'};
  CHECK_THROWS_WITH(fieldstar::app::decodePermalink(link(belowOne)), Catch::Contains("cost value 10 is below 256"));
  CHECK_THROWS_WITH(fieldstar::app::decodePermalink(link(std::string(1, '\x07'))), Catch::Contains("extra bytes (7 starts no known section)"));
  // 2x1, one run of 2 cells at raw 512 (cost 2): decodes.
  const auto two = fieldstar::app::decodePermalink(link(std::string{'\x01', '\x02', '\x01', '\x01', '\x02', '\x80', '\x04'}));
  REQUIRE(two.costs.has_value());
  CHECK(two.costs->runs.size() == 1);
  CHECK(two.costs->runs[0].second == 512);
}

#ifdef FIELDSTAR_CLI_PATH
namespace {
/// Writes a cost map as a binary PGM (maxval 255) that parseCostMap reads back to the same costs:
/// grey 255 / cost, which must be a whole number (cost 1 -> 255, 15 -> 17, 5 -> 51).
std::string writeCostPgm(const fieldstar::CostMap& costs, const std::string& name) {
  const std::string path = "/tmp/fieldstar-ui-" + std::to_string(::getpid()) + "-" + name + ".pgm";
  std::string bytes = "P5\n" + std::to_string(costs.width()) + " " + std::to_string(costs.height()) + "\n255\n";
  for (std::size_t i = 0; i < costs.cellCount(); ++i) {
    const double grey = costs.wall(i) ? 0.0 : 255.0 / costs.cost(i);
    REQUIRE(grey == std::floor(grey));
    bytes += char(std::uint8_t(grey));
  }
  FILE* f = std::fopen(path.c_str(), "wb");
  REQUIRE(f != nullptr);
  REQUIRE(std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size());
  std::fclose(f);
  return path;
}
}  // namespace

TEST_CASE("a scenario with costs (swamp) plays with them: the demo's run is the CLI's, field by field", "[ui][api][cli][costs]") {
  for (const char* algo : {"astar", "hybrid"}) {
    INFO(algo);
    Harness h(std::string("scenario=swamp&speed=max&algo=") + algo);
    REQUIRE(h.runToEnd());
    REQUIRE_FALSE(h.app().scene().costs.empty());
    const nlohmann::json s = h.state();
    CHECK(s["map"]["costed"].get<int>() > 1000);
    const nlohmann::json cli = cliPlan(std::string("--scenario swamp --algo ") + algo);
    CHECK(s["cost"] == cli["cost"]);
    requireSameRun(s["result"], cli);
    requireSameRun(nlohmann::json::parse(h.app().planJson(nlohmann::json{{"scenario", "swamp"}, {"algo", algo}}.dump())), cli);
  }
}

TEST_CASE("painted costs plan as `fieldstar plan --costs` plans with the same cost map, field by field", "[ui][api][cli][costs]") {
  Harness h("scenario=case1&algo=astar&speed=max");
  REQUIRE(h.runToEnd());
  paintCostAcrossPath(h, 15.0, 14.0);
  REQUIRE(h.runToEnd());
  const std::string pgm = writeCostPgm(h.app().scene().costs, "brush");
  const nlohmann::json cli = cliPlan("--scenario case1 --algo astar --costs '" + pgm + "'");
  std::remove(pgm.c_str());
  const nlohmann::json s = h.state();
  INFO("page cost " << s["cost"] << ", CLI cost " << cli["cost"]);
  requireSameRun(s["result"], cli);
  CHECK(s["cost"] == cli["cost"]);
  // plan() on the same state gives the same answer (it builds its own world with the costs).
  requireSameRun(nlohmann::json::parse(h.app().planJson(R"({"algo":"astar"})")), cli);
}

TEST_CASE("load({costs}) takes the scenario's cost regions and plans as the CLI on that scenario", "[ui][api][cli][costs]") {
  Harness h("scenario=case1&autoplay=0");
  const nlohmann::json regions = nlohmann::json::parse(R"([{"rect": [200, 0, 230, 359], "cost": 3}, {"rect": [60, 250, 120, 330], "cost": 2.5}])");
  const auto loaded = nlohmann::json::parse(h.app().loadJson(nlohmann::json{{"algo", "astar"}, {"costs", regions}, {"speed", "max"}}.dump()));
  REQUIRE_FALSE(loaded.contains("error"));
  REQUIRE(h.runToEnd());
  // The same regions in a copy of case1's scenario file.
  const auto text = fieldstar::assets::find("scenarios/case1.json");
  REQUIRE(text.has_value());
  nlohmann::json scenario = nlohmann::json::parse(*text);
  scenario["costs"] = regions;
  const std::string file = "/tmp/fieldstar-ui-" + std::to_string(::getpid()) + "-costs.json";
  {
    FILE* f = std::fopen(file.c_str(), "wb");
    REQUIRE(f != nullptr);
    const std::string dumped = scenario.dump();
    std::fwrite(dumped.data(), 1, dumped.size(), f);
    std::fclose(f);
  }
  const nlohmann::json cli = cliPlan("--scenario '" + file + "' --algo astar");
  std::remove(file.c_str());
  const nlohmann::json s = h.state();
  INFO("page cost " << s["cost"] << ", CLI cost " << cli["cost"]);
  CHECK(s["cost"] == cli["cost"]);
  for (const char* key : {"status", "length", "raw_length", "cost", "expansions", "path"}) {
    INFO(key);
    CHECK(s["result"][key] == cli[key]);
  }
  CHECK(cli["cost"].get<double>() > cli["length"].get<double>());  // every route crosses the full-height band
  // plan() answers the same without touching the page; bad regions name the problem.
  const auto planned = nlohmann::json::parse(h.app().planJson(nlohmann::json{{"algo", "astar"}, {"path", false}}.dump()));
  CHECK(planned["cost"] == cli["cost"]);
  const auto bad = nlohmann::json::parse(h.app().loadJson(R"({"costs":[{"rect":[0,0,5,5],"cost":0.5}]})"));
  REQUIRE(bad.contains("error"));
  CHECK(bad["error"].get<std::string>().find("costs[0].cost: 0.5 must be in [1, 255]") != std::string::npos);
  CHECK(h.state()["cost"] == cli["cost"]);  // unchanged
  // An empty list clears the costs: the cost is the length again.
  REQUIRE_FALSE(nlohmann::json::parse(h.app().loadJson(R"({"costs":[]})")).contains("error"));
  REQUIRE(h.runToEnd());
  CHECK(h.state()["cost"] == h.state()["length"]);
}
#endif

TEST_CASE("replay and compare: the map shows one of them, the one opened last", "[ui][replay][compare]") {
  Harness h("scenario=case2&algo=hybrid&speed=max");
  REQUIRE(h.runToEnd());
  const std::int64_t total = workOf(h.app().result());
  // Replaying, then opening compare: the replay ends and the compare run's paths show.
  nlohmann::json s = nlohmann::json::parse(h.app().replayJson(total / 3));
  REQUIRE(s["replay"]["active"] == true);
  h.click("compare");
  h.frames(2);
  s = h.state();
  CHECK(s["compare"]["active"] == true);
  CHECK(s["replay"]["active"] == false);
  // Scrubbing while comparing: the comparison closes and the replayed run shows.
  s = nlohmann::json::parse(h.app().replayJson(total / 2));
  CHECK(s["replay"]["active"] == true);
  CHECK(s["compare"]["active"] == false);
  // The same through the slider: compare again, then a click on the slider.
  h.click("compare");
  h.frames(2);
  REQUIRE(h.state()["compare"]["active"] == true);
  REQUIRE(h.state()["replay"]["active"] == false);
  const App::Rect* slider = h.app().itemRect("replay");
  REQUIRE(slider != nullptr);
  h.clickAt(slider->x0 + 0.25f * slider->width(), slider->cy());
  h.frames(3);
  s = h.state();
  CHECK(s["replay"]["active"] == true);
  CHECK(s["compare"]["active"] == false);
  // load({compare: true}) while replaying ends the replay at once.
  s = nlohmann::json::parse(h.app().loadJson(R"({"compare": true})"));
  CHECK(s["compare"]["active"] == true);
  CHECK(s["replay"]["active"] == false);
}

// ---- layout on small screens, and the boxes over the map ------------------------------------

namespace {
using Box = fieldstar::app::Rect;
Box boxOf(const nlohmann::json& a) { return Box{a[0].get<float>(), a[1].get<float>(), a[2].get<float>(), a[3].get<float>()}; }
bool inside(const Box& inner, const Box& outer) {
  return inner.x0 >= outer.x0 - 0.5f && inner.y0 >= outer.y0 - 0.5f && inner.x1 <= outer.x1 + 0.5f && inner.y1 <= outer.y1 + 0.5f;
}

/// What every layout must hold: the panels (bar, control panel, timeline) inside the window and
/// off the map, the boxes over the map inside it, apart, and off the start, goal and robot.
void checkLayout(const nlohmann::json& s) {
  const nlohmann::json& l = s["layout"];
  const Box display = boxOf(l["display"]), map = boxOf(l["map"]);
  INFO("layout " << l.dump());
  CHECK(inside(map, display));
  for (const char* panel : {"window:bar", "window:panel", "window:timeline"}) {
    if (!s["items"].contains(panel)) continue;
    const Box p = boxOf(s["items"][panel]);
    INFO(panel);
    CHECK(inside(p, display));
    CHECK_FALSE(fieldstar::app::overlaps(p, map));
  }
  std::vector<Box> boxes;
  for (const auto& [name, rect] : l["overlays"].items()) {
    INFO("box " << name);
    const Box b = boxOf(rect);
    CHECK(inside(b, map));
    for (const Box& other : boxes) CHECK_FALSE(fieldstar::app::overlaps(b, other));
    for (const auto& k : l["keep_clear"]) CHECK_FALSE(fieldstar::app::overlaps(b, boxOf(k)));
    boxes.push_back(b);
  }
  CHECK(l["covered"] == 0);
}
}  // namespace

TEST_CASE("at a phone's 390x800 the map takes the width, the panels open as a sheet, nothing overlaps", "[ui][layout]") {
  Harness h("scenario=case2&algo=hybrid&speed=max", 390, 800);
  REQUIRE(h.runToEnd());
  h.frames(3);
  nlohmann::json s = h.state();
  CHECK(s["layout"]["mode"] == "compact");
  CHECK(s["layout"]["sheet"] == "none");
  const Box map = boxOf(s["layout"]["map"]);
  CHECK(map.width() == Approx(390.0f));
  CHECK(map.height() > 600.0f);
  CHECK(s["view"]["scale"].get<double>() * 460.0 > 370.0);  // the 460-cell map fills the width but the margins
  CHECK_FALSE(s["items"].contains("window:panel"));
  CHECK_FALSE(s["items"].contains("window:timeline"));
  checkLayout(s);
  // Menu: the control panel as a bottom sheet; the map above it, refitted.
  h.click("menu");
  h.frames(3);
  s = h.state();
  CHECK(s["layout"]["sheet"] == "controls");
  REQUIRE(s["items"].contains("window:panel"));
  const Box panel = boxOf(s["items"]["window:panel"]);
  CHECK(panel.width() == Approx(390.0f));
  CHECK(boxOf(s["layout"]["map"]).y1 <= panel.y0 + 0.5f);
  CHECK(boxOf(s["layout"]["map"]).height() >= 200.0f);
  CHECK(s["items"].contains("algo"));  // the pickers are in the sheet
  checkLayout(s);
  // Timeline: the events in the sheet, the table as wide as its columns (it scrolls sideways).
  h.click("sheet:timeline");
  h.frames(3);
  s = h.state();
  CHECK(s["layout"]["sheet"] == "timeline");
  REQUIRE(s["items"].contains("window:timeline"));
  CHECK_FALSE(s["items"].contains("window:panel"));
  REQUIRE(s["items"].contains("event:0"));
  CHECK(boxOf(s["items"]["event:0"]).width() > 390.0f);  // a row spans columns wider than the phone
  checkLayout(s);
  h.click("sheet:timeline");
  h.frames(2);
  CHECK(h.state()["layout"]["sheet"] == "none");
  // The bar's Play restarts the finished run.
  h.click("play");
  CHECK(h.app().playing());
}

TEST_CASE("a 360x240 embed: the minimal and the full UI keep the map clear, the menu takes the window", "[ui][layout]") {
  {
    Harness h("scenario=case2&algo=hybrid&speed=max&ui=minimal", 360, 240);
    REQUIRE(h.runToEnd());
    h.frames(3);
    const nlohmann::json s = h.state();
    CHECK(s["layout"]["mode"] == "minimal");
    CHECK(boxOf(s["layout"]["map"]).width() == Approx(360.0f));
    REQUIRE(s["layout"]["overlays"].contains("status"));
    CHECK(boxOf(s["layout"]["overlays"]["status"]).width() <= 350.0f);  // the short lines fit
    checkLayout(s);
  }
  Harness h("scenario=case2&algo=hybrid&speed=max", 360, 240);
  REQUIRE(h.runToEnd());
  h.frames(3);
  nlohmann::json s = h.state();
  CHECK(s["layout"]["mode"] == "compact");
  checkLayout(s);
  h.click("menu");
  h.frames(3);
  s = h.state();
  CHECK(boxOf(s["layout"]["map"]).height() == Approx(0.0f));  // too low for both: the menu in its place
  REQUIRE(s["items"].contains("window:panel"));
  CHECK(boxOf(s["items"]["window:panel"]).y1 == Approx(240.0f));
  CHECK(s["layout"]["overlays"].empty());
  checkLayout(s);
  h.click("menu");
  h.frames(3);
  CHECK(boxOf(h.state()["layout"]["map"]).height() > 150.0f);
}

TEST_CASE("the legend and the status box move off the goal, the start and the robot", "[ui][layout]") {
  SECTION("moving_crowd at 1280x800 after Fit view, while the robot drives") {
    Harness h("scenario=moving_crowd&speed=max");
    h.key(SDLK_f);
    for (int i = 0; i < 40 && !h.app().simulation().finished(); ++i) {
      h.frames(3);
      const nlohmann::json s = h.state();
      REQUIRE(s["simulation"]["active"] == true);
      CHECK(s["layout"]["keep_clear"].size() == 3);  // start, goal, robot
      checkLayout(s);
    }
  }
  SECTION("a 512x512 map: the status box stays off the corners") {
    Harness h("scenario=map:64room_000&algo=astar&speed=max");
    REQUIRE(h.runToEnd());
    h.frames(3);
    checkLayout(h.state());
  }
  SECTION("the boxes move when the view is panned under them") {
    Harness h("scenario=case2&algo=astar&speed=max");
    REQUIRE(h.runToEnd());
    h.frames(3);
    nlohmann::json s = h.state();
    const Box legend = boxOf(s["layout"]["overlays"]["legend"]);
    // Pan the goal under where the legend is (bottom right), then the boxes must have moved.
    const Box goal = boxOf(s["layout"]["keep_clear"][1]);
    const Box map = boxOf(s["layout"]["map"]);
    const ImVec2 from((goal.x0 + goal.x1) / 2, (goal.y0 + goal.y1) / 2 + 40);  // off the goal: a pan
    const ImVec2 to(legend.cx(), legend.cy() + 40);
    REQUIRE(map.contains(from));
    h.drag({from, ImVec2((from.x + to.x) / 2, (from.y + to.y) / 2), to});
    h.frames(3);
    s = h.state();
    CHECK(fieldstar::app::overlaps(boxOf(s["layout"]["keep_clear"][1]), legend));  // the goal is where the legend was
    checkLayout(s);
  }
}

TEST_CASE("OverlayPlacer: the first corner that covers nothing, stacked under the boxes there", "[ui][layout]") {
  using fieldstar::app::OverlayPlacer;
  OverlayPlacer p;
  p.beginFrame(Box{0, 0, 400, 300}, {Box{350, 250, 380, 280}});
  const Box br = p.candidate(OverlayPlacer::Corner::BottomRight, 100, 40);
  CHECK(br.x1 == Approx(390.0f));
  CHECK(br.y1 == Approx(290.0f));
  CHECK(fieldstar::app::overlaps(br, Box{350, 250, 380, 280}));
  const Box tl = p.candidate(OverlayPlacer::Corner::TopLeft, 100, 40);
  CHECK(tl.x0 == Approx(10.0f));
  CHECK(tl.y0 == Approx(10.0f));
}

TEST_CASE("Fit view is final from the first frames: the room for the status box and legend is computed", "[ui][layout]") {
  for (const auto& [query, w, h] : {std::tuple{"scenario=case1&algo=astar&speed=max", 1280, 800},
                                    std::tuple{"scenario=case1&algo=astar&speed=max&ui=minimal", 360, 240},
                                    std::tuple{"scenario=case2&speed=max", 390, 800}}) {
    INFO(query << " at " << w << "x" << h);
    Harness harness(query, w, h, 1);  // the page's API is there after its first frame
    const nlohmann::json first = harness.state()["view"];
    harness.frames(12);
    const nlohmann::json later = harness.state()["view"];
    CHECK(first == later);
  }
}

// ---- faults: the GL context lost, a device reset, a long session -------------------------------

namespace {

/// Distinct RGB colours of a capture (a lost context's page showed 1, against 171 before).
std::size_t colours(const App::Capture& c) {
  std::vector<std::uint32_t> seen;
  seen.reserve(c.rgba.size() / 4);
  for (std::size_t i = 0; i + 3 < c.rgba.size(); i += 4)
    seen.push_back(std::uint32_t(c.rgba[i]) << 16 | std::uint32_t(c.rgba[i + 1]) << 8 | c.rgba[i + 2]);
  std::sort(seen.begin(), seen.end());
  return std::size_t(std::unique(seen.begin(), seen.end()) - seen.begin());
}

App::Capture captureFrame(Harness& h) {
  h.app().requestCapture();
  h.frames(1);
  return h.app().capture();
}

/// A paint stroke across the map's middle (the paint tool), one edit with an undo step.
void paintAcross(Harness& h) {
  h.click("tool:paint");
  const fieldstar::OccupancyGrid& g = h.app().world().grid();
  std::vector<ImVec2> stroke;
  for (int k = 0; k <= 8; ++k) stroke.push_back(h.app().view().toScreen(Vec2(g.width() * (0.3 + 0.05 * k), g.height() * 0.5)));
  h.drag(stroke);
  h.click("tool:pan");
}

}  // namespace

TEST_CASE("a lost GL context: frames draw nothing while the run, the edits and the JS API go on, and a new one draws again",
          "[ui][graphics]") {
  Harness h("scenario=case1&algo=astar&speed=max");
  paintAcross(h);
  REQUIRE(h.runToEnd());
  h.frames(2);
  const App::Capture before = captureFrame(h);
  const std::size_t coloursBefore = colours(before);
  const std::size_t blocked = h.app().world().grid().blockedCount();
  REQUIRE(h.app().editor().undoDepth() == 1);
  CHECK(coloursBefore > 50);

  h.app().onGraphicsLost();
  h.frames(3);
  nlohmann::json s = h.state();
  CHECK(s["graphics"] == nlohmann::json({{"context_lost", true}, {"losses", 1}, {"restores", 0}}));
  CHECK(h.app().perf().renderMs == 0.0);  // nothing was drawn
  // A capture asked for meanwhile waits for a context: the frames read nothing back.
  h.app().requestCapture();
  h.frames(1);
  CHECK(h.app().capture().rgba == before.rgba);
  // The JS API answers, and load() starts a run that plays while nothing is drawn.
  const auto planned = nlohmann::json::parse(h.app().planJson(R"({"scenario":"utrap","algo":"hybrid","path":false})"));
  CHECK(planned["status"] == "reached");
  const auto loaded = nlohmann::json::parse(h.app().loadJson(R"({"algo":"theta","speed":"max"})"));
  REQUIRE_FALSE(loaded.contains("error"));
  REQUIRE(h.runToEnd());
  CHECK(h.state()["algo"] == "theta");
  CHECK(h.state()["status"] == "reached");

  // The browser's new context: every GL object is made again, the frame draws the same map.
  h.recreateContext();
  h.app().onGraphicsRestored();
  h.frames(2);
  s = h.state();
  CHECK(s["graphics"] == nlohmann::json({{"context_lost", false}, {"losses", 1}, {"restores", 1}}));
  const App::Capture after = captureFrame(h);
  INFO("colours before " << coloursBefore << ", after " << colours(after));
  CHECK(colours(after) > coloursBefore / 2);
  CHECK(near(after, fieldstar::palette::obstacle, 2) > 1000);
  // Nothing was lost: the painted map, its undo step, the run.
  CHECK(h.app().world().grid().blockedCount() == blocked);
  CHECK(s["map"]["edits"].get<int>() >= 1);
  CHECK(h.app().editor().undoDepth() == 1);
  // Z, the undo key (the panel's Undo button was once missing from an ASan frame's items).
  h.key(SDLK_z);
  h.frames(1);
  CHECK(h.app().world().grid().blockedCount() < blocked);
}

TEST_CASE("SDL_RENDER_DEVICE_RESET after the GL objects are gone: the next frames make them again", "[ui][graphics]") {
  Harness h("scenario=case2&algo=hybrid&speed=max");
  REQUIRE(h.runToEnd());
  h.frames(2);
  const std::size_t coloursBefore = colours(captureFrame(h));
  CHECK(coloursBefore > 50);
  // The context is replaced behind the app's back: what the issue saw in the browser, a blank
  // frame (the old names draw nothing).
  h.recreateContext();
  const std::size_t blank = colours(captureFrame(h));
  CHECK(blank < coloursBefore / 4);
  SDL_Event e{};
  e.type = SDL_RENDER_DEVICE_RESET;
  SDL_PushEvent(&e);
  h.frames(2);
  const App::Capture after = captureFrame(h);
  INFO("colours before " << coloursBefore << ", with the old names " << blank << ", after the reset " << colours(after));
  CHECK(colours(after) > coloursBefore / 2);
  CHECK(h.state()["graphics"] == nlohmann::json({{"context_lost", false}, {"losses", 1}, {"restores", 1}}));
  CHECK(h.app().result().status == fieldstar::Status::Reached);
}

namespace {

/// The long session's plan() requests, taken in turn: every planner on small scenarios, terrain
/// costs, a robot radius, maps of the caller's own (text and object) and bad requests.
const char* const kSoakPlans[] = {
    R"({"scenario":"utrap","algo":"astar"})",
    R"({"scenario":"utrap","algo":"hybrid"})",
    R"({"scenario":"two_traps","algo":"theta","path":false})",
    R"({"scenario":"narrow_passage","algo":"jps"})",
    R"({"scenario":"utrap","algo":"apf"})",
    R"({"scenario":"two_traps","algo":"modified-apf","events":false})",
    R"({"scenario":"narrow_passage","algo":"hybrid-paper"})",
    R"({"scenario":"swamp","algo":"astar"})",
    R"({"scenario":"moving_door","algo":"hybrid","radius":0.8})",
    R"({"map":"type octile\nheight 6\nwidth 10\nmap\n..........\n.@@@@@@@@.\n.......@..\n.@@@@@.@..\n.@.....@..\n..........\n","algo":"theta"})",
    R"({"map":{"width":40,"height":30,"obstacles":[{"rect":[10,0,12,20]}]},"start":[2,2],"goal":[37,27],"algo":"hybrid","costs":[{"rect":[15,5,25,25],"cost":6}]})",
    R"({"scenario":"nowhere"})",
    R"({"scenario":"utrap","start":[5000,3]})",
    R"({"algo":"hybrid","max-iterations":"-1"})",
    R"({not json)",
};
constexpr int kSoakPlansPerRound = 75, kSoakReplaysPerRound = 10, kSoakRounds = 20;
constexpr long kSoakTicksPerRound = 500;  // 10,000 in the 20 measured rounds

struct SoakCounts {
  int plans = 0, replays = 0, errors = 0;
  long ticks = 0;
};

/// One round: a run of the hybrid replayed at ten iterations, 75 plan() requests, then moving
/// corridor simulations until at least kSoakTicksPerRound more ticks have passed.
void soakRound(Harness& h, SoakCounts& n) {
  REQUIRE_FALSE(nlohmann::json::parse(h.app().loadJson(R"({"scenario":"utrap","algo":"hybrid","speed":"max","simulate":false})"))
                    .contains("error"));
  REQUIRE(h.runToEnd());
  const std::int64_t last = h.state()["result"]["iterations"].get<std::int64_t>();
  for (int k = 0; k < kSoakReplaysPerRound; ++k, ++n.replays)
    REQUIRE(nlohmann::json::parse(h.app().replayJson(k == kSoakReplaysPerRound - 1 ? -1 : last * k / kSoakReplaysPerRound))
                .contains("replay"));
  for (int k = 0; k < kSoakPlansPerRound; ++k, ++n.plans)
    n.errors += nlohmann::json::parse(h.app().planJson(kSoakPlans[n.plans % std::size(kSoakPlans)])).contains("error");
  for (long ticks = 0; ticks < kSoakTicksPerRound;) {
    REQUIRE_FALSE(nlohmann::json::parse(h.app().loadJson(R"({"scenario":"moving_corridor","simulate":true,"speed":"max"})"))
                      .contains("error"));
    for (int frame = 0; frame < 5000 && !h.app().simulation().finished(); ++frame) h.frames(1);
    REQUIRE(h.app().simulation().finished());
    ticks += h.state()["simulation"]["ticks"].get<long>();
    n.ticks += h.state()["simulation"]["ticks"].get<long>();
  }
}

}  // namespace

TEST_CASE("a long session: 1,500 plans, 200 replays and 10,000 simulation ticks keep heap_in_use within 4 MB",
          "[ui][soak]") {
  Harness h("scenario=utrap&algo=hybrid&speed=max");
  SoakCounts warmUp, n;
  soakRound(h, warmUp);  // caches, the font atlas, the allocator's first chunks
  const auto heap0 = h.state()["memory"]["heap_in_use"].get<std::uint64_t>();
  for (int round = 0; round < kSoakRounds; ++round) soakRound(h, n);
  const auto heap1 = h.state()["memory"]["heap_in_use"].get<std::uint64_t>();
  const double growthMB = (double(heap1) - double(heap0)) / (1024.0 * 1024.0);
  std::printf("long session: %d plans (%d refused), %d replays, %ld simulation ticks: heap_in_use %.2f MB -> %.2f MB "
              "(%+.3f MB after the warm-up round)\n",
              n.plans, n.errors, n.replays, n.ticks, double(heap0) / 1048576.0, double(heap1) / 1048576.0, growthMB);
  CHECK(n.plans == 1500);
  CHECK(n.errors == 4 * n.plans / int(std::size(kSoakPlans)));  // the four bad requests, and only those
  CHECK(n.replays == 200);
  CHECK(n.ticks >= 10000);
  CHECK(heap0 > 0);
  CHECK(growthMB <= 4.0);
}
