// fieldstar::io: SVG figures (the CLI's plan/simulate --format svg, the demo's "Save SVG"). Everything is laid out in pixels (the
// map is scaled so its longer side is 800 px); the heat map and the search area are embedded PNGs, one pixel per cell, so the
// file stays small whatever the path looks like.
#include "fieldstar/io/svg.hpp"

#include "fieldstar/colormap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <sstream>
#include <utility>

namespace fieldstar::io {

namespace {

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  char small[256];
  const int n = std::vsnprintf(small, sizeof small, fmt, args);
  va_end(args);
  if (n < 0) return {};
  if (std::size_t(n) < sizeof small) return std::string(small, std::size_t(n));
  std::string out(std::size_t(n), '\0');
  va_start(args, fmt);
  std::vsnprintf(out.data(), out.size() + 1, fmt, args);
  va_end(args);
  return out;
}

constexpr double kMapPixels = 800.0;  // longer map side [px]
constexpr double kMargin = 12.0;
constexpr double kTitleHeight = 48.0;
constexpr double kLegendWidth = 132.0;
constexpr double kFont = 12.0;
constexpr std::size_t kMaxImageCells = 4'000'000;  // bigger maps are subsampled in the PNGs

// The heat map: Viridis (fieldstar/colormap.hpp, the demo's too), lightened towards white so the
// paths stay readable on paper.
constexpr double kLighten = 0.35;

Color heatColor(double t) {
  const ColorF v = viridisF(t);
  auto lighten = [](double x) { return std::uint8_t(std::lround(x * (1.0 - kLighten) + 255.0 * kLighten)); };
  Color c;
  c.r = lighten(v.r);
  c.g = lighten(v.g);
  c.b = lighten(v.b);
  return c;
}

std::string hex(Color c) { return format("#%02x%02x%02x", c.r, c.g, c.b); }
std::string num(double v) { return format("%.2f", v); }

struct Layout {
  int width = 0, height = 0;  // cells
  double scale = 1.0;         // px per cell
  double ox = kMargin, oy = kTitleHeight;
  double X(double x) const { return ox + (x + 0.5) * scale; }
  double Y(double y) const { return oy + (y + 0.5) * scale; }
  double mapW() const { return width * scale; }
  double mapH() const { return height * scale; }
};

double textWidth(const std::string& s, double font) { return double(s.size()) * font * 0.56; }

void text(std::ostringstream& out, double x, double y, const std::string& s, double size = kFont, const char* extra = "") {
  out << "<text x=\"" << num(x) << "\" y=\"" << num(y) << "\" font-size=\"" << num(size) << "\"" << extra << ">" << xmlEscape(s)
      << "</text>\n";
}

void circle(std::ostringstream& out, double x, double y, double r, Color fill, const std::string& stroke, double strokeWidth) {
  out << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"" << num(r) << "\" fill=\"" << hex(fill) << "\" stroke=\""
      << stroke << "\" stroke-width=\"" << num(strokeWidth) << "\"/>\n";
}

void diamond(std::ostringstream& out, double x, double y, double r, Color fill) {
  out << "<polygon points=\"" << num(x) << "," << num(y - r) << " " << num(x + r) << "," << num(y) << " " << num(x) << ","
      << num(y + r) << " " << num(x - r) << "," << num(y) << "\" fill=\"" << hex(fill)
      << "\" stroke=\"#000\" stroke-width=\"1\"/>\n";
}

void polyline(std::ostringstream& out, const Layout& L, const std::vector<Vec2>& path, int first, int last,
              const std::string& stroke, double width, double opacity) {
  if (last <= first) return;
  out << "<polyline fill=\"none\" stroke=\"" << stroke << "\" stroke-width=\"" << num(width)
      << "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";
  if (opacity < 1.0) out << " stroke-opacity=\"" << num(opacity) << "\"";
  out << " points=\"";
  for (int i = first; i <= last; ++i) out << (i == first ? "" : " ") << num(L.X(path[i].x())) << "," << num(L.Y(path[i].y()));
  out << "\"/>\n";
}

// The document's opening: XML prolog, the svg element of totalW x totalH, title, description,
// `defs` (may be empty), the white page and the two heading lines.
void openDocument(std::ostringstream& out, double totalW, double totalH, const std::string& title, const std::string& subtitle,
                  const std::string& defs, double ox) {
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" version=\"1.1\" width=\""
      << std::lround(totalW) << "\" height=\"" << std::lround(totalH) << "\" viewBox=\"0 0 " << num(totalW) << " " << num(totalH)
      << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
  out << "<title>" << xmlEscape(title) << "</title>\n";
  out << "<desc>" << xmlEscape(subtitle) << "</desc>\n";
  out << defs;
  out << "<rect x=\"0\" y=\"0\" width=\"" << num(totalW) << "\" height=\"" << num(totalH) << "\" fill=\"#ffffff\"/>\n";
  text(out, ox, 20.0, title, 15.0, " font-weight=\"bold\"");
  text(out, ox, 38.0, subtitle, kFont);
}

// A map-sized pixel image (pixelated, PNG of `channels` 3 or 4) as <image id=...>.
void mapImage(std::ostringstream& out, const Layout& L, const char* id, int iw, int ih, int channels,
              const std::vector<std::uint8_t>& pixels) {
  out << "<image id=\"" << id << "\" x=\"" << num(L.ox) << "\" y=\"" << num(L.oy) << "\" width=\"" << num(L.mapW())
      << "\" height=\"" << num(L.mapH())
      << "\" preserveAspectRatio=\"none\" image-rendering=\"optimizeSpeed\" style=\"image-rendering:pixelated\""
      << " xlink:href=\"data:image/png;base64," << encodePngBase64(iw, ih, channels, pixels) << "\"/>\n";
}

// The map's frame.
void mapFrame(std::ostringstream& out, const Layout& L) {
  out << "<rect x=\"" << num(L.ox) << "\" y=\"" << num(L.oy) << "\" width=\"" << num(L.mapW()) << "\" height=\"" << num(L.mapH())
      << "\" fill=\"none\" stroke=\"#444\" stroke-width=\"1\"/>\n";
}

std::string tickLabel(int k) {
  static const char* kLabels[] = {"1", "10", "100", "1000"};
  return k < 4 ? kLabels[k] : "1e" + std::to_string(k);
}

}  // namespace

