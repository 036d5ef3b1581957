// fieldstar UI tests: layout on small screens, and the boxes over the map.
#include "ui_harness.hpp"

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
    Harness h("scenario=moving_crowd&speed=20");
    h.key(SDLK_f);
    // Every frame from the plan to the simulation's end (it starts once the plan is there; at
    // speed=max the harness's frames would run it in one): a box's glitch lasts a frame.
    int driving = 0;
    for (int i = 0; i < 3000; ++i) {
      h.frames(1);
      const nlohmann::json s = h.state();
      if (s["simulation"]["active"] != true) continue;
      ++driving;
      CHECK(s["layout"]["keep_clear"].size() == 3);  // start, goal, robot
      checkLayout(s);
      if (s["simulation"]["finished"] == true) break;
    }
    CHECK(driving > 10);  // about 100 frames at this speed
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
