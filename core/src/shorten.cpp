// fieldstar: greedy and taut shortening of a planned path (fieldstar/shorten.hpp).
#include "fieldstar/shorten.hpp"

#include "fieldstar/costs.hpp"

#include <algorithm>
#include <cmath>

namespace fieldstar {

namespace {
// Rounds of taut shortening: each slides every vertex once and drops the redundant ones; a
// vertex that moves less than kSettled is at rest [rounds, cells].
constexpr int kTautRounds = 12;
constexpr double kSettled = 1e-3;
constexpr int kSlideBisections = 8;

bool clearSegment(const ShortenContext& c, const Vec2& a, const Vec2& b, double required) {
  return c.graph->segmentClear(a, b, required);
}

double stretchCost(const ShortenContext& c, const Vec2& a, const Vec2& v, const Vec2& b) {
  return segmentCost(a, v, c.costs) + segmentCost(v, b, c.costs);
}

// The point of segment a-b nearest to p.
Vec2 nearestOnSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return a + t * d;
}
}  // namespace

void keepPoints(const std::vector<int>& kept, std::vector<Vec2>& path, std::vector<Segment>& segments) {
  std::vector<int> segmentOfEdge(path.size(), 0);
  for (std::size_t s = 0; s < segments.size(); ++s)
    for (int i = segments[s].first; i < segments[s].last; ++i) segmentOfEdge[std::size_t(i)] = int(s);
  std::vector<Vec2> newPath;
  std::vector<Segment> newSegments;
  newPath.reserve(kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) {
    newPath.push_back(path[std::size_t(kept[k])]);
    if (k + 1 == kept.size()) break;
    const Segment& from = segments[std::size_t(segmentOfEdge[std::size_t(kept[k])])];
    if (newSegments.empty() || newSegments.back().algorithm != from.algorithm)
      newSegments.push_back(Segment{from.algorithm, int(k), int(k) + 1});
    else newSegments.back().last = int(k) + 1;
  }
  if (newSegments.empty() && !segments.empty()) newSegments.push_back(Segment{segments.front().algorithm, 0, 0});
  path = std::move(newPath);
  segments = std::move(newSegments);
}

double slideVertices(const ShortenContext& c, std::vector<Vec2>& path) {
  double largest = 0.0;
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const Vec2 a = path[i - 1], v = path[i], b = path[i + 1];
    const Vec2 target = nearestOnSegment(a, b, v);
    if ((target - v).norm() < kSettled) continue;
    // The slid vertex keeps what the stretch a-v-b kept (its ends' clearance, capped).
    const double required = std::min({c.graph->pointClearance(a, c.clearance), c.graph->pointClearance(v, c.clearance),
                                      c.graph->pointClearance(b, c.clearance)});
    const double before = c.costs != nullptr ? stretchCost(c, a, v, b) : 0.0;
    auto allowed = [&](double t) {
      const Vec2 p = v + t * (target - v);
      if (!clearSegment(c, a, p, required) || !clearSegment(c, p, b, required)) return false;
      return c.costs == nullptr || stretchCost(c, a, p, b) <= before * (1.0 + 1e-12);
    };
    double lo = 0.0;
    if (allowed(1.0)) {
      lo = 1.0;
    } else {
      double hi = 1.0;
      for (int k = 0; k < kSlideBisections; ++k) {
        const double mid = 0.5 * (lo + hi);
        (allowed(mid) ? lo : hi) = mid;
      }
    }
    if (lo <= 0.0) continue;
    path[i] = v + lo * (target - v);
    largest = std::max(largest, (path[i] - v).norm());
  }
  return largest;
}

bool shortenPath(const ShortenContext& c, Shortening mode, std::vector<Vec2>& path, std::vector<Segment>& segments) {
  if (mode == Shortening::Off || mode == Shortening::Auto || path.size() < 3) return false;
  const double before = pathLength(path);
  // Each round drops what the line of sight allows; taut rounds then slide the vertices. A round
  // that neither drops nor moves anything is the fixpoint.
  for (int round = 0; round < (mode == Shortening::Taut ? kTautRounds : 1); ++round) {
    const std::vector<int> kept = shortcutPath(*c.graph, path, c.clearance, c.costs);
    const bool dropped = kept.size() < path.size();
    if (dropped) keepPoints(kept, path, segments);
    if (mode != Shortening::Taut) break;
    const double moved = slideVertices(c, path);
    if (!dropped && moved < kSettled) break;
  }
  return pathLength(path) < before;
}

}  // namespace fieldstar
