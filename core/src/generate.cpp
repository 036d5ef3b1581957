// fieldstar: map generators.
#include "fieldstar/generate.hpp"

#include <algorithm>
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
    grid.fillRect(wall + cx * pitch, wall + cy * pitch, wall + cx * pitch + corridor - 1,
                  wall + cy * pitch + corridor - 1, false);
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

}  // namespace fieldstar
