// fieldstar CLI: shared helpers.
#include "common.hpp"

#include "fieldstar/parse.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace fieldstar::cli {

Cell parseCellFlag(const std::string& flag, const std::string& value) {
  const std::optional<Cell> c = parseCellPair(value);
  if (!c) throw UsageError(flag + " '" + value + "': expected X,Y with integer cell coordinates (x = column, y = row)");
  return *c;
}

int exitCodeFor(Status s) {
  switch (s) {
    case Status::Reached: return kExitReached;
    case Status::InvalidStart:
    case Status::InvalidGoal: return kExitBadInput;
    default: return kExitNotReached;
  }
}

std::string modeName(const PlannerConfig& config) { return std::string(fusionModeName(config.fusion.mode)); }

std::string format(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, fmt, copy);
  va_end(copy);
  std::string out(n > 0 ? std::size_t(n) : 0, '\0');
  if (n > 0) std::vsnprintf(out.data(), out.size() + 1, fmt, args);
  va_end(args);
  return out;
}

Output::Output(const std::string& path) : path_(path), stdout_(&std::cout) {
  if (path.empty() || path == "-") return;
  file_.open(path, std::ios::binary | std::ios::trunc);
  if (!file_) throw UsageError("-o " + path + ": cannot open for writing: " + std::strerror(errno));
}

void Output::finish() {
  stream().flush();
  if (file_.is_open()) {
    file_.close();
    if (file_.fail()) throw UsageError("-o " + path_ + ": write failed");
  }
}

Progress::Progress(std::size_t total) : total_(total), enabled_(total > 0 && ::isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() { clear(); }

void Progress::update(std::size_t done) {
  if (!enabled_) return;
  const int permille = int(done * 1000 / total_);
  if (permille == lastPermille_) return;
  lastPermille_ = permille;
  constexpr int kWidth = 40;
  const int filled = permille * kWidth / 1000;
  std::string bar(std::size_t(filled), '#');
  bar.append(std::size_t(kWidth - filled), '.');
  std::fprintf(stderr, "\r[%s] %zu/%zu %5.1f%%", bar.c_str(), done, total_, permille / 10.0);
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::clear() {
  if (!drawn_) return;
  std::fprintf(stderr, "\r%*s\r", 72, "");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace fieldstar::cli
