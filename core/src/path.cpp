// fieldstar: path validation.
#include "fieldstar/path.hpp"

#include "fieldstar/costs.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fieldstar {

namespace {
std::string describe(const Vec2& p) {
  std::ostringstream out;
  out << "(" << p.x() << "," << p.y() << ")";
  return out.str();
}
}  // namespace

PathCheck validatePath(const OccupancyGrid& grid, const std::vector<Vec2>& path, const Vec2& start, const Vec2& goal,
                       double tolerance) {
  PathCheck check;
  auto fail = [&](int index, std::string problem) {
    check.valid = false;
    check.index = index;
    check.problem = std::move(problem);
    return check;
  };
  if (path.empty()) return fail(-1, "empty path");
  if ((path.front() - start).norm() > tolerance)
    return fail(0, "starts at " + describe(path.front()) + ", not at the start " + describe(start));
  if ((path.back() - goal).norm() > tolerance)
    return fail(int(path.size()) - 1, "ends at " + describe(path.back()) + ", not at the goal " + describe(goal));
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!grid.pointIsFree(path[i])) return fail(int(i), "point " + std::to_string(i) + " " + describe(path[i]) + " is blocked");
    if (i > 0 && !grid.segmentIsFree(path[i - 1], path[i]))
      return fail(int(i) - 1, "segment " + std::to_string(i - 1) + " " + describe(path[i - 1]) + "-" + describe(path[i]) +
                                  " crosses an obstacle");
  }
  return check;
}

}  // namespace fieldstar

namespace fieldstar {

std::vector<int> shortcutPath(const SearchGraph& graph, const std::vector<Vec2>& path, double clearance, const CostMap* costs) {
  std::vector<int> kept;
  const int n = int(path.size());
  if (n == 0) return kept;
  // The clearance at every path point, as far as the rule can ask (capped at the parameter), and
  // the clearance a shortcut anchor -> j must keep: the smallest of the points it replaces.
  std::vector<double> pointClear(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) pointClear[std::size_t(i)] = graph.pointClearance(path[std::size_t(i)], clearance);
  // With costs: along[i] = the path's cost from path[0] to path[i], so a stretch's cost is a difference.
  std::vector<double> along;
  if (costs != nullptr) {
    along.assign(std::size_t(n), 0.0);
    for (int i = 1; i < n; ++i)
      along[std::size_t(i)] = along[std::size_t(i) - 1] + segmentCost(path[std::size_t(i) - 1], path[std::size_t(i)], costs);
  }
  auto sees = [&](int anchor, int j, double replaced) {
    const Vec2& a = path[std::size_t(anchor)];
    const Vec2& b = path[std::size_t(j)];
    if (!graph.segmentClear(a, b, std::min(replaced, clearance))) return false;
    // A relative 1e-12 slack: a straight stretch of the path is its own shortcut.
    if (costs != nullptr) {
      const double replacedCost = along[std::size_t(j)] - along[std::size_t(anchor)];
      if (segmentCost(a, b, costs) > replacedCost * (1.0 + 1e-12)) return false;
    }
    return true;
  };
  // Visibility along a path is nearly monotone (once a corner hides the path it stays hidden), so
  // the farthest visible point is found by doubling the reach, then halving the gap; a short
  // linear look beyond catches points that hide only briefly (a wiggle toward a wall).
  constexpr int kLookahead = 6;
  std::vector<double> prefixMin;  // prefixMin[k] = min pointClear over path[anchor .. anchor + k]
  int anchor = 0;
  kept.push_back(0);
  // Each round keeps one point strictly after the anchor: at most n rounds.
  while (anchor < n - 1) {
    prefixMin.assign(1, pointClear[std::size_t(anchor)]);
    auto replacedUpTo = [&](int j) {
      while (int(prefixMin.size()) <= j - anchor)
        prefixMin.push_back(std::min(prefixMin.back(), pointClear[std::size_t(anchor) + prefixMin.size()]));
      return prefixMin[std::size_t(j - anchor)];
    };
    int best = anchor + 1;  // the path's own edge is always allowed
    int step = 1, hi = n;   // hi: first index known not to be seen (or n)
    while (best + step < n) {
      const int j = best + step;
      if (!sees(anchor, j, replacedUpTo(j))) {
        hi = j;
        break;
      }
      best = j;
      step *= 2;
    }
    for (int lo = best; hi - lo > 1;) {
      const int mid = lo + (hi - lo) / 2;
      if (sees(anchor, mid, replacedUpTo(mid))) lo = best = mid;
      else hi = mid;
    }
    for (int j = best + 1; j < n && j <= best + kLookahead; ++j)
      if (sees(anchor, j, replacedUpTo(j))) best = j;
    kept.push_back(best);
    anchor = best;
  }
  return kept;
}

}  // namespace fieldstar
