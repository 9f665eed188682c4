// Wall-clock time on the steady clock: the phase timings runs report and
// the benchmarks' measurements.
#pragma once

#include <chrono>

namespace hairl {

using Clock = std::chrono::steady_clock;

// Seconds from `start` to now.
inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace hairl
