#pragma once
// Mean, extremes and the 5th / 95th percentiles of a set of temperatures (a class of components, the whole
// model), as `segment` gives them per component.
#include <cstddef>
#include <span>

namespace thermolio::analyze::report {

struct TemperatureStats {
  std::size_t count = 0;  // finite values
  double mean_c = 0, min_c = 0, max_c = 0, p5_c = 0, p95_c = 0;
};

// Non-finite values are skipped; percentiles interpolate linearly between order statistics. All zero when no
// value is finite.
TemperatureStats temperature_stats(std::span<const float> temperatures_c);

}  // namespace thermolio::analyze::report
