// fieldstar demo: the map view: the screen <-> cell mapping, zoom, pan and fit, the mouse on the
// map (drag the start or the goal, pan, paint with the editor's tool), and the map drawn onto
// ImGui's background draw list: the heat map, the run's path and markers (through the planner's
// own debugDraw()), the start and the goal, and whatever overlays other parts add.
#pragma once

#include "session.hpp"
#include "ui.hpp"

#include <SDL.h>

#include <vector>

namespace fieldstar::app {

class MapEditor;

/// Screen <-> cell mapping of the map view: screen = origin + (cell + 0.5) * scale.
struct View {
  float scale = 1.0f;            ///< pixels per cell
  ImVec2 origin = ImVec2(0, 0);  ///< screen position of the map's top-left corner
  ImVec2 toScreen(const Vec2& p) const {
    return ImVec2(origin.x + float(p.x() + 0.5) * scale, origin.y + float(p.y() + 0.5) * scale);
  }
  Vec2 toCell(ImVec2 s) const { return Vec2(double((s.x - origin.x) / scale) - 0.5, double((s.y - origin.y) / scale) - 0.5); }
};

/// What an overlay draws on: the map's draw list (clipped to the map area) and the mapping.
struct MapCanvas {
  ImDrawList* drawList;
  const View& view;
  Rect area;
};

/// Something drawn on the map by another part (the heat map, the compare paths, the timeline's
/// selected event, ...).
class MapOverlay {
 public:
  /// Where it goes: under the run's path, in its place, or over the start and goal markers.
  enum class Depth : std::uint8_t { Field, Paths, Top };
  virtual ~MapOverlay() = default;
  virtual void drawOnMap(const MapCanvas& canvas) const = 0;
  /// True while the overlay's paths replace the run's (compare mode).
  virtual bool replacesRunPath() const { return false; }
};

/// A part that may take a left press on the map before it pans or paints (the simulation's discs);
/// when it does, it gets the drag and the release.
class MapInput {
 public:
  virtual ~MapInput() = default;
  virtual bool mapPress(const Vec2& cell, ImVec2 screen, const View& view) = 0;
  virtual void mapDrag(const Vec2& cell) = 0;
  virtual void mapRelease() = 0;
};

/// A polyline with runs of sub-pixel segments merged (long paths stay cheap at low zoom).
void drawPath(ImDrawList* dl, const View& view, const std::vector<Vec2>& path, int first, int last, ImU32 color, float width);
/// A planner's own debugDraw() (path, markers) on the map, with the shown layers.
void drawRun(const MapCanvas& canvas, const Planner& planner, const Layers& layers);

class MapView : public SessionObserver {
 public:
  MapView(Session& session, MapEditor& editor);
  /// Overlays are not owned; drawn in the order added within their depth.
  void addOverlay(MapOverlay* overlay, MapOverlay::Depth depth);
  /// Not owned; asked after the start and the goal, before pan and paint.
  void setInput(MapInput* input) { input_ = input; }
  /// Sets the map area for this frame (and fits the view when asked to or when the area changed).
  void layout(const Layout& layout);
  void draw(const Layers& layers) const;

  const View& view() const { return view_; }
  const Rect& area() const { return area_; }
  /// The cell under the mouse (may be outside the map).
  Cell cellUnderMouse() const { return cellOf(view_.toCell(mouse_)); }
  /// The last mouse position seen in events, and whether it is over the window.
  ImVec2 mouse() const { return mouse_; }
  bool mouseInside() const { return mouseInside_; }
  void fit() { autoFit_ = true; }
  /// Room the fit leaves above the map for the status box and below it for a small legend [px]
  /// (their heights when last drawn; 0 below: none).
  void setReserve(float top, float bottom) {
    topReserve_ = top;
    bottomReserve_ = bottom;
  }
  /// The start and the goal markers with their labels, where they are drawn [screen px]: what
  /// the boxes over the map must not cover.
  std::vector<Rect> markerRects() const;
  void centreOn(const Vec2& cell);

  // SDL input (ImGui has seen the events first and may want them).
  void onMouseDown(const SDL_MouseButtonEvent& e);
  void onMouseMove(int x, int y);
  void onMouseUp(const SDL_MouseButtonEvent& e);
  void onWheel(const SDL_MouseWheelEvent& e);
  void onLeave() { mouseInside_ = false; }
  /// F fit, +/- zoom.
  bool onKey(SDL_Keycode key);

  // For touch input (touch.hpp), in screen px.
  /// Which end is under `s`: 'g' goal, 's' start (as the mouse grabs them), 0 neither.
  char endAt(ImVec2 s) const;
  /// Moves the start ('s') or the goal ('g') to the free cell under `s`.
  void dragEndTo(char end, ImVec2 s);
  void panBy(ImVec2 delta);
  /// Zooms by `factor` keeping the map point under `s` in place.
  void zoomAt(ImVec2 screen, float factor);

  void problemChanged(ProblemChange change) override {
    if (change == ProblemChange::NewScene) autoFit_ = true;
  }

 private:
  enum class Drag : std::uint8_t { None, Pan, Stroke, Start, Goal, Input };
  void fitView();
  void drawMarkers(ImDrawList* dl) const;

  Session& session_;
  MapEditor& editor_;
  std::vector<MapOverlay*> overlays_[3];
  MapInput* input_ = nullptr;
  View view_;
  Rect area_{0, 0, 1, 1};
  ImVec2 lastSize_ = ImVec2(0, 0);
  bool autoFit_ = true;
  bool minimal_ = false;
  float topReserve_ = 0.0f;  // 0: the defaults of fitView()
  float bottomReserve_ = 0.0f;
  Drag drag_ = Drag::None;
  ImVec2 mouse_ = ImVec2(-1, -1);
  bool mouseInside_ = false;
};

}  // namespace fieldstar::app
