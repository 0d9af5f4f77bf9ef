#include "common/anomaly/SurfaceBackground.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace thermolio::anomaly {

namespace {

using Item = std::pair<float, std::uint32_t>;
using Iterator = std::vector<Item>::iterator;

// The value at half the total weight of (value, weight) pairs sorted by (value, weight).
float weighted_median_sorted(Iterator begin, Iterator end) {
  std::uint64_t total = 0;
  for (Iterator it = begin; it != end; ++it) total += it->second;
  std::uint64_t cumulative = 0;
  for (Iterator it = begin; it != end; ++it) {
    cumulative += it->second;
    if (2 * cumulative >= total) return it->first;
  }
  return (end - 1)->first;
}

// The same value without sorting them all (a weighted quickselect: a background is computed for every patch
// near a change, and its sorts were most of an incremental examination). The pairs are totally ordered, so
// the item at a rank, and the value returned, are those of the sorted sequence.
float weighted_median(std::vector<Item>& items) {
  std::uint64_t total = 0;
  for (const Item& item : items) total += item.second;
  Iterator lo = items.begin(), hi = items.end();
  std::uint64_t below = 0;  // weight of the items ranked before lo
  while (hi - lo > 32) {
    const Iterator mid = lo + (hi - lo) / 2;
    std::nth_element(lo, mid, hi);
    std::uint64_t left = 0;
    for (Iterator it = lo; it != mid; ++it) left += it->second;
    if (2 * (below + left) >= total) {
      hi = mid;
    } else if (2 * (below + left + mid->second) >= total) {
      return mid->first;
    } else {
      below += left + mid->second;
      lo = mid + 1;
    }
  }
  std::sort(lo, hi);
  std::uint64_t cumulative = below;
  for (Iterator it = lo; it != hi; ++it) {
    cumulative += it->second;
    if (2 * cumulative >= total) return it->first;
  }
  return items.empty() ? 0.0f : std::max_element(items.begin(), items.end())->first;
}

// The dominant value: the centre of the window of width 2 half_width holding the most weight (two pointers over
// the sorted values), refined to the weighted median of the values in that window. Unlike the median it holds
// when an anomaly or a window's glass covers more of the neighbourhood than the surface itself does locally, as
// long as the surface's own temperature is the most common one.
float dominant_value(std::vector<Item>& items, float half_width) {
  std::sort(items.begin(), items.end());
  std::size_t best_lo = 0, best_hi = 0, lo = 0;
  std::uint64_t window = 0, best = 0;
  for (std::size_t hi = 0; hi < items.size(); ++hi) {
    window += items[hi].second;
    while (items[hi].first - items[lo].first > 2 * half_width) window -= items[lo++].second;
    if (window > best) best = window, best_lo = lo, best_hi = hi;
  }
  return weighted_median_sorted(items.begin() + static_cast<std::ptrdiff_t>(best_lo),
                                items.begin() + static_cast<std::ptrdiff_t>(best_hi) + 1);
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
