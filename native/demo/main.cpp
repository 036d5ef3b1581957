// fieldstar-demo: the desktop build of the browser demo (same App, SDL2 + OpenGL 3 / GLES 3).
//
//   fieldstar-demo [--scenario case2] [--algo hybrid] [--mode robust|paper] [--speed N|max]
//                  [--ui full|minimal] [--layers total,arrows,...] [--autoplay 0|1] [--compare 1]
//                  [--start X,Y] [--goal X,Y] [--repulsive-gain 1000 ...: any planner parameter]
//                  ["scenario=case2&algo=apf"]              the page's URL parameters work too
//                  [--permalink URL]                         a page's permalink (#s=...; "Copy link")
//   tool options:  --size WxH  --gles | --gl  --frames N  --until-finished
//                  --screenshot FILE.png  --state  --perf  --help
// Headless: SDL_VIDEODRIVER=offscreen fieldstar-demo --until-finished --screenshot out.png
#include "algorithms.hpp"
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
#include <vector>

namespace {

void usage() {
  std::puts(
      "fieldstar-demo: the fieldstar browser demo on the desktop (SDL2 + Dear ImGui + OpenGL)\n"
      "\n"
      "demo options (the same names as the page's URL parameters):\n"
      "  --scenario NAME      case1, case2, ... or map:NAME for a bundled Moving AI map");
  std::string algos;
  for (const fieldstar::app::AlgorithmEntry& a : fieldstar::app::algorithmEntries()) algos += (algos.empty() ? "" : ", ") + a.id;
  std::printf("  --algo NAME          %s\n", algos.c_str());
  std::puts(
      "  --mode robust|paper  fusion manager mode\n"
      "  --speed N|max        APF steps per frame (A*: 50x as many expansions), or max\n"
      "  --autoplay 0|1  --ui full|minimal  --layers total,arrows,search,path,markers,legend\n"
      "  --compare 1          run every algorithm and show the comparison table\n"
      "  --start X,Y --goal X,Y   the query's cells\n"
      "  --NAME VALUE         any planner parameter by its CLI flag name (fieldstar plan --help)\n"
      "  \"k=v&k=v\"            a URL query string\n"
      "tool options:\n"
      "  --size WxH           window size (default 1280x800)\n"
      "  --gles / --gl        prefer an OpenGL ES 3.0 / OpenGL 3.3 core context\n"
      "  --frames N           quit after N frames\n"
      "  --until-finished     quit once the run (and the simulation, when on) has finished (and 5 more frames)\n"
      "  --screenshot FILE    write the last frame as PNG\n"
      "  --permalink URL      open a page's permalink (its #s=...: map edits, start, goal, parameters)\n"
      "  --state              print the state JSON (as the JS API's state()) at the end\n"
      "  --perf               print frame-time figures at the end (with bench=1 / --bench 1 the heat\n"
      "                       map is rebuilt every frame)\n"
      "keys: space play/pause, right step, R reset, F fit, C compare, 0-3 field layer, A arrows,\n"
      "      H/P/E pan/paint/erase; mouse: drag start/goal, wheel zoom, right-drag pan");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> demoArgs;
  fieldstar::app::HostOptions host;
  host.title = "fieldstar demo";
  const char* driver = std::getenv("SDL_VIDEODRIVER");
  host.preferGles = driver != nullptr && std::strcmp(driver, "offscreen") == 0;
  long frames = -1;
  bool untilFinished = false, printState = false, bench = false;
  std::string screenshot, permalink;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "fieldstar-demo: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      usage();
      return 0;
    } else if (a == "--size") {
      const std::string v = value();
      if (std::sscanf(v.c_str(), "%dx%d", &host.width, &host.height) != 2 || host.width < 64 || host.height < 64) {
        std::fprintf(stderr, "fieldstar-demo: --size %s is not WxH\n", v.c_str());
        return 2;
      }
    } else if (a == "--gles") {
      host.preferGles = true;
    } else if (a == "--gl") {
      host.preferGles = false;
    } else if (a == "--frames") {
      frames = std::strtol(value().c_str(), nullptr, 10);
    } else if (a == "--until-finished") {
      untilFinished = true;
    } else if (a == "--screenshot") {
      screenshot = value();
    } else if (a == "--state") {
      printState = true;
    } else if (a == "--permalink") {
      const std::string v = value();
      const std::size_t hash = v.find('#');
      permalink = hash == std::string::npos ? v : v.substr(hash);
    } else if (a == "--perf") {
      bench = true;
    } else {
      demoArgs.push_back(a);
    }
  }
  fieldstar::app::AppOptions options = fieldstar::app::parseArguments(demoArgs);
  if (!permalink.empty()) {
    options = fieldstar::app::applyPermalink(std::move(options), permalink);
    if (permalink.rfind("#s=", 0) != 0 && permalink.rfind("s=", 0) != 0)
      options.notices.push_back("--permalink " + permalink.substr(0, 40) + " has no #s=..., ignored");
  }
  for (const std::string& n : options.notices) std::fprintf(stderr, "fieldstar-demo: notice: %s\n", n.c_str());
  try {
    fieldstar::app::GuiHost gui(host);
    fieldstar::app::App app(gui.window(), options);
    if (bench) std::fprintf(stderr, "GL: %s\n", gui.glInfo().c_str());
    long n = 0, after = -1;
    double sum = 0.0, worst = 0.0, cpu = 0.0, texUi = 0.0, render = 0.0, field = 0.0, upload = 0.0, ui = 0.0;
    long counted = 0;
    const long cap = frames >= 0 ? frames : (untilFinished ? 200000 : -1);
    while (!app.quitRequested() && (cap < 0 || n < cap)) {
      const bool last = (frames >= 0 && n + 1 == frames) || after == 1;
      if (last && !screenshot.empty()) app.requestCapture();
      app.frame();
      ++n;
      if (n > 3) {  // the first frames build fonts, shaders and textures
        const auto& p = app.perf();
        sum += p.frameMs;
        worst = std::max(worst, p.frameMs);
        cpu += p.cpuMs;
        texUi += p.textureMs + p.uiMs;
        render += p.renderMs;
        if (options.bench) field += p.fieldMs;  // rebuilt every frame only with bench=1
        upload += p.uploadMs;
        ui += p.uiMs;
        ++counted;
      }
      if (untilFinished && after < 0 && app.finished() && app.simulation().finished()) after = 6;
      if (after > 0 && --after == 0) break;
    }
    if (!screenshot.empty()) {
      const auto& c = app.capture();
      if (c.rgba.empty() || stbi_write_png(screenshot.c_str(), c.width, c.height, 4, c.rgba.data(), c.width * 4) == 0) {
        std::fprintf(stderr, "fieldstar-demo: could not write %s\n", screenshot.c_str());
        return 1;
      }
      std::fprintf(stderr, "fieldstar-demo: wrote %s (%dx%d)\n", screenshot.c_str(), c.width, c.height);
    }
    if (bench) {
      const double k = counted > 0 ? 1.0 / double(counted) : 0.0;
      std::printf("frames %ld on a %d x %d map: frame %.3f ms mean (%.3f worst); texture + UI %.3f ms "
                  "(heat map %.3f, upload %.3f, UI %.3f), CPU %.3f ms, GL submission %.3f ms (means)\n",
                  counted, app.world().grid().width(), app.world().grid().height(), sum * k, worst, texUi * k,
                  field * k, upload * k, ui * k, cpu * k, render * k);
    }
    if (printState) std::printf("%s\n", app.stateJson().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fieldstar-demo: %s\n", e.what());
    return 1;
  }
  return 0;
}
