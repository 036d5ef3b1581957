// fieldstar: memory for the big per-cell arrays (fieldstar/big_alloc.hpp).
#include "fieldstar/big_alloc.hpp"

#include <cstdlib>
#include <new>

#if defined(__linux__) && !defined(__EMSCRIPTEN__)
#include <sys/mman.h>
#endif

namespace fieldstar {

namespace detail {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;
}

void* allocateBig(std::size_t bytes) {
#if defined(__linux__) && !defined(__EMSCRIPTEN__)
  if (bytes >= kHugePage) {
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = nullptr;
    if (posix_memalign(&p, kHugePage, rounded) != 0) throw std::bad_alloc();
    madvise(p, rounded, MADV_HUGEPAGE);  // a hint: without huge pages it is plain memory
    return p;
  }
#endif
  return ::operator new(bytes);
}

void releaseBig(void* p, std::size_t bytes) noexcept {
#if defined(__linux__) && !defined(__EMSCRIPTEN__)
  if (bytes >= kHugePage) {
    std::free(p);
    return;
  }
#endif
  (void)bytes;
  ::operator delete(p);
}

}  // namespace detail

}  // namespace fieldstar
