// fieldstar demo: the algorithms the demo offers (the picker, the `algo` URL parameter and the JS
// API's `algo` accept exactly these ids) and the labels people read: the registry's listed
// planners (fieldstar/registry.hpp) and the hybrid's paper mode. A new planner joins the demo
// with its registry row.
#pragma once

#include "fieldstar/events.hpp"
#include "fieldstar/types.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fieldstar::app {

struct AlgorithmEntry {
  std::string id;     ///< the URL / API value: a core algorithmName, or "hybrid-paper"
  std::string label;  ///< for the picker and the status line
  Algorithm algorithm;
  bool paperMode;  ///< the hybrid with mode=paper
};
/// The picker's entries, in the registry's order, each mode after its planner.
const std::vector<AlgorithmEntry>& algorithmEntries();

/// The entry of an id after the aliases people type ("a*", "a-star", "mapf", "modified_apf").
const AlgorithmEntry* findAlgorithm(std::string_view id);
/// "astar, theta, jps, apf, modified-apf, hybrid" (the planners, for messages).
std::string algorithmList();
/// The picker label of an id ("?" when unknown).
const char* algorithmEntryLabel(std::string_view id);

/// The registry's label for people: "A*", "Theta*", "JPS", "traditional APF", "modified APF", ...
std::string_view algorithmLabel(Algorithm a);
/// "handoff APF -> A*", "border point", ...: an event for people.
std::string eventLabel(const Event& e);

}  // namespace fieldstar::app