std::string xmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters are not allowed in XML 1.0 (tab, newline and CR are).
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') out += ' ';
        else out += ch;
    }
  }
  return out;
}

namespace {

/// The heat map's pixels: log10(1 + U) of the total potential at every free cell centre, one pixel
/// per `sub` x `sub` cells (sub > 1 only on maps above kMaxImageCells).
struct HeatImage {
  int sub = 1, iw = 0, ih = 0;    // cells per pixel side; image size [px]
  double vmax = 1.0, umax = 0.0;  // the largest log10(1 + U) and U drawn
  std::vector<std::uint8_t> rgb;
};

HeatImage heatImage(const SvgScene& s, const Layout& L, bool tinted) {
  const OccupancyGrid& grid = *s.grid;
  const PotentialField field = PotentialField(*s.distance, s.field, s.goal).withCosts(s.costs);
  HeatImage h;
  int sub = 1;
  while (std::size_t((L.width + sub - 1) / sub) * std::size_t((L.height + sub - 1) / sub) > kMaxImageCells) ++sub;
  const int iw = (L.width + sub - 1) / sub, ih = (L.height + sub - 1) / sub;
  std::vector<double> heat(std::size_t(iw) * std::size_t(ih), -1.0);
  double vmax = 0.0, umax = 0.0;
  for (int j = 0; j < ih; ++j)
    for (int i = 0; i < iw; ++i) {
      const int x = i * sub, y = j * sub;
      if (grid.blocked(x, y)) continue;
      const double u = field.potentialAtCell(x, y);
      const double v = std::log10(1.0 + std::max(0.0, u));
      if (!std::isfinite(v)) continue;
      heat[std::size_t(j) * std::size_t(iw) + std::size_t(i)] = v;
      vmax = std::max(vmax, v);
      umax = std::max(umax, u);
    }
  if (vmax <= 0.0) vmax = 1.0;
  h.rgb.resize(std::size_t(iw) * std::size_t(ih) * 3);
  for (std::size_t k = 0; k < heat.size(); ++k) {
    Color c = heat[k] < 0.0 ? palette::obstacle : heatColor(heat[k] / vmax);
    if (tinted && heat[k] >= 0.0) {
      const int x = int(k % std::size_t(iw)) * sub, y = int(k / std::size_t(iw)) * sub;
      c = tintForTerrain(c, s.terrain->cost(x, y));
    }
    h.rgb[3 * k] = c.r;
    h.rgb[3 * k + 1] = c.g;
    h.rgb[3 * k + 2] = c.b;
  }
  h.sub = sub;
  h.iw = iw;
  h.ih = ih;
  h.vmax = vmax;
  h.umax = umax;
  return h;
}

/// The search area overlay (RGBA, the heat map's size) and how many cells the search expanded;
/// empty without an expanded set of the map's size.
struct SearchImage {
  std::size_t searched = 0;
  std::vector<std::uint8_t> rgba;
};

SearchImage searchImage(const SvgScene& s, const Layout& L, const HeatImage& h) {
  const OccupancyGrid& grid = *s.grid;
  SearchImage out;
  if (s.expanded.size() != grid.cellCount()) return out;
  out.rgba.assign(std::size_t(h.iw) * std::size_t(h.ih) * 4, 0);
  for (int y = 0; y < L.height; ++y)
    for (int x = 0; x < L.width; ++x) {
      if (!s.expanded[grid.index(x, y)]) continue;
      ++out.searched;
      const std::size_t k = std::size_t(y / h.sub) * std::size_t(h.iw) + std::size_t(x / h.sub);
      out.rgba[4 * k] = palette::searchArea.r;
      out.rgba[4 * k + 1] = palette::searchArea.g;
      out.rgba[4 * k + 2] = palette::searchArea.b;
      out.rgba[4 * k + 3] = palette::searchArea.a;
    }
  return out;
}

/// One entry of the key under the map: a symbol and its label.
struct KeyItem {
  enum Kind { Line, Square, Dot, Diamond, Ring } kind;
  Color color;
  std::string label;
};

/// The key's entries: the segment kinds the path has, the search area, the events, start, goal,
/// obstacles and (with a terrain) the dearest cost.
std::vector<KeyItem> keyItems(const SvgScene& s, std::size_t searched, bool tinted) {
  const OccupancyGrid& grid = *s.grid;
  const PlanResult& r = *s.result;
  bool hasApf = false, hasAStar = false, hasTheta = false;
  for (const Segment& seg : r.segments) {
    const std::string n = std::string(segmentName(seg.algorithm));
    hasApf |= n == "apf";
    hasAStar |= n == "astar" || n == "jps";
    hasTheta |= n == "theta";
  }
  if (r.segments.empty() && r.path.size() > 1) {
    const std::string n = std::string(segmentName(r.algorithm));
    hasApf |= n == "apf";
    hasAStar |= n == "astar" || n == "jps";
    hasTheta |= n == "theta";
  }
  const int minima = r.countEvents(EventType::LocalMinimum);
  const int borders = r.countEvents(EventType::BorderPoint);
  const int rejected = r.countEvents(EventType::BorderRejected);
  std::vector<KeyItem> key;
  if (hasApf) key.push_back({KeyItem::Line, palette::apfPath, "APF segment"});
  if (hasAStar) key.push_back({KeyItem::Line, palette::astarPath, "A* segment"});
  if (hasTheta) key.push_back({KeyItem::Line, palette::thetaPath, "Theta* segment"});
  if (searched > 0)
    key.push_back({KeyItem::Square, palette::searchArea, "A* search area (" + std::to_string(searched) + " cells)"});
  key.push_back({KeyItem::Dot, palette::localMinimum, "local minimum (" + std::to_string(minima) + ")"});
  key.push_back({KeyItem::Diamond, palette::borderPoint, "border point (" + std::to_string(borders) + ")"});
  if (rejected > 0) key.push_back({KeyItem::Ring, palette::borderPoint, "rejected border (" + std::to_string(rejected) + ")"});
  key.push_back({KeyItem::Dot, palette::start, "start"});
  key.push_back({KeyItem::Dot, palette::goal, "goal"});
  key.push_back({KeyItem::Square, palette::obstacle, "obstacle"});
  if (tinted) {
    double dearest = 1.0;
    for (std::size_t i = 0; i < s.terrain->cellCount(); ++i)
      if (grid.cells()[i] == 0) dearest = std::max(dearest, s.terrain->cost(i));
    if (dearest > 1.0) {
      key.push_back({KeyItem::Square, tintForTerrain(Color{255, 255, 255, 255}, kTerrainTintFullCost),
                     "terrain cost above 1 (up to " + format("%.3g", dearest) + ")"});
    }
  }
  return key;
}

constexpr double kKeyRowHeight = 20.0;  // [px]

/// Flows the key's items into rows no wider than the map: each item's (x [px], row).
std::vector<std::pair<double, int>> placeKey(const std::vector<KeyItem>& key, const Layout& L) {
  std::vector<std::pair<double, int>> placed;
  double x = L.ox;
  int row = 0;
  for (const KeyItem& item : key) {
    const double w = 26.0 + textWidth(item.label, kFont) + 18.0;
    if (x > L.ox && x + w > L.ox + std::max(L.mapW(), 420.0)) {
      x = L.ox;
      ++row;
    }
    placed.emplace_back(x, row);
    x += w;
  }
  return placed;
}

/// The <defs> with the heat map's colour ramp, for the legend's bar.
std::string heatGradientDefs() {
  std::ostringstream defs;
  defs << "<defs><linearGradient id=\"heat\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">\n";
  for (int k = 0; k <= 16; ++k)
    defs << "<stop offset=\"" << num(k / 16.0) << "\" stop-color=\"" << hex(heatColor(k / 16.0)) << "\"/>\n";
  defs << "</linearGradient></defs>\n";
  return defs.str();
}

/// The path: a white halo, then each segment in its algorithm's colour.
void writePath(std::ostringstream& out, const Layout& L, const PlanResult& r) {
  out << "<g id=\"path\">\n";
  if (r.path.size() > 1) {
    polyline(out, L, r.path, 0, int(r.path.size()) - 1, "#ffffff", 5.0, 0.8);
    if (r.segments.empty()) {
      polyline(out, L, r.path, 0, int(r.path.size()) - 1, hex(colorFor(r.algorithm)), 2.5, 1.0);
    } else {
      for (const Segment& seg : r.segments) {
        const int first = std::clamp(seg.first, 0, int(r.path.size()) - 1);
        const int last = std::clamp(seg.last, 0, int(r.path.size()) - 1);
        polyline(out, L, r.path, first, last, hex(colorFor(seg.algorithm)), 2.5, 1.0);
      }
    }
  }
  out << "</g>\n";
}

/// Rejected borders, local minima, border points, start and goal.
void writeMarkers(std::ostringstream& out, const Layout& L, const SvgScene& s) {
  const PlanResult& r = *s.result;
  out << "<g id=\"markers\">\n";
  for (const Event& e : r.events) {
    if (e.type == EventType::BorderRejected) {
      out << "<circle cx=\"" << num(L.X(e.at.x())) << "\" cy=\"" << num(L.Y(e.at.y())) << "\" r=\"4\" fill=\"none\" stroke=\""
          << hex(palette::borderPoint) << "\" stroke-width=\"1.5\"/>\n";
    }
  }
  for (const Event& e : r.events)
    if (e.type == EventType::LocalMinimum) circle(out, L.X(e.at.x()), L.Y(e.at.y()), 6.0, palette::localMinimum, "#000", 1.0);
  for (const Event& e : r.events)
    if (e.type == EventType::BorderPoint) diamond(out, L.X(e.at.x()), L.Y(e.at.y()), 7.0, palette::borderPoint);
  circle(out, L.X(s.start.x()), L.Y(s.start.y()), 7.0, palette::start, "#ffffff", 2.0);
  circle(out, L.X(s.goal.x()), L.Y(s.goal.y()), 7.0, palette::goal, "#ffffff", 2.0);
  out << "</g>\n";
}

/// Where the colour legend's bar sits, right of the map [px].
struct LegendBar {
  double x, top, height, width;
};

/// The colour legend: log10(1 + U), ticks at powers of ten.
void writePotentialLegend(std::ostringstream& out, const Layout& L, const LegendBar& bar, const HeatImage& h) {
  out << "<g id=\"legend\">\n";
  text(out, bar.x, L.oy + 10.0, "total potential U", kFont, " font-weight=\"bold\"");
  out << "<rect x=\"" << num(bar.x) << "\" y=\"" << num(bar.top) << "\" width=\"" << num(bar.width) << "\" height=\""
      << num(bar.height) << "\" fill=\"url(#heat)\" stroke=\"#444\" stroke-width=\"0.8\"/>\n";
  auto tick = [&](double v, const std::string& label) {
    const double y = bar.top + bar.height * (1.0 - std::clamp(v / h.vmax, 0.0, 1.0));
    out << "<line x1=\"" << num(bar.x + bar.width) << "\" y1=\"" << num(y) << "\" x2=\"" << num(bar.x + bar.width + 5)
        << "\" y2=\"" << num(y) << "\" stroke=\"#444\" stroke-width=\"1\"/>\n";
    text(out, bar.x + bar.width + 8.0, y + 4.0, label, 11.0);
  };
  tick(0.0, "0");
  for (int k = 0; std::pow(10.0, k) <= h.umax && k < 40; ++k) tick(std::log10(1.0 + std::pow(10.0, k)), tickLabel(k));
  text(out, bar.x, bar.top + bar.height + 18.0, "log scale, 1 + U", 11.0);
  text(out, bar.x, bar.top + bar.height + 33.0, format("max %.3g", h.umax), 11.0);
  out << "</g>\n";
}

/// The key's symbols and labels at their places (placeKey), rows from `keyTop` [px] down.
void writeKey(std::ostringstream& out, const std::vector<KeyItem>& key, const std::vector<std::pair<double, int>>& placed,
              double keyTop) {
  out << "<g id=\"key\">\n";
  for (std::size_t k = 0; k < key.size(); ++k) {
    const KeyItem& item = key[k];
    const double x = placed[k].first, y = keyTop + placed[k].second * kKeyRowHeight + 10.0;
    switch (item.kind) {
      case KeyItem::Line:
        out << "<line x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\"" << num(x + 20) << "\" y2=\"" << num(y)
            << "\" stroke=\"" << hex(item.color) << "\" stroke-width=\"3\"/>\n";
        break;
      case KeyItem::Square:
        out << "<rect x=\"" << num(x + 3) << "\" y=\"" << num(y - 7) << "\" width=\"14\" height=\"14\" fill=\"" << hex(item.color)
            << "\"" << (item.color.a < 255 ? " fill-opacity=\"" + num(item.color.a / 255.0) + "\"" : "")
            << " stroke=\"#444\" stroke-width=\"0.5\"/>\n";
        break;
      case KeyItem::Dot: circle(out, x + 10, y, 6.0, item.color, "#000", 0.8); break;
      case KeyItem::Diamond: diamond(out, x + 10, y, 7.0, item.color); break;
      case KeyItem::Ring:
        out << "<circle cx=\"" << num(x + 10) << "\" cy=\"" << num(y) << "\" r=\"4\" fill=\"none\" stroke=\"" << hex(item.color)
            << "\" stroke-width=\"1.5\"/>\n";
        break;
    }
    text(out, x + 26.0, y + 4.0, item.label, kFont);
  }
  out << "</g>\n";
}

}  // namespace

