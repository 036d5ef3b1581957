// fieldstar demo: the notices overlay.
#include "notices.hpp"

#include "options.hpp"

#include <algorithm>

namespace fieldstar::app {

namespace {
constexpr std::size_t kMaxNotices = 8;
}

Notices::Notices(std::vector<std::string> lines) {
  for (std::string& line : lines) add(std::move(line));
}

void Notices::add(std::string text) {
  std::string message = messageLine(text);  // state() writes the lines as JSON: one line of valid UTF-8 each
  if (std::find(lines_.begin(), lines_.end(), message) == lines_.end()) lines_.push_back(std::move(message));
  if (lines_.size() > kMaxNotices) lines_.erase(lines_.begin());
}

void Notices::draw(ItemRects& items, const Layout& layout, OverlayPlacer& overlays) {
  if (lines_.empty()) return;
  using Corner = OverlayPlacer::Corner;
  overlays.place("notices", {Corner::TopLeft, Corner::TopRight, Corner::BottomLeft, Corner::BottomRight});
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.35f, 0.25f, 0.02f, 0.95f));
  ImGui::Begin("##notices", nullptr, kOverlayFlags);
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + std::max(120.0f, layout.map.width() - 40.0f));
  for (const std::string& n : lines_) ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.3f, 1.0f), "notice: %s", n.c_str());
  ImGui::PopTextWrapPos();
  if (ImGui::SmallButton("dismiss")) lines_.clear();
  items.track("notice-dismiss");
  items.trackWindow("notices");
  overlays.drawn("notices");
  ImGui::End();
  ImGui::PopStyleColor();
}

}  // namespace fieldstar::app
