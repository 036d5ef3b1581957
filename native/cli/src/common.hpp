// fieldstar CLI: what every command shares (errors, exit codes, planner flags, output).
#pragma once

#include "fieldstar/fieldstar.hpp"
#include "fieldstar/io/read_error.hpp"
#include "fieldstar/io/run_json.hpp"
#include "fieldstar/run.hpp"

#include <cstdint>
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fieldstar::cli {

/// Exit codes (README, docs/reproduction.md): 0 goal reached, 1 planned but not reached, 2 bad usage or bad input.
enum ExitCode : int { kExitReached = 0, kExitNotReached = 1, kExitBadInput = 2 };

/// Bad usage or bad input (fieldstar::run, shared with the Python module). main() prints what()
/// as one line on stderr and exits with 2.
using UsageError = run::InputError;

// The planner flags and the input checks (fieldstar/run.hpp).
using run::applyCostsFlag;
using run::applyFlags;
using run::cellText;
using run::parseAlgorithmFlag;
using run::parseDouble;
using run::PlannerFlags;
using run::requireFreeCell;

/// "X,Y" with integer X and Y; throws UsageError naming `flag`.
Cell parseCellFlag(const std::string& flag, const std::string& value);

/// Exit code for a finished run.
int exitCodeFor(Status s);
/// "fusion manager (robust)" style label of the configuration used.
std::string modeName(const PlannerConfig& config);

/// `v` rounded to `decimals` decimal places (keeps the JSON short; sums use the raw values).
using io::roundTo;
/// printf-style formatting into a std::string.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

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
