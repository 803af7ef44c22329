#pragma once
// Wall-clock seconds of a stage, for the timings of report.json.
#include <chrono>

namespace forcegrid {

using Clock = std::chrono::steady_clock;

//! Seconds since t0.
inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace forcegrid
