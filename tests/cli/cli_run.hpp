// Runs the built `fieldstar` binary as a process: the one CLI runner of the C++ tests (tests/cli, tests/robustness
// and tests/ui). The including target defines FIELDSTAR_CLI_PATH and FIELDSTAR_TEST_TMP.
#pragma once

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <algorithm>
#include <string>
#include <vector>

namespace fscli {

inline const std::string kCli = FIELDSTAR_CLI_PATH;

/// A scratch folder per test process, removed when the process ends.
struct ScratchDir {
  std::string path = std::string(FIELDSTAR_TEST_TMP) + "/" + std::to_string(::getpid());
  ScratchDir() { std::filesystem::create_directories(path); }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

inline std::string tmpDir() {
  static const ScratchDir dir;
  return dir.path;
}

inline std::string tmpPath(const std::string& name) {
  static std::atomic<int> counter{0};
  return tmpDir() + "/" + std::to_string(counter++) + "-" + name;
}

inline std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

struct Run {
  int code = -1;
  std::string out;
  std::string err;
};

/// Runs `fieldstar ARGS` (ARGS is shell text: quote paths with quote()).
inline Run run(const std::string& args) {
  const std::string errPath = tmpPath("stderr.txt");
  const std::string command = quote(kCli) + " " + args + " 2>" + quote(errPath) + " </dev/null";
  Run r;
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[65536];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.out.append(buffer, n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = readText(errPath);
  std::filesystem::remove(errPath);
  return r;
}

/// Exit code 2 and exactly one line on stderr that mentions every `needle`.
inline void requireUsageError(const std::string& args, const std::vector<std::string>& needles) {
  INFO("fieldstar " << args);
  const Run r = run(args);
  INFO("stderr: " << r.err);
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  REQUIRE(!r.err.empty());
  CHECK(r.err.back() == '\n');
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  for (const std::string& needle : needles) CHECK(r.err.find(needle) != std::string::npos);
}

}  // namespace fscli
