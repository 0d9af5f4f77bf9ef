#pragma once
// Percentiles of a set of numbers, by selection (std::nth_element, O(n)) rather than a full sort: maps and
// images have up to tens of millions of values. Three conventions, all on the position
// rank = pct / 100 * (n - 1) among the values in ascending order (0-based):
//   kLinear  — linear between the order statistics either side of rank (numpy.percentile's default,
//              "linear"); the median of an even count is halfway between the two middle values.
//   kNearest — the order statistic at round(rank), halves rounded up (numpy's "nearest" rounds halves to
//              even: it differs where rank is exactly k + 0.5). At 50 this is the value at index n / 2, the
//              upper of the two middle values of an even count.
//   kLower   — the order statistic at floor(rank) (numpy's "lower").
// kNearest and kLower give one of the values itself (as a double). Infinities are ordinary values (kLinear
// interpolating towards one gives what the arithmetic gives: an infinity, or NaN); NaN has no place in an
// order and is refused, as are an empty set and pct outside 0 .. 100: std::invalid_argument, never a
// value made up. Callers that have non-finite values to skip filter them first (the image's pixels, the map's
// voxels: what is not finite there means "no measurement").
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace thermolio::util {

enum class PercentileMethod { kLinear, kNearest, kLower };

namespace detail {

template <typename T>
void check_percentile_input(const std::vector<T>& values, double pct) {
  if (values.empty()) throw std::invalid_argument("percentile: no values");
  if (!(pct >= 0.0 && pct <= 100.0)) {
    throw std::invalid_argument("percentile: " + std::to_string(pct) + " is not within 0 .. 100");
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (std::any_of(values.begin(), values.end(), [](T v) { return std::isnan(v); })) {
      throw std::invalid_argument("percentile: NaN among the " + std::to_string(values.size()) + " values");
    }
  }
}

inline double percentile_rank(std::size_t count, double pct) {
  return pct / 100.0 * static_cast<double>(count - 1);
}

}  // namespace detail

// The pct-th percentile (0 .. 100) of `values`, which it reorders (the multiset stays: calling it again on
// the same vector, for another pct, is right). Throws std::invalid_argument for no values, a NaN among
// them, or pct outside 0 .. 100.
template <typename T>
double percentile(std::vector<T>& values, double pct, PercentileMethod method) {
  detail::check_percentile_input(values, pct);
  const double rank = detail::percentile_rank(values.size(), pct);
  const auto at = [&values](std::size_t k) {
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    return static_cast<double>(values[k]);
  };
  if (method == PercentileMethod::kNearest) return at(static_cast<std::size_t>(std::lround(rank)));
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const double at_lo = at(lo);
  if (method == PercentileMethod::kLower || lo + 1 >= values.size()) return at_lo;
  // After nth_element everything beyond lo is >= values[lo]: the next order statistic is their minimum.
  const double at_hi = static_cast<double>(
      *std::min_element(values.begin() + static_cast<std::ptrdiff_t>(lo) + 1, values.end()));
  return at_lo + (rank - static_cast<double>(lo)) * (at_hi - at_lo);
}

// The same of values already in ascending order (not checked; nothing is reordered).
template <typename T>
double sorted_percentile(const std::vector<T>& sorted, double pct, PercentileMethod method) {
  detail::check_percentile_input(sorted, pct);
  const double rank = detail::percentile_rank(sorted.size(), pct);
  if (method == PercentileMethod::kNearest)
    return static_cast<double>(sorted[static_cast<std::size_t>(std::lround(rank))]);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const double at_lo = static_cast<double>(sorted[lo]);
  if (method == PercentileMethod::kLower || lo + 1 >= sorted.size()) return at_lo;
  return at_lo + (rank - static_cast<double>(lo)) * (static_cast<double>(sorted[lo + 1]) - at_lo);
}

}  // namespace thermolio::util
