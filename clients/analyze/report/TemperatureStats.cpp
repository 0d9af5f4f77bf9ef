#include "clients/analyze/report/TemperatureStats.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace thermolio::analyze::report {

TemperatureStats temperature_stats(std::span<const float> temperatures_c) {
  std::vector<float> v;
  v.reserve(temperatures_c.size());
  double sum = 0;
  for (const float t : temperatures_c) {
    if (!std::isfinite(t)) continue;
    v.push_back(t);
    sum += t;
  }
  TemperatureStats s;
  s.count = v.size();
  if (v.empty()) return s;
  const auto percentile = [&v](double q) {
    const double at = q * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(at));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(lo), v.end());
    const double a = v[lo];
    if (lo + 1 >= v.size()) return a;
    const double b = *std::min_element(v.begin() + static_cast<std::ptrdiff_t>(lo) + 1, v.end());
    return a + (at - static_cast<double>(lo)) * (b - a);
  };
  s.mean_c = sum / static_cast<double>(v.size());
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  s.min_c = *lo;
  s.max_c = *hi;
  s.p5_c = percentile(0.05);
  s.p95_c = percentile(0.95);
  return s;
}

}  // namespace thermolio::analyze::report
