// fieldstar demo: what the program's memory holds, for state().memory and the long-session tests
// (docs/robustness.md, "Long sessions"): the size of the wasm memory (the browser reserves it and
// never gives it back) and the bytes malloc has handed out and not had back (what grows when
// something leaks or a cache keeps growing).
#pragma once

#include <cstdint>
#include <optional>

namespace fieldstar::app {

struct MemoryUse {
  /// The wasm memory's size [bytes]; none natively.
  std::optional<std::uint64_t> wasmBytes;
  /// Bytes in use by malloc [bytes]: emscripten's dlmalloc (mallinfo), glibc's (mallinfo2,
  /// mmapped blocks included) or, under AddressSanitizer, its allocator's.
  std::uint64_t heapInUse = 0;
};

MemoryUse memoryUse();

}  // namespace fieldstar::app
