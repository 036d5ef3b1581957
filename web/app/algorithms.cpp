// fieldstar demo: algorithm ids and labels.
#include "algorithms.hpp"

#include "fieldstar/simulation.hpp"

#include <cctype>

namespace fieldstar::app {

const AlgorithmEntry* findAlgorithm(std::string_view raw) {
  std::string id(raw);
  for (char& c : id) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (id == "a*" || id == "a-star") id = "astar";
  if (id == "modified_apf" || id == "mapf") id = "modified-apf";
  for (const AlgorithmEntry& a : kAlgorithms)
    if (id == a.id) return &a;
  return nullptr;
}

std::string algorithmList() {
  std::string out;
  for (const AlgorithmEntry& a : kAlgorithms) {
    if (a.paperMode) continue;
    if (!out.empty()) out += ", ";
    out += a.id;
  }
  return out;
}

const char* algorithmEntryLabel(std::string_view id) {
  for (const AlgorithmEntry& a : kAlgorithms)
    if (id == a.id) return a.label;
  return "?";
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
    case EventType::SegmentJoined: return "segment (" + std::string(segmentName(e.algorithm)) + ")";
    case EventType::Oscillation: return "oscillation";
    case EventType::Finished: return "finished";
    case EventType::Replan: return "replan (" + std::string(replanReasonName(ReplanReason(int(e.value)))) + ")";
    default: return std::string(eventName(e.type));
  }
}

}  // namespace fieldstar::app
