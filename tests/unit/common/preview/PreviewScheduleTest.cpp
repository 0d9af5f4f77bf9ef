// Which frames become previews, against counted stamps: the average rate is rate_hz whenever the camera is
// faster, every frame when it is slower, none at 0; a fast replay is held to half a period of the caller's
// clock; a clock step back and a gap restart the schedule without a burst.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "common/preview/PreviewSchedule.hpp"

namespace thermolio::preview {
namespace {

constexpr int64_t kMs = 1'000'000;

// The stamps admitted among frames at `frame_hz` for `seconds`, the caller's clock running with them.
std::vector<int64_t> admitted_stamps(double rate_hz, double frame_hz, double seconds,
                                     int64_t t0 = 5'000 * kMs) {
  PreviewSchedule s(rate_hz);
  std::vector<int64_t> out;
  const int frames = static_cast<int>(seconds * frame_hz);
  for (int i = 0; i < frames; ++i) {
    const int64_t t = t0 + static_cast<int64_t>(i * 1e9 / frame_hz);
    if (s.admit(t, t)) out.push_back(t);
  }
  return out;
}

TEST(PreviewSchedule, AverageRateIsTheConfiguredOneWhenTheCameraIsFaster) {
  for (double camera_hz : {10.0, 30.0, 50.0}) {
    const std::vector<int64_t> a = admitted_stamps(4.0, camera_hz, 10.0);
    EXPECT_NEAR(static_cast<double>(a.size()), 40.0, 1.0) << camera_hz;
    for (std::size_t i = 1; i < a.size(); ++i) {
      // Never closer than one camera period before the due time, never later than one after.
      const int64_t gap = a[i] - a[i - 1];
      EXPECT_GE(gap, 250 * kMs - static_cast<int64_t>(1e9 / camera_hz)) << camera_hz;
      EXPECT_LE(gap, 250 * kMs + static_cast<int64_t>(1e9 / camera_hz)) << camera_hz;
    }
  }
}

TEST(PreviewSchedule, EveryFrameWhenTheCameraIsSlowerAndNoneAtZero) {
  EXPECT_EQ(admitted_stamps(4.0, 2.0, 10.0).size(), 20u);
  EXPECT_TRUE(admitted_stamps(0.0, 50.0, 10.0).empty());
}

TEST(PreviewSchedule, AFastReplayIsHeldToHalfAPeriodOfTheCallersClock) {
  PreviewSchedule s(4.0);
  int admitted = 0;
  // 50 Hz of exposure time delivered at 1 kHz: 10 s of frames in 0.5 s of the caller's clock.
  for (int i = 0; i < 500; ++i) admitted += s.admit(i * 20 * kMs, i * kMs);
  EXPECT_LE(admitted, 5);  // 0, 125, 250, 375, 500 ms
  EXPECT_GE(admitted, 3);
}

TEST(PreviewSchedule, AStepBackOrAGapRestartsWithoutABurst) {
  PreviewSchedule s(4.0);
  EXPECT_TRUE(s.admit(10'000 * kMs, 0));
  EXPECT_FALSE(s.admit(10'100 * kMs, 100 * kMs));
  EXPECT_TRUE(s.admit(2'000 * kMs, 200 * kMs));  // the clock stepped back: a new schedule
  EXPECT_FALSE(s.admit(2'100 * kMs, 300 * kMs));
  EXPECT_TRUE(s.admit(2'250 * kMs, 450 * kMs));
  // Five seconds without frames, then 50 Hz again: the next one at once, then 4 Hz, not 20 due frames.
  int64_t t = 7'250 * kMs;
  EXPECT_TRUE(s.admit(t, t));
  int admitted = 0;
  for (int i = 1; i <= 50; ++i) admitted += s.admit(t + i * 20 * kMs, t + i * 20 * kMs);
  EXPECT_EQ(admitted, 4);  // 0.25, 0.5, 0.75, 1.0 s
}

}  // namespace
}  // namespace thermolio::preview
