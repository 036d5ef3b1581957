// fieldstar demo: the JS API (window.fieldstarReady -> {plan, state, load}; natively the same JSON).
// A run is written by fieldstar::io::planJson, the CLI's serialiser, so plan() and
// `fieldstar plan --format json` give the same fields for the same query.
#include "app.hpp"
#include "memory_use.hpp"
#include "permalink.hpp"
#include "timing.hpp"

#include "fieldstar/io/run_json.hpp"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

namespace fieldstar::app {

using io::Json;

namespace {
/// plan()'s work between two looks at the clock [expansions or APF steps]: about a millisecond.
constexpr std::int64_t kPlanStepBudget = 1 << 14;

/// A run as the CLI writes it, plus the page's "map": {width, height} (the CLI's "map" is the
/// --map file, which the page never has).
Json runJson(const Scene& scene, const World& world, Algorithm algorithm, const PlanResult& r,
             const io::RunJsonOptions& options = {}) {
  io::RunInfo info = runInfoOf(scene, algorithm);
  info.fieldMs = world.fieldBuildMs();
  info.grid = &world.grid();
  Json j = io::planJson(info, r, options);
  j["map"] = {{"width", info.width}, {"height", info.height}};
  return j;
}

/// Cells whose terrain cost is above 1 (walls not counted).
std::size_t costedCells(const CostMap& costs) {
  std::size_t n = 0;
  for (const std::uint16_t raw : costs.rawCells()) n += raw > CostMap::kScale ? 1 : 0;
  return n;
}

/// {"error": message}: one line of valid UTF-8 whatever the exception says (a reader may quote
/// the bytes it refused; JSON cannot carry invalid UTF-8, and writing it would throw).
std::string errorJson(const std::exception& e) { return Json{{"error", messageLine(e.what())}}.dump(); }

Json rectJson(const Rect& r) { return Json::array({r.x0, r.y0, r.x1, r.y1}); }
}  // namespace

Json App::layoutJson() const {
  Json overlays = Json::object();
  for (const auto& [name, rect] : overlays_.drawnThisFrame()) overlays[name] = rectJson(rect);
  Json keepClear = Json::array();
  for (const Rect& r : overlays_.keptClear()) keepClear.push_back(rectJson(r));
  return {{"mode", layoutModeName(layout_.mode)}, {"sheet", sheetName(layout_.sheet)}, {"display", rectJson(layout_.display)},
          {"map", rectJson(layout_.map)},         {"panel", rectJson(layout_.panel)},  {"timeline", rectJson(layout_.timeline)},
          {"bar", rectJson(layout_.bar)},         {"overlays", std::move(overlays)},   {"keep_clear", std::move(keepClear)},
          {"covered", overlays_.covered()}};
}

std::string App::stateJson() const {
  const Scene& scene = session_.scene();
  const World& world = session_.world();
  const PlanResult& r = session_.result();
  Json j;
  j["version"] = FIELDSTAR_VERSION;
  j["finished"] = session_.finished();
  j["playing"] = session_.playing();
  j["scenario"] = scene.id;
  j["description"] = scene.description;
  j["algo"] = std::string(algorithmName(session_.algorithm()));
  j["algo_id"] = session_.algorithmId();
  j["mode"] = std::string(fusionModeName(scene.config.fusion.mode));
  j["status"] = std::string(statusName(r.status));
  j["reached"] = r.status == Status::Reached;
  j["local_minima"] = r.localMinimumCount();
  Json run = runJson(scene, world, session_.algorithm(), r);
  // The figures next to the status, as the CLI's JSON writes them (cost: the line integral of the
  // planning costs along the path, cost x cells; equal to length without costs).
  j["length"] = run["length"];
  j["cost"] = run["cost"];
  if (session_.planner().hasPhases()) {
    j["phase"] = session_.phaseName();
    j["known_minima"] = session_.planner().knownMinima().size();
  }
  j["first_astar_ends_at"] = session_.firstAStarEnd();
  j["result"] = std::move(run);
  if (run_.speedMax()) j["speed"] = "max";
  else j["speed"] = run_.speed();
  j["ui"] = minimalUi_ ? "minimal" : "full";
  j["layers"] = layersToString(heatMap_.layers());
  j["notices"] = notices_.lines();
  j["map"] = {{"width", world.grid().width()},
              {"height", world.grid().height()},
              {"blocked", world.grid().blockedCount()},
              {"edits", session_.edits()},
              {"costed", scene.costs.empty() ? 0 : costedCells(scene.costs)},
              {"field_ms", world.fieldBuildMs()}};
  j["start"] = io::cellJson(scene.start);
  j["goal"] = io::cellJson(scene.goal);
  Json parameters = Json::object();  // every parameter as the URL and the CLI write it
  for (const ParameterInfo& p : parameterTable()) parameters[std::string(p.name)] = p.text(scene.config);
  j["parameters"] = std::move(parameters);
  j["searched_cells"] = heatMap_.image().searchedCount();
  // Screen (CSS px) = origin + (cell + 0.5) * scale; for scripts that point at the map.
  const View& v = map_.view();
  const Rect& area = map_.area();
  j["view"] = {{"scale", v.scale}, {"origin", {v.origin.x, v.origin.y}}, {"map_area", {area.x0, area.y0, area.x1, area.y1}}};
  j["frames"] = stats_.frames();
  j["paused"] = paused_;
  j["layout"] = layoutJson();
  j["perf"] = stats_.toJson(heatMap_.bench());
  j["compare"] = compare_.toJson();
  j["simulation"] = simulation_.toJson();
  j["last_copy"] = {{"kind", lastCopyKind_}, {"text", lastCopy_}};
  j["guide"] = {{"url", guideUrl_}, {"opened", lastLink_}};
  j["last_export"] = {{"kind", lastExport_}, {"count", exports_}};
  j["replay"] = replay_.toJson();
  j["steps"] = steps_.toJson();
  j["touch"] = touch_.toJson();
  // The GL context (lost: the page draws nothing until the browser restores it) and memory.
  j["graphics"] = {{"context_lost", graphics_.lost}, {"losses", graphics_.losses}, {"restores", graphics_.restores}};
  const MemoryUse memory = memoryUse();
  j["memory"] = {{"wasm_bytes", memory.wasmBytes ? Json(*memory.wasmBytes) : Json(nullptr)}, {"heap_in_use", memory.heapInUse}};
  Json items = Json::object();  // the controls as drawn in the last frame, for scripts that click them
  for (const std::string& name : items_.names())
    if (const Rect* rect = items_.find(name)) items[name] = {rect->x0, rect->y0, rect->x1, rect->y1};
  j["items"] = std::move(items);
  return j.dump();
}

std::string App::planJson(std::string_view optionsJson) const {
  try {
    const AppOptions o = parseOptionsJson(optionsJson);
    const Request req = resolveRequest(o, &session_.scene(), session_.algorithm());
    // Beside what the page holds (the run on screen, compare, replay), within its budget.
    const OccupancyGrid& g = req.scene.grid;
    requirePageMemory(estimateMemory(req.algorithm, g.width(), g.height(), req.scene.config, !req.scene.costs.empty()),
                      memoryHeldBytes(),
                      std::string(algorithmName(req.algorithm)) + " on a " + std::to_string(g.width()) + "x" +
                          std::to_string(g.height()) + " map");
    World world(req.scene.grid, req.scene.config.field);
    if (!req.scene.costs.empty()) world.setCosts(req.scene.costs);
    const auto planner = makePlanner(req.algorithm, world, req.scene.config);
    // Budgeted steps against a deadline: plan() runs on the page's main thread.
    const Clock::time_point deadline = Clock::now() + std::chrono::microseconds(std::int64_t(o.timeLimitMs * 1000.0));
    planner->reset(Query{centreOf(req.scene.start), centreOf(req.scene.goal)});
    while (!planner->finished()) {
      if (Clock::now() > deadline) {
        const PlanResult& partial = planner->result();
        char limit[32];
        std::snprintf(limit, sizeof limit, "%g", o.timeLimitMs);
        throw std::runtime_error("plan() stopped at time_limit_ms " + std::string(limit) + " (" +
                                 std::to_string(partial.expansions) + " expansions, " + std::to_string(partial.iterations) +
                                 " APF iterations so far); give a larger "
                                 "time_limit_ms or a smaller max-iterations");
      }
      planner->step(kPlanStepBudget);
    }
    const PlanResult& r = planner->result();
    return runJson(req.scene, world, req.algorithm, r, {o.path, o.events}).dump();
  } catch (const std::exception& e) {
    return errorJson(e);
  }
}

std::string App::loadJson(std::string_view optionsJson) {
  try {
    // Everything is checked before anything changes.
    const AppOptions o = parseOptionsJson(optionsJson);
    Request req = resolveRequest(o, &session_.scene(), session_.algorithm());
    const bool wasCompare = compare_.active();
    if (req.sceneChanged) session_.setScene(std::move(req.scene), req.algorithm);
    else if (o.has("costs"))
      session_.setQuery(req.scene.start, req.scene.goal, req.scene.config, req.algorithm, req.scene.grid, req.scene.costs);
    else session_.setQuery(req.scene.start, req.scene.goal, req.scene.config, req.algorithm);
    if (o.has("layers")) heatMap_.setLayers(o.layers);
    if (o.has("speed")) run_.setSpeed(o.speedMax ? run_.speed() : o.speed, o.speedMax);
    if (o.has("bench")) heatMap_.setBench(o.bench);
    if (o.has("ui")) minimalUi_ = o.minimalUi;
    if (o.has("simulate")) simulation_.setActive(o.simulate);
    simulation_.sync();
    session_.setPlaying(o.has("autoplay") ? o.autoplay : true);
    if (o.has("compare") ? o.compare : wasCompare) compare_.start();
    else compare_.stop();
    keepReplayAndCompareApart();
    return stateJson();
  } catch (const std::exception& e) {
    return errorJson(e);
  }
}

std::string App::resultJson() const {
  return runJson(session_.scene(), session_.world(), session_.algorithm(), session_.result()).dump();
}

std::string App::permalink() const {
  return pageUrl_ + (minimalUi_ ? "?ui=minimal" : "") + "#" +
         encodePermalink(session_.scene(), session_.algorithm(), heatMap_.layers());
}

std::string App::embedCode() const {
  const std::size_t slash = pageUrl_.rfind('/');
  const std::string folder = slash == std::string::npos ? "" : pageUrl_.substr(0, slash + 1);
  return "<script src=\"" + folder + "fieldstar-embed.js\"></script>\n<fieldstar-view src=\"" + permalink() +
         "\" style=\"display:block;width:100%;height:480px\"></fieldstar-view>";
}

}  // namespace fieldstar::app
