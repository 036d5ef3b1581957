// fieldstar-demo: the desktop build of the browser demo (same App, SDL2 + OpenGL 3 / GLES 3).
//
//   fieldstar-demo [--NAME VALUE ...] ["scenario=case2&algo=apf"] [tool options]
// The page's options (its URL parameters as --NAME, from app::optionsHelp's table) and the tool's
// own (toolFlags below); --help lists both.
// Headless: SDL_VIDEODRIVER=offscreen fieldstar-demo --until-finished --screenshot out.png
#include "app.hpp"
#include "host.hpp"
#include "permalink.hpp"

#include <stb_image_write.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

namespace {

/// The tool's own options (the rest are the page's, fieldstar::app::optionsHelp).
struct ToolOptions {
  fieldstar::app::HostOptions host;
  long frames = -1;
  bool untilFinished = false, printState = false, perf = false;
  std::string screenshot, permalink;
  std::vector<std::string> demoArgs;  ///< everything else, for parseArguments
};

/// One tool option: its flag, its value ("" = none), what it does and how it is taken.
struct ToolFlag {
  std::string_view flag;
  std::string_view value;
  std::string_view help;
  bool (*take)(ToolOptions& t, const std::string& value);  ///< false: a bad value
};

const std::vector<ToolFlag>& toolFlags() {
  static const std::vector<ToolFlag> flags = {
      {"--size", "WxH", "window size (default 1280x800)",
       [](ToolOptions& t, const std::string& v) {
         return std::sscanf(v.c_str(), "%dx%d", &t.host.width, &t.host.height) == 2 && t.host.width >= 64 && t.host.height >= 64;
       }},
      {"--gles", "", "prefer an OpenGL ES 3.0 context",
       [](ToolOptions& t, const std::string&) { return t.host.preferGles = true; }},
      {"--gl", "", "prefer an OpenGL 3.3 core context",
       [](ToolOptions& t, const std::string&) { return !(t.host.preferGles = false); }},
      {"--frames", "N", "quit after N frames",
       [](ToolOptions& t, const std::string& v) { return (t.frames = std::strtol(v.c_str(), nullptr, 10)), true; }},
      {"--until-finished", "", "quit once the run (and the simulation, when on) has finished (and 5 more frames)",
       [](ToolOptions& t, const std::string&) { return t.untilFinished = true; }},
      {"--screenshot", "FILE", "write the last frame as PNG",
       [](ToolOptions& t, const std::string& v) { return (t.screenshot = v), true; }},
      {"--permalink", "URL", "open a page's permalink (its #s=...: map edits, start, goal, parameters)",
       [](ToolOptions& t, const std::string& v) {
         const std::size_t hash = v.find('#');
         t.permalink = hash == std::string::npos ? v : v.substr(hash);
         return true;
       }},
      {"--state", "", "print the state JSON (as the JS API's state()) at the end",
       [](ToolOptions& t, const std::string&) { return t.printState = true; }},
      {"--perf", "", "print frame-time figures at the end (with bench=1 / --bench 1 the heat map is rebuilt every frame)",
       [](ToolOptions& t, const std::string&) { return t.perf = true; }},
  };
  return flags;
}

void usage() {
  std::string text =
      "fieldstar-demo: the fieldstar browser demo on the desktop (SDL2 + Dear ImGui + OpenGL)\n"
      "\n"
      "demo options (the same names as the page's URL parameters):\n" +
      fieldstar::app::optionsHelp("--") +
      "  \"k=v&k=v\"                 a URL query string\n"
      "tool options:\n";
  for (const ToolFlag& f : toolFlags()) {
    std::string line = "  " + std::string(f.flag) + (f.value.empty() ? "" : " ") + std::string(f.value);
    line.resize(std::max<std::size_t>(line.size() + 1, 28), ' ');
    text += line + std::string(f.help) + "\n";
  }
  text +=
      "  --help                    this text\n"
      "keys: space play/pause, right step, R reset, F fit, C compare, 0-3 field layer, A arrows,\n"
      "      H/P/E pan/paint/erase; mouse: drag start/goal, wheel zoom, right-drag pan";
  std::puts(text.c_str());
}

/// Reads the command line; exits on --help (0) and on a bad or missing tool value (2).
ToolOptions parseCommandLine(int argc, char** argv) {
  ToolOptions t;
  t.host.title = "fieldstar demo";
  const char* driver = std::getenv("SDL_VIDEODRIVER");
  t.host.preferGles = driver != nullptr && std::strcmp(driver, "offscreen") == 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage();
      std::exit(0);
    }
    const auto& flags = toolFlags();
    const auto f = std::find_if(flags.begin(), flags.end(), [&](const ToolFlag& tf) { return tf.flag == a; });
    if (f == flags.end()) {
      t.demoArgs.push_back(a);
      continue;
    }
    if (!f->value.empty() && i + 1 >= argc) {
      std::fprintf(stderr, "fieldstar-demo: %s needs a value\n", a.c_str());
      std::exit(2);
    }
    const std::string v = f->value.empty() ? std::string() : argv[++i];
    if (!f->take(t, v)) {
      std::fprintf(stderr, "fieldstar-demo: %s %s is not %s\n", a.c_str(), v.c_str(), std::string(f->value).c_str());
      std::exit(2);
    }
  }
  return t;
}

