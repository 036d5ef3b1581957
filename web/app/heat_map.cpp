// fieldstar demo: the heat map.
#include "heat_map.hpp"

#include "gl.hpp"
#include "timing.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <cstdio>

namespace fieldstar::app {

namespace {
/// Below these map sizes [px] the minimal and compact legends take one line.
constexpr float kOneLineBelowHeight = 320.0f;
constexpr float kOneLineBelowWidth = 420.0f;
}  // namespace

HeatMap::HeatMap(const Session& session, const Layers& layers, bool bench) : session_(session), layers_(layers), bench_(bench) {
  image_.setShowSearch(layers_.search);
}

HeatMap::~HeatMap() { releaseTexture(); }

void HeatMap::releaseTexture() {
  if (texture_ != 0) {
    GLuint t = texture_;
    glDeleteTextures(1, &t);
  }
  texture_ = 0;
  textureW_ = textureH_ = 0;
}

void HeatMap::setLayers(const Layers& layers) {
  if (layers.field != layers_.field || layers.cost != layers_.cost) dirty_ = true;
  layers_ = layers;
  image_.setShowSearch(layers_.search);
}

void HeatMap::refresh() {
  const OccupancyGrid& grid = session_.world().grid();
  if (dirty_ || (bench_ && !computedThisFrame_) || image_.empty() || image_.width() != grid.width() ||
      image_.height() != grid.height()) {
    // The planners' cost layer (terrain and inflation): the total potential's cost term, and what
    // the cost layer shows (cost 1 everywhere when there is neither).
    const CostMap* terrain = session_.scene().costs.empty() ? nullptr : &session_.scene().costs;
    image_.compute(session_.world(), fieldParamsFor(session_.config()), session_.query().goal, layers_.field,
                   session_.planningCosts(), layers_.cost, terrain);
    imageHasCosts_ = session_.planningCosts() != nullptr;
    dirty_ = false;
    computedThisFrame_ = true;
  }
}

void HeatMap::updateTexture() {
  const auto t0 = Clock::now();
  refresh();  // a layer switched in the UI of the last frame
  const int w = image_.width(), h = image_.height();
  if (texture_ == 0) {
    GLuint t = 0;
    glGenTextures(1, &t);
    texture_ = t;
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    textureW_ = textureH_ = 0;
  }
  glBindTexture(GL_TEXTURE_2D, GLuint(texture_));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  int y0 = 0, y1 = -1;
  const auto tUpload = Clock::now();
  if (w != textureW_ || h != textureH_) {
    image_.takeDirty(y0, y1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, image_.pixels());
    textureW_ = w;
    textureH_ = h;
  } else if (image_.takeDirty(y0, y1)) {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, y0, w, y1 - y0 + 1, GL_RGBA, GL_UNSIGNED_BYTE,
                    image_.pixels() + std::size_t(y0) * std::size_t(w) * 4);
  }
  uploadMs_ = msSince(tUpload);
  textureMs_ = msSince(t0) + (computedThisFrame_ ? image_.computeMs() : 0.0);
  computedThisFrame_ = false;
}

bool HeatMap::onKey(SDL_Keycode key) {
  Layers l = layers_;
  switch (key) {
    case SDLK_0: l.field = FieldLayer::None; break;
    case SDLK_1: l.field = FieldLayer::Total; break;
    case SDLK_2: l.field = FieldLayer::Attractive; break;
    case SDLK_3: l.field = FieldLayer::Repulsive; break;
    case SDLK_a: l.arrows = !l.arrows; break;
    default: return false;
  }
  setLayers(l);
  return true;
}

void HeatMap::drawLayers(ItemRects& items) {
  Layers l = layers_;
  auto radio = [&](const char* label, FieldLayer f, const char* id) {
    if (ImGui::RadioButton(label, l.field == f)) l.field = f;
    items.track(id);
  };
  radio("total", FieldLayer::Total, "layer:total");
  ImGui::SameLine();
  radio("attractive", FieldLayer::Attractive, "layer:attractive");
  ImGui::SameLine();
  radio("repulsive", FieldLayer::Repulsive, "layer:repulsive");
  ImGui::SameLine();
  radio("none", FieldLayer::None, "layer:none");
  auto check = [&](const char* label, bool& flag, const char* id) {
    ImGui::Checkbox(label, &flag);
    items.track(id);
  };
  check("arrows", l.arrows, "layer:arrows");
  ImGui::SameLine();
  check("search", l.search, "layer:search");
  ImGui::SameLine();
  check("path", l.path, "layer:path");
  check("markers", l.markers, "layer:markers");
  ImGui::SameLine();
  check("basin", l.basin, "layer:basin");
  ImGui::SameLine();
  check("raw path", l.raw, "layer:raw");
  check("legend", l.legend, "layer:legend");
  ImGui::SameLine();
  check("cost##layer", l.cost, "layer:cost");
  ImGui::SameLine();
  check("steps", l.steps, "layer:steps");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The modified APF's long steps and the disc around each start the distance field proved free");
  setLayers(l);
}

