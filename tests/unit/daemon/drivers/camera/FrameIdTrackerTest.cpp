#include "daemon/drivers/camera/FrameIdTracker.hpp"

#include <gtest/gtest.h>

namespace thermolio::drivers::camera {
namespace {

TEST(FrameIdTracker, ConsecutiveIdsMissNothing) {
  FrameIdTracker ids;
  EXPECT_EQ(ids.observe(100), 0u);
  for (uint64_t id = 101; id < 200; ++id) EXPECT_EQ(ids.observe(id), 0u) << id;
}

TEST(FrameIdTracker, GapCountsTheFramesBetween) {
  FrameIdTracker ids;
  ids.observe(10);
  EXPECT_EQ(ids.observe(14), 3u);  // 11, 12, 13 never came
  EXPECT_EQ(ids.observe(15), 0u);
}

TEST(FrameIdTracker, SixteenBitIdsWrapPastZero) {
  // GigE Vision 1.x: 65534, 65535, 1, 2 (0 is not a valid block id).
  FrameIdTracker ids;
  ids.observe(65534);
  EXPECT_EQ(ids.observe(65535), 0u);
  EXPECT_EQ(ids.observe(1), 0u);
  EXPECT_EQ(ids.observe(65534), 0u);  // an old id from before the wrap: late, the sequence stays at 1
  EXPECT_EQ(ids.observe(2), 0u);
  ids.reset();
  ids.observe(65534);
  EXPECT_EQ(ids.observe(3), 3u);  // 65535, 1, 2 missing
}

TEST(FrameIdTracker, DuplicatesAndLateIdsAreNotGaps) {
  FrameIdTracker ids;
  ids.observe(500);
  EXPECT_EQ(ids.observe(500), 0u);
  EXPECT_EQ(ids.observe(499), 0u);
  EXPECT_EQ(ids.observe(501), 0u);
  EXPECT_EQ(ids.observe(0), 0u);  // invalid id
  EXPECT_EQ(ids.observe(502), 0u);
}

TEST(FrameIdTracker, ImplausibleJumpIsACameraRestartNotLoss) {
  FrameIdTracker ids;
  ids.observe(500);
  EXPECT_EQ(ids.observe(65401), 0u);  // Aravis's fake camera restarts at 65401
  EXPECT_EQ(ids.restarts(), 1u);
  EXPECT_EQ(ids.observe(65402), 0u);
  // Extended (64-bit) ids far apart: also a restart.
  FrameIdTracker extended;
  extended.observe(1'000'000'000);
  EXPECT_EQ(extended.observe(1'000'000'002), 1u);
  EXPECT_EQ(extended.observe(999'999'990), 0u);  // a few behind: late, ignored
  EXPECT_EQ(extended.observe(1'000'000'003), 0u);
  EXPECT_EQ(extended.restarts(), 0u);
  EXPECT_EQ(extended.observe(5), 0u);  // far behind: the camera counts from scratch
  EXPECT_EQ(extended.restarts(), 1u);
  EXPECT_EQ(extended.observe(7), 1u);
}

}  // namespace
}  // namespace thermolio::drivers::camera
