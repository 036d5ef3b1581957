// fieldstar: the event table (what each event type's `value` and `to` mean, its names).
#include "fieldstar/events.hpp"

#include "fieldstar/simulation.hpp"

#include <cstdio>

namespace fieldstar {

namespace {
using T = EventType;
using V = EventValue;

// clang-format off
const std::vector<EventInfo> kEvents = {
  // type, name, label, major, value kind, value meaning, JSON key, format for people,
  //   to meaning, JSON key, written as "to", format for people
  {T::ApfStep, "apf_step", "APF step", false, V::Measure,
   "the radius proved free around the step's start for a long step, else 0 [cells]", "", "",
   "the step's start [cells]", "", false, ""},
  {T::NodeExpanded, "node_expanded", "node expanded", false, V::None, "", "", "", "", "", false, ""},
  {T::Oscillation, "oscillation", "oscillation", false, V::Measure,
   "the angle between successive steps, below the limit [degrees]", "angle", "angle %.1f deg", "", "", false, ""},
  {T::LocalMinimum, "local_minimum", "local minimum", true, V::Measure,
   "the cancellation ratio |mean F_i| / mean |F_i| where the planner stopped [1]", "ratio", "force ratio %.3f",
   "", "", false, ""},
  {T::HandoffToAStar, "handoff", "handoff APF -> A*", true, V::Flag,
   "1 when the A* goes all the way to the goal, 0 when it escapes to a border", "all_the_way", "",
   "the goal [cells]", "", true, "toward the goal (%.0f, %.0f)"},
  {T::HandoffToApf, "handoff", "handoff A* -> APF", true, V::None, "", "", "",
   "the other end of the handoff [cells]", "", true, ""},
  {T::BorderPoint, "border", "border point", true, V::Count,
   "the border point's index along the A* route", "route_index", "",
   "the local minimum the border leads out of [cells]", "minimum", true, "minimum (%.1f, %.1f)"},
  {T::BorderRejected, "border_rejected", "border rejected", false, V::Count,
   "the candidate's index along the A* route", "route_index", "",
   "where the probe from the candidate ended [cells]", "probe_end", true, "probe ended (%.1f, %.1f)"},
  {T::RepulsiveGainChanged, "repulsion", "repulsive gain", false, V::Measure,
   "the new repulsive gain (as the repulsive-gain parameter)", "gain", "gain %.4g", "", "", false, ""},
  {T::SegmentJoined, "segment", "segment", false, V::Count,
   "the segment's first index in the fused path", "first", "from path index %.0f", "", "", false, ""},
  {T::HedgeWon, "hedge", "hedge won", false, V::Count,
   "the expansions of the A* from the start that reached the goal first", "", "%.0f expansions", "", "", false, ""},
  {T::Descent, "descent", "descent", false, V::None, "", "", "",
   "the sink the field's discrete descent from the border reached [cells]", "", false, "down to (%.1f, %.1f)"},
  {T::Shortened, "shortened", "shortened", false, V::Measure,
   "the length the line-of-sight shortcuts saved [cells]", "", "%.1f cells shorter", "", "", false, ""},
  {T::Replan, "replan", "replan", true, V::ReplanReason,
   "why the simulation planned again (a ReplanReason)", "reason", "", "", "", false, ""},
  {T::Finished, "finished", "finished", true, V::Status,
   "how the run ended (a Status; a simulation's final event: its SimulationStatus)", "status", "", "", "", false, ""},
};
// clang-format on

std::string formatted(std::string_view format, double a, double b = 0.0) {
  char text[96];
  const std::string f(format);
  std::snprintf(text, sizeof text, f.c_str(), a, b);
  return text;
}
}  // namespace

const std::vector<EventInfo>& eventTable() { return kEvents; }

const EventInfo& eventInfo(EventType t) {
  const std::size_t i = std::size_t(t);
  return i < kEvents.size() ? kEvents[i] : kEvents.back();
}

std::string eventDetail(const Event& e) {
  const EventInfo& info = eventInfo(e.type);
  if (info.valueKind == EventValue::Status) return std::string(statusName(e.status()));
  if (info.valueKind == EventValue::ReplanReason) return std::string(replanReasonName(e.replanReason()));
  if (!info.valueFormat.empty()) return formatted(info.valueFormat, e.value);
  if (!info.toFormat.empty()) return formatted(info.toFormat, e.to.x(), e.to.y());
  return {};
}

}  // namespace fieldstar