void HeatMap::drawOnMap(const MapCanvas& canvas) const {
  const OccupancyGrid& grid = session_.world().grid();
  const ImVec2 a = canvas.view.toScreen(Vec2(-0.5, -0.5));
  const ImVec2 b = canvas.view.toScreen(Vec2(grid.width() - 0.5, grid.height() - 0.5));
  canvas.drawList->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture_)), a, b);
  if (layers_.arrows) drawArrows(canvas);
}

void HeatMap::drawArrows(const MapCanvas& canvas) const {
  const OccupancyGrid& grid = session_.world().grid();
  const View& view = canvas.view;
  ImDrawList* dl = canvas.drawList;
  const PotentialField field =
      PotentialField(session_.world().distance(), fieldParamsFor(session_.config()), session_.query().goal)
          .withCosts(session_.planningCosts());
  int k = std::max(1, int(std::ceil(26.0f / view.scale)));
  const Vec2 c0 = view.toCell(ImVec2(canvas.area.x0, canvas.area.y0)), c1 = view.toCell(ImVec2(canvas.area.x1, canvas.area.y1));
  int x0 = std::max(0, int(std::floor(c0.x()))), y0 = std::max(0, int(std::floor(c0.y())));
  int x1 = std::min(grid.width() - 1, int(std::ceil(c1.x()))), y1 = std::min(grid.height() - 1, int(std::ceil(c1.y())));
  while (double((x1 - x0) / k + 1) * double((y1 - y0) / k + 1) > 2500.0) ++k;
  x0 -= x0 % k;
  y0 -= y0 % k;
  const ImDrawListFlags saved = dl->Flags;
  dl->Flags &= ~ImDrawListFlags_AntiAliasedLines;
  const ImU32 col = IM_COL32(255, 255, 255, 190);
  const float len = 0.8f * float(k) * view.scale;
  for (int y = y0 + k / 2; y <= y1; y += k) {
    for (int x = x0 + k / 2; x <= x1; x += k) {
      if (grid.blocked(x, y)) continue;
      const Vec2 p(x, y);
      Vec2 f;
      switch (layers_.field) {
        case FieldLayer::Attractive: f = field.attractiveForce(p); break;
        case FieldLayer::Repulsive: f = field.repulsiveForce(p); break;
        default: f = field.force(p); break;
      }
      const double n = f.norm();
      if (!(n > 1e-12)) continue;
      const ImVec2 d(float(f.x() / n), float(f.y() / n));
      const ImVec2 s = view.toScreen(p);
      const ImVec2 from(s.x - d.x * len * 0.5f, s.y - d.y * len * 0.5f), to(s.x + d.x * len * 0.5f, s.y + d.y * len * 0.5f);
      dl->AddLine(from, to, col, 1.0f);
      const float hl = len * 0.32f;
      const ImVec2 l(to.x - hl * (d.x * 0.87f - d.y * 0.5f), to.y - hl * (d.y * 0.87f + d.x * 0.5f));
      const ImVec2 r(to.x - hl * (d.x * 0.87f + d.y * 0.5f), to.y - hl * (d.y * 0.87f - d.x * 0.5f));
      dl->AddLine(to, l, col, 1.0f);
      dl->AddLine(to, r, col, 1.0f);
    }
  }
  dl->Flags = saved;
}

void HeatMap::drawColourBar(float width, bool oneLine) const {
  const float h = 12.0f;
  char loText[32], hiText[32];
  std::snprintf(loText, sizeof loText, "%.2g", image_.low());
  std::snprintf(hiText, sizeof hiText, "%.3g", image_.high());
  if (oneLine) {
    ImGui::TextUnformatted(loText);
    ImGui::SameLine();
  }
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(width, h));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const auto& lut = image_.colorMap();
  constexpr int pieces = 32;
  for (int i = 0; i < pieces; ++i) {
    const ImU32 c0 = toU32(lut[std::size_t(i * 255 / pieces)]), c1 = toU32(lut[std::size_t((i + 1) * 255 / pieces)]);
    const float x0 = p.x + width * float(i) / pieces, x1 = p.x + width * float(i + 1) / pieces;
    dl->AddRectFilledMultiColor(ImVec2(x0, p.y), ImVec2(x1, p.y + h), c0, c1, c1, c0);
  }
  // Decade ticks (none for a flat cost layer).
  const double l0 = std::log10(image_.low()), l1 = std::log10(image_.high());
  for (double d = std::ceil(l0); l1 > l0 && d <= l1; d += 1.0) {
    const float x = p.x + width * float((d - l0) / (l1 - l0));
    dl->AddLine(ImVec2(x, p.y + h - 4), ImVec2(x, p.y + h), IM_COL32(0, 0, 0, 255), 1.0f);
  }
  if (oneLine) {
    ImGui::SameLine();
    ImGui::TextUnformatted(hiText);
    return;
  }
  ImGui::TextUnformatted(loText);
  ImGui::SameLine(width - ImGui::CalcTextSize(hiText).x + ImGui::GetStyle().WindowPadding.x);
  ImGui::TextUnformatted(hiText);
}

