// fieldstar demo: frame statistics: what each part of a frame took (events, planner, field
// texture, UI, GL submission), means and worst over the last 120 frames, fps, and the
// "Performance" section of the control panel. Figures are measured, never asserted.
#pragma once

#include "ui.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <vector>

namespace fieldstar::app {

struct Perf {
  double frameMs = 0;         ///< last frame: events + planner + texture + UI + GL submission (before swap)
  double frameAvgMs = 0;      ///< mean of the last 120 frames (after the first 10)
  double frameMaxMs = 0;      ///< worst of the last 120 frames
  double textureMs = 0;       ///< last field texture update (heat-map compute when needed + upload)
  double fieldMs = 0;         ///< last heat-map compute
  double uploadMs = 0;        ///< texture upload in the last frame (glTex(Sub)Image2D; with a
                              ///< software rasteriser this waits until it has finished with the texture)
  double plannerMs = 0;       ///< planner time in the last frame (the run and the compare rows)
  double uiMs = 0;            ///< ImGui: building the windows and draw lists (CPU) in the last frame
  double renderMs = 0;        ///< GL: clear + ImGui_ImplOpenGL3_RenderDrawData (with a software
                              ///< rasteriser this includes waiting for it)
  double cpuMs = 0;           ///< texture + UI + planner + events: the frame without GL submission
  double cpuAvgMs = 0;        ///< mean of cpuMs over the last 120 frames
  double textureUiAvgMs = 0;  ///< mean of textureMs + uiMs over the last 120 frames
  double fps = 0;
  double startupMs = 0;  ///< App construction: scenario, world (distance field), planner
};

class FrameStats {
 public:
  FrameStats();
  /// The figures of the frame that ends (frameMs, renderMs, textureMs, fieldMs, uploadMs,
  /// plannerMs, uiMs filled in by the App); updates the means, the worst and fps.
  void endFrame(const Perf& frame);
  void setStartupMs(double ms) { perf_.startupMs = ms; }
  const Perf& perf() const { return perf_; }
  std::int64_t frames() const { return frames_; }

  /// The "Performance" section: the figures, the map size and searched cells, and the switch that
  /// rebuilds the heat map every frame.
  void draw(int mapWidth, int mapHeight, std::size_t searchedCells, bool& rebuildEveryFrame) const;
  /// state().perf: the figures in ms (`bench` is the rebuild switch).
  nlohmann::ordered_json toJson(bool bench) const;

 private:
  Perf perf_;
  std::vector<double> frameTimes_, cpuTimes_, textureUiTimes_;
  std::size_t cursor_ = 0;
  std::chrono::steady_clock::time_point lastFrame_;
  std::int64_t frames_ = 0;
};

}  // namespace fieldstar::app
