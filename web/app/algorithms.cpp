// fieldstar demo: algorithm ids and labels.
#include "algorithms.hpp"

#include "fieldstar/registry.hpp"
#include "fieldstar/simulation.hpp"

#include <cctype>

namespace fieldstar::app {

namespace {

/// A planner's second mode as its own picker entry: the plain id runs the other mode.
struct ModeEntry {
  Algorithm algorithm;
  const char* plainSuffix;  ///< added to the plain entry's label
  const char* id;
  const char* suffix;  ///< added to the planner's label
};
constexpr ModeEntry kModes[] = {{Algorithm::Hybrid, " (robust)", "hybrid-paper", " (paper)"}};

std::vector<AlgorithmEntry> makeEntries() {
  std::vector<AlgorithmEntry> out;
  for (const PlannerInfo& p : planners()) {
    if (!p.listed) continue;
    const std::string label(p.label);
    out.push_back(AlgorithmEntry{std::string(p.id), label, p.algorithm, false});
    for (const ModeEntry& m : kModes) {
      if (m.algorithm != p.algorithm) continue;
      out[out.size() - 1].label = label + m.plainSuffix;
      out.push_back(AlgorithmEntry{m.id, label + m.suffix, p.algorithm, true});
    }
  }
  return out;
}

}  // namespace

const std::vector<AlgorithmEntry>& algorithmEntries() {
  static const std::vector<AlgorithmEntry> entries = makeEntries();
  return entries;
}

const AlgorithmEntry* findAlgorithm(std::string_view raw) {
  std::string id(raw);
  for (char& c : id) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (id == "a*" || id == "a-star") id = "astar";
  if (id == "modified_apf" || id == "mapf") id = "modified-apf";
  for (const AlgorithmEntry& a : algorithmEntries())
    if (id == a.id) return &a;
  return nullptr;
}

std::string algorithmList() {
  std::string out;
  for (const AlgorithmEntry& a : algorithmEntries()) {
    if (a.paperMode) continue;
    if (!out.empty()) out += ", ";
    out += a.id;
  }
  return out;
}

const char* algorithmEntryLabel(std::string_view id) {
  for (const AlgorithmEntry& a : algorithmEntries())
    if (id == a.id) return a.label.c_str();
  return "?";
}

std::string_view algorithmLabel(Algorithm a) {
  const PlannerInfo* p = findPlanner(a);
  return p != nullptr ? p->label : "?";
}

std::string eventLabel(const Event& e) {
  std::string label(eventInfo(e.type).label);  // the event table's, with what the value says for these three
  if (e.type == EventType::HandoffToAStar && e.allTheWay()) label += " (all the way)";
  if (e.type == EventType::SegmentJoined) label += " (" + std::string(segmentName(e.algorithm)) + ")";
  if (e.type == EventType::Replan) label += " (" + std::string(replanReasonName(e.replanReason())) + ")";
  return label;
}

}  // namespace fieldstar::app
