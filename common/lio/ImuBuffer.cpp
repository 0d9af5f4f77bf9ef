#include "common/lio/ImuBuffer.hpp"

#include <algorithm>

namespace thermolio::lio {

bool ImuBuffer::add(const ImuSample& s) {
  if (!s.gyro_rad_s.allFinite() || !s.acc_m_s2.allFinite()) return false;
  if (!samples_.empty() && s.stamp_ns <= samples_.back().stamp_ns) return false;
  samples_.push_back(s);
  return true;
}

bool ImuBuffer::covers(int64_t from_ns, int64_t to_ns) const {
  return !samples_.empty() && samples_.front().stamp_ns <= from_ns && samples_.back().stamp_ns >= to_ns;
}

ImuInput ImuBuffer::at(int64_t t_ns) const {
  if (samples_.empty()) return {};
  if (t_ns <= samples_.front().stamp_ns) return {samples_.front().gyro_rad_s, samples_.front().acc_m_s2};
  if (t_ns >= samples_.back().stamp_ns) return {samples_.back().gyro_rad_s, samples_.back().acc_m_s2};
  const auto after = std::lower_bound(samples_.begin(), samples_.end(), t_ns,
                                      [](const ImuSample& s, int64_t t) { return s.stamp_ns < t; });
  const auto before = std::prev(after);
  if (after->stamp_ns == t_ns) return {after->gyro_rad_s, after->acc_m_s2};
  const double f = double(t_ns - before->stamp_ns) / double(after->stamp_ns - before->stamp_ns);
  return {(1 - f) * before->gyro_rad_s + f * after->gyro_rad_s, (1 - f) * before->acc_m_s2 + f * after->acc_m_s2};
}

void ImuBuffer::discard_before(int64_t t_ns) {
  while (samples_.size() >= 2 && samples_[1].stamp_ns <= t_ns) samples_.pop_front();
}

}  // namespace thermolio::lio
