// fieldstar UI tests: the steps layer.
#include "ui_harness.hpp"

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
  for (int guard = 0; guard < 1000000 && !p->finished() && workOf(p->result()) < k; ++guard) p->step(k - workOf(p->result()));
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
