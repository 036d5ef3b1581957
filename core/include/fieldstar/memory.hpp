// fieldstar: the memory budget of a run. A run that would need more than the budget is refused
// before anything big is allocated (the grid by the readers, the field and the search by World
// and makePlanner), with "needs N MB, limit M MB". The estimate and its terms are explained in
// docs/robustness.md ("Memory budget").
#pragma once

#include "fieldstar/config.hpp"
#include "fieldstar/types.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>

namespace fieldstar {

/// The budget when nothing else is said (the CLI's --max-memory default) [MB].
constexpr double kDefaultMemoryLimitMB = 2048.0;

/// What a run would allocate at most, by part [bytes].
struct MemoryEstimate {
  std::uint64_t grid = 0;       ///< occupancy grid: 1 byte per cell
  std::uint64_t field = 0;      ///< distance field (rho): 4 bytes per cell
  std::uint64_t search = 0;     ///< A* per-cell search records
  std::uint64_t path = 0;       ///< route and path, at most one point per two cells
  std::uint64_t history = 0;    ///< APF path and events at the iteration bound
  std::uint64_t costs = 0;      ///< terrain and combined cost layers (2 bytes per cell each), costed g (8 per search)
  std::uint64_t total() const;  ///< the sum (saturating)
  /// "needs N MB, limit M MB (grid a, distance field b, ...)"; `limitMB` as given.
  std::string describe(double limitMB) const;
};

/// The per-cell part of `algorithm` (grid, field, search, path) [bytes per cell]. Readers use
/// it to refuse a map header before allocating the grid.
double memoryBytesPerCell(Algorithm algorithm);

/// Estimate for `algorithm` with `config` on a width x height map.
/// With `terrain` (a terrain cost layer is loaded) or inflation on (config.costs), the cost layers,
/// the costed searches' g and (inflation) the distance field count too.
MemoryEstimate estimateMemory(Algorithm algorithm, long long width, long long height, const PlannerConfig& config,
                              bool terrain = false);

/// Thrown when a run would exceed its budget. what(): "WHAT needs N MB, limit M MB (...)".
class MemoryLimitError : public std::runtime_error {
 public:
  MemoryLimitError(std::uint64_t neededBytes, double limitMB, const std::string& message)
      : std::runtime_error(message), neededBytes_(neededBytes), limitMB_(limitMB) {}
  std::uint64_t neededBytes() const { return neededBytes_; }
  double limitMB() const { return limitMB_; }

 private:
  std::uint64_t neededBytes_;
  double limitMB_;
};

/// Throws MemoryLimitError("WHAT needs N MB, limit M MB ...") when `estimate` exceeds `limitMB`
/// (0 or less: no limit). `what` names the run, e.g. "hybrid on a 4096x4096 map".
void requireMemory(const MemoryEstimate& estimate, double limitMB, const std::string& what);

/// "N MB" as printed in the messages: bytes rounded up to whole MiB.
std::uint64_t megabytesRoundedUp(std::uint64_t bytes);

}  // namespace fieldstar
