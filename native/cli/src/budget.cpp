// fieldstar CLI: the --max-memory budget shared by plan, batch and bench.
#include "commands.hpp"

#include <algorithm>
#include <cmath>

namespace fieldstar::cli {

void requireMemoryFlag(double maxMemoryMB) {
  // 2^40 MB: far above any machine, and small enough that MB -> bytes stays exact.
  if (!std::isfinite(maxMemoryMB) || maxMemoryMB <= 0.0 || maxMemoryMB > double(1LL << 40))
    throw UsageError("--max-memory '" + format("%g", maxMemoryMB) + "': must be a positive number of MB");
}

io::ReadLimits readLimitsFor(Algorithm algorithm, double maxMemoryMB) {
  io::ReadLimits limits;
  limits.memoryLimitMB = maxMemoryMB;
  limits.memoryBytesPerCell = memoryBytesPerCell(algorithm);
  const double budgetBytes = maxMemoryMB * double(1 << 20);
  limits.maxFileBytes = std::size_t(std::min(double(limits.maxFileBytes), budgetBytes));
  return limits;
}

}  // namespace fieldstar::cli
