// Which frames become previews, against counted arrival times: the average rate is rate_hz whenever the
// camera is faster, every frame when it is slower, none at 0; a fast replay is held to rate_hz of the
// caller's clock; a gap restarts the schedule without a burst.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "common/preview/PreviewSchedule.hpp"

namespace thermolio::preview {
namespace {

constexpr int64_t kMs = 1'000'000;

// The arrival times admitted among frames arriving at `frame_hz` for `seconds`.
std::vector<int64_t> admitted_times(double rate_hz, double frame_hz, double seconds,
                                    int64_t t0 = 5'000 * kMs) {
  PreviewSchedule s(rate_hz);
  std::vector<int64_t> out;
  const int frames = static_cast<int>(seconds * frame_hz);
  for (int i = 0; i < frames; ++i) {
    const int64_t t = t0 + static_cast<int64_t>(i * 1e9 / frame_hz);
    if (s.admit(t)) out.push_back(t);
  }
  return out;
}

TEST(PreviewSchedule, AverageRateIsTheConfiguredOneWhenTheCameraIsFaster) {
  for (double camera_hz : {10.0, 30.0, 50.0, 1000.0}) {
    const std::vector<int64_t> a = admitted_times(4.0, camera_hz, 10.0);
    EXPECT_NEAR(static_cast<double>(a.size()), 40.0, 1.0) << camera_hz;
    for (std::size_t i = 1; i < a.size(); ++i) {
      // Never more than one camera period from the due time.
      const int64_t gap = a[i] - a[i - 1], camera_period = static_cast<int64_t>(1e9 / camera_hz);
      EXPECT_GE(gap, 250 * kMs - camera_period) << camera_hz;
      EXPECT_LE(gap, 250 * kMs + camera_period) << camera_hz;
    }
  }
}

TEST(PreviewSchedule, EveryFrameWhenTheCameraIsSlowerAndNoneAtZero) {
  EXPECT_EQ(admitted_times(4.0, 2.0, 10.0).size(), 20u);
  EXPECT_TRUE(admitted_times(0.0, 50.0, 10.0).empty());
}

TEST(PreviewSchedule, AGapRestartsWithoutABurst) {
  PreviewSchedule s(4.0);
  EXPECT_TRUE(s.admit(10'000 * kMs));
  EXPECT_FALSE(s.admit(10'100 * kMs));
  EXPECT_TRUE(s.admit(10'250 * kMs));
  // Five seconds without frames, then 50 Hz again: the first one at once, then 4 Hz, not 20 due frames.
  const int64_t t = 15'250 * kMs;
  EXPECT_TRUE(s.admit(t));
  int admitted = 0;
  for (int i = 1; i <= 50; ++i) admitted += s.admit(t + i * 20 * kMs);
  EXPECT_EQ(admitted, 4);  // 0.25, 0.5, 0.75, 1.0 s
}

}  // namespace
}  // namespace thermolio::preview
