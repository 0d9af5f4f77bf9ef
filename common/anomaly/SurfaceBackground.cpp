#include "common/anomaly/SurfaceBackground.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace thermolio::anomaly {

namespace {

// The value at half the total weight of (value, weight) pairs.
float weighted_median(std::vector<std::pair<float, std::uint32_t>>& items) {
  std::sort(items.begin(), items.end());
  std::uint64_t total = 0;
  for (const auto& [value, weight] : items) total += weight;
  std::uint64_t cumulative = 0;
  for (const auto& [value, weight] : items) {
    cumulative += weight;
    if (2 * cumulative >= total) return value;
  }
  return items.back().first;
}

// The dominant value: the centre of the window of width 2 half_width holding the most weight (two pointers over
// the sorted values), refined to the weighted median of the values in that window. Unlike the median it holds
// when an anomaly or a window's glass covers more of the neighbourhood than the surface itself does locally, as
// long as the surface's own temperature is the most common one.
float dominant_value(std::vector<std::pair<float, std::uint32_t>>& items, float half_width) {
  std::sort(items.begin(), items.end());
  std::size_t best_lo = 0, best_hi = 0, lo = 0;
  std::uint64_t window = 0, best = 0;
  for (std::size_t hi = 0; hi < items.size(); ++hi) {
    window += items[hi].second;
    while (items[hi].first - items[lo].first > 2 * half_width) window -= items[lo++].second;
    if (window > best) best = window, best_lo = lo, best_hi = hi;
  }
  std::vector<std::pair<float, std::uint32_t>> inside(items.begin() + static_cast<std::ptrdiff_t>(best_lo),
                                                      items.begin() + static_cast<std::ptrdiff_t>(best_hi) + 1);
  return weighted_median(inside);
}

}  // namespace

PatchBackground background_of(std::vector<std::pair<float, std::uint32_t>>& medians,
                              std::vector<std::pair<float, std::uint32_t>>& scatters, std::uint32_t support,
                              const AnomalyConfig& config) {
  PatchBackground result;
  if (medians.empty()) return result;
  result.scatter_c = 1.4826f * weighted_median(scatters);
  const float half_width = std::max<float>(static_cast<float>(config.background_window_c), 2 * result.scatter_c);
  result.background_c = dominant_value(medians, half_width);
  result.support = support;
  result.valid = true;
  return result;
}

}  // namespace thermolio::anomaly
