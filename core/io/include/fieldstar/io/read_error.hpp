// fieldstar::io: the error every reader throws. Its message names the source, the line and the
// offending value: "maps/arena.map:3: height 'abc' is not a number".
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace fieldstar::io {

class ReadError : public std::runtime_error {
 public:
  ReadError(std::string source, long line, const std::string& problem)
      : std::runtime_error(source + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + problem),
        source_(std::move(source)),
        line_(line) {}
  const std::string& source() const { return source_; }
  long line() const { return line_; }  ///< 1-based; 0 when the problem has no line

 private:
  std::string source_;
  long line_;
};

/// Limits that protect against absurd headers (refused before any allocation).
struct ReadLimits {
  long long maxCells = 1LL << 28;    ///< 268 M cells (a 16384 x 16384 map)
  long long maxDimension = 1 << 16;  ///< per side [cells]
  std::size_t maxScenQueries = 10'000'000;
  std::size_t maxFileBytes = std::size_t(1) << 31;  ///< loadMap / loadScenarioFile refuse larger files
  /// Memory budget of the run the map is read for [MB] (0: none), and what that run needs per cell
  /// [bytes] (fieldstar::memoryBytesPerCell): a header asking for more is refused before the grid
  /// is allocated, with "needs N MB, limit M MB".
  double memoryLimitMB = 0.0;
  double memoryBytesPerCell = 1.0;
};

}  // namespace fieldstar::io
