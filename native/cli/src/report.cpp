// fieldstar CLI: the text report of one run (the JSON one is fieldstar::io::planJson).
#include "report.hpp"

#include "common.hpp"

namespace fieldstar::cli {

void writePlanText(std::ostream& out, const RunInfo& info, const PlanResult& r) {
  const std::string where = !info.scenario.empty() ? info.scenario : info.map;
  out << where << ": " << algorithmName(info.algorithm) << " (" << modeName(info.config) << " mode, "
      << info.config.astar.connectivity << "-connected, " << heuristicName(info.config.astar.heuristic) << ") on " << info.width
      << "x" << info.height << ", start " << cellText(info.start) << ", goal " << cellText(info.goal) << "\n";
  out << format("  status        %s\n", std::string(statusName(r.status)).c_str());
  if (!r.message.empty()) out << "  message       " << r.message << "\n";
  out << format("  length        %.3f cells (%zu points)\n", r.length, r.path.size());
  out << format("  time          %.3f ms planning, %.3f ms field build\n", r.elapsedMs, info.fieldMs);
  out << format("  iterations    %lld APF steps\n", (long long)r.iterations);
  out << format("  expansions    %lld\n", (long long)r.expansions);
  out << format("  local minima  %d\n", r.localMinimumCount());
  out << "  segments     ";
  if (r.segments.empty()) out << " none";
  for (const Segment& s : r.segments)
    out << " " << std::string(segmentName(s.algorithm)) << "[" << s.first << ".." << s.last << "]";
  out << "\n";
  int shown = 0;
  for (const Event& e : r.events) {
    if (isHighVolume(e.type) || e.type == EventType::Finished || e.type == EventType::SegmentJoined) continue;
    if (shown == 0) out << "  events\n";
    if (++shown > 40) {
      out << "    ... (" << r.events.size() << " events in all; --format json lists them)\n";
      break;
    }
    out << format("    %-16s at (%.2f, %.2f)  iteration %lld  value %.4g\n", std::string(eventName(e.type)).c_str(), e.at.x(),
                  e.at.y(), (long long)e.iteration, e.value);
  }
}

}  // namespace fieldstar::cli
