// Shared by the fuzz targets of the page's parsers (web/app: the options of the URL, the command
// line and the JS API, permalinks, plan()/load() requests): what every result must satisfy.
#pragma once

#include "fuzz_common.hpp"

#include "algorithms.hpp"
#include "options.hpp"
#include "scene.hpp"

#include "fieldstar/params.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace fsfuzz {

/// A message for people as the page shows and answers it: not empty, one line, at most
/// kMaxMessageBytes (options.hpp), valid UTF-8 (the answer is JSON: written, it must not throw).
inline void checkMessage(const std::string& m, const char* what) {
  if (m.empty()) {
    std::fprintf(stderr, "%s: an empty message\n", what);
    std::abort();
  }
  if (m.size() > fieldstar::app::kMaxMessageBytes) {
    std::fprintf(stderr, "%s: a message of %zu bytes: %.200s...\n", what, m.size(), m.c_str());
    std::abort();
  }
  for (const char c : m)
    if (static_cast<unsigned char>(c) < 32) {
      std::fprintf(stderr, "%s: a control character in the message: %.200s\n", what, m.c_str());
      std::abort();
    }
  try {
    (void)nlohmann::json{{"error", m}}.dump();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: the message cannot be written as JSON (%s): %.200s\n", what, e.what(), m.c_str());
    std::abort();
  }
}

/// `f` must not throw at all.
template <class F>
void expectNoException(const char* what, F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: unexpected exception: %s\n", what, e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "%s: unexpected non-std exception\n", what);
    std::abort();
  }
}

/// Every value the parser kept is one the page can use.
inline void checkOptions(const fieldstar::app::AppOptions& o, const char* what) {
  using namespace fieldstar::app;
  if (resolveScenarioId(o.scenario) != o.scenario) fail("the options' scenario does not resolve");
  if (findAlgorithm(o.algo) == nullptr) fail("the options' algo is unknown");
  if (!std::isfinite(o.speed) || !(o.speed > 0.0) || o.speed > 1e7) fail("the options' speed is out of range");
  if (!std::isfinite(o.timeLimitMs) || !(o.timeLimitMs > 0.0) || o.timeLimitMs > 600000.0) fail("time_limit_ms out of range");
  for (const auto& [name, value] : o.parameters) {
    fieldstar::PlannerConfig scratch = fieldstar::defaultPlannerConfig();
    try {
      fieldstar::setParameterText(scratch, name, value);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "%s: kept parameter %s = %.80s, which the table refuses: %s\n", what, name.c_str(), value.c_str(),
                   e.what());
      std::abort();
    }
  }
  for (const std::string& n : o.notices) checkMessage(n, what);
}

}  // namespace fsfuzz
