#pragma once
// The IMU samples the estimator has not used up yet, in time order, with linear interpolation between
// them so that propagation can start and stop at any instant (a scan's end, a point's time).
#include <cstdint>
#include <deque>
#include <optional>

#include "common/lio/ImuPropagation.hpp"
#include "common/lio/LioTypes.hpp"

namespace thermolio::lio {

class ImuBuffer {
 public:
  // False (sample not kept) for a stamp not after the newest one or a non-finite value.
  bool add(const ImuSample& s);
  bool empty() const { return samples_.empty(); }
  std::size_t size() const { return samples_.size(); }
  int64_t newest_ns() const { return samples_.empty() ? INT64_MIN : samples_.back().stamp_ns; }
  int64_t oldest_ns() const { return samples_.empty() ? INT64_MAX : samples_.front().stamp_ns; }
  // True when the buffer holds samples at or before `from` and at or after `to`.
  bool covers(int64_t from_ns, int64_t to_ns) const;
  // The measurement at t, interpolated linearly; held at the ends outside the samples. Empty buffer: zeros.
  ImuInput at(int64_t t_ns) const;
  // Stamps of the samples strictly inside (from_ns, to_ns), appended to out in time order.
  template <typename Out>
  void stamps_between(int64_t from_ns, int64_t to_ns, Out& out) const {
    for (const ImuSample& s : samples_)
      if (s.stamp_ns > from_ns && s.stamp_ns < to_ns) out.push_back(s.stamp_ns);
  }
  // Drops samples no longer needed to interpolate at t_ns or later (keeps the last one at or before it).
  void discard_before(int64_t t_ns);
  const std::deque<ImuSample>& samples() const { return samples_; }
  void clear() { samples_.clear(); }

 private:
  std::deque<ImuSample> samples_;
};

}  // namespace thermolio::lio
