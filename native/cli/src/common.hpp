// fieldstar CLI: what every command shares (errors, exit codes, planner flags, output).
#pragma once

#include "fieldstar/fieldstar.hpp"
#include "fieldstar/io/read_error.hpp"
#include "fieldstar/io/run_json.hpp"

#include <cstdint>
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fieldstar::cli {

/// Exit codes (README, docs/reproduction.md): 0 goal reached, 1 planned but not reached, 2 bad usage or bad input.
enum ExitCode : int { kExitReached = 0, kExitNotReached = 1, kExitBadInput = 2 };

/// Bad usage or bad input. main() prints what() as one line on stderr and exits with 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The planner flags of `plan` and `batch`, kept as text until every flag is parsed so that each
/// message can name the flag and the value exactly as typed.
struct PlannerFlags {
  std::string algo;  ///< empty: the command's default
  /// One entry per fieldstar::parameterTable() row, same order; `given` says which were on the line.
  std::vector<std::string> values;
  std::vector<bool> given;
  /// Marks the flag of table parameter `name` as given with `text` (for commands with own flags).
  void give(std::string_view name, std::string text);
};

/// The algorithms: astar, apf, modified-apf, hybrid, theta (the contract's five) and jps.
Algorithm parseAlgorithmFlag(const std::string& value);
/// `base` with the given flags applied in table order (setParameterText), then validated.
/// Throws UsageError naming the flag and the value as typed.
PlannerConfig applyFlags(PlannerConfig base, const PlannerFlags& flags);

/// A decimal number, the whole string (NaN and infinities parse; the caller refuses them).
bool parseDouble(const std::string& text, double& out);
/// "X,Y" with integer X and Y; throws UsageError naming `flag`.
Cell parseCellFlag(const std::string& flag, const std::string& value);
/// Throws UsageError when `c` is outside `grid` or blocked; `what` is "start" or "goal".
void requireFreeCell(const OccupancyGrid& grid, Cell c, const std::string& what);

/// `--costs FILE`: reads the cost map (PGM or PNG, fieldstar/io/costmap.hpp) into `world`; a size
/// that does not match the map is a UsageError naming the flag and the file. "" does nothing.
void applyCostsFlag(World& world, const std::string& path, const io::ReadLimits& limits);

/// Exit code for a finished run.
int exitCodeFor(Status s);
/// "fusion manager (robust)" style label of the configuration used.
std::string modeName(const PlannerConfig& config);

/// `v` rounded to `decimals` decimal places (keeps the JSON short; sums use the raw values).
using io::roundTo;
/// printf-style formatting into a std::string.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string cellText(Cell c);

/// Where a command writes: the file given with -o, or stdout ("" and "-").
class Output {
 public:
  explicit Output(const std::string& path);
  std::ostream& stream() { return file_.is_open() ? static_cast<std::ostream&>(file_) : *stdout_; }
  /// Flushes; throws UsageError when the file could not be written.
  void finish();

 private:
  std::string path_;
  std::ofstream file_;
  std::ostream* stdout_;
};

/// A progress bar on stderr, drawn only when stderr is a terminal.
class Progress {
 public:
  explicit Progress(std::size_t total);
  ~Progress();
  void update(std::size_t done);
  void clear();

 private:
  std::size_t total_;
  bool enabled_;
  int lastPermille_ = -1;
  bool drawn_ = false;
};

}  // namespace fieldstar::cli
