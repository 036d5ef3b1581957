// fieldstar demo: touch on the map: one finger drags the start or the goal (when it comes down on
// one) or pans, two fingers pinch-zoom about their midpoint (and pan with it). From SDL's finger
// events (SDL_FINGERDOWN / MOTION / UP; in the browser Emscripten's SDL2 makes them from the
// canvas's touch events). SDL also turns the first finger into mouse events (which ==
// SDL_TOUCH_MOUSEID) for Dear ImGui's controls; the App keeps those away from the map, so a touch
// is handled once.
#pragma once

#include "map_view.hpp"

#include <SDL.h>

#include <nlohmann/json.hpp>

#include <vector>

namespace fieldstar::app {

class TouchInput {
 public:
  explicit TouchInput(MapView& map) : map_(map) {}
  /// A finger event; `windowSize` [screen px] scales SDL's 0..1 finger coordinates.
  void onFinger(const SDL_TouchFingerEvent& e, ImVec2 windowSize);
  /// state().touch: {fingers, gesture ("none", "pan", "start", "goal", "pinch"), pinches}.
  nlohmann::json toJson() const;

 private:
  enum class Gesture : std::uint8_t { None, Pan, Start, Goal, Pinch };
  struct Finger {
    SDL_FingerID id;
    ImVec2 at;
  };
  Finger* find(SDL_FingerID id);
  MapView& map_;
  std::vector<Finger> fingers_;  // the (at most two) fingers of the gesture, in the order they came down
  Gesture gesture_ = Gesture::None;
  int pinches_ = 0;  // two-finger gestures so far
};

}  // namespace fieldstar::app
