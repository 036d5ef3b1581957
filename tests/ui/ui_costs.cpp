// fieldstar UI tests: terrain costs: the cost brush, the cost layer, undo, permalinks, load({costs}).
#include "ui_harness.hpp"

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
  CHECK(largestCostAlong(before.path, costs) == 15.0);    // the band lies across the old route
  REQUIRE(h.runToEnd());
  const fieldstar::PlanResult after = h.app().result();
  REQUIRE(after.status == fieldstar::Status::Reached);
  // Around the band: cheaper than the old route through it, and the new route stays on cost 1.
  const double straightThrough = fieldstar::pathCost(before.path, &costs);
  INFO("before: length " << before.length << "; through the band: cost " << straightThrough << "; after: length " << after.length
                         << ", cost " << after.cost);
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
      "#s=AVNzY2VuYXJpbz1jYXNlMSZhbGdvPWFzdGFyJnN0YXJ0PTYwLDMwMCZnb2FsPTM5MCw2MCZsYXllcnM9dG90YWwscGF0aCZjb25uZWN0aXZpdHk9NAHMA-"
      "gCA_joAgPlpAc");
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
  CHECK_THROWS_WITH(fieldstar::app::decodePermalink(link(std::string(1, '\x07'))),
                    Catch::Contains("extra bytes (7 starts no known section)"));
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

TEST_CASE("painted costs plan as `fieldstar plan --costs` plans with the same cost map, field by field",
          "[ui][api][cli][costs]") {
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
  const nlohmann::json regions =
      nlohmann::json::parse(R"([{"rect": [200, 0, 230, 359], "cost": 3}, {"rect": [60, 250, 120, 330], "cost": 2.5}])");
  const auto loaded =
      nlohmann::json::parse(h.app().loadJson(nlohmann::json{{"algo", "astar"}, {"costs", regions}, {"speed", "max"}}.dump()));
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
