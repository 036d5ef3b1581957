// fieldstar: what planners report while they run, and the small drawing interface the demo
// implements. The core never draws itself; it has no GUI, GL or file-system dependency.
#pragma once

#include "fieldstar/types.hpp"

#include <cstdint>
#include <string_view>

namespace fieldstar {

enum class EventType : std::uint8_t {
  ApfStep,               ///< high volume: one gradient step (at = new point)
  NodeExpanded,          ///< high volume: one A* / Theta* expansion (at = cell centre)
  Oscillation,           ///< modified APF saw an angle below the limit (value = angle, degrees)
  LocalMinimum,          ///< an APF planner stopped in a local minimum (value = cancellation ratio)
  HandoffToAStar,        ///< fusion manager: APF -> modified A*
  HandoffToApf,          ///< fusion manager: modified A* -> APF
  BorderPoint,           ///< modified A* found the local-minimum border (at = border point)
  BorderRejected,        ///< robust mode: a border candidate leads back into a known minimum
  RepulsiveGainChanged,  ///< value = the new repulsive gain
  SegmentJoined,         ///< a segment was appended to the fused path (value = its first index)
  Finished,              ///< the run ended (value = the Status as a number)
};

/// "apf_step", "node_expanded", "oscillation", "local_minimum", "handoff", "handoff",
/// "border", "border_rejected", "repulsion", "segment", "finished" (the CLI JSON names).
std::string_view eventName(EventType t);
/// ApfStep and NodeExpanded: emitted only to sinks that ask for them (there can be millions).
inline bool isHighVolume(EventType t) { return t == EventType::ApfStep || t == EventType::NodeExpanded; }

struct Event {
  EventType type = EventType::Finished;
  Algorithm algorithm = Algorithm::Apf;  ///< the planner that emitted it
  long iteration = 0;                    ///< the emitting run's work counter (steps or expansions)
  Vec2 at = Vec2::Zero();                ///< where it happened [cells]
  double value = 0.0;                    ///< meaning depends on the type (see EventType)
  Vec2 to = Vec2::Zero();                ///< for handoffs and borders: the other end
};

/// Receives events as they happen. Set with Planner::setEventSink(); not owned.
class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual void onEvent(const Event& event) = 0;
  /// Return true to also receive ApfStep and NodeExpanded.
  virtual bool wantsHighVolume() const { return false; }
};

/// RGBA colour, 0..255 each.
struct Color {
  std::uint8_t r = 255, g = 255, b = 255, a = 255;
};

/// Palette shared by the CLI's SVG and the demo so the same segment has the same colour.
namespace palette {
constexpr Color apfPath{40, 110, 240, 255};      // blue: APF segments
constexpr Color astarPath{235, 60, 50, 255};     // red: A* segments
constexpr Color thetaPath{150, 60, 200, 255};    // purple: Theta*
constexpr Color searchArea{250, 170, 150, 150};  // light red: A* expanded cells
constexpr Color localMinimum{255, 200, 0, 255};  // amber
constexpr Color borderPoint{20, 200, 90, 255};   // green
constexpr Color start{0, 170, 0, 255};
constexpr Color goal{200, 0, 160, 255};
constexpr Color obstacle{40, 40, 40, 255};
}  // namespace palette

/// Colour of a path segment by the algorithm that made it.
Color colorFor(Algorithm a);

/// Minimal immediate-mode drawing interface (the recastnavigation duDebugDraw idea). Coordinates
/// are in cells; the implementer maps them to pixels.
class DebugDraw {
 public:
  virtual ~DebugDraw() = default;
  virtual void line(const Vec2& a, const Vec2& b, Color color, float widthCells) = 0;
  virtual void point(const Vec2& p, float radiusCells, Color color) = 0;
  virtual void cell(Cell c, Color color) = 0;
};

}  // namespace fieldstar
