// fieldstar demo: permalinks. The whole state that decides a run (scenario or map, every map edit,
// start, goal, algorithm, parameters, terrain costs) and the layers in the URL hash `#s=...`, so a link opens the
// same plan. The payload is the page's own query text (read back by parseQuery, the one options
// parser; parameters written through fieldstar::parameterTable()) and the map edits as a
// run-length diff against the scenario's map, then (when they differ from the scenario's) the
// terrain costs as runs of equal values, packed in bytes and base64url-encoded. Format in
// docs/embedding.md ("Permalinks").
#pragma once

#include "options.hpp"
#include "scene.hpp"

#include <string>
#include <string_view>

namespace fieldstar::app {

/// The longest `#s=` value read [characters]: about 750 KB of payload.
constexpr std::size_t kMaxPermalinkChars = 1u << 20;

/// "s=..." (the hash without '#') for `scene` run with `algorithm`, drawn with `layers`.
std::string encodePermalink(const Scene& scene, Algorithm algorithm, const Layers& layers);

/// What a permalink holds: the query text for parseQuery and the map edits.
struct Permalink {
  std::string query;
  std::optional<GridDiff> grid;
  std::optional<CostRuns> costs;  ///< terrain costs that differ from the scenario's (older links have none)
};
/// Reads a hash ("#s=...", "s=..."). Throws std::invalid_argument naming the problem (bad
/// characters, too long, truncated, an unknown version, runs that do not cover the map).
Permalink decodePermalink(std::string_view hash);

/// The page's start-up options: the URL query, then the permalink of the hash, whose values win.
/// A bad hash leaves a notice and is ignored; a hash without "s=" is ignored.
AppOptions parseStartup(std::string_view query, std::string_view hash);
/// The same for options already read (the desktop program's command line): `page` with the
/// permalink of `hash` applied.
AppOptions applyPermalink(AppOptions page, std::string_view hash);

/// Applies `diff` to `grid`. Throws std::invalid_argument when the sizes differ or the runs do
/// not cover the map exactly.
void applyGridDiff(OccupancyGrid& grid, const GridDiff& diff);

}  // namespace fieldstar::app
