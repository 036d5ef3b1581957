// fieldstar demo: permalinks (#s=...): encoder, bounded decoder, start-up options.
#include "permalink.hpp"

#include "fieldstar/memory.hpp"
#include "fieldstar/params.hpp"

#include <cstdint>
#include <cstdio>
#include <stdexcept>

namespace fieldstar::app {

namespace {

constexpr std::uint8_t kVersion = 1;
enum GridKind : std::uint8_t { kNoEdits = 0, kScenarioBase = 1, kEmptyBase = 2 };
// Sections after the map edits; a link without any (every link before costs) decodes as before.
enum Section : std::uint8_t { kCostsSection = 1 };
constexpr int kMaxSide = 65535;  // [cells]

constexpr char kBase64Url[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

std::string base64url(const std::string& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t b0 = std::uint8_t(bytes[i]);
    const std::uint32_t b1 = i + 1 < bytes.size() ? std::uint8_t(bytes[i + 1]) : 0;
    const std::uint32_t b2 = i + 2 < bytes.size() ? std::uint8_t(bytes[i + 2]) : 0;
    const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += kBase64Url[(v >> 18) & 63];
    out += kBase64Url[(v >> 12) & 63];
    if (i + 1 < bytes.size()) out += kBase64Url[(v >> 6) & 63];
    if (i + 2 < bytes.size()) out += kBase64Url[v & 63];
  }
  return out;
}

int base64Value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '-') return 62;
  if (c == '_') return 63;
  return -1;
}

std::string unbase64url(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i)
    if (base64Value(text[i]) < 0)
      throw std::invalid_argument("permalink: character " + std::to_string(i + 1) + " is not base64url");
  if (text.size() % 4 == 1) throw std::invalid_argument("permalink: truncated (" + std::to_string(text.size()) + " characters)");
  std::string out;
  out.reserve(text.size() / 4 * 3 + 2);
  std::uint32_t acc = 0;
  int bits = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const int v = base64Value(text[i]);  // checked above
    acc = (acc << 6) | std::uint32_t(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += char((acc >> bits) & 0xFF);
    }
  }
  return out;
}

void putVarint(std::string& out, std::uint64_t v) {
  while (v >= 0x80) {
    out += char((v & 0x7F) | 0x80);
    v >>= 7;
  }
  out += char(v);
}

/// Reads the payload with every read checked against its end.
struct Reader {
  std::string_view data;
  std::size_t at = 0;
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("permalink: " + what + " at byte " + std::to_string(at) + " of " + std::to_string(data.size()));
  }
  std::uint8_t byte() {
    if (at >= data.size()) fail("ends early");
    return std::uint8_t(data[at++]);
  }
  std::uint64_t varint() {
    std::uint64_t v = 0;
    for (int shift = 0; shift < 63; shift += 7) {  // at most 9 bytes
      const std::uint8_t b = byte();
      v |= std::uint64_t(b & 0x7F) << shift;
      if ((b & 0x80) == 0) return v;
    }
    fail("a number is too long");
  }
  std::string_view bytes(std::uint64_t n) {
    if (n > data.size() - at) fail("ends early");
    const std::string_view s = data.substr(at, std::size_t(n));
    at += std::size_t(n);
    return s;
  }
};

/// The cells of the largest map a permalink may describe: what the page's readers accept.
std::uint64_t maxCells() {
  const io::ReadLimits limits = pageReadLimits();
  return std::uint64_t(limits.memoryLimitMB * 1024.0 * 1024.0 / limits.memoryBytesPerCell);
}

std::string cellValue(Cell c) { return std::to_string(c.x) + "," + std::to_string(c.y); }

/// A parameter's value as text that setParameterText reads back to the same double: the table's
/// text, or all 17 digits when its 10 do not round-trip (a slider's value).
std::string exactText(const ParameterInfo& p, const PlannerConfig& config) {
  std::string t = p.text(config);
  PlannerConfig check = config;
  setParameterText(check, p.name, t);
  if (p.get(check) != p.get(config)) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.17g", p.get(config));
    t = buffer;
  }
  return t;
}

}  // namespace

void applyGridDiff(OccupancyGrid& grid, const GridDiff& d) {
  if (d.width != grid.width() || d.height != grid.height())
    throw std::invalid_argument("permalink: its map edits are for a " + std::to_string(d.width) + "x" + std::to_string(d.height) +
                                " map, this map is " + std::to_string(grid.width()) + "x" + std::to_string(grid.height()));
  const std::uint64_t cells = grid.cellCount();
  std::uint64_t at = 0;
  bool flip = false;
  for (const std::uint64_t run : d.runs) {
    if (run > cells - at)
      throw std::invalid_argument("permalink: map edits run past the map's " + std::to_string(cells) + " cells");
    if (flip) {
      for (std::uint64_t i = at; i < at + run; ++i) {
        const int x = int(i % std::uint64_t(grid.width())), y = int(i / std::uint64_t(grid.width()));
        grid.setBlocked(x, y, !grid.blocked(x, y));
      }
    }
    at += run;
    flip = !flip;
  }
  if (at != cells)
    throw std::invalid_argument("permalink: map edits cover " + std::to_string(at) + " of the map's " + std::to_string(cells) +
                                " cells");
}

