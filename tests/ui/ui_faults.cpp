// fieldstar UI tests: faults: the GL context lost, a device reset, a long session.
#include "ui_harness.hpp"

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

TEST_CASE("a long session: 1,500 plans, 200 replays and 10,000 simulation ticks keep heap_in_use within 4 MB", "[ui][soak]") {
  Harness h("scenario=utrap&algo=hybrid&speed=max");
  SoakCounts warmUp, n;
  soakRound(h, warmUp);  // caches, the font atlas, the allocator's first chunks
  const auto heap0 = h.state()["memory"]["heap_in_use"].get<std::uint64_t>();
  for (int round = 0; round < kSoakRounds; ++round) soakRound(h, n);
  const auto heap1 = h.state()["memory"]["heap_in_use"].get<std::uint64_t>();
  const double growthMB = (double(heap1) - double(heap0)) / (1024.0 * 1024.0);
  std::printf(
      "long session: %d plans (%d refused), %d replays, %ld simulation ticks: heap_in_use %.2f MB -> %.2f MB "
      "(%+.3f MB after the warm-up round)\n",
      n.plans, n.errors, n.replays, n.ticks, double(heap0) / 1048576.0, double(heap1) / 1048576.0, growthMB);
  CHECK(n.plans == 1500);
  CHECK(n.errors == 4 * n.plans / int(std::size(kSoakPlans)));  // the four bad requests, and only those
  CHECK(n.replays == 200);
  CHECK(n.ticks >= 10000);
  CHECK(heap0 > 0);
  CHECK(growthMB <= 4.0);
}
