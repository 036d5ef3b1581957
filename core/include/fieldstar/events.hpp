// fieldstar: what planners report while they run (the demo's timeline, the CLI's JSON events).
#pragma once

#include "fieldstar/types.hpp"

#include <cstdint>
#include <string_view>

namespace fieldstar {

enum class EventType : std::uint8_t {
  ApfStep,               ///< high volume: one gradient step (at = new point, to = the step's start;
                         ///< value = the radius proved free around the start for a long step, else 0)
  NodeExpanded,          ///< high volume: one A* / Theta* expansion (at = cell centre)
  Oscillation,           ///< modified APF saw an angle below the limit (value = angle, degrees)
  LocalMinimum,          ///< an APF planner stopped in a local minimum (value = cancellation ratio)
  HandoffToAStar,        ///< fusion manager: APF -> modified A*
  HandoffToApf,          ///< fusion manager: modified A* -> APF
  BorderPoint,           ///< modified A* found the local-minimum border (at = border point)
  BorderRejected,        ///< robust mode: a border candidate leads back into a known minimum
  RepulsiveGainChanged,  ///< value = the new repulsive gain
  SegmentJoined,         ///< a segment was appended to the fused path (value = its first index)
  HedgeWon,              ///< robust hybrid: the A* from the start reached the goal before the escapes did
                         ///< (value = its expansions); its path is the result
  Descent,               ///< robust hybrid: APF slid back into a known minimum; the path follows the field's
                         ///< discrete descent from the border instead (at = border, to = the sink reached)
  Shortened,             ///< robust hybrid: line-of-sight shortcuts (value = length saved [cells])
  Replan,                ///< a Simulation planned again (value = the ReplanReason as a number, at = the robot)
  Finished,              ///< the run ended (value = the Status as a number)
};

/// "apf_step", "node_expanded", "oscillation", "local_minimum", "handoff", "handoff",
/// "border", "border_rejected", "repulsion", "segment", "hedge", "descent", "shortened",
/// "replan", "finished" (the CLI JSON names).
std::string_view eventName(EventType t);
/// ApfStep and NodeExpanded: emitted only to sinks that ask for them (there can be millions).
inline bool isHighVolume(EventType t) { return t == EventType::ApfStep || t == EventType::NodeExpanded; }

struct Event {
  EventType type = EventType::Finished;
  Algorithm algorithm = Algorithm::Apf;  ///< the planner that emitted it
  std::int64_t iteration = 0;            ///< the emitting run's work counter (steps + expansions)
  Vec2 at = Vec2::Zero();                ///< where it happened [cells]
  double value = 0.0;                    ///< meaning depends on the type (see EventType)
  Vec2 to = Vec2::Zero();                ///< for handoffs, borders and APF steps: the other end
};

/// Receives events as they happen. Set with Planner::setEventSink(); not owned.
class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual void onEvent(const Event& event) = 0;
  /// Return true to also receive ApfStep and NodeExpanded.
  virtual bool wantsHighVolume() const { return false; }
};

}  // namespace fieldstar