namespace {
/// The map's edits against `base` (the same size): none, or the runs of unchanged / flipped cells.
void putGridEdits(std::string& payload, const OccupancyGrid& base, const OccupancyGrid& grid, bool fromEmpty) {
  if (!fromEmpty && base == grid) {
    payload += char(kNoEdits);
    return;
  }
  payload += char(fromEmpty ? kEmptyBase : kScenarioBase);
  std::vector<std::uint64_t> runs;
  bool flip = false;
  std::uint64_t run = 0;
  const std::vector<std::uint8_t>& a = base.cells();
  const std::vector<std::uint8_t>& b = grid.cells();
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (((a[i] != 0) != (b[i] != 0)) != flip) {
      runs.push_back(run);
      run = 0;
      flip = !flip;
    }
    ++run;
  }
  runs.push_back(run);
  putVarint(payload, std::uint64_t(grid.width()));
  putVarint(payload, std::uint64_t(grid.height()));
  putVarint(payload, runs.size());
  for (const std::uint64_t r : runs) putVarint(payload, r);
}

/// The terrain costs, whole, as runs of equal raw values.
void putCosts(std::string& payload, const CostMap& costs) {
  payload += char(kCostsSection);
  putVarint(payload, std::uint64_t(costs.width()));
  putVarint(payload, std::uint64_t(costs.height()));
  std::vector<std::pair<std::uint64_t, std::uint16_t>> runs;
  for (const std::uint16_t raw : costs.rawCells()) {
    if (runs.empty() || runs.back().second != raw) runs.emplace_back(0, raw);
    ++runs.back().first;
  }
  putVarint(payload, runs.size());
  for (const auto& [count, raw] : runs) {
    putVarint(payload, count);
    putVarint(payload, raw);
  }
}
}  // namespace

std::string encodePermalink(const Scene& scene, Algorithm algorithm, const Layers& layers) {
  const std::string scenarioId = resolveScenarioId(scene.id);
  const bool custom = scenarioId.empty() || scenarioId != scene.id;
  // The base the run's map and parameters are written against.
  OccupancyGrid baseGrid(scene.grid.width(), scene.grid.height());
  PlannerConfig baseConfig = defaultPlannerConfig();
  CostMap baseTerrain;
  if (!custom) {
    Scene base = loadScene(scenarioId);
    baseGrid = std::move(base.grid);
    baseConfig = base.config;
    baseTerrain = std::move(base.costs);
  }
  std::string query;
  auto add = [&](const std::string& key, const std::string& value) {
    query += (query.empty() ? "" : "&") + key + "=" + queryEscape(value);
  };
  if (!custom) add("scenario", scenarioId);
  add("algo", std::string(algorithmName(algorithm)));
  add("start", cellValue(scene.start));
  add("goal", cellValue(scene.goal));
  add("layers", layersToString(layers));
  // Parameters that differ from the base; all of them when applying only those (mode first, as the
  // reader does) would not give the same configuration.
  std::vector<std::pair<std::string, std::string>> changed, all;
  for (const ParameterInfo& p : parameterTable()) {
    const std::string value = exactText(p, scene.config);
    all.emplace_back(std::string(p.name), value);
    if (value != exactText(p, baseConfig)) changed.emplace_back(std::string(p.name), value);
  }
  PlannerConfig replay = baseConfig;
  setParametersText(replay, changed);
  bool same = true;
  for (const ParameterInfo& p : parameterTable()) same = same && p.get(replay) == p.get(scene.config);
  for (const auto& [name, value] : same ? changed : all) add(name, value);

  std::string payload(1, char(kVersion));
  putVarint(payload, query.size());
  payload += query;
  const bool sameSize = baseGrid.width() == scene.grid.width() && baseGrid.height() == scene.grid.height();
  if (!sameSize) baseGrid = OccupancyGrid(scene.grid.width(), scene.grid.height());
  const bool fromEmpty = custom || !sameSize;
  putGridEdits(payload, baseGrid, scene.grid, fromEmpty);
  // The terrain costs, whole, when they differ from the base's (an empty map is cost 1 everywhere).
  const CostMap ones(scene.grid.width(), scene.grid.height());
  const CostMap& costs = scene.costs.empty() ? ones : scene.costs;
  const CostMap& baseCosts = baseTerrain.empty() || baseTerrain.cellCount() != costs.cellCount() ? ones : baseTerrain;
  if (!(costs == baseCosts)) putCosts(payload, costs);
  return "s=" + base64url(payload);
}

