// Wall-clock timing for the figures the engine reports (ms per stage).
#pragma once

#include <chrono>

namespace ptvk {

using Clock = std::chrono::steady_clock;

// Milliseconds from t0 to now.
inline double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace ptvk
