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
  std::string label(eventInfo(e.type).label);  // the event table's, with what the value says for these three
  if (e.type == EventType::HandoffToAStar && e.allTheWay()) label += " (all the way)";
  if (e.type == EventType::SegmentJoined) label += " (" + std::string(segmentName(e.algorithm)) + ")";
  if (e.type == EventType::Replan) label += " (" + std::string(replanReasonName(e.replanReason())) + ")";
  return label;
}

}  // namespace fieldstar::app