std::string renderSvg(const SvgScene& s) {
  const OccupancyGrid& grid = *s.grid;
  Layout L;
  L.width = grid.width();
  L.height = grid.height();
  L.scale = kMapPixels / double(std::max(L.width, L.height));

  const bool tinted = s.terrain != nullptr && s.terrain->cellCount() == grid.cellCount();
  const HeatImage heat = heatImage(s, L, tinted);
  const SearchImage search = searchImage(s, L, heat);
  const std::vector<KeyItem> key = keyItems(s, search.searched, tinted);
  const double keyTop = L.oy + L.mapH() + 10.0;
  const std::vector<std::pair<double, int>> placed = placeKey(key, L);
  const int rows = placed.empty() ? 0 : placed.back().second + 1;

  const double legendX = L.ox + std::max(L.mapW(), 0.0) + 18.0;
  const LegendBar bar{legendX, L.oy + 22.0, std::min(std::max(L.mapH() * 0.75, 120.0), 420.0), 18.0};
  const double totalW = std::max(legendX + kLegendWidth, L.ox + 420.0 + kMargin);
  const double totalH = std::max(keyTop + rows * kKeyRowHeight + 8.0, bar.top + bar.height + 60.0);

  std::ostringstream out;
  openDocument(out, totalW, totalH, s.title, s.subtitle, heatGradientDefs(), L.ox);
  // Map: heat map with obstacles, search area, frame.
  out << "<g id=\"map\">\n";
  mapImage(out, L, "field", heat.iw, heat.ih, 3, heat.rgb);
  if (search.searched > 0) mapImage(out, L, "search-area", heat.iw, heat.ih, 4, search.rgba);
  mapFrame(out, L);
  out << "</g>\n";
  writePath(out, L, *s.result);
  writeMarkers(out, L, s);
  writePotentialLegend(out, L, bar, heat);
  writeKey(out, key, placed, keyTop);
  out << "</svg>\n";
  return out.str();
}

