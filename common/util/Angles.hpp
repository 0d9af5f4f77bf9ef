#pragma once
// Degrees and radians: `angle_deg * kRadPerDeg`.
#include <numbers>

namespace thermolio::util {

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace thermolio::util
