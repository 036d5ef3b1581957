// fieldstar: memory for the big per-cell arrays (fieldstar/big_alloc.hpp).
#include "fieldstar/big_alloc.hpp"

#include <cstdlib>
#include <new>

#if defined(__linux__) && !defined(__EMSCRIPTEN__)
#include <sys/mman.h>
#endif

namespace fieldstar {

namespace detail {

#if defined(__linux__) && !defined(__EMSCRIPTEN__)
namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;  // bytes: one transparent huge page
}
#endif

void* allocateBig(std::size_t bytes) {
#if defined(__linux__) && !defined(__EMSCRIPTEN__)
  if (bytes >= kHugePage) {
    // Aligned operator new (not posix_memalign): replaced allocators, such as the robustness
    // tests' meter, see these arrays too.
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = ::operator new(rounded, std::align_val_t(kHugePage));
    madvise(p, rounded, MADV_HUGEPAGE);  // a hint: without huge pages it is plain memory
    return p;
  }
#endif
  return ::operator new(bytes);
}

void releaseBig(void* p, std::size_t bytes) noexcept {
#if defined(__linux__) && !defined(__EMSCRIPTEN__)
  if (bytes >= kHugePage) {
    ::operator delete(p, std::align_val_t(kHugePage));
    return;
  }
#endif
  (void)bytes;
  ::operator delete(p);
}

}  // namespace detail

}  // namespace fieldstar
