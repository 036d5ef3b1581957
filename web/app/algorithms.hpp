// fieldstar demo: the algorithms the demo offers (the picker, the `algo` URL parameter and the JS
// API's `algo` accept exactly these ids) and the labels people read. A new planner joins the demo
// with one row in kAlgorithms.
#pragma once

#include "fieldstar/events.hpp"
#include "fieldstar/types.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace fieldstar::app {

struct AlgorithmEntry {
  const char* id;        ///< the URL / API value: a core algorithmName, or "hybrid-paper"
  const char* label;     ///< for the picker and the status line
  Algorithm algorithm;
  bool paperMode;        ///< the hybrid with mode=paper
};
inline constexpr AlgorithmEntry kAlgorithms[] = {
    {"astar", "A*", Algorithm::AStar, false},
    {"theta", "Theta*", Algorithm::ThetaStar, false},
    {"jps", "JPS", Algorithm::Jps, false},
    {"apf", "APF (traditional)", Algorithm::Apf, false},
    {"modified-apf", "modified APF", Algorithm::ModifiedApf, false},
    {"hybrid", "hybrid (robust)", Algorithm::Hybrid, false},
    {"hybrid-paper", "hybrid (paper)", Algorithm::Hybrid, true},
};

/// The entry of an id after the aliases people type ("a*", "a-star", "mapf", "modified_apf").
const AlgorithmEntry* findAlgorithm(std::string_view id);
/// "astar, theta, jps, apf, modified-apf, hybrid" (the planners, for messages).
std::string algorithmList();
/// The picker label of an id ("?" when unknown).
const char* algorithmEntryLabel(std::string_view id);

/// Short label for people: "A*", "Theta*", "JPS", "APF", "modified APF", "modified A*", "hybrid".
std::string_view algorithmLabel(Algorithm a);
/// "handoff APF -> A*", "border point", ...: an event for people.
std::string eventLabel(const Event& e);

}  // namespace fieldstar::app
