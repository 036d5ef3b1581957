// fieldstar: path validation.
#include "fieldstar/path.hpp"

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
  if ((path.front() - start).norm() > tolerance) return fail(0, "starts at " + describe(path.front()) + ", not at the start " + describe(start));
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
