// UI tests of the demo App: a real window and GLES context under SDL_VIDEODRIVER=offscreen, the
// App driven through App::frame() with synthetic SDL events (clicks on the controls, a paint
// stroke, a drag of the goal), then checked through the App's state and a framebuffer read-back.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "app.hpp"
#include "host.hpp"
#include "options.hpp"

#include "fieldstar/path.hpp"

#include <nlohmann/json.hpp>

#include <dlfcn.h>
#include <link.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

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
  explicit Harness(const std::string& query) : host_(std::make_unique<GuiHost>(hostOptions())), app_(host_->window(), parseQuery(query)) {
    pinGlDrivers();
    frames(3);  // fonts, textures, first layout
  }
  App& app() { return app_; }
  SDL_Window* window() { return host_->window(); }

  void frames(int n) {
    for (int i = 0; i < n; ++i) app_.frame();
  }
  void moveTo(float x, float y) {
    SDL_WarpMouseInWindow(window(), int(std::lround(x)), int(std::lround(y)));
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
  static fieldstar::app::HostOptions hostOptions() {
    setenv("SDL_VIDEODRIVER", "offscreen", 0);
    fieldstar::app::HostOptions o;
    o.width = 1280;
    o.height = 800;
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
  REQUIRE(rows.size() == 7);
  std::map<std::string, std::string> status;
  for (const auto& row : rows) status[row["id"].get<std::string>()] = row["status"].get<std::string>();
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
  const auto onScreen = nlohmann::json::parse(h.app().planJson(R"({"algo":"astar"})"));  // the map on screen
  CHECK(onScreen["scenario"] == "case2");
  CHECK(onScreen["status"] == "reached");
  const auto loaded = nlohmann::json::parse(h.app().loadJson(R"({"scenario":"case1","algo":"astar","speed":"max"})"));
  CHECK(loaded["scenario"] == "case1");
  CHECK(loaded["algo"] == "astar");
  REQUIRE(h.runToEnd());
  CHECK(h.app().result().status == fieldstar::Status::Reached);
}
