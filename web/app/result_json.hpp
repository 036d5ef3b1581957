// fieldstar demo: a PlanResult as the CLI's `plan` JSON (algo, status, length, time_ms,
// expansions, path, segments, events), used by the JS API and state().
#pragma once

#include "fieldstar/planner.hpp"

#include <nlohmann/json.hpp>

#include <string_view>

namespace fieldstar::app {

/// "apf" for APF-made segments, "astar" for A*-made ones (the CLI's segment names).
std::string_view segmentAlgoName(Algorithm a);
/// Short label for people: "A*", "Theta*", "APF", "modified APF", "modified A*", "hybrid".
std::string_view algorithmLabel(Algorithm a);
/// "handoff -> A*", "border point", ...: an event type for people.
std::string eventLabel(const Event& e);

nlohmann::json eventJson(const Event& e);
/// `algo` is the planner's name (algorithmName). Numbers are rounded to 1e-4 cells / 1e-4 ms.
nlohmann::json resultJson(const PlanResult& r, bool withPath = true, bool withEvents = true);

}  // namespace fieldstar::app
