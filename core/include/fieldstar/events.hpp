// fieldstar: what planners report while they run (the demo's timeline, the CLI's JSON events).
#pragma once

#include "fieldstar/types.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fieldstar {

enum class ReplanReason : std::uint8_t;  // simulation.hpp: the value of a Replan event

/// What `value` and `to` hold for each type, with units, is the event table (eventInfo below).
enum class EventType : std::uint8_t {
  ApfStep,               ///< high volume: one gradient step (at = new point)
  NodeExpanded,          ///< high volume: one A* / Theta* expansion (at = cell centre)
  Oscillation,           ///< modified APF saw an angle below the limit
  LocalMinimum,          ///< an APF planner stopped in a local minimum
  HandoffToAStar,        ///< fusion manager: APF -> modified A*
  HandoffToApf,          ///< fusion manager: modified A* -> APF
  BorderPoint,           ///< modified A* found the local-minimum border (at = border point)
  BorderRejected,        ///< robust mode: a border candidate leads back into a known minimum
  RepulsiveGainChanged,  ///< the repulsive gain changed
  SegmentJoined,         ///< a segment was appended to the fused path
  HedgeWon,              ///< robust hybrid: the A* from the start reached the goal before the escapes did;
                         ///< its path is the result
  Descent,               ///< robust hybrid: APF slid back into a known minimum; the path follows the field's
                         ///< discrete descent from the border instead (at = border)
  Shortened,             ///< robust hybrid: line-of-sight shortcuts
  Replan,                ///< a Simulation planned again (at = the robot)
  Finished,              ///< the run ended
};

/// The CLI JSON name of the type (EventInfo::name): "apf_step", "node_expanded", "oscillation",
/// "local_minimum", "handoff", "handoff", "border", "border_rejected", "repulsion", "segment", "hedge",
/// "descent", "shortened", "replan", "finished".
std::string_view eventName(EventType t);
/// ApfStep and NodeExpanded: emitted only to sinks that ask for them (there can be millions).
inline bool isHighVolume(EventType t) { return t == EventType::ApfStep || t == EventType::NodeExpanded; }

struct Event {
  EventType type = EventType::Finished;
  Algorithm algorithm = Algorithm::Apf;  ///< the planner that emitted it
  std::int64_t iteration = 0;            ///< the emitting run's work counter (steps + expansions)
  Vec2 at = Vec2::Zero();                ///< where it happened [cells]
  double value = 0.0;                    ///< meaning depends on the type (eventInfo(type).valueMeaning)
  Vec2 to = Vec2::Zero();                ///< meaning depends on the type (eventInfo(type).toMeaning)

  // `value` read as what it is for the types that carry one of these.
  Status status() const { return Status(int(value)); }                    ///< Finished
  ReplanReason replanReason() const { return ReplanReason(int(value)); }  ///< Replan
  int index() const { return int(value); }        ///< SegmentJoined: first path index; BorderPoint, BorderRejected: route index
  bool allTheWay() const { return value > 0.5; }  ///< HandoffToAStar: the A* goes on to the goal, not to a border
};

/// What an event's `value` holds, which says how it is written and read.
enum class EventValue : std::uint8_t {
  None,          ///< unused (0)
  Measure,       ///< a real quantity (EventInfo::valueMeaning gives it and its unit)
  Count,         ///< an integer (an index or a count)
  Flag,          ///< 1 or 0 (Event::allTheWay)
  Status,        ///< a Status as a number (Event::status)
  ReplanReason,  ///< a ReplanReason as a number (Event::replanReason)
};

/// One row of the event table: what differs by event type, for the JSON writer (io::eventJson),
/// the demo's timeline and the documentation. Every EventType has exactly one row.
struct EventInfo {
  EventType type;
  std::string_view name;   ///< the CLI JSON "type" (eventName)
  std::string_view label;  ///< for people (the demo's timeline)
  bool major;              ///< a turn of the run: a tall tick on the timeline's strip
  EventValue valueKind;
  std::string_view valueMeaning;  ///< what `value` is, with its unit; empty when unused
  std::string_view valueKey;      ///< the JSON key of value's readable copy; empty: none
  std::string_view valueFormat;   ///< printf format of value for people (one double); empty: by kind or nothing
  std::string_view toMeaning;     ///< what `to` is [cells]; empty when unused
  std::string_view toKey;         ///< the JSON key of `to` under a name of its own; empty: none
  bool toIsOtherEnd;              ///< the JSON writes `to` as "to" (the other end of a handoff or border)
  std::string_view toFormat;      ///< printf format of `to` for people (two doubles); empty: not shown
};

/// The row of `t`.
const EventInfo& eventInfo(EventType t);
/// Every row, in EventType order.
const std::vector<EventInfo>& eventTable();
/// What the event's value or `to` says, for people ("force ratio 0.012", "minimum (3.0, 4.5)",
/// "blocked"); empty when the type carries neither.
std::string eventDetail(const Event& e);

/// Receives events as they happen. Set with Planner::setEventSink(); not owned.
class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual void onEvent(const Event& event) = 0;
  /// Return true to also receive ApfStep and NodeExpanded.
  virtual bool wantsHighVolume() const { return false; }
};

}  // namespace fieldstar
