// fieldstar internal: the one range check every parameter struct uses.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace fieldstar {

/// Throws std::invalid_argument("parameter NAME: VALUE must be in [LO, HI]") for NaN, infinities
/// and values outside the range.
inline void requireRange(double v, double lo, double hi, const char* name) {
  if (!std::isfinite(v) || v < lo || v > hi)
    throw std::invalid_argument(std::string("parameter ") + name + ": " + std::to_string(v) + " must be in [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

}  // namespace fieldstar
