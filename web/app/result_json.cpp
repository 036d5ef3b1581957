// fieldstar demo: results as JSON.
#include "result_json.hpp"

#include <cmath>
#include <string>

namespace fieldstar::app {

using nlohmann::json;

namespace {
double round4(double v) { return std::isfinite(v) ? std::round(v * 1e4) / 1e4 : 0.0; }
json point(const Vec2& p) { return json::array({round4(p.x()), round4(p.y())}); }
}  // namespace

std::string_view segmentAlgoName(Algorithm a) {
  switch (a) {
    case Algorithm::AStar:
    case Algorithm::ModifiedAStar:
    case Algorithm::ThetaStar:
    case Algorithm::Jps: return "astar";
    default: return "apf";
  }
}

std::string_view algorithmLabel(Algorithm a) {
  switch (a) {
    case Algorithm::AStar: return "A*";
    case Algorithm::ThetaStar: return "Theta*";
    case Algorithm::Jps: return "JPS";
    case Algorithm::Apf: return "APF";
    case Algorithm::ModifiedApf: return "modified APF";
    case Algorithm::ModifiedAStar: return "modified A*";
    case Algorithm::Hybrid: return "hybrid";
  }
  return "?";
}

std::string eventLabel(const Event& e) {
  switch (e.type) {
    case EventType::HandoffToAStar: return e.value > 0.5 ? "handoff APF -> A* (all the way)" : "handoff APF -> A*";
    case EventType::HandoffToApf: return "handoff A* -> APF";
    case EventType::LocalMinimum: return "local minimum";
    case EventType::BorderPoint: return "border point";
    case EventType::BorderRejected: return "border rejected";
    case EventType::RepulsiveGainChanged: return "repulsive gain";
    case EventType::SegmentJoined: return std::string("segment (") + std::string(segmentAlgoName(e.algorithm)) + ")";
    case EventType::Oscillation: return "oscillation";
    case EventType::Finished: return "finished";
    default: return std::string(eventName(e.type));
  }
}

json eventJson(const Event& e) {
  json j = {{"type", std::string(eventName(e.type))},
            {"at", point(e.at)},
            {"iteration", e.iteration},
            {"planner", std::string(algorithmName(e.algorithm))}};
  switch (e.type) {
    case EventType::HandoffToAStar:
      j["from"] = "apf";
      j["to"] = "astar";
      j["all_the_way"] = e.value > 0.5;
      break;
    case EventType::HandoffToApf:
      j["from"] = "astar";
      j["to"] = "apf";
      break;
    case EventType::LocalMinimum: j["ratio"] = round4(e.value); break;
    case EventType::Oscillation: j["angle"] = round4(e.value); break;
    case EventType::BorderPoint:
      j["route_index"] = int(e.value);
      j["minimum"] = point(e.to);
      break;
    case EventType::BorderRejected:
      j["route_index"] = int(e.value);
      j["probe_end"] = point(e.to);
      break;
    case EventType::RepulsiveGainChanged: j["gain"] = round4(e.value); break;
    case EventType::SegmentJoined:
      j["algo"] = std::string(segmentAlgoName(e.algorithm));
      j["first"] = int(e.value);
      break;
    case EventType::Finished: j["status"] = std::string(statusName(Status(int(e.value)))); break;
    default: break;
  }
  return j;
}

json resultJson(const PlanResult& r, bool withPath, bool withEvents) {
  json j = {{"algo", std::string(algorithmName(r.algorithm))},
            {"status", std::string(statusName(r.status))},
            {"length", round4(r.length)},
            {"raw_length", round4(r.rawLength)},
            {"time_ms", round4(r.elapsedMs)},
            {"expansions", r.expansions},
            {"iterations", r.iterations},
            {"local_minima", r.localMinimumCount()},
            {"message", r.message}};
  if (withPath) {
    json path = json::array();
    for (const Vec2& p : r.path) path.push_back(point(p));
    j["path"] = std::move(path);
  }
  json segments = json::array();
  for (const Segment& s : r.segments)
    segments.push_back({{"algo", std::string(segmentAlgoName(s.algorithm))},
                        {"planner", std::string(algorithmName(s.algorithm))},
                        {"first", s.first},
                        {"last", s.last}});
  j["segments"] = std::move(segments);
  if (withEvents) {
    json events = json::array();
    for (const Event& e : r.events) events.push_back(eventJson(e));
    j["events"] = std::move(events);
  }
  return j;
}

}  // namespace fieldstar::app
