// fieldstar: map generators.
#include "fieldstar/generate.hpp"

#include "fieldstar/clearance.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>
#include <string>
#include <vector>

namespace fieldstar {

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

OccupancyGrid randomClutter(int width, int height, double density, std::uint64_t seed) {
  if (!(density >= 0.0 && density <= 1.0))
    throw std::invalid_argument("density " + std::to_string(density) + " must be in [0, 1]");
  OccupancyGrid grid(width, height);
  SplitMix64 rng(seed);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (rng.uniform() < density) grid.setBlocked(x, y);
  return grid;
}

MazeSize mazeSize(int cols, int rows, int corridor, int wall) {
  const long long pitch = (long long)corridor + wall;
  return MazeSize{cols * pitch + wall, rows * pitch + wall};
}

OccupancyGrid maze(int cols, int rows, int corridor, int wall, std::uint64_t seed) {
  if (cols <= 0 || rows <= 0 || corridor <= 0 || wall <= 0 || cols > 4096 || rows > 4096 || corridor > 256 || wall > 256)
    throw std::invalid_argument("maze size " + std::to_string(cols) + "x" + std::to_string(rows) + " corridor " +
                                std::to_string(corridor) + " wall " + std::to_string(wall) + " is out of range");
  const int pitch = corridor + wall;
  // Each side is at most 4096 * 512 + 256 cells, so it fits an int; callers check it against
  // their own per-side limit (see mazeSize).
  const MazeSize size = mazeSize(cols, rows, corridor, wall);
  OccupancyGrid grid(int(size.width), int(size.height));
  grid.fillRect(0, 0, grid.width() - 1, grid.height() - 1, true);
  auto carveRoom = [&](int cx, int cy) {
    grid.fillRect(wall + cx * pitch, wall + cy * pitch, wall + cx * pitch + corridor - 1, wall + cy * pitch + corridor - 1,
                  false);
  };
  std::vector<std::uint8_t> visited(std::size_t(cols) * std::size_t(rows), 0);
  std::vector<int> stack;
  SplitMix64 rng(seed);
  stack.push_back(0);
  visited[0] = 1;
  carveRoom(0, 0);
  static constexpr int kDirs[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  while (!stack.empty()) {  // each room is pushed once: at most cols*rows iterations push
    const int cur = stack.back();
    const int cx = cur % cols, cy = cur / cols;
    int options[4], count = 0;
    for (int d = 0; d < 4; ++d) {
      const int nx = cx + kDirs[d][0], ny = cy + kDirs[d][1];
      if (nx >= 0 && ny >= 0 && nx < cols && ny < rows && !visited[std::size_t(ny) * std::size_t(cols) + std::size_t(nx)])
        options[count++] = d;
    }
    if (count == 0) {
      stack.pop_back();
      continue;
    }
    const int d = options[rng.below(std::uint64_t(count))];
    const int nx = cx + kDirs[d][0], ny = cy + kDirs[d][1];
    visited[std::size_t(ny) * std::size_t(cols) + std::size_t(nx)] = 1;
    carveRoom(nx, ny);
    // Knock down the wall between the two rooms.
    const int x0 = wall + std::min(cx, nx) * pitch, y0 = wall + std::min(cy, ny) * pitch;
    if (kDirs[d][0] != 0) grid.fillRect(x0 + corridor, y0, x0 + pitch - 1, y0 + corridor - 1, false);
    else grid.fillRect(x0, y0 + corridor, x0 + corridor - 1, y0 + pitch - 1, false);
    stack.push_back(ny * cols + nx);
  }
  return grid;
}

namespace {

// 4-connected flood fill on `grid` (with no corner cutting the same as 8-connected).
bool connected(const OccupancyGrid& grid, Cell from, Cell to) {
  if (grid.blocked(from) || grid.blocked(to)) return false;
  std::vector<std::uint8_t> seen(grid.cellCount(), 0);
  std::deque<Cell> open{from};
  seen[grid.index(from.x, from.y)] = 1;
  while (!open.empty()) {  // each cell enters once
    const Cell c = open.front();
    open.pop_front();
    if (c == to) return true;
    for (const Cell n : {Cell{c.x + 1, c.y}, Cell{c.x - 1, c.y}, Cell{c.x, c.y + 1}, Cell{c.x, c.y - 1}}) {
      if (grid.blocked(n) || seen[grid.index(n.x, n.y)]) continue;
      seen[grid.index(n.x, n.y)] = 1;
      open.push_back(n);
    }
  }
  return false;
}

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

// A track the disc can drive: every point of it clears the static cells by the disc's radius,
// and it keeps `room` cells beyond contact from the start and the goal.
bool goodTrack(const DynamicScene& s, const MovingDisc& d, double room) {
  for (std::size_t k = 1; k < d.path.size(); ++k) {
    if (segmentClearance(s.grid, d.path[k - 1], d.path[k], d.radius + 1.0) < d.radius + 0.05) return false;
    for (const Vec2& p : {s.start, s.goal})
      if (distanceToSegment(p, d.path[k - 1], d.path[k]) < d.radius + s.robot.radius + room) return false;
  }
  return true;
}

// Disc `k` of `n` has its track's first point in the k-th of n equal stretches of the corridor.
MovingDisc corridorDisc(SplitMix64& rng, const DynamicScene& s, int top, int bottom, int k, int n) {
  MovingDisc d;
  d.radius = 0.5 + rng.uniform();
  d.speed = s.robot.speed * (0.3 + 0.55 * rng.uniform());
  const double w = s.grid.width();
  const double lo = top + d.radius, hi = bottom - d.radius;  // the centre's band across the corridor
  auto across = [&] { return lo + (hi - lo) * rng.uniform(); };
  const double stretch = (w - 16.0) / n;
  auto within = [&] { return 8.0 + stretch * (k + rng.uniform()); };
  switch (rng.below(3)) {
    case 0: {  // crossing the corridor, a little askew
      const double x = within();
      d.path = {Vec2(x - 2.0 + 4.0 * rng.uniform(), lo), Vec2(x - 2.0 + 4.0 * rng.uniform(), hi)};
      break;
    }
    case 1: {  // along the corridor: head on or ahead of the robot, depending on the phase
      const double x = within(), l = 12.0 + 20.0 * rng.uniform();
      const double x1 = std::clamp(x + (rng.uniform() < 0.5 ? -l : l), 6.0, w - 7.0);
      d.path = {Vec2(x, across()), Vec2(x1, across())};
      break;
    }
    default:  // a round of three points
      d.path.emplace_back(within(), across());
      for (int p = 0; p < 2; ++p)
        d.path.emplace_back(std::clamp(d.path.front().x() - 10.0 + 20.0 * rng.uniform(), 6.0, w - 7.0), across());
  }
  return d;
}

}  // namespace

DynamicScene corridorDynamicScene(std::uint64_t seed) {
  SplitMix64 rng(seed * 0xD1B54A32D192ED03ull + 0x2545F4914F6CDD1Dull);
  DynamicScene s;
  s.robot = RobotParams{0.8, 4.0};
  const int width = 64 + int(rng.below(17)), clear = 13 + int(rng.below(5)), wall = 2;
  const int top = wall, bottom = wall + clear - 1;  // the corridor's first and last free rows
  s.grid = OccupancyGrid(width, clear + 2 * wall);
  s.grid.fillRect(0, 0, width - 1, wall - 1);
  s.grid.fillRect(0, bottom + 1, width - 1, s.grid.height() - 1);
  const double mid = 0.5 * (top + bottom);
  s.start = Vec2(3 + int(rng.below(3)), std::round(mid) - 2 + int(rng.below(5)));
  s.goal = Vec2(width - 4 - int(rng.below(3)), std::round(mid) - 2 + int(rng.below(5)));
  // Blocks: a block that closes the way for the robot is taken out again.
  const int blocks = 3 + int(rng.below(4));
  for (int b = 0; b < blocks; ++b) {
    const int bw = 2 + int(rng.below(3)), bh = 2 + int(rng.below(5));
    const int x = 12 + int(rng.below(std::uint64_t(width - 24 - bw))), y = top + int(rng.below(std::uint64_t(clear - bh + 1)));
    OccupancyGrid with = s.grid;
    with.fillRect(x, y, x + bw - 1, y + bh - 1);
    if (connected(inflateForRobot(with, s.robot.radius), cellOf(s.start), cellOf(s.goal))) s.grid = std::move(with);
  }
  const int discs = 6 + int(rng.below(5));
  for (int attempts = 0; int(s.moving.size()) < discs && attempts < 2000; ++attempts) {
    MovingDisc d = corridorDisc(rng, s, top, bottom, int(s.moving.size()), discs);
    if (goodTrack(s, d, 3.0)) s.moving.push_back(std::move(d));
  }
  return s;
}

}  // namespace fieldstar