Permalink decodePermalink(std::string_view hash) {
  if (!hash.empty() && hash.front() == '#') hash.remove_prefix(1);
  if (hash.rfind("s=", 0) != 0) throw std::invalid_argument("permalink: the hash does not start with s=");
  hash.remove_prefix(2);
  if (hash.size() > kMaxPermalinkChars)
    throw std::invalid_argument("permalink: " + std::to_string(hash.size()) + " characters, more than the " +
                                std::to_string(kMaxPermalinkChars) + " read");
  if (hash.empty()) throw std::invalid_argument("permalink: s= is empty");
  const std::string payload = unbase64url(hash);
  Reader in{payload};
  const std::uint8_t version = in.byte();
  if (version != kVersion) in.fail("unknown version " + std::to_string(version));
  Permalink p;
  p.query = std::string(in.bytes(in.varint()));
  const std::uint8_t kind = in.byte();
  if (kind > kEmptyBase) in.fail("unknown map edit kind " + std::to_string(kind));
  if (kind != kNoEdits) {
    GridDiff d;
    const std::uint64_t w = in.varint(), h = in.varint();
    if (w < 1 || h < 1 || w > std::uint64_t(kMaxSide) || h > std::uint64_t(kMaxSide) || w * h > maxCells())
      in.fail("map size " + std::to_string(w) + "x" + std::to_string(h) + " is outside the page's limits");
    d.width = int(w);
    d.height = int(h);
    d.fromEmpty = kind == kEmptyBase;
    const std::uint64_t count = in.varint();
    if (count > payload.size() - in.at) in.fail(std::to_string(count) + " map edit runs do not fit");
    d.runs.reserve(std::size_t(count));
    std::uint64_t covered = 0;
    for (std::uint64_t i = 0; i < count; ++i) {
      const std::uint64_t r = in.varint();
      if (r > w * h - covered) in.fail("map edits run past the map's " + std::to_string(w * h) + " cells");
      covered += r;
      d.runs.push_back(r);
    }
    if (covered != w * h) in.fail("map edits cover " + std::to_string(covered) + " of " + std::to_string(w * h) + " cells");
    p.grid = std::move(d);
  }
  if (in.at < payload.size()) {
    const std::uint8_t section = in.byte();
    if (section != kCostsSection) in.fail("extra bytes (" + std::to_string(section) + " starts no known section)");
    CostRuns c;
    const std::uint64_t w = in.varint(), h = in.varint();
    if (w < 1 || h < 1 || w > std::uint64_t(kMaxSide) || h > std::uint64_t(kMaxSide) || w * h > maxCells())
      in.fail("cost map size " + std::to_string(w) + "x" + std::to_string(h) + " is outside the page's limits");
    c.width = int(w);
    c.height = int(h);
    const std::uint64_t count = in.varint();
    if (count > (payload.size() - in.at) / 2) in.fail(std::to_string(count) + " cost runs do not fit");
    c.runs.reserve(std::size_t(count));
    std::uint64_t covered = 0;
    for (std::uint64_t i = 0; i < count; ++i) {
      const std::uint64_t r = in.varint();
      if (r > w * h - covered) in.fail("costs run past the map's " + std::to_string(w * h) + " cells");
      const std::uint64_t raw = in.varint();
      if (raw > 0xFFFF) in.fail("cost value " + std::to_string(raw) + " is above 65535 (1/256 units)");
      if (raw != 0 && raw < CostMap::kScale) in.fail("cost value " + std::to_string(raw) + " is below 256 (cost 1)");
      covered += r;
      c.runs.emplace_back(r, std::uint16_t(raw));
    }
    if (covered != w * h) in.fail("costs cover " + std::to_string(covered) + " of " + std::to_string(w * h) + " cells");
    p.costs = std::move(c);
  }
  if (in.at != payload.size()) in.fail("extra bytes");
  return p;
}

AppOptions parseStartup(std::string_view query, std::string_view hash) { return applyPermalink(parseQuery(query), hash); }

AppOptions applyPermalink(AppOptions page, std::string_view hash) {
  if (!hash.empty() && hash.front() == '#') hash.remove_prefix(1);
  if (hash.rfind("s=", 0) != 0) return page;
  Permalink link;
  try {
    link = decodePermalink(hash);
  } catch (const std::invalid_argument& e) {
    page.notices.push_back(std::string(e.what()) + "; the link is ignored");
    return page;
  }
  // The link is the state; the page's query still says how to show it.
  AppOptions o = parseQuery(link.query);
  for (std::string& n : o.notices) n = "permalink: " + n;
  o.gridDiff = std::move(link.grid);
  o.costRuns = std::move(link.costs);
  if (page.has("autoplay")) o.autoplay = page.autoplay;
  if (page.has("speed")) {
    o.speed = page.speed;
    o.speedMax = page.speedMax;
  }
  if (page.has("ui")) o.minimalUi = page.minimalUi;
  if (page.has("compare")) o.compare = page.compare;
  if (page.has("bench")) o.bench = page.bench;
  if (page.has("simulate")) o.simulate = page.simulate;
  for (const char* key : {"autoplay", "speed", "ui", "compare", "bench", "simulate"})
    if (page.has(key)) o.given.insert(key);
  o.notices.insert(o.notices.begin(), page.notices.begin(), page.notices.end());
  return o;
}

}  // namespace fieldstar::app