/// The page's options from the command line and the permalink, with their notices printed.
fieldstar::app::AppOptions demoOptions(const ToolOptions& t) {
  fieldstar::app::AppOptions options = fieldstar::app::parseArguments(t.demoArgs);
  if (!t.permalink.empty()) {
    options = fieldstar::app::applyPermalink(std::move(options), t.permalink);
    if (t.permalink.rfind("#s=", 0) != 0 && t.permalink.rfind("s=", 0) != 0)
      options.notices.push_back("--permalink " + t.permalink.substr(0, 40) + " has no #s=..., ignored");
  }
  for (const std::string& n : options.notices) std::fprintf(stderr, "fieldstar-demo: notice: %s\n", n.c_str());
  return options;
}

/// Frame-time sums over the frames after the first few [ms].
struct FrameTimes {
  double sum = 0.0, worst = 0.0, cpu = 0.0, texUi = 0.0, render = 0.0, field = 0.0, upload = 0.0, ui = 0.0;
  long counted = 0;
  void add(const fieldstar::app::App::Perf& p, bool fieldEveryFrame) {
    sum += p.frameMs;
    worst = std::max(worst, p.frameMs);
    cpu += p.cpuMs;
    texUi += p.textureMs + p.uiMs;
    render += p.renderMs;
    if (fieldEveryFrame) field += p.fieldMs;  // rebuilt every frame only with bench=1
    upload += p.uploadMs;
    ui += p.uiMs;
    ++counted;
  }
  void print(const fieldstar::app::App& app) const {
    const double k = counted > 0 ? 1.0 / double(counted) : 0.0;
    std::printf(
        "frames %ld on a %d x %d map: frame %.3f ms mean (%.3f worst); texture + UI %.3f ms "
        "(heat map %.3f, upload %.3f, UI %.3f), CPU %.3f ms, GL submission %.3f ms (means)\n",
        counted, app.world().grid().width(), app.world().grid().height(), sum * k, worst, texUi * k, field * k, upload * k,
        ui * k, cpu * k, render * k);
  }
};

/// Runs frames until the app quits, --frames are done or, with --until-finished, 5 frames after the end.
FrameTimes runFrames(fieldstar::app::App& app, const ToolOptions& t, bool fieldEveryFrame) {
  FrameTimes times;
  long n = 0, after = -1;
  const long cap = t.frames >= 0 ? t.frames : (t.untilFinished ? 200000 : -1);
  while (!app.quitRequested() && (cap < 0 || n < cap)) {
    const bool last = (t.frames >= 0 && n + 1 == t.frames) || after == 1;
    if (last && !t.screenshot.empty()) app.requestCapture();
    app.frame();
    ++n;
    if (n > 3) times.add(app.perf(), fieldEveryFrame);  // the first frames build fonts, shaders and textures
    if (t.untilFinished && after < 0 && app.finished() && app.simulation().finished()) after = 6;
    if (after > 0 && --after == 0) break;
  }
  return times;
}

bool writeScreenshot(const fieldstar::app::App& app, const std::string& file) {
  const auto& c = app.capture();
  if (c.rgba.empty() || stbi_write_png(file.c_str(), c.width, c.height, 4, c.rgba.data(), c.width * 4) == 0) {
    std::fprintf(stderr, "fieldstar-demo: could not write %s\n", file.c_str());
    return false;
  }
  std::fprintf(stderr, "fieldstar-demo: wrote %s (%dx%d)\n", file.c_str(), c.width, c.height);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const ToolOptions tool = parseCommandLine(argc, argv);
  const fieldstar::app::AppOptions options = demoOptions(tool);
  try {
    fieldstar::app::GuiHost gui(tool.host);
    fieldstar::app::App app(gui.window(), options);
    if (tool.perf) std::fprintf(stderr, "GL: %s\n", gui.glInfo().c_str());
    const FrameTimes times = runFrames(app, tool, options.bench);
    if (!tool.screenshot.empty() && !writeScreenshot(app, tool.screenshot)) return 1;
    if (tool.perf) times.print(app);
    if (tool.printState) std::printf("%s\n", app.stateJson().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fieldstar-demo: %s\n", e.what());
    return 1;
  }
  return 0;
}