bool HeatMap::legendOnOneLine(const Layout& layout) const {
  return (layout.minimal || layout.compact) &&
         (layout.map.height() < kOneLineBelowHeight || layout.map.width() < kOneLineBelowWidth);
}

float HeatMap::barLegendHeight(const Layout& layout) const {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float line = ImGui::GetTextLineHeight(), bar = 12.0f;
  const bool hasBar = image_.showsCost() || (layers_.field != FieldLayer::None && image_.hasRange());
  const float content = !hasBar                   ? 0.0f
                        : legendOnOneLine(layout) ? std::max(line, bar)
                                                  : 2.0f * line + bar + 2.0f * style.ItemSpacing.y;
  return content + 2.0f * style.WindowPadding.y;
}

void HeatMap::drawLegend(const Layout& layout, bool runPathShown, OverlayPlacer& overlays) {
  using Corner = OverlayPlacer::Corner;
  overlays.place("legend", {Corner::BottomRight, Corner::BottomLeft, Corner::TopRight, Corner::TopLeft});
  ImGui::SetNextWindowBgAlpha(0.78f);
  ImGui::Begin("##legend", nullptr, kOverlayFlags);
  const bool barOnly = layout.minimal || layout.compact;  // the embedded view, a phone: the colour bar only
  // A small map (a docs column, a phone held sideways): title, bar and range on one line.
  const bool oneLine = legendOnOneLine(layout);
  const bool costBar = image_.showsCost();
  if (costBar || (layers_.field != FieldLayer::None && image_.hasRange())) {
    const std::string field(fieldLayerName(layers_.field));
    if (oneLine) ImGui::Text("%s (log)", costBar ? "cost" : field.c_str());
    else if (costBar)
      ImGui::TextUnformatted(barOnly ? "planning cost, log scale" : "planning cost (terrain, inflation), log scale");
    else ImGui::Text("%s potential, log scale", field.c_str());
    if (oneLine) ImGui::SameLine();
    // At most 45 % of a narrow map's width (a quarter on one line) [px].
    drawColourBar(
        oneLine ? std::clamp(0.25f * layout.map.width(), 60.0f, 120.0f) : std::clamp(0.45f * layout.map.width(), 100.0f, 220.0f),
        oneLine);
  }
  auto key = [&](Color c, const char* label, bool dot) {
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    if (dot) dl->AddCircleFilled(ImVec2(p.x + 9, p.y + 7), 5.0f, toU32(c));
    else dl->AddLine(ImVec2(p.x, p.y + 7), ImVec2(p.x + 18, p.y + 7), toU32(c), 3.0f);
    ImGui::Dummy(ImVec2(20, 13));
    ImGui::SameLine();
    ImGui::TextUnformatted(label);
  };
  if (barOnly) {
    overlays.drawn("legend");
    ImGui::End();
    return;
  }
  if (runPathShown) {
    key(palette::apfPath, "APF segment", false);
    ImGui::SameLine();
    key(palette::astarPath, "A* segment", false);
    key(Color{250, 170, 150, 255}, "A* search area", false);
    ImGui::SameLine();
    key(palette::thetaPath, "Theta*", false);
    key(palette::localMinimum, "local minimum", true);
    ImGui::SameLine();
    key(palette::borderPoint, "border point", true);
    key(palette::basin, "basin being escaped", false);
    ImGui::SameLine();
    key(palette::rawPath, "before shortening", false);
  }
  key(palette::start, "start", true);
  ImGui::SameLine();
  key(palette::goal, "goal", true);
  if (!costBar && !session_.scene().costs.empty()) key(Color{140, 90, 40, 255}, "terrain cost > 1 (brown)", false);
  overlays.drawn("legend");
  ImGui::End();
}

}  // namespace fieldstar::app
