#include "common/calib/radiometric/SettleTest.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace thermolio::calib {
namespace {

// "set point 30.00 C"
std::string set_point_name(double temperature_c) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "set point %.2f C", temperature_c);
  return buf;
}

}  // namespace

FrameStatistics roi_statistics(const cv::Mat1w& frame, const cv::Mat1b& roi_mask, double time_s) {
  if (frame.size() != roi_mask.size()) {
    throw std::invalid_argument("roi_statistics: frame is " + std::to_string(frame.cols) + "x" +
                                std::to_string(frame.rows) + ", the ROI mask " + std::to_string(roi_mask.cols) +
                                "x" + std::to_string(roi_mask.rows));
  }
  if (cv::countNonZero(roi_mask) == 0) throw std::invalid_argument("roi_statistics: the ROI mask is empty");
  cv::Scalar mean, stddev;
  cv::meanStdDev(frame, mean, stddev, roi_mask);
  return {time_s, mean[0], stddev[0]};
}

void SettleTestConfig::validate(const std::string& where) const { config::validate_keys(*this, where); }

SetPointMeasurement analyse_set_point(double reference_temperature_c, std::span<const FrameStatistics> frames,
                                      double dn_per_kelvin, const SettleTestConfig& config) {
  config.validate();
  if (frames.empty()) {
    throw std::invalid_argument(set_point_name(reference_temperature_c) + ": no frames");
  }
  if (!(dn_per_kelvin > 0.0) || !std::isfinite(dn_per_kelvin)) {
    throw std::invalid_argument(set_point_name(reference_temperature_c) +
                                ": dDN/dT must be positive, got " + std::to_string(dn_per_kelvin));
  }
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!std::isfinite(frames[i].time_s) || !std::isfinite(frames[i].mean_dn) ||
        (i > 0 && !(frames[i].time_s > frames[i - 1].time_s))) {
      throw std::invalid_argument(set_point_name(reference_temperature_c) + ": frame " +
                                  std::to_string(i) + " has a time or mean that is not finite and increasing");
    }
  }
  SetPointMeasurement m;
  m.reference_temperature_c = reference_temperature_c;
  m.dn_per_kelvin = dn_per_kelvin;
  m.frames = frames.size();
  m.drift_mk_per_s.assign(frames.size(), std::numeric_limits<double>::quiet_NaN());
  const double half = 0.5 * config.window_s;
  // Sliding window by two pointers over the sorted times.
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    while (frames[lo].time_s < frames[i].time_s - half) ++lo;
    while (hi < frames.size() && frames[hi].time_s <= frames[i].time_s + half) ++hi;
    const std::size_t n = hi - lo;
    if (n < 3) continue;
    double mt = 0, md = 0;
    for (std::size_t j = lo; j < hi; ++j) mt += frames[j].time_s, md += frames[j].mean_dn;
    mt /= static_cast<double>(n);
    md /= static_cast<double>(n);
    double stt = 0, std_ = 0;
    for (std::size_t j = lo; j < hi; ++j) {
      const double dt = frames[j].time_s - mt;
      stt += dt * dt;
      std_ += dt * (frames[j].mean_dn - md);
    }
    m.drift_mk_per_s[i] = 1e3 * (std_ / stt) / dn_per_kelvin;
  }
  // The first frame after which no window drifts (a window that could not be measured does not count as
  // settled).
  std::size_t first = frames.size();
  for (std::size_t i = frames.size(); i-- > 0;) {
    const double d = m.drift_mk_per_s[i];
    if (!(std::abs(d) < config.max_drift_mk_per_s)) break;
    first = i;
  }
  m.first_settled_frame = first;
  m.settled_frames = frames.size() - first;
  if (m.settled_frames < config.min_settled_frames) {
    m.settled = false;
    const double last = m.drift_mk_per_s.back();
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%s did not settle: %zu frames with |drift| < %.3g mK/s (needs %zu), drift at the last frame %.3g mK/s",
                  set_point_name(reference_temperature_c).c_str(), m.settled_frames, config.max_drift_mk_per_s,
                  config.min_settled_frames, last);
    m.verdict = buf;
    return m;
  }
  m.settled = true;
  m.first_settled_time_s = frames[first].time_s;
  m.settled_after_s = frames[first].time_s - frames.front().time_s;
  double sum = 0, sum_std = 0;
  for (std::size_t j = first; j < frames.size(); ++j) {
    sum += frames[j].mean_dn;
    sum_std += frames[j].std_dn;
    m.max_settled_drift_mk_per_s = std::max(m.max_settled_drift_mk_per_s, std::abs(m.drift_mk_per_s[j]));
  }
  const double n = static_cast<double>(m.settled_frames);
  m.mean_dn = sum / n;
  m.spatial_std_dn = sum_std / n;
  double ss = 0;
  for (std::size_t j = first; j < frames.size(); ++j) ss += (frames[j].mean_dn - m.mean_dn) * (frames[j].mean_dn - m.mean_dn);
  m.standard_error_dn = std::sqrt(ss / (n - 1.0) / n);
  return m;
}

}  // namespace thermolio::calib
