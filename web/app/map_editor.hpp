// fieldstar demo: the map editor: the tool (pan, paint walls, erase walls, paint terrain cost)
// and the brush, strokes painted into a copy of the map and its costs and handed to the session
// once per frame (the distance field is rebuilt once per frame, not per mouse event), undo and
// redo of the last strokes, "undo all edits", and its section of the control panel.
#pragma once

#include "session.hpp"
#include "ui.hpp"

#include <SDL.h>

#include <deque>

namespace fieldstar::app {

class MapView;

class MapEditor : public SessionObserver {
 public:
  enum class Tool : std::uint8_t { Pan, Paint, Erase, Cost };
  /// The cost brush's range [cost units]: 1 clears (open ground), 255 is the dearest a scenario's
  /// "costs" or a cost-map PGM can state (grey level 1).
  static constexpr float kMinBrushCost = 1.0f;
  static constexpr float kMaxBrushCost = 255.0f;
  /// Memory the undo and redo histories may hold (map and cost snapshots) [bytes]; the oldest
  /// undo steps go first, then the furthest redo steps.
  static constexpr std::size_t kUndoBudgetBytes = std::size_t(64) << 20;

  MapEditor(Session& session, Notices& notices) : session_(session), notices_(notices) {}

  Tool tool() const { return tool_; }
  void setTool(Tool tool) { tool_ = tool; }
  /// The cost the cost tool paints [cost units, kMinBrushCost..kMaxBrushCost].
  float brushCost() const { return brushCost_; }
  void setBrushCost(float cost);
  /// True when a left drag on the map paints or erases (not pans).
  bool painting() const { return tool_ != Tool::Pan; }
  void beginStroke(const Vec2& at);
  void strokeTo(const Vec2& to);
  /// Hands this frame's strokes to the session (called once per frame, before the planner runs).
  void apply();
  /// Takes back the last stroke (walls or costs); false when there is none.
  bool undo();
  /// Puts back the last stroke undone; false when there is none. A new edit forgets them.
  bool redo();
  std::size_t undoDepth() const { return history_.size(); }
  std::size_t redoDepth() const { return future_.size(); }

  /// "Edit the map": tools, brush, undo, fit, the cell under the mouse.
  void draw(ItemRects& items, MapView& view);
  /// H pan, P paint, E erase, T terrain cost, Z undo, Y redo.
  bool onKey(SDL_Keycode key);

  void problemChanged(ProblemChange change) override {
    if (change == ProblemChange::NewScene) {
      edited_ = costsEdited_ = false;
      history_.clear();
      future_.clear();
      historyBytes_ = 0;
    }
  }

 private:
  /// The map and its terrain costs before a stroke.
  struct Snapshot {
    OccupancyGrid grid;
    CostMap costs;
    std::size_t bytes() const { return grid.cellCount() + costs.cellCount() * CostMap::bytesPerCell(); }
  };
  void paint(const Vec2& from, const Vec2& to);
  /// Keeps the map as it is now for undo (and forgets what could be redone).
  void remember();
  /// The map and costs as they are now, this frame's strokes included.
  Snapshot current() const;
  /// Makes `s` the map and costs (handed to the session at the next apply()).
  void restore(Snapshot s);
  /// Undo (history_ to future_) or redo (the other way): the map now goes to `to`, the latest of
  /// `from` becomes the map. False when `from` is empty.
  bool stepHistory(std::deque<Snapshot>& from, std::deque<Snapshot>& to);
  /// Drops snapshots until the histories fit kUndoBudgetBytes.
  void trimHistory();
  Session& session_;
  Notices& notices_;
  Tool tool_ = Tool::Pan;
  float brushRadius_ = 3.0f;  // [cells]
  float brushCost_ = 5.0f;    // [cost units]
  bool strokeBlocks_ = true;  // paint (true) or erase
  OccupancyGrid grid_;        // the map with this frame's strokes
  CostMap costs_;             // the terrain costs with this frame's strokes
  bool edited_ = false, costsEdited_ = false;
  Vec2 last_ = Vec2::Zero();
  std::deque<Snapshot> history_;  // undo steps, the latest at the back
  std::deque<Snapshot> future_;   // redo steps, the next at the back
  std::size_t historyBytes_ = 0;  // of both
};

}  // namespace fieldstar::app
