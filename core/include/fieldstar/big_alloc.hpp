// fieldstar: the allocator of the big per-cell arrays (the distance field, the search records).
#pragma once

#include <cstddef>
#include <new>

namespace fieldstar::detail {

/// Memory for an array of `bytes`: on huge pages when the system offers them (Linux transparent
/// huge pages, asked for with madvise), so a new 1024x1024 array of floats takes two page faults
/// instead of a thousand (a fault costs microseconds in a virtual machine).
void* allocateBig(std::size_t bytes);
void releaseBig(void* p, std::size_t bytes) noexcept;

/// std::allocator's interface over allocateBig(); elements made without a value are left
/// uninitialised (every user writes an element before reading it), so resizing a vector does not
/// touch the pages first.
template <class T>
struct BigAllocator {
  using value_type = T;
  BigAllocator() = default;
  template <class U>
  BigAllocator(const BigAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocateBig(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { releaseBig(p, n * sizeof(T)); }
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;  // default-initialised: no fill
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(static_cast<Args&&>(args)...);
  }
  friend bool operator==(const BigAllocator&, const BigAllocator&) { return true; }
  friend bool operator!=(const BigAllocator&, const BigAllocator&) { return false; }
};

}  // namespace fieldstar::detail
