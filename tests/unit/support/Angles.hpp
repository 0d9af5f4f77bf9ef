#pragma once
// Degrees in the tests' own words: `30 * kDeg` radians.
namespace thermolio::test {

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;

}  // namespace thermolio::test
