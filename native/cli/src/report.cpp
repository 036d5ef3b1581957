// fieldstar CLI: JSON and text reports of one run.
#include "report.hpp"

#include "common.hpp"

namespace fieldstar::cli {

namespace {
constexpr int kPointDecimals = 4;  // path points: 0.1 milli-cell is plenty
constexpr int kTimeDecimals = 6;    // times in ms: 1 ns

bool hasOtherEnd(EventType t) {
  return t == EventType::HandoffToAStar || t == EventType::HandoffToApf || t == EventType::BorderPoint ||
         t == EventType::BorderRejected;
}
}  // namespace

Json pointJson(const Vec2& p) { return Json::array({roundTo(p.x(), kPointDecimals), roundTo(p.y(), kPointDecimals)}); }

Json cellJson(Cell c) { return Json::array({c.x, c.y}); }

Json eventJson(const Event& e) {
  Json j;
  j["type"] = std::string(eventName(e.type));
  j["at"] = pointJson(e.at);
  j["iteration"] = e.iteration;
  j["value"] = e.value;
  j["algo"] = std::string(algorithmName(e.algorithm));
  if (e.type == EventType::HandoffToAStar) j["direction"] = "to_astar";
  if (e.type == EventType::HandoffToApf) j["direction"] = "to_apf";
  if (e.type == EventType::Finished) j["status"] = std::string(statusName(Status(int(e.value))));
  if (hasOtherEnd(e.type)) j["to"] = pointJson(e.to);
  return j;
}

Json segmentJson(const Segment& s) {
  Json j;
  j["algo"] = std::string(segmentName(s.algorithm));
  j["first"] = s.first;
  j["last"] = s.last;
  return j;
}

Json planJson(const RunInfo& info, const PlanResult& r) {
  Json j;
  j["algo"] = std::string(algorithmName(info.algorithm));
  j["status"] = std::string(statusName(r.status));
  j["length"] = r.length;
  j["raw_length"] = r.rawLength;
  j["time_ms"] = roundTo(r.elapsedMs, kTimeDecimals);
  j["field_ms"] = roundTo(info.fieldMs, kTimeDecimals);
  j["expansions"] = r.expansions;
  Json path = Json::array();
  for (const Vec2& p : r.path) path.push_back(pointJson(p));
  j["path"] = std::move(path);
  Json segments = Json::array();
  for (const Segment& s : r.segments) segments.push_back(segmentJson(s));
  j["segments"] = std::move(segments);
  Json events = Json::array();
  for (const Event& e : r.events)
    if (!isHighVolume(e.type)) events.push_back(eventJson(e));
  j["events"] = std::move(events);
  // Additions beyond the documented fields (more fields are allowed).
  j["iterations"] = r.iterations;
  j["local_minima"] = r.localMinimumCount();
  j["message"] = r.message;
  if (!info.scenario.empty()) j["scenario"] = info.scenario;
  if (!info.map.empty()) j["map"] = info.map;
  j["size"] = Json::array({info.width, info.height});
  j["start"] = cellJson(info.start);
  j["goal"] = cellJson(info.goal);
  j["mode"] = modeName(info.config);
  j["connectivity"] = info.config.astar.connectivity;
  j["heuristic"] = std::string(heuristicName(info.config.astar.heuristic));
  return j;
}

void writePlanText(std::ostream& out, const RunInfo& info, const PlanResult& r) {
  const std::string where = !info.scenario.empty() ? info.scenario : info.map;
  out << where << ": " << algorithmName(info.algorithm) << " (" << modeName(info.config) << " mode, "
      << info.config.astar.connectivity << "-connected, " << heuristicName(info.config.astar.heuristic)
      << ") on " << info.width << "x" << info.height << ", start " << cellText(info.start) << ", goal "
      << cellText(info.goal) << "\n";
  out << format("  status        %s\n", std::string(statusName(r.status)).c_str());
  if (!r.message.empty()) out << "  message       " << r.message << "\n";
  out << format("  length        %.3f cells (%zu points)\n", r.length, r.path.size());
  out << format("  time          %.3f ms planning, %.3f ms field build\n", r.elapsedMs, info.fieldMs);
  out << format("  iterations    %lld APF steps\n", (long long)r.iterations);
  out << format("  expansions    %lld\n", (long long)r.expansions);
  out << format("  local minima  %d\n", r.localMinimumCount());
  out << "  segments     ";
  if (r.segments.empty()) out << " none";
  for (const Segment& s : r.segments) out << " " << std::string(segmentName(s.algorithm)) << "[" << s.first << ".." << s.last << "]";
  out << "\n";
  int shown = 0;
  for (const Event& e : r.events) {
    if (isHighVolume(e.type) || e.type == EventType::Finished || e.type == EventType::SegmentJoined) continue;
    if (shown == 0) out << "  events\n";
    if (++shown > 40) {
      out << "    ... (" << r.events.size() << " events in all; --format json lists them)\n";
      break;
    }
    out << format("    %-16s at (%.2f, %.2f)  iteration %lld  value %.4g\n", std::string(eventName(e.type)).c_str(),
                  e.at.x(), e.at.y(), (long long)e.iteration, e.value);
  }
}

}  // namespace fieldstar::cli