std::string renderSimulationSvg(const SimulationSvgScene& s) {
  const Simulation& sim = *s.sim;
  const OccupancyGrid& grid = sim.grid();
  Layout L;
  L.width = grid.width();
  L.height = grid.height();
  L.scale = kMapPixels / double(std::max(L.width, L.height));
  int sub = 1;
  while (std::size_t((L.width + sub - 1) / sub) * std::size_t((L.height + sub - 1) / sub) > kMaxImageCells) ++sub;
  const int iw = (L.width + sub - 1) / sub, ih = (L.height + sub - 1) / sub;
  std::vector<std::uint8_t> rgb(std::size_t(iw) * std::size_t(ih) * 3, 255);
  for (int j = 0; j < ih; ++j)
    for (int i = 0; i < iw; ++i) {
      if (!grid.blocked(i * sub, j * sub)) continue;
      const std::size_t k = std::size_t(j) * std::size_t(iw) + std::size_t(i);
      rgb[3 * k] = palette::obstacle.r;
      rgb[3 * k + 1] = palette::obstacle.g;
      rgb[3 * k + 2] = palette::obstacle.b;
    }
  const double keyTop = L.oy + L.mapH() + 10.0;
  const double totalW = std::max(L.ox + L.mapW() + kMargin, L.ox + 420.0 + kMargin);
  const double totalH = keyTop + 30.0;
  const std::string trackColour = "#d9534f", robotColour = hex(colorFor(sim.algorithm()));

  std::ostringstream out;
  openDocument(out, totalW, totalH, s.title, s.subtitle, "", L.ox);
  out << "<g id=\"map\">\n";
  mapImage(out, L, "obstacles", iw, ih, 3, rgb);
  mapFrame(out, L);
  out << "</g>\n";
  // Swept tracks: the polyline as wide as the disc, translucent; the disc where it ends.
  out << "<g id=\"tracks\">\n";
  const std::vector<Disc> finalDiscs = sim.discsAt(sim.time());
  for (std::size_t i = 0; i < sim.moving().size(); ++i) {
    const MovingDisc& d = sim.moving()[i];
    if (d.path.size() > 1)
      polyline(out, L, d.path, 0, int(d.path.size()) - 1, trackColour, std::max(2.0 * d.radius * L.scale, 1.0), 0.25);
    out << "<circle cx=\"" << num(L.X(finalDiscs[i].centre.x())) << "\" cy=\"" << num(L.Y(finalDiscs[i].centre.y())) << "\" r=\""
        << num(std::max(d.radius * L.scale, 1.0)) << "\" fill=\"" << trackColour
        << "\" fill-opacity=\"0.7\" stroke=\"#000\" stroke-width=\"0.8\"/>\n";
  }
  out << "</g>\n";
  out << "<g id=\"trajectory\">\n";
  std::vector<Vec2> points;
  for (const TrajectoryPoint& p : sim.trajectory()) points.push_back(p.p);
  if (points.size() > 1) {
    polyline(out, L, points, 0, int(points.size()) - 1, "#ffffff", 5.0, 0.8);
    polyline(out, L, points, 0, int(points.size()) - 1, robotColour, 2.5, 1.0);
  }
  out << "<circle cx=\"" << num(L.X(sim.position().x())) << "\" cy=\"" << num(L.Y(sim.position().y())) << "\" r=\""
      << num(std::max(sim.robot().radius * L.scale, 2.0)) << "\" fill=\"none\" stroke=\"" << robotColour
      << "\" stroke-width=\"2\"/>\n";
  out << "</g>\n";
  out << "<g id=\"markers\">\n";
  for (const SimulationEvent& e : sim.events())
    if (e.event.type == EventType::Replan) diamond(out, L.X(e.event.at.x()), L.Y(e.event.at.y()), 5.0, palette::borderPoint);
  circle(out, L.X(s.start.x()), L.Y(s.start.y()), 7.0, palette::start, "#ffffff", 2.0);
  circle(out, L.X(sim.goal().x()), L.Y(sim.goal().y()), 7.0, palette::goal, "#ffffff", 2.0);
  out << "</g>\n";
  out << "<g id=\"key\">\n";
  const double y = keyTop + 10.0;
  out << "<line x1=\"" << num(L.ox) << "\" y1=\"" << num(y) << "\" x2=\"" << num(L.ox + 20) << "\" y2=\"" << num(y)
      << "\" stroke=\"" << robotColour << "\" stroke-width=\"3\"/>\n";
  text(out, L.ox + 26.0, y + 4.0, "trajectory", kFont);
  out << "<line x1=\"" << num(L.ox + 110) << "\" y1=\"" << num(y) << "\" x2=\"" << num(L.ox + 130) << "\" y2=\"" << num(y)
      << "\" stroke=\"" << trackColour << "\" stroke-opacity=\"0.4\" stroke-width=\"8\"/>\n";
  text(out, L.ox + 136.0, y + 4.0, "swept track", kFont);
  diamond(out, L.ox + 240, y, 5.0, palette::borderPoint);
  text(out, L.ox + 252.0, y + 4.0, "replan (" + std::to_string(sim.replans()) + ")", kFont);
  out << "</g>\n";
  out << "</svg>\n";
  return out.str();
}

