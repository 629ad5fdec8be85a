// Wall-clock time since a moment, for the times the commands report.
#pragma once

#include <chrono>

namespace rawlog_reducer {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace rawlog_reducer
