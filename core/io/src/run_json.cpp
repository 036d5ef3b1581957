// fieldstar::io: a run as JSON (see run_json.hpp for the fields).
#include "fieldstar/io/run_json.hpp"

#include "fieldstar/clearance.hpp"

#include <cmath>
#include <optional>

namespace fieldstar::io {

namespace {
constexpr int kPointDecimals = 4;  // path points: 0.1 milli-cell is plenty
constexpr int kTimeDecimals = 6;   // times in ms: 1 ns
constexpr int kValueDecimals = 4;  // the readable copies of event values (ratio, angle, gain)

std::string text(std::string_view s) { return std::string(s); }

/// A rounded number, or null for an infinity (no disc at all: no clearance to one).
Json finiteOrNull(double v, int decimals) { return std::isfinite(v) ? Json(roundTo(v, decimals)) : Json(nullptr); }

/// The readable copy of an event's value, as its kind reads.
Json readableValue(const Event& e, EventValue kind) {
  switch (kind) {
    case EventValue::Measure: return roundTo(e.value, kValueDecimals);
    case EventValue::Count: return e.index();
    case EventValue::Flag: return e.allTheWay();
    case EventValue::Status: return text(statusName(e.status()));
    case EventValue::ReplanReason: return text(replanReasonName(e.replanReason()));
    case EventValue::None: break;
  }
  return nullptr;
}

/// A handoff's ends under names of their own ("apf", "astar").
struct HandoffEnds {
  const char* from;
  const char* to;
};
std::optional<HandoffEnds> handoffEnds(EventType t) {
  if (t == EventType::HandoffToAStar) return HandoffEnds{"apf", "astar"};
  if (t == EventType::HandoffToApf) return HandoffEnds{"astar", "apf"};
  return std::nullopt;
}

/// The result's fields; with `info`, field_ms after time_ms and the run's context at the end.
Json build(const PlanResult& r, const RunInfo* info, const RunJsonOptions& options) {
  Json j;
  j["algo"] = text(algorithmName(info != nullptr ? info->algorithm : r.algorithm));
  j["status"] = text(statusName(r.status));
  j["length"] = r.length;
  j["raw_length"] = r.rawLength;
  j["cost"] = r.cost;
  if (info != nullptr && info->grid != nullptr)
    j["clearance"] = r.path.empty()
                         ? Json(nullptr)
                         : Json(roundTo(pathClearance(*info->grid, r.path, kReportedClearanceLimit), kPointDecimals + 2));
  j["time_ms"] = roundTo(r.elapsedMs, kTimeDecimals);
  if (info != nullptr) j["field_ms"] = roundTo(info->fieldMs, kTimeDecimals);
  j["expansions"] = r.expansions;
  if (options.path) {
    Json path = Json::array();
    for (const Vec2& p : r.path) path.push_back(pointJson(p));
    j["path"] = std::move(path);
  }
  Json segments = Json::array();
  for (const Segment& s : r.segments) segments.push_back(segmentJson(s));
  j["segments"] = std::move(segments);
  if (options.events) {
    Json events = Json::array();
    for (const Event& e : r.events)
      if (!isHighVolume(e.type)) events.push_back(eventJson(e));
    j["events"] = std::move(events);
  }
  j["iterations"] = r.iterations;
  j["local_minima"] = r.localMinimumCount();
  j["message"] = r.message;
  if (info == nullptr) return j;
  if (!info->scenario.empty()) j["scenario"] = info->scenario;
  if (!info->map.empty()) j["map"] = info->map;
  j["size"] = Json::array({info->width, info->height});
  j["start"] = cellJson(info->start);
  j["goal"] = cellJson(info->goal);
  j["mode"] = text(fusionModeName(info->config.fusion.mode));
  j["connectivity"] = info->config.astar.connectivity;
  j["heuristic"] = text(heuristicName(info->config.astar.heuristic));
  j["radius"] = info->config.footprint.radius;
  j["version"] = kRunJsonVersion;
  return j;
}
}  // namespace

double roundTo(double v, int decimals) {
  if (!std::isfinite(v)) return v;
  const double scale = std::pow(10.0, decimals);   // exact for the small powers used here
  const double r = std::round(v * scale) / scale;  // division: the nearest double to the decimal
  return std::isfinite(r) ? r : v;
}

Json pointJson(const Vec2& p) { return Json::array({roundTo(p.x(), kPointDecimals), roundTo(p.y(), kPointDecimals)}); }

Json cellJson(Cell c) { return Json::array({c.x, c.y}); }

Json eventJson(const Event& e) {
  const EventInfo& info = eventInfo(e.type);
  const auto handoff = handoffEnds(e.type);
  Json j;
  j["type"] = text(info.name);
  j["at"] = pointJson(e.at);
  j["iteration"] = e.iteration;
  j["value"] = e.value;
  j["algo"] = text(algorithmName(e.algorithm));
  if (handoff) j["direction"] = std::string("to_") + handoff->to;
  // A status is a field of its own, not a copy: it comes with the fields above, before the copies.
  if (info.valueKind == EventValue::Status) j[std::string(info.valueKey)] = readableValue(e, info.valueKind);
  if (info.toIsOtherEnd) j["to"] = pointJson(e.to);
  // Readable copies of `value` and `to` under names of their own (the table's keys).
  j["planner"] = text(algorithmName(e.algorithm));
  if (handoff) {
    j["from"] = handoff->from;
    j["handoff_to"] = handoff->to;
  }
  if (e.type == EventType::SegmentJoined) j["segment"] = text(segmentName(e.algorithm));
  if (!info.valueKey.empty() && info.valueKind != EventValue::Status)
    j[std::string(info.valueKey)] = readableValue(e, info.valueKind);
  if (!info.toKey.empty()) j[std::string(info.toKey)] = pointJson(e.to);
  return j;
}

Json segmentJson(const Segment& s) {
  Json j;
  j["algo"] = text(segmentName(s.algorithm));
  j["first"] = s.first;
  j["last"] = s.last;
  j["planner"] = text(algorithmName(s.algorithm));
  return j;
}

Json simulationJson(const RunInfo& info, const Simulation& sim, const RunJsonOptions& options) {
  Json j;
  j["algo"] = text(algorithmName(sim.algorithm()));
  j["status"] = text(simulationStatusName(sim.status()));
  j["time"] = roundTo(sim.time(), kTimeDecimals);
  if (options.path) {
    Json trajectory = Json::array();
    for (const TrajectoryPoint& p : sim.trajectory())
      trajectory.push_back(
          Json::array({roundTo(p.t, kTimeDecimals), roundTo(p.p.x(), kPointDecimals), roundTo(p.p.y(), kPointDecimals)}));
    j["trajectory"] = std::move(trajectory);
  }
  j["replans"] = sim.replans();
  j["plans"] = sim.plans();
  j["min_clearance"] = roundTo(sim.minClearance(), kPointDecimals);
  j["min_disc_clearance"] = finiteOrNull(sim.minDiscClearance(), kPointDecimals);
  j["min_static_clearance"] = finiteOrNull(sim.minStaticClearance(), kPointDecimals);
  j["time_below_margin"] = roundTo(sim.timeBelowMargin(), kPointDecimals);
  j["length"] = sim.length();
  const PlanCost& first = sim.firstPlanCost();
  const PlanCost& again = sim.replanCost();
  const double replans = again.plans > 0 ? double(again.plans) : 1.0;
  j["plan_ms"] = roundTo(first.ms, kTimeDecimals);
  j["plan_expansions"] = first.expansions;
  j["replan_ms"] = roundTo(again.ms / replans, kTimeDecimals);  // per replan
  j["replan_expansions"] = roundTo(double(again.expansions) / replans, 1);
  j["incremental_replans"] = again.repaired;
  if (options.events) {
    Json events = Json::array();
    for (const SimulationEvent& e : sim.events()) {
      Json ej = eventJson(e.event);
      ej["time"] = roundTo(e.time, kTimeDecimals);
      events.push_back(std::move(ej));
    }
    j["events"] = std::move(events);
  }
  j["message"] = sim.message();
  j["robot"] = Json{{"radius", sim.robot().radius}, {"speed", sim.robot().speed}};
  j["dt"] = sim.params().dt;
  j["max_time"] = sim.params().maxTime;
  j["moving"] = sim.moving().size();
  j["predict"] = text(predictionName(sim.prediction().mode));
  j["prediction_horizon"] = sim.prediction().horizon;
  j["safety_margin"] = sim.prediction().safetyMargin;
  if (!info.scenario.empty()) j["scenario"] = info.scenario;
  if (!info.map.empty()) j["map"] = info.map;
  j["size"] = Json::array({info.width, info.height});
  j["start"] = cellJson(info.start);
  j["goal"] = cellJson(info.goal);
  j["mode"] = text(fusionModeName(info.config.fusion.mode));
  j["connectivity"] = info.config.astar.connectivity;
  j["heuristic"] = text(heuristicName(info.config.astar.heuristic));
  j["version"] = kRunJsonVersion;
  return j;
}

Json resultJson(const PlanResult& result, const RunJsonOptions& options) { return build(result, nullptr, options); }

Json planJson(const RunInfo& info, const PlanResult& result, const RunJsonOptions& options) {
  return build(result, &info, options);
}

}  // namespace fieldstar::io
