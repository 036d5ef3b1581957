// fieldstar CLI: the --max-memory budget shared by plan, batch and bench.
#include "commands.hpp"

#include "fieldstar/assets.hpp"
#include "fieldstar/io/files.hpp"

#include <sys/stat.h>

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

io::Scenario loadScenarioFlag(const std::string& nameOrFile, const io::ReadLimits& limits) {
  const auto names = assets::scenarioNames();
  const bool builtIn = std::find(names.begin(), names.end(), nameOrFile) != names.end();
  // Anything at the path (a directory or a FIFO too: the reader then says what is wrong with it).
  struct stat st {};
  const bool atPath = ::stat(nameOrFile.c_str(), &st) == 0;
  if (builtIn || !atPath) return assets::loadScenario(nameOrFile);
  return io::loadScenarioFile(nameOrFile, limits);
}

}  // namespace fieldstar::cli
