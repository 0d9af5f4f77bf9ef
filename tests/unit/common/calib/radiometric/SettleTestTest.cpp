// The DN drift test against a first-order source: the first settled frame is where the closed-form rate
// dT/dt = dT0 / tau exp(-t / tau) falls below the threshold.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/calib/radiometric/SettleTest.hpp"

namespace thermolio::calib {
namespace {

constexpr double kDnPerK = 115.0;

std::vector<FrameStatistics> first_order(double step_k, double tau_s, double interval_s, double dwell_s) {
  std::vector<FrameStatistics> frames;
  for (double t = interval_s; t <= dwell_s + 1e-9; t += interval_s)
    frames.push_back({t, 8000.0 + kDnPerK * step_k * std::exp(-t / tau_s), 4.0});
  return frames;
}

TEST(SettleTest, RejectsTheTransientAsTheClosedFormSays) {
  const double step = 8.0, tau = 60.0, threshold_mk_s = 0.5;
  const auto frames = first_order(step, tau, 5.0, 600.0);
  SettleTestConfig c;
  c.max_drift_mk_per_s = threshold_mk_s;
  const SetPointMeasurement m = analyse_set_point(30.0, frames, kDnPerK, c);
  ASSERT_TRUE(m.settled) << m.verdict;
  // |dT/dt| = step / tau exp(-t / tau) < threshold  <=>  t > tau ln(step / (tau threshold)).
  const double t_closed = tau * std::log(step / (tau * threshold_mk_s * 1e-3));
  // The window's least-squares slope over a convex exponential reads a little steep: within 2 frames.
  EXPECT_NEAR(m.first_settled_time_s, t_closed, 10.0);
  EXPECT_GT(m.first_settled_time_s, t_closed - 5.0);
  EXPECT_LT(m.max_settled_drift_mk_per_s, threshold_mk_s);
  EXPECT_EQ(m.frames, frames.size());
  EXPECT_EQ(m.settled_frames + m.first_settled_frame, frames.size());
  // What is left of the transient in the mean is below drift * tau at the first kept frame.
  EXPECT_GT(m.mean_dn, 8000.0);
  EXPECT_LT((m.mean_dn - 8000.0) / kDnPerK, threshold_mk_s * 1e-3 * tau);
  // The drift of an early frame is the closed-form rate (to the window's curvature).
  const double early = frames[12].time_s;
  EXPECT_NEAR(-m.drift_mk_per_s[12], 1e3 * step / tau * std::exp(-early / tau), 0.06 * 1e3 * step / tau * std::exp(-early / tau));
}

TEST(SettleTest, NeverSettlingIsAVerdictNotAnException) {
  std::vector<FrameStatistics> ramp;
  for (int i = 1; i <= 60; ++i) ramp.push_back({5.0 * i, 8000.0 + 0.2 * i, 4.0});  // 0.35 mK/s for ever
  SettleTestConfig c;
  c.max_drift_mk_per_s = 0.1;
  const SetPointMeasurement m = analyse_set_point(40.0, ramp, kDnPerK, c);
  EXPECT_FALSE(m.settled);
  EXPECT_NE(m.verdict.find("did not settle"), std::string::npos) << m.verdict;
}

TEST(SettleTest, RefusesBadInput) {
  const std::vector<FrameStatistics> backwards{{2.0, 1.0, 0.0}, {1.0, 1.0, 0.0}};
  EXPECT_THROW(analyse_set_point(30.0, backwards, kDnPerK, {}), std::invalid_argument);
  EXPECT_THROW(analyse_set_point(30.0, {}, kDnPerK, {}), std::invalid_argument);
  EXPECT_THROW(analyse_set_point(30.0, first_order(1, 60, 5, 100), 0.0, {}), std::invalid_argument);
  SettleTestConfig c;
  c.window_s = -1;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(SettleTest, RoiStatisticsAreOpenCvsMaskedMean) {
  cv::Mat1w frame(4, 4, std::uint16_t(100));
  frame(1, 1) = 200;
  cv::Mat1b mask = cv::Mat1b::zeros(4, 4);
  mask(1, 1) = mask(1, 2) = 255;
  const FrameStatistics s = roi_statistics(frame, mask, 3.0);
  EXPECT_DOUBLE_EQ(s.mean_dn, 150.0);
  EXPECT_DOUBLE_EQ(s.std_dn, 50.0);
  EXPECT_THROW(roi_statistics(frame, cv::Mat1b::zeros(4, 4), 0.0), std::invalid_argument);
  EXPECT_THROW(roi_statistics(frame, cv::Mat1b::zeros(3, 4), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::calib