namespace {
class SearchAreaSink : public EventSink {
 public:
  explicit SearchAreaSink(const OccupancyGrid& grid) : grid_(grid), cells_(grid.cellCount(), 0) {}
  void onEvent(const Event& e) override {
    if (e.type != EventType::NodeExpanded) return;
    const Cell c = cellOf(e.at);
    if (grid_.inBounds(c)) cells_[grid_.index(c.x, c.y)] = 1;
  }
  bool wantsHighVolume() const override { return true; }
  std::vector<std::uint8_t>& cells() { return cells_; }

 private:
  const OccupancyGrid& grid_;
  std::vector<std::uint8_t> cells_;
};
}  // namespace

std::vector<std::uint8_t> searchAreaOf(Planner& planner, const Query& query, std::int64_t work) {
  SearchAreaSink sink(planner.grid());
  EventSink* const previous = planner.eventSink();
  planner.setEventSink(&sink);
  planner.reset(query);
  for (std::int64_t done = 0; !planner.finished() && done < work;) {
    planner.step(work - done);  // at most that much counted work
    // Phase changes do no counted work but cost a unit: the loop ends all the same.
    done = std::max(planner.result().iterations + planner.result().expansions, done + 1);
  }
  planner.setEventSink(previous);
  return std::move(sink.cells());
}

