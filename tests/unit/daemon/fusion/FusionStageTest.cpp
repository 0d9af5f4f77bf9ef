// FusionStage with synthetic input whose truth is analytic: the default rig walks sideways at 0.5 m/s past a
// wall (the plane x = 5 m in the world) whose surface temperature is a linear function of position. The LIO's
// scans are points on the wall with their times spread over the scan and the IMU-rate body track; the thermal
// frames are rendered from the same poses through the rig's camera (every pixel's ray cast onto the wall, its
// temperature turned into DN by the rig's radiometric model with the fusion's emissivity and reflected
// temperature). Checks: the fused clouds and the map carry the wall's temperature at their points, frames no
// pose covers and frames of the wrong size are counted (not fused, no crash), scans go out unpainted when no
// camera sends frames, and a LIO re-initialisation starts a new map session.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>
#include <vector>

#include "common/fusion/ThermalVoxelMap.hpp"
#include "common/radiometry/RadiometricModel.hpp"
#include "common/rig/RigCalibration.hpp"
#include "daemon/fusion/FusionStage.hpp"
#include "tests/unit/daemon/fusion/WallFrame.hpp"
#include "tests/unit/support/ExpectThrow.hpp"
#include "tests/unit/support/WallScene.hpp"

namespace thermolio::daemon {
namespace {

using test::kEpochNs;
using test::kMs;
using test::truth_c;

struct Scene : test::WalkingWallScene {
  FusionStageConfig config() const {
    FusionStageConfig c;
    c.pipeline = pipeline_config("test-session");
    return c;
  }

