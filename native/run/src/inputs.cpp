// fieldstar::run: flags, cells, the memory budget and scenario names, checked with the CLI's messages.
#include "fieldstar/run.hpp"

#include "fieldstar/assets.hpp"
#include "fieldstar/io/costmap.hpp"
#include "fieldstar/io/files.hpp"
#include "fieldstar/parse.hpp"
#include "fieldstar/registry.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace fieldstar::run {

namespace {

std::string numberText(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

Algorithm parseAlgorithmFlag(const std::string& value) {
  if (const auto a = parseAlgorithm(value)) return *a;
  throw InputError("--algo '" + value + "': unknown algorithm (" + plannerIdList(true) + ")");
}

bool PlannerFlags::give(std::string_view name, std::string text) {
  const auto& table = parameterTable();
  const ParameterInfo* p = findParameter(name);
  if (p == nullptr) return false;
  const std::size_t i = std::size_t(p - table.data());
  values.resize(table.size());
  given.resize(table.size(), false);
  values[i] = std::move(text);
  given[i] = true;
  return true;
}

bool PlannerFlags::isGiven(std::string_view name) const {
  const ParameterInfo* p = findParameter(name);
  if (p == nullptr) return false;
  const std::size_t i = std::size_t(p - parameterTable().data());
  return i < given.size() && given[i];
}

PlannerConfig applyFlags(PlannerConfig config, const PlannerFlags& flags) {
  const auto& table = parameterTable();
  for (std::size_t i = 0; i < table.size() && i < flags.values.size(); ++i) {
    if (i >= flags.given.size() || !flags.given[i]) continue;
    const std::string name(table[i].name);
    const std::string& text = flags.values[i];
    try {
      setParameterText(config, name, text);
    } catch (const std::invalid_argument& e) {
      // setParameterText says "parameter NAME: TEXT why" (names quoted); keep the why.
      std::string why = e.what();
      for (const std::string& prefix : {"parameter " + name + ": '" + text + "' ", "parameter " + name + ": " + text + " "})
        if (why.compare(0, prefix.size(), prefix) == 0) why = why.substr(prefix.size());
      throw InputError("--" + name + " '" + text + "': " + why);
    }
    if (!table[i].deprecation.empty())  // accepted and checked, but the user should know
      std::fprintf(stderr, "fieldstar: --%s %s; it is accepted for compatibility\n", name.c_str(),
                   std::string(table[i].deprecation).c_str());
  }
  try {
    validate(config);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("invalid configuration: ") + e.what());
  }
  return config;
}

std::string oneLine(std::string s) {
  for (char& ch : s)
    if (ch == '\n' || ch == '\r') ch = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

bool parseDouble(const std::string& text, double& out) {
  const std::optional<double> v = parseStrictNumber(text);
  if (!v) return false;
  out = *v;  // overflow gives +-inf (refused later as not finite), underflow a denormal or 0
  return true;
}

std::string cellText(Cell c) { return "(" + std::to_string(c.x) + "," + std::to_string(c.y) + ")"; }

void requireFreeCell(const OccupancyGrid& grid, Cell c, const std::string& what) {
  if (!grid.inBounds(c))
    throw InputError(what + " " + cellText(c) + " is outside the " + std::to_string(grid.width()) + "x" +
                     std::to_string(grid.height()) + " map");
  if (grid.blocked(c)) throw InputError(what + " " + cellText(c) + " is on an obstacle");
}

void requireMemoryFlag(double maxMemoryMB) {
  // 2^40 MB: far above any machine, and small enough that MB -> bytes stays exact.
  if (!std::isfinite(maxMemoryMB) || maxMemoryMB <= 0.0 || maxMemoryMB > double(1LL << 40))
    throw InputError("--max-memory '" + numberText(maxMemoryMB) + "': must be a positive number of MB");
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

void applyCostsFlag(World& world, const std::string& path, const io::ReadLimits& limits) {
  if (path.empty()) return;
  CostMap costs = io::loadCostMap(path, limits);
  try {
    world.setCosts(std::move(costs));
  } catch (const std::invalid_argument& e) {
    throw InputError("--costs " + path + ": " + e.what());
  }
}

}  // namespace fieldstar::run
