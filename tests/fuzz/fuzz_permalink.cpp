// The permalink decoder (web/app/permalink.cpp). The input is a URL hash ("s=..." and anything),
// or, when its first byte is 1, the payload the hash carries (the target base64url-encodes the
// rest behind "s="): mutations of the payload's bytes reach the decoder's structure (versions,
// varints, runs, sections) where mutations of its text mostly break the base64.
//   - decodePermalink only throws std::invalid_argument, with a bounded message; what it returns
//     is consistent (the map edits and the cost runs cover their map exactly);
//   - parseStartup never throws (a bad link is a notice) and keeps only usable options;
//   - for a link that decodes, on a map of at most kSceneCells cells (the page builds any within its budget; the fuzzer
//     keeps inputs cheap), startupScene never throws and gives a scene with its start and goal on
//     free cells, and the scene's own permalink opens the same scene again (map, costs, start,
//     goal, parameters, algorithm): encode and decode are inverse.
#include "fuzz_app.hpp"

#include "permalink.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

using namespace fieldstar;
using namespace fieldstar::app;

namespace {

constexpr std::uint64_t kSceneCells = 1u << 16;

void checkDecoded(const Permalink& p) {
  if (p.grid) {
    const GridDiff& d = *p.grid;
    std::uint64_t covered = 0;
    for (const std::uint64_t r : d.runs) covered += r;
    if (d.width < 1 || d.height < 1 || covered != std::uint64_t(d.width) * std::uint64_t(d.height))
      fsfuzz::fail("decodePermalink: map edit runs do not cover the map");
  }
  if (p.costs) {
    const CostRuns& c = *p.costs;
    std::uint64_t covered = 0;
    for (const auto& [count, raw] : c.runs) {
      covered += count;
      if (raw != 0 && raw < CostMap::kScale) fsfuzz::fail("decodePermalink: a cost below 1");
    }
    if (c.width < 1 || c.height < 1 || covered != std::uint64_t(c.width) * std::uint64_t(c.height))
      fsfuzz::fail("decodePermalink: cost runs do not cover the map");
  }
}

std::string base64url(std::string_view bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) v |= std::uint8_t(bytes[i + 2]);
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    if (i + 1 < bytes.size()) out += digits[(v >> 6) & 63];
    if (i + 2 < bytes.size()) out += digits[v & 63];
  }
  return out;
}

bool cheap(const AppOptions& o) {
  if (o.gridDiff && std::uint64_t(o.gridDiff->width) * std::uint64_t(o.gridDiff->height) > kSceneCells) return false;
  if (o.costRuns && std::uint64_t(o.costRuns->width) * std::uint64_t(o.costRuns->height) > kSceneCells) return false;
  return true;
}

Algorithm algorithmOf(const AppOptions& o) {
  const AlgorithmEntry* a = findAlgorithm(o.algo);
  return a != nullptr ? a->algorithm : Algorithm::Hybrid;
}

void checkScene(const Scene& s, const char* what) {
  if (!s.grid.free(s.start) || !s.grid.free(s.goal)) {
    std::fprintf(stderr, "%s: start or goal not on a free cell\n", what);
    std::abort();
  }
  try {
    validate(s.config);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: the scene's parameters do not validate: %s\n", what, e.what());
    std::abort();
  }
}

/// The scene's own link opens the same scene.
void checkRoundTrip(const Scene& first, const AppOptions& o) {
  const std::string link = encodePermalink(first, algorithmOf(o), o.layers);
  const AppOptions again = parseStartup("", link);
  if (!again.notices.empty()) {
    std::fprintf(stderr, "a scene's own permalink gave a notice: %s\n", again.notices.front().c_str());
    std::abort();
  }
  std::vector<std::string> notices;
  const Scene second = startupScene(again, notices);
  if (!notices.empty()) {
    std::fprintf(stderr, "a scene's own permalink gave a notice: %s\n", notices.front().c_str());
    std::abort();
  }
  if (!(second.grid == first.grid)) fsfuzz::fail("round trip: the map differs");
  if (!(second.costs == first.costs)) fsfuzz::fail("round trip: the costs differ");
  if (second.start != first.start || second.goal != first.goal) fsfuzz::fail("round trip: start or goal differs");
  for (const ParameterInfo& p : parameterTable())
    if (const double a = p.get(first.config), b = p.get(second.config); !(a == b) && !(std::isnan(a) && std::isnan(b))) {
      std::fprintf(stderr, "round trip: parameter %s differs\n", std::string(p.name).c_str());
      std::abort();
    }
  if (algorithmOf(again) != algorithmOf(o)) fsfuzz::fail("round trip: the algorithm differs");
  if (layersToString(again.layers) != layersToString(o.layers)) fsfuzz::fail("round trip: the layers differ");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::string hash = size > 0 && data[0] == 1 ? "s=" + base64url(input.substr(1)) : std::string(input);
  bool decoded = false;
  try {
    checkDecoded(decodePermalink(hash));
    decoded = true;
  } catch (const std::invalid_argument& e) {
    fsfuzz::checkMessage(e.what(), "decodePermalink");
  }
  fsfuzz::expectNoException("parseStartup, startupScene, the round trip", [&] {
    const AppOptions o = parseStartup("", hash);
    fsfuzz::checkOptions(o, "parseStartup");
    // A link that does not decode opens the default scene, the same for every such input.
    if (!decoded || !cheap(o)) return;
    std::vector<std::string> notices;
    const Scene scene = startupScene(o, notices);
    for (const std::string& n : notices) fsfuzz::checkMessage(n, "startupScene");
    checkScene(scene, "startupScene");
    checkRoundTrip(scene, o);
  });
  return 0;
}
