#pragma once
// Wall-clock timing of the sessions' stages (steady clock, seconds) and the median of a
// stage's per-frame times.
#include <chrono>
#include <vector>

namespace activemap::pipeline {

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
// The median (the mean of the middle two for an even count); 0 for none.
double median_of(std::vector<double> values);

}  // namespace activemap::pipeline