SvgScene planFigure(const World& world, const RunInfo& info, const Query& query, const PlanResult& result,
                    std::vector<std::uint8_t> expanded) {
  SvgScene scene;
  scene.grid = &world.grid();
  scene.distance = &world.distance();
  scene.field = info.config.field;
  scene.costs = world.planningCosts(info.config);
  scene.terrain = world.terrainCosts();
  scene.start = query.start;
  scene.goal = query.goal;
  scene.result = &result;
  scene.expanded = std::move(expanded);
  scene.title = planFigureTitle(info, result);
  scene.subtitle = planFigureSubtitle(info, result);
  return scene;
}

std::string planFigureTitle(const RunInfo& info, const PlanResult& result) {
  const std::string where = !info.scenario.empty() ? info.scenario : info.map.substr(info.map.find_last_of('/') + 1);
  return where + ": " + std::string(algorithmName(info.algorithm)) +
         (info.algorithm == Algorithm::Hybrid ? " (" + std::string(fusionModeName(info.config.fusion.mode)) + " mode)"
                                              : std::string()) +
         ", " + std::string(statusName(result.status));
}

std::string planFigureSubtitle(const RunInfo& info, const PlanResult& result) {
  // The cost only where costs made it differ from the length (paths on uniform terrain unchanged).
  const std::string cost = std::fabs(result.cost - result.length) > 1e-9 * std::max(1.0, result.length)
                               ? format(", cost %.1f", result.cost)
                               : std::string();
  return format(
      "length %.1f cells%s, %d local minima, %lld A* expansions, %lld APF steps, %.2f ms; "
      "%dx%d, start (%d,%d), goal (%d,%d), %d-connected %s",
      result.length, cost.c_str(), result.localMinimumCount(), (long long)result.expansions, (long long)result.iterations,
      result.elapsedMs, info.width, info.height, info.start.x, info.start.y, info.goal.x, info.goal.y,
      info.config.astar.connectivity, std::string(heuristicName(info.config.astar.heuristic)).c_str());
}

}  // namespace fieldstar::io
