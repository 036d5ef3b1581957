// fieldstar demo: frame statistics.
#include "frame_stats.hpp"

#include "timing.hpp"

#include <algorithm>

namespace fieldstar::app {

namespace {
constexpr std::size_t kWindow = 120;        // frames in the means
constexpr std::int64_t kWarmUpFrames = 10;  // left out: fonts, shaders, textures and the first heat map
}  // namespace

FrameStats::FrameStats()
    : frameTimes_(kWindow, 0.0), cpuTimes_(kWindow, 0.0), textureUiTimes_(kWindow, 0.0), lastFrame_(Clock::now()) {}

void FrameStats::endFrame(const Perf& f) {
  const double startup = perf_.startupMs, fps = perf_.fps;
  perf_ = f;
  perf_.startupMs = startup;
  perf_.fps = fps;
  perf_.cpuMs = perf_.frameMs - perf_.renderMs;
  ++frames_;
  if (frames_ > kWarmUpFrames) {
    frameTimes_[cursor_] = perf_.frameMs;
    cpuTimes_[cursor_] = perf_.cpuMs;
    textureUiTimes_[cursor_] = perf_.textureMs + perf_.uiMs;
    cursor_ = (cursor_ + 1) % frameTimes_.size();
  }
  const std::size_t n = std::max<std::size_t>(
      1, std::min<std::size_t>(std::size_t(std::max<std::int64_t>(0, frames_ - kWarmUpFrames)), frameTimes_.size()));
  double sum = 0.0, mx = 0.0, cpu = 0.0, texUi = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += frameTimes_[i];
    cpu += cpuTimes_[i];
    texUi += textureUiTimes_[i];
    mx = std::max(mx, frameTimes_[i]);
  }
  perf_.frameAvgMs = sum / double(n);
  perf_.cpuAvgMs = cpu / double(n);
  perf_.textureUiAvgMs = texUi / double(n);
  perf_.frameMaxMs = mx;
  const double dt = msSince(lastFrame_);
  lastFrame_ = Clock::now();
  if (dt > 0.0) perf_.fps = perf_.fps <= 0.0 ? 1000.0 / dt : 0.9 * perf_.fps + 0.1 * (1000.0 / dt);
}

void FrameStats::draw(int mapWidth, int mapHeight, std::size_t searchedCells, bool& rebuildEveryFrame) const {
  const Perf& p = perf_;
  ImGui::Text("frame %.2f ms (avg %.2f, max %.2f)", p.frameMs, p.frameAvgMs, p.frameMaxMs);
  ImGui::Text("CPU %.2f ms (avg %.2f), GL submit %.2f ms", p.cpuMs, p.cpuAvgMs, p.renderMs);
  ImGui::Text("texture %.2f ms, heat map %.2f ms", p.textureMs, p.fieldMs);
  ImGui::Text("planner %.2f ms, UI %.2f ms, %.0f fps", p.plannerMs, p.uiMs, p.fps);
  ImGui::Text("map %d x %d, %zu searched cells", mapWidth, mapHeight, searchedCells);
  ImGui::Checkbox("rebuild the heat map every frame", &rebuildEveryFrame);
}

nlohmann::ordered_json FrameStats::toJson(bool bench) const {
  const Perf& p = perf_;
  return {{"frame_ms", p.frameMs},
          {"frame_avg_ms", p.frameAvgMs},
          {"frame_max_ms", p.frameMaxMs},
          {"cpu_ms", p.cpuMs},
          {"cpu_avg_ms", p.cpuAvgMs},
          {"texture_ms", p.textureMs},
          {"texture_ui_avg_ms", p.textureUiAvgMs},
          {"upload_ms", p.uploadMs},
          {"field_image_ms", p.fieldMs},
          {"planner_ms", p.plannerMs},
          {"ui_ms", p.uiMs},
          {"render_ms", p.renderMs},
          {"startup_ms", p.startupMs},
          {"fps", p.fps},
          {"bench", bench}};
}

}  // namespace fieldstar::app
