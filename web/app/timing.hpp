// fieldstar demo: wall-clock time for the frame figures and the event clock.
#pragma once

#include <chrono>

namespace fieldstar::app {

using Clock = std::chrono::steady_clock;
/// Milliseconds since `t0`.
inline double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

}  // namespace fieldstar::app