  drivers::ThermalFrame render(int64_t t_ns, uint64_t number) const {
    return test::wall_frame(*this, t_ns, number, T_world_body(t_ns));
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

struct Collector {
  std::mutex mutex;
  std::vector<FusedScan> scans;
  FusionStage::CloudCallback callback() {
    return [this](FusedScan&& s) {
      std::lock_guard lock(mutex);
      scans.push_back(std::move(s));
    };
  }
};

TEST(FusionStage, PaintsTheWallsTemperatureOnScansAndMap) {
  const Scene& s = scene();
  Collector out;
  FusionStage stage(s.config(), out.callback());
  // Three frames before the LIO tracks (no pose covers them), one of the wrong size.
  uint64_t number = 0;
  for (int64_t t : {-300, -200, -100}) stage.push_frame(s.render(kEpochNs + t * kMs, number++));
  drivers::ThermalFrame small;
  small.host_stamp_ns = kEpochNs + 5 * kMs;
  small.host_stamp_mapped = true;
  small.width = 320;
  small.height = 256;
  small.pixels.assign(320 * 256, 30000);
  stage.push_frame(std::move(small));
  // As a live rig delivers them: the frames of a scan's time before the scan (the LIO lags).
  const int scans = 6;
  int64_t next_frame = kEpochNs + 10 * kMs;
  for (int k = 0; k < scans; ++k) {
    for (;
         next_frame < kEpochNs + (k + 1) * 100 * kMs + 30 * kMs && next_frame < kEpochNs + scans * 100 * kMs;
         next_frame += 20 * kMs) {
      stage.push_frame(s.render(next_frame, number++));
    }
    stage.push_scan(Scene::scan(k));
  }
  ASSERT_TRUE(stage.drain(30.0, true));

  const FusionStageCounters c = stage.counters();
  EXPECT_EQ(c.frames_received, 3u + 1u + 30u);
  EXPECT_EQ(c.frames_unmatched, 3u);
  EXPECT_EQ(c.frames_bad_size, 1u);
  EXPECT_EQ(c.frames_fused, 30u);
  EXPECT_EQ(c.scans_completed, std::size_t(scans));

  std::lock_guard lock(out.mutex);
  ASSERT_EQ(out.scans.size(), std::size_t(scans));
  for (std::size_t k = 0; k < out.scans.size(); ++k) {
    const FusedScan& f = out.scans[k];
    EXPECT_EQ(f.state.stamp_ns, kEpochNs + int64_t(k + 1) * 100 * kMs) << "scans in order";
    ASSERT_TRUE(f.cloud.has_temperature()) << "scan " << k;
    // Every point is in view, at 5 m, at most 30 deg off the normal: nearly all painted.
    EXPECT_GT(f.cloud.size(), f.scan_points * 9 / 10) << "scan " << k;
    ASSERT_EQ(f.cloud.intensity.size(), f.cloud.size());
    ASSERT_EQ(f.cloud.time_s.size(), f.cloud.size());
    double worst = 0;
    for (std::size_t i = 0; i < f.cloud.size(); ++i) {
      const auto& p = f.cloud.position_m[i];
      worst =
          std::max(worst, std::abs(f.cloud.temperature_c[i] - truth_c(Eigen::Vector3d(p[0], p[1], p[2]))));
    }
    EXPECT_LT(worst, 0.1) << "scan " << k << ": largest temperature error " << worst << " degC";
  }

  std::vector<fusion::VoxelRecord> voxels;
  stage.read_map([&](const fusion::ThermalVoxelMap& m) { voxels = m.all_voxels(); });
  // The grid moves 5 cm a scan with the rig: two interleaved grids of 41 x 31 points, plus the columns at the
  // ends.
  ASSERT_GT(voxels.size(), 2u * 41u * 31u);
  double worst = 0;
  for (const fusion::VoxelRecord& v : voxels) {
    worst = std::max(worst, std::abs(v.temperature_c - truth_c(v.position_m.cast<double>())));
    EXPECT_NEAR(v.voxel_size_m, s.fusion.voxel_size_m, 1e-6);  // not stationary: the coarse voxels
  }
  EXPECT_LT(worst, 0.1) << "largest voxel temperature error " << worst << " degC";
}

TEST(FusionStage, WithoutACameraScansGoOutUnpaintedAtOnce) {
  const Scene& s = scene();
  Collector out;
  FusionStage stage(s.config(), out.callback());
  for (int k = 0; k < 3; ++k) stage.push_scan(Scene::scan(k));
  ASSERT_TRUE(stage.drain(10.0));  // no end-of-stream flush: nothing waits for frames that never come
  std::lock_guard lock(out.mutex);
  ASSERT_EQ(out.scans.size(), 3u);
  for (const FusedScan& f : out.scans) {
    EXPECT_FALSE(f.cloud.has_temperature());
    EXPECT_EQ(f.cloud.size(), f.scan_points);
    EXPECT_EQ(f.cloud.size(), 41u * 31u);
  }
}

TEST(FusionStage, AScanWaitsForTheFramesAroundItsEnd) {
  const Scene& s = scene();
  Collector out;
  FusionStage stage(s.config(), out.callback());
  stage.push_frame(s.render(kEpochNs + 50 * kMs, 0));
  stage.push_scan(Scene::scan(0));
  ASSERT_TRUE(stage.drain(10.0));
  {
    // Frames up to 100 + 50 ms may still paint it.
    std::lock_guard lock(out.mutex);
    EXPECT_TRUE(out.scans.empty());
  }
  stage.push_frame(s.render(kEpochNs + 170 * kMs, 1));
  stage.push_scan(Scene::scan(1));
  ASSERT_TRUE(stage.drain(10.0));
  std::lock_guard lock(out.mutex);
  ASSERT_EQ(out.scans.size(), 1u);
  EXPECT_TRUE(out.scans[0].cloud.has_temperature());
}

TEST(FusionStage, LiveAScanStopsWaitingAfterCameraTimeoutOfWallTime) {
  // The stage reads the monotonic clock for the pipeline: live, a scan whose later frames never come goes out
  // camera_timeout_s after the last frame, with what it has, though no data arrives any more.
  const Scene& s = scene();
  Collector out;
  FusionStageConfig config = s.config();
  config.pipeline.wall_clock_timeouts = true;
  config.pipeline.camera_timeout_s = 0.2;
  FusionStage stage(config, out.callback());
  const auto start = std::chrono::steady_clock::now();
  stage.push_frame(s.render(kEpochNs + 50 * kMs, 0));
  stage.push_scan(Scene::scan(0));
  ASSERT_TRUE(stage.drain(10.0));
  const auto deadline = start + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    {
      std::lock_guard lock(out.mutex);
      if (!out.scans.empty()) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const double waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::lock_guard lock(out.mutex);
  ASSERT_EQ(out.scans.size(), 1u) << "still waiting after " << waited_s << " s";
  EXPECT_GE(waited_s, 0.2) << "it went out before camera_timeout_s";
  EXPECT_TRUE(out.scans[0].cloud.has_temperature());
}

TEST(FusionStage, ReinitialisationStartsANewMapSession) {
  const Scene& s = scene();
  Collector out;
  FusionStage stage(s.config(), out.callback());
  for (int k = 0; k < 2; ++k) {
    stage.push_frame(s.render(kEpochNs + (k * 100 + 50) * kMs, uint64_t(k)));
    stage.push_scan(Scene::scan(k));
  }
  stage.push_scan(Scene::scan(2, lio::LioStatus::Initialising));  // the LIO lost its world frame
  lio::ScanResult again = Scene::scan(3);
  again.map_seeded = true;
  stage.push_frame(s.render(kEpochNs + 350 * kMs, 3));
  stage.push_scan(std::move(again));
  stage.push_scan(Scene::scan(4));
  ASSERT_TRUE(stage.drain(10.0, true));
  EXPECT_EQ(stage.counters().sessions, 2u);
  std::size_t sessions = 0;
  bool second_used = false;
  stage.read_map([&](const fusion::ThermalVoxelMap& m) {
    sessions = m.sessions().size();
    m.for_each_voxel([&](const fusion::VoxelRecord& v) { second_used |= v.session_index == 1; });
  });
  EXPECT_EQ(sessions, 2u);
  EXPECT_TRUE(second_used) << "the frame after the re-initialisation went into the new session";
  std::lock_guard lock(out.mutex);
  EXPECT_EQ(out.scans.size(), 5u);
}

TEST(FusionStage, RefusesAnInvalidConfigByField) {
  FusionStageConfig c = scene().config();
  c.pipeline.fusion.window_s = -1;
  test::expect_throw_naming([&] { FusionStage stage(c); }, "window_s");
}

}  // namespace
}  // namespace thermolio::daemon
