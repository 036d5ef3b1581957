// fieldstar demo: memory in use, from the allocator that is linked in.
#include "memory_use.hpp"

#include <malloc.h>

#include <cstddef>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FIELDSTAR_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define FIELDSTAR_ASAN 1
#endif
#if defined(FIELDSTAR_ASAN)
// From the sanitizer runtime (GCC's libasan and clang's both export it; GCC 12 ships no
// sanitizer/allocator_interface.h to declare it).
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#endif

namespace fieldstar::app {

MemoryUse memoryUse() {
  MemoryUse use;
#if defined(__EMSCRIPTEN__)
  use.wasmBytes = std::uint64_t(__builtin_wasm_memory_size(0)) * 65536u;  // pages of 64 KiB
  use.heapInUse = std::uint64_t(mallinfo().uordblks);
#elif defined(FIELDSTAR_ASAN)
  // ASan's allocator serves malloc; glibc's statistics would stay at zero.
  use.heapInUse = std::uint64_t(__sanitizer_get_current_allocated_bytes());
#else
  const struct mallinfo2 m = mallinfo2();
  use.heapInUse = std::uint64_t(m.uordblks) + std::uint64_t(m.hblkhd);  // arenas + mmapped blocks
#endif
  return use;
}

}  // namespace fieldstar::app
