// fieldstar demo: the map editor: the tool (pan, paint, erase) and the brush, strokes painted
// into a copy of the map and handed to the session once per frame (the distance field is rebuilt
// once per frame, not per mouse event), "undo all edits", and its section of the control panel.
#pragma once

#include "session.hpp"
#include "ui.hpp"

#include <SDL.h>

namespace fieldstar::app {

class MapView;

class MapEditor : public SessionObserver {
 public:
  enum class Tool : std::uint8_t { Pan, Paint, Erase };
  MapEditor(Session& session, Notices& notices) : session_(session), notices_(notices) {}

  Tool tool() const { return tool_; }
  /// True when a left drag on the map paints or erases (not pans).
  bool painting() const { return tool_ != Tool::Pan; }
  void beginStroke(const Vec2& at);
  void strokeTo(const Vec2& to);
  /// Hands this frame's strokes to the session (called once per frame, before the planner runs).
  void apply();

  /// "Edit the map": tools, brush, undo, fit, the cell under the mouse.
  void draw(ItemRects& items, MapView& view);
  /// H pan, P paint, E erase.
  bool onKey(SDL_Keycode key);

  void problemChanged(ProblemChange change) override {
    if (change == ProblemChange::NewScene) edited_ = false;
  }

 private:
  void paint(const Vec2& from, const Vec2& to);
  Session& session_;
  Notices& notices_;
  Tool tool_ = Tool::Pan;
  float brushRadius_ = 3.0f;  // [cells]
  bool strokeBlocks_ = true;  // paint (true) or erase
  OccupancyGrid grid_;        // the map with this frame's strokes
  bool edited_ = false;
  Vec2 last_ = Vec2::Zero();
};

}  // namespace fieldstar::app
