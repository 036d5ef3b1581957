// fieldstar UI tests: a run played to the end, map edits and a dragged goal re-planning, the framebuffer's colours.
#include "ui_harness.hpp"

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
