// fieldstar: shortening a planned path, the post-process every planner can apply (parameter
// `shorten`, docs/algorithm.md "Shortening").
//
// Greedy: line-of-sight post-smoothing (the textbook "A* PS": from each kept point the farthest
// later one in sight is kept next; shortcutPath() in path.hpp). Taut: greedy, then each vertex is
// slid toward the chord of its two neighbours (toward the obstacle corner it wraps) as far as the
// line of sight and the clearance rule allow, and vertices that became redundant are dropped,
// until nothing moves (string pulling to a fixpoint). Both keep the clearance rule of
// shortcutPath (never closer to an obstacle than min(clearance, the path they replace)) and,
// under terrain costs, never make the path dearer.
#pragma once

#include "fieldstar/config.hpp"
#include "fieldstar/field.hpp"
#include "fieldstar/grid.hpp"
#include "fieldstar/path.hpp"
#include "fieldstar/planner.hpp"

#include <vector>

namespace fieldstar {

/// Keeps path[kept[0]], path[kept[1]], ... and maps the segments onto the kept points: each new
/// edge belongs to the segment its first original edge was in, so the segments still cover the path.
void keepPoints(const std::vector<int>& kept, std::vector<Vec2>& path, std::vector<Segment>& segments);

/// Slides each interior vertex toward the chord of its neighbours as far as the rules allow (a
/// bisection of the slide, to 1/256 of it); returns the largest distance a vertex moved [cells].
double slideVertices(const ShortenContext& context, std::vector<Vec2>& path);

/// Shortens `path` (and its segments) as `mode` says (Off, Greedy or Taut; Auto is resolved by
/// the caller, shorteningFor()). Returns true when the path changed.
bool shortenPath(const ShortenContext& context, Shortening mode, std::vector<Vec2>& path, std::vector<Segment>& segments);

}  // namespace fieldstar
