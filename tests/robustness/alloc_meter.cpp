// Replaces the global operator new / delete of this test binary with a counting version: each
// block carries its size in a header (16 bytes, or the alignment for the aligned forms that the
// big per-cell arrays use), so the live total and its peak are exact.
#include "alloc_meter.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<std::size_t> gLive{0};
std::atomic<std::size_t> gPeak{0};
constexpr std::size_t kHeader = 16;  // keeps the default new alignment

void* allocate(std::size_t size) {
  void* raw = std::malloc(size + kHeader);
  if (raw == nullptr) throw std::bad_alloc();
  *static_cast<std::size_t*>(raw) = size;
  const std::size_t live = gLive.fetch_add(size) + size;
  std::size_t peak = gPeak.load();
  while (live > peak && !gPeak.compare_exchange_weak(peak, live)) {
  }
  return static_cast<char*>(raw) + kHeader;
}

void release(void* p) noexcept {
  if (p == nullptr) return;
  void* raw = static_cast<char*>(p) - kHeader;
  gLive.fetch_sub(*static_cast<std::size_t*>(raw));
  std::free(raw);
}

// Aligned blocks: `align` bytes of header in front (a power of two of at least 16), the size in
// its last word.
void* allocateAligned(std::size_t size, std::size_t align) {
  void* raw = std::aligned_alloc(align, ((size + align) + align - 1) / align * align);
  if (raw == nullptr) throw std::bad_alloc();
  char* p = static_cast<char*>(raw) + align;
  reinterpret_cast<std::size_t*>(p)[-1] = size;
  reinterpret_cast<std::size_t*>(p)[-2] = align;
  const std::size_t live = gLive.fetch_add(size) + size;
  std::size_t peak = gPeak.load();
  while (live > peak && !gPeak.compare_exchange_weak(peak, live)) {
  }
  return p;
}

void releaseAligned(void* p) noexcept {
  if (p == nullptr) return;
  const std::size_t size = static_cast<std::size_t*>(p)[-1], align = static_cast<std::size_t*>(p)[-2];
  gLive.fetch_sub(size);
  std::free(static_cast<char*>(p) - align);
}
}  // namespace

void* operator new(std::size_t size, std::align_val_t a) {
  return allocateAligned(size, std::max<std::size_t>(16, std::size_t(a)));
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return allocateAligned(size, std::max<std::size_t>(16, std::size_t(a)));
}
void operator delete(void* p, std::align_val_t) noexcept { releaseAligned(p); }
void operator delete[](void* p, std::align_val_t) noexcept { releaseAligned(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { releaseAligned(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { releaseAligned(p); }

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return operator new(size, std::nothrow); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }

namespace fsrobust {

AllocationMeter::AllocationMeter() : base_(gLive.load()) { gPeak.store(base_); }

std::size_t AllocationMeter::peakBytes() const {
  const std::size_t peak = gPeak.load();
  return peak > base_ ? peak - base_ : 0;
}

}  // namespace fsrobust
