// Shared by the libFuzzer targets: readers may throw io::ReadError (bad input) or
// std::invalid_argument (parameter validation); any other exception is a finding and aborts.
#pragma once

#include "fieldstar/io/read_error.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>

namespace fsfuzz {

template <class F>
void expectOnlyReadErrors(const char* what, F&& f) {
  try {
    f();
  } catch (const fieldstar::io::ReadError&) {
  } catch (const std::invalid_argument&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: unexpected exception (not io::ReadError): %s\n", what, e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "%s: unexpected non-std exception\n", what);
    std::abort();
  }
}

/// The readers' limits for fuzzing: small enough that every input is cheap; the limits
/// themselves are what is tested [cells].
inline fieldstar::io::ReadLimits fuzzLimits() {
  fieldstar::io::ReadLimits limits;
  limits.maxCells = 1 << 20;
  limits.maxDimension = 4096;
  return limits;
}

[[noreturn]] inline void fail(const char* message) {
  std::fprintf(stderr, "property violated: %s\n", message);
  std::abort();
}

}  // namespace fsfuzz
