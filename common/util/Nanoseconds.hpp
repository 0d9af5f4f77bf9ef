#pragma once
// Seconds (a config's double) to the int64 nanoseconds of the stamps, rounded to the nearest.
#include <cmath>
#include <cstdint>

namespace thermolio::util {

inline int64_t ns_of(double seconds) { return static_cast<int64_t>(std::llround(seconds * 1e9)); }

}  // namespace thermolio::util
