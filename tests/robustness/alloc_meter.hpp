// Counts what the program allocates through operator new (this test binary replaces it), so a
// test can assert that a reader refused a header before allocating what it asked for.
#pragma once

#include <cstddef>

namespace fsrobust {

/// Peak of the bytes allocated through operator new and still live, since the meter started.
class AllocationMeter {
 public:
  AllocationMeter();
  /// Bytes above the live total at construction, at their highest so far.
  std::size_t peakBytes() const;

 private:
  std::size_t base_;
};

}  // namespace fsrobust
