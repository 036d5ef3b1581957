// fieldstar demo: the heat map: the field image (field_image.hpp) of the chosen layer with the
// run's search area, its GL texture (rows uploaded as they change), the layer switches, the
// gradient arrows, the colour legend, and the "Layers" section of the control panel.
#pragma once

#include "field_image.hpp"
#include "map_view.hpp"
#include "options.hpp"
#include "overlays.hpp"
#include "session.hpp"
#include "ui.hpp"

#include <SDL.h>

namespace fieldstar::app {

class HeatMap : public SessionObserver, public MapOverlay {
 public:
  HeatMap(const Session& session, const Layers& layers, bool bench);
  ~HeatMap() override;
  HeatMap(const HeatMap&) = delete;
  HeatMap& operator=(const HeatMap&) = delete;

  const Layers& layers() const { return layers_; }
  void setLayers(const Layers& layers);
  /// Rebuild the image every frame (frame-time measurement).
  bool bench() const { return bench_; }
  void setBench(bool bench) { bench_ = bench; }
  const FieldImage& image() const { return image_; }

  /// Recomputes the image when the field or the layer changed. Before the planner runs in a frame:
  /// its NodeExpanded events paint into the image.
  void refresh();
  /// Uploads what changed to the texture (needs the GL context).
  void updateTexture();
  /// Deletes the texture (a new GL context: App::onGraphicsRestored); the next updateTexture()
  /// makes it again from the whole image.
  void releaseTexture();
  /// Times of the last frame [ms]: texture update (compute included), heat-map compute, upload.
  double textureMs() const { return textureMs_; }
  double computeMs() const { return image_.computeMs(); }
  double uploadMs() const { return uploadMs_; }

  /// The "Layers" section of the control panel.
  void drawLayers(ItemRects& items);
  /// The colour bar and the key, bottom right of the map unless that covers the start, the goal
  /// or the robot (`overlays` places it); the colour bar alone in the minimal and compact UIs.
  void drawLegend(const Layout& layout, bool runPathShown, OverlayPlacer& overlays);
  /// The minimal and compact UIs' legend (a colour bar) height as it will be drawn [px], so Fit view
  /// leaves room for it from the first frame on.
  float barLegendHeight(const Layout& layout) const;
  /// 0-3 field layer, A arrows.
  bool onKey(SDL_Keycode key);

  // MapOverlay: the texture and the arrows.
  void drawOnMap(const MapCanvas& canvas) const override;
  // SessionObserver: the search area and the field follow the run.
  void runRestarted() override { image_.clearSearch(); }
  void runEvent(const Event& e) override {
    if (e.type == EventType::NodeExpanded) image_.markSearched(cellOf(e.at));
  }
  void fieldChanged() override { dirty_ = true; }
  /// The cost layer and the total potential's cost term follow the map, the terrain and the
  /// inflation parameters (a change to or from no costs included).
  void problemChanged(ProblemChange change) override {
    if (change != ProblemChange::Ends && (layers_.cost || imageHasCosts_ || session_.planningCosts() != nullptr)) dirty_ = true;
  }

 private:
  void drawArrows(const MapCanvas& canvas) const;
  bool legendOnOneLine(const Layout& layout) const;
  /// The colour bar `width` px wide with the range under it, or on one line with it.
  void drawColourBar(float width, bool oneLine) const;
  const Session& session_;
  Layers layers_;
  bool bench_;
  FieldImage image_;
  bool dirty_ = true;
  bool imageHasCosts_ = false;  // the image was computed with a cost layer
  bool computedThisFrame_ = false;
  unsigned int texture_ = 0;
  int textureW_ = 0, textureH_ = 0;
  double textureMs_ = 0.0, uploadMs_ = 0.0;
};

}  // namespace fieldstar::app
