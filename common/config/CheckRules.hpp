#pragma once
// Ranges that config::Check's own forms (inclusive [min, max], positive, non_negative) do not express: an
// integer with only a lower bound, and intervals with an open end ([0, 50) of a percentile that must stay
// below the median). Each is a Check rule whose text says what is allowed;
// non-finite numbers fail the comparisons (and Check refuses them besides).
#include <string>

#include "common/config/Check.hpp"
#include "common/config/ValueText.hpp"

namespace thermolio::config {

// min or more (an integer count without an upper bound): "at least 3".
template <class T>
Check<T> at_least(T min) {
  return {"at least " + format_value(min), [min](const T& v) { return v >= min; }};
}

// lo .. hi with each end included or not: interval(0, true, 50, false) is [0, 50), "0 <= x < 50".
inline Check<double> interval(double lo, bool lo_included, double hi, bool hi_included) {
  return {
      format_value(lo) + (lo_included ? " <= x " : " < x ") + (hi_included ? "<= " : "< ") + format_value(hi),
      [=](const double& v) { return (lo_included ? v >= lo : v > lo) && (hi_included ? v <= hi : v < hi); }};
}

}  // namespace thermolio::config
