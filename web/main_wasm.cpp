// fieldstar demo, browser build: the page (web/shell/index.html) passes its URL query as argv[1],
// its hash (a permalink, #s=...) as argv[2] and its URL without either as argv[3];
// emscripten_set_main_loop_arg drives App::frame() once per animation frame. The JS API
// (window.fieldstarReady -> {plan, state, load, permalink, replay}) calls the exported functions below with the
// pointer handed to Module.fieldstarAttach after the first frame; each returns a JSON string that
// stays valid until the next call.
#include "app.hpp"
#include "host.hpp"
#include "permalink.hpp"

#include <emscripten.h>
#include <emscripten/html5.h>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>

namespace {

// Start-up marks for the page's window.fieldstarTiming (milliseconds since navigation start):
// where the time before the first frame goes (docs/performance.md, "start-up").
void markStartup(const char* name) {
  EM_ASM(
      {
        if (Module.fieldstarMark) Module.fieldstarMark(UTF8ToString($0));
      },
      name);
}

struct WebDemo {
  fieldstar::app::GuiHost host;
  fieldstar::app::App app;
  std::string reply;
  bool attached = false;
  WebDemo(const fieldstar::app::HostOptions& h, fieldstar::app::AppOptions o)
      : host(h), app((markStartup("host_ready_ms"), host.window()), std::move(o)) {}
};

void frame(void* arg) {
  auto* demo = static_cast<WebDemo*>(arg);
  demo->app.frame();
  if (!demo->attached) {
    demo->attached = true;
    EM_ASM(
        {
          if (Module.fieldstarAttach) Module.fieldstarAttach($0);
        },
        demo);
  }
}

// The browser may take the WebGL context back at any time (a GPU reset, a tab in the background
// on mobile) and give a new one later. Returning true calls preventDefault() on the loss, which
// tells the browser the page will handle a restore (else it never restores the context).
EM_BOOL onContextLost(int, const void*, void* arg) {
  static_cast<WebDemo*>(arg)->app.onGraphicsLost();
  return EM_TRUE;
}
EM_BOOL onContextRestored(int, const void*, void* arg) {
  static_cast<WebDemo*>(arg)->app.onGraphicsRestored();
  return EM_TRUE;
}

const char* reply(void* arg, std::string text) {
  auto* demo = static_cast<WebDemo*>(arg);
  demo->reply = std::move(text);
  return demo->reply.c_str();
}

}  // namespace

extern "C" {
EMSCRIPTEN_KEEPALIVE const char* fs_state(void* demo) { return reply(demo, static_cast<WebDemo*>(demo)->app.stateJson()); }
EMSCRIPTEN_KEEPALIVE const char* fs_plan(void* demo, const char* options) {
  return reply(demo, static_cast<WebDemo*>(demo)->app.planJson(options != nullptr ? options : ""));
}
EMSCRIPTEN_KEEPALIVE const char* fs_permalink(void* demo) { return reply(demo, static_cast<WebDemo*>(demo)->app.permalink()); }
EMSCRIPTEN_KEEPALIVE const char* fs_load(void* demo, const char* options) {
  return reply(demo, static_cast<WebDemo*>(demo)->app.loadJson(options != nullptr ? options : ""));
}
/// The replay slider's iteration (-1: the run as it ended); returns state().
EMSCRIPTEN_KEEPALIVE const char* fs_replay(void* demo, double iteration) {
  const double k = iteration >= 0.0 && iteration < 9.0e18 ? iteration : -1.0;
  return reply(demo, static_cast<WebDemo*>(demo)->app.replayJson(std::int64_t(k)));
}
/// The page's view of the demo is near the viewport (1) or far from it (0; web/shell/index.html,
/// pauseWhenFarAway): far away the frames stop, so many demos on one page cost only where they are
/// seen. The JS API still answers.
EMSCRIPTEN_KEEPALIVE void fs_set_visible(void* demo, int visible) {
  auto* d = static_cast<WebDemo*>(demo);
  if ((visible == 0) == d->app.paused()) return;
  d->app.setPaused(visible == 0);
  if (visible == 0) emscripten_pause_main_loop();
  else emscripten_resume_main_loop();
}
/// The site has the guide at `url` (web/shell/index.html found it): the control panel links to it.
EMSCRIPTEN_KEEPALIVE void fs_set_guide(void* demo, const char* url) {
  static_cast<WebDemo*>(demo)->app.setGuideUrl(url != nullptr ? url : "");
}
/// A file dropped on the page (web/shell/index.html reads it): `size` bytes at `bytes`.
EMSCRIPTEN_KEEPALIVE int fs_load_file(void* demo, const char* name, const char* bytes, int size) {
  const std::string_view data(bytes, bytes != nullptr && size > 0 ? std::size_t(size) : 0);
  return static_cast<WebDemo*>(demo)->app.loadFile(name != nullptr ? name : "", data) ? 1 : 0;
}
}

int main(int argc, char** argv) {
  markStartup("main_start_ms");
  const std::string query = argc > 1 ? argv[1] : "";
  const std::string hash = argc > 2 ? argv[2] : "";
  fieldstar::app::AppOptions options = fieldstar::app::parseStartup(query, hash);
  double cssW = 0, cssH = 0;
  emscripten_get_element_css_size("#canvas", &cssW, &cssH);
  fieldstar::app::HostOptions host;
  host.title = "fieldstar";
  host.width = std::max(320, int(cssW));
  host.height = std::max(240, int(cssH));
  try {
    auto* demo = new WebDemo(host, std::move(options));  // lives as long as the page
    markStartup("app_ready_ms");
    if (argc > 3) demo->app.setPageUrl(argv[3]);
    demo->app.setExportHandler([](const std::string& kind, const std::string& text) {
      EM_ASM(
          {
            if (Module.fieldstarDownload) Module.fieldstarDownload(UTF8ToString($0), UTF8ToString($1));
          },
          kind.c_str(), text.c_str());
    });
    demo->app.setCopyHandler([](const std::string& text) {
      EM_ASM(
          {
            if (Module.fieldstarCopy) Module.fieldstarCopy(UTF8ToString($0));
          },
          text.c_str());
    });
    demo->app.setLinkHandler([](const std::string& url) {
      EM_ASM(
          {
            if (Module.fieldstarOpen) Module.fieldstarOpen(UTF8ToString($0));
          },
          url.c_str());
    });
    emscripten_set_webglcontextlost_callback("#canvas", demo, EM_FALSE, onContextLost);
    emscripten_set_webglcontextrestored_callback("#canvas", demo, EM_FALSE, onContextRestored);
    // The first frame now rather than at the next animation frame (one frame sooner on screen);
    // the browser shows it when main() returns.
    frame(demo);
    emscripten_set_main_loop_arg(frame, demo, 0, 1);
  } catch (const std::exception& e) {
    EM_ASM(
        {
          if (Module.fieldstarFail) Module.fieldstarFail(UTF8ToString($0));
        },
        e.what());
    return 1;
  }
  return 0;
}
