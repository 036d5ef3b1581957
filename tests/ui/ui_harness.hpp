// The UI tests' shared fixture: a real window and GLES context under SDL_VIDEODRIVER=offscreen, the
// App driven through App::frame() with synthetic SDL events (clicks on the controls, a paint
// stroke, a drag of the goal), then checked through the App's state and a framebuffer read-back.
// Each ui_*.cpp holds the tests of one part of the demo; ui_main.cpp is Catch2's main.
#pragma once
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

/// Keeps the GL driver libraries (Mesa's EGL/GLX vendor libraries, the DRI driver, LLVM) loaded
/// until exit. Mesa keeps allocations for the life of the process, referenced from its globals;
/// when SDL_Quit unloads the driver those references vanish and LeakSanitizer (the
/// FIELDSTAR_SANITIZE build) reports Mesa's memory as leaked from an unknown module. Pinned,
/// it stays reachable, and leak checking stays meaningful for our own code.
inline void pinGlDrivers() {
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
  void moveTo(float x, float y) { SDL_WarpMouseInWindow(window(), int(std::lround(x)), int(std::lround(y))); }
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

inline int near(const App::Capture& c, fieldstar::Color want, int tol) {
  int n = 0;
  for (std::size_t i = 0; i + 3 < c.rgba.size(); i += 4)
    if (std::abs(int(c.rgba[i]) - want.r) <= tol && std::abs(int(c.rgba[i + 1]) - want.g) <= tol &&
        std::abs(int(c.rgba[i + 2]) - want.b) <= tol)
      ++n;
  return n;
}

/// Counted work of a run (the replay's and the timeline's iteration).
inline std::int64_t workOf(const fieldstar::PlanResult& r) { return r.iterations + r.expansions; }

#ifdef FIELDSTAR_CLI_PATH
/// `fieldstar plan --format json ARGS`, parsed.
inline nlohmann::json cliPlan(const std::string& args) {
  const fscli::Run r = fscli::run("plan --format json " + args);
  INFO("fieldstar plan " << args << " (exit " << r.code << "): " << r.err);
  REQUIRE(!r.out.empty());
  return nlohmann::json::parse(r.out);
}

/// Every field the CLI prints is in the page's answer with the same value (times excepted: they
/// are measured); the page adds only its "map": {width, height}.
inline void requireSameRun(const nlohmann::json& page, const nlohmann::json& cli) {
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
#endif
