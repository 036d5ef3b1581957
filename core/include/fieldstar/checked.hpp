// fieldstar: the one double -> int conversion for numbers that come from users (files, flags, the
// page's API) or from arithmetic on them. A plain int(v) is undefined behaviour when v is NaN or
// outside int's range (clang's -fsanitize=float-cast-overflow reports it; GCC's UBSan does not);
// these never are.
#pragma once

#include <climits>
#include <optional>

namespace fieldstar {

/// v clamped to [lo, hi], then truncated toward zero (as int(v) for values in range). NaN gives
/// `lo`. Used where a shape or a point may lie far outside the map: clamping to just outside the
/// map (e.g. [-1, width]) keeps the answer and removes the undefined cast.
constexpr int clampToInt(double v, int lo = INT_MIN, int hi = INT_MAX) noexcept {
  if (!(v >= double(lo))) return lo;  // also NaN
  if (v >= double(hi)) return hi;
  return static_cast<int>(v);
}

/// v as an int when it is finite, whole and within [lo, hi]; nullopt otherwise (the caller
/// refuses the value with a message naming it).
constexpr std::optional<int> checkedInt(double v, int lo = INT_MIN, int hi = INT_MAX) noexcept {
  if (!(v >= double(lo) && v <= double(hi))) return std::nullopt;  // also NaN and infinities
  const int i = clampToInt(v, lo, hi);
  if (double(i) != v) return std::nullopt;
  return i;
}

}  // namespace fieldstar
