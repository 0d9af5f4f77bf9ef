// FusionPipeline with synthetic input whose truth is analytic: the default rig walks sideways at 0.5 m/s past
// a wall (the plane x = 5 m in the world) whose surface temperature is a linear function of position. The
// LIO's scans are points on the wall with their times spread over the scan and the IMU-rate body track; the
// thermal frames are rendered from the same poses through the rig's true camera (every pixel's ray cast onto
// the wall, its temperature turned into DN by the rig's radiometric model with the fusion's emissivity and
// reflected temperature). No thread and no clock: every time is the test's, so each test states exactly which
// call hands out which scan.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/fusion/FusionPipeline.hpp"
#include "common/fusion/ThermalVoxelMap.hpp"
#include "common/radiometry/RadiometricModel.hpp"
#include "common/rig/RigCalibration.hpp"
#include "tests/unit/support/WallScene.hpp"

namespace thermolio::fusion {
namespace {

using test::kEpochNs;
using test::kMs;
using test::truth_c;
constexpr int64_t kMonoNs = 5'000'000'000'000;  // the caller's monotonic clock at the start
constexpr int kWallPoints = 41 * 31;

struct Scene : test::WalkingWallScene {
  // The data decides (each test that wants the wall clock says so).
  FusionPipelineConfig config() const { return pipeline_config("test-session"); }

  // The frame exposed at kEpochNs + t_ms.
  TimedThermalFrame render(int64_t t_ms, uint64_t number = 0) const {
    const int64_t t_ns = kEpochNs + t_ms * kMs;
    TimedThermalFrame f;
    f.stamp_ns = t_ns;
    f.stamp_mapped = true;
    f.frame_number = number;
    f.width_px = uint32_t(rig.camera.intrinsics.width_px);
    f.height_px = uint32_t(rig.camera.intrinsics.height_px);
    f.dn = render_dn(T_world_body(t_ns));
    return f;
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

int64_t scan_end_ns(int k) { return kEpochNs + int64_t(k + 1) * 100 * kMs; }

// The largest error of the scan's painted points against the wall's truth.
double largest_error_c(const FusedScan& f) {
  double worst = 0;
  for (std::size_t i = 0; i < f.cloud.size(); ++i) {
    const auto& p = f.cloud.position_m[i];
    worst = std::max(worst, std::abs(f.cloud.temperature_c[i] - truth_c(Eigen::Vector3d(p[0], p[1], p[2]))));
  }
  return worst;
}

// As a live rig delivers them: the frames (every 20 ms from 10 ms) of a scan's time and 30 ms beyond before
// the scan (the LIO lags), up to `frames_until_ms`. Returns every poll's output, one entry per scan added.
std::vector<std::vector<FusedScan>> feed(FusionPipeline& pipeline, int scans, int64_t frames_until_ms) {
  std::vector<std::vector<FusedScan>> out;
  int64_t next_ms = 10;
  uint64_t number = 0;
  for (int k = 0; k < scans; ++k) {
    for (; next_ms < (k + 1) * 100 + 30 && next_ms < frames_until_ms; next_ms += 20) {
      pipeline.add_frame(scene().render(next_ms, number++), kMonoNs);
    }
    pipeline.add_scan(Scene::scan(k), kMonoNs);
    out.push_back(pipeline.poll(kMonoNs));
  }
  return out;
}

TEST(FusionPipeline, EachScanGoesOutOnceTheFramesAroundItsEndWereFused) {
  FusionPipeline pipeline(scene().config());
  const int scans = 6;
  const std::vector<std::vector<FusedScan>> polled = feed(pipeline, scans, scans * 100);
  // Scan k needs the frames up to its end + 50 ms: they are fused once scan k + 1 brought the points after
  // them, and the frame at its end + 70 ms shows none is missing.
  ASSERT_EQ(polled.size(), std::size_t(scans));
  EXPECT_TRUE(polled[0].empty());
  std::vector<FusedScan> all;
  for (int k = 1; k < scans; ++k) {
    ASSERT_EQ(polled[k].size(), 1u) << "after scan " << k;
    EXPECT_EQ(polled[k][0].state.stamp_ns, scan_end_ns(k - 1));
    all.push_back(polled[k][0]);
  }
  // The last one has no frame after its window (they stop at 590 ms): the end of the stream releases it.
  EXPECT_TRUE(pipeline.poll(kMonoNs).empty());
  std::vector<FusedScan> last = pipeline.finish(kMonoNs);
  ASSERT_EQ(last.size(), 1u);
  EXPECT_EQ(last[0].state.stamp_ns, scan_end_ns(scans - 1));
  all.push_back(std::move(last[0]));
  EXPECT_EQ(pipeline.waiting_scans(), 0u);
  EXPECT_EQ(pipeline.held_frames(), 0u);

  const FusionPipelineCounters& c = pipeline.counters();
  EXPECT_EQ(c.frames_received, 30u);
  EXPECT_EQ(c.frames_fused, 30u);
  EXPECT_EQ(c.frames_unmatched, 0u);
  EXPECT_EQ(c.scans_received, std::size_t(scans));
  EXPECT_EQ(c.scans_completed, std::size_t(scans));
  EXPECT_EQ(c.scans_painted, std::size_t(scans));
  EXPECT_EQ(c.sessions, 1u);
  uint64_t painted = 0;
  for (std::size_t k = 0; k < all.size(); ++k) {
    const FusedScan& f = all[k];
    ASSERT_TRUE(f.cloud.has_temperature()) << "scan " << k;
    EXPECT_EQ(f.scan_points, std::size_t(kWallPoints));
    // Every point is in view, at 5 m, at most 30 deg off the normal: nearly all painted.
    EXPECT_GT(f.cloud.size(), f.scan_points * 9 / 10) << "scan " << k;
    ASSERT_EQ(f.cloud.intensity.size(), f.cloud.size());
    ASSERT_EQ(f.cloud.time_s.size(), f.cloud.size());
    EXPECT_LT(largest_error_c(f), 0.1) << "scan " << k;
    painted += f.cloud.size();
  }
  EXPECT_EQ(c.points_painted, painted);

  // The map: the observations of every frame, at the wall's temperature.
  const std::vector<VoxelRecord> voxels = pipeline.map().all_voxels();
  ASSERT_GT(voxels.size(), 2u * 41u * 31u);
  double worst = 0;
  for (const VoxelRecord& v : voxels) {
    worst = std::max(worst, std::abs(v.temperature_c - truth_c(v.position_m.cast<double>())));
    EXPECT_NEAR(v.voxel_size_m, scene().fusion.voxel_size_m, 1e-6);  // not stationary: the coarse voxels
    EXPECT_EQ(v.session_index, 0u);
  }
  EXPECT_LT(worst, 0.1) << "largest voxel temperature error " << worst << " degC";
}

TEST(FusionPipeline, FramesNoPoseCoversOrOfAnotherSizeAreCountedNotFused) {
  FusionPipeline pipeline(scene().config());
  for (int64_t t : {-300, -200, -100})
    pipeline.add_frame(scene().render(t), kMonoNs);  // before the LIO tracks
  TimedThermalFrame small;
  small.stamp_ns = kEpochNs + 5 * kMs;
  small.stamp_mapped = true;
  small.width_px = 320;
  small.height_px = 256;
  small.dn.assign(320 * 256, 30000);
  pipeline.add_frame(std::move(small), kMonoNs);
  TimedThermalFrame unmapped = scene().render(30);
  unmapped.stamp_mapped = false;  // a receive time: not on the LIO's clock
  pipeline.add_frame(std::move(unmapped), kMonoNs);
  TimedThermalFrame short_frame = scene().render(50);
  short_frame.dn.pop_back();  // the size says 640 x 512, the pixels do not
  pipeline.add_frame(std::move(short_frame), kMonoNs);
  pipeline.add_scan(Scene::scan(0), kMonoNs);
  pipeline.add_scan(Scene::scan(1), kMonoNs);
  const std::vector<FusedScan> out = pipeline.finish(kMonoNs);
  const FusionPipelineCounters& c = pipeline.counters();
  EXPECT_EQ(c.frames_received, 6u);
  EXPECT_EQ(c.frames_unmatched, 4u);  // three before the first pose, one not on the LIO's clock
  EXPECT_EQ(c.frames_bad_size, 2u);
  EXPECT_EQ(c.frames_fused, 0u);
  ASSERT_EQ(out.size(), 2u);
  for (const FusedScan& f : out) EXPECT_FALSE(f.cloud.has_temperature());
  EXPECT_EQ(pipeline.map().voxel_count(), 0u);
}

TEST(FusionPipeline, WithoutACameraScansGoOutUnpaintedAtOnce) {
  FusionPipeline pipeline(scene().config());
  for (int k = 0; k < 3; ++k) {
    pipeline.add_scan(Scene::scan(k), kMonoNs);
    const std::vector<FusedScan> out = pipeline.poll(kMonoNs);
    ASSERT_EQ(out.size(), 1u) << "scan " << k << ": no frame ever came, none is waited for";
    EXPECT_FALSE(out[0].cloud.has_temperature());
    EXPECT_EQ(out[0].cloud.size(), out[0].scan_points);
    EXPECT_EQ(out[0].cloud.size(), std::size_t(kWallPoints));
    ASSERT_EQ(out[0].cloud.intensity.size(), out[0].cloud.size());
  }
}

TEST(FusionPipeline, ACameraThatStopsReleasesTheScansOnceTheyRunCameraTimeoutPastItsLastFrame) {
  FusionPipeline pipeline(scene().config());  // camera_timeout_s 0.5, data time only
  // Frames up to 210 ms, scans on to 800 ms.
  const std::vector<std::vector<FusedScan>> polled = feed(pipeline, 8, 230);
  ASSERT_EQ(polled.size(), 8u);
  EXPECT_TRUE(polled[0].empty());
  ASSERT_EQ(polled[1].size(), 1u);  // scan 0: the frame at 210 ms is after its window
  EXPECT_EQ(polled[1][0].state.stamp_ns, scan_end_ns(0));
  // Scan 1 waits for a frame after 250 ms; scan 6 ends 490 ms after the last frame, scan 7 590 ms.
  for (int k = 2; k <= 6; ++k) EXPECT_TRUE(polled[k].empty()) << "after scan " << k;
  ASSERT_EQ(polled[7].size(), 7u);
  for (int k = 1; k <= 7; ++k) EXPECT_EQ(polled[7][k - 1].state.stamp_ns, scan_end_ns(k)) << "in order";
  // Scans 1 and 2 have points within 50 ms of the last frames; 3.. none: all their points, no temperature.
  EXPECT_TRUE(polled[7][0].cloud.has_temperature());
  EXPECT_LT(largest_error_c(polled[7][0]), 0.1);
  EXPECT_TRUE(polled[7][1].cloud.has_temperature());
  for (int k = 3; k <= 7; ++k) {
    const FusedScan& f = polled[7][k - 1];
    EXPECT_FALSE(f.cloud.has_temperature()) << "scan " << k;
    EXPECT_EQ(f.cloud.size(), std::size_t(kWallPoints)) << "scan " << k;
  }
}

TEST(FusionPipeline, WallClockTimeoutsReleaseAScanByTheCallersTime) {
  FusionPipelineConfig config = scene().config();
  config.wall_clock_timeouts = true;
  const int64_t timeout_ns = 500 * kMs;
  {
    // The camera stops (no frame arrives for camera_timeout_s): the scan goes out with what it has.
    FusionPipeline pipeline(config);
    pipeline.add_frame(scene().render(50), kMonoNs);
    pipeline.add_scan(Scene::scan(0), kMonoNs);
    EXPECT_TRUE(pipeline.poll(kMonoNs + timeout_ns).empty()) << "not longer than the timeout yet";
    const std::vector<FusedScan> out = pipeline.poll(kMonoNs + timeout_ns + 1);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_TRUE(out[0].cloud.has_temperature());
    EXPECT_LT(largest_error_c(out[0]), 0.1);
  }
  {
    // Frames keep arriving but none after the scan's window (the camera lags): the scan waits
    // camera_timeout_s from its own arrival, not longer.
    FusionPipeline pipeline(config);
    pipeline.add_frame(scene().render(50), kMonoNs);
    pipeline.add_scan(Scene::scan(0), kMonoNs);
    pipeline.add_frame(scene().render(40), kMonoNs + 400 * kMs);
    EXPECT_TRUE(pipeline.poll(kMonoNs + timeout_ns).empty());
    const std::vector<FusedScan> out = pipeline.poll(kMonoNs + timeout_ns + 1);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_TRUE(out[0].cloud.has_temperature());
    EXPECT_EQ(pipeline.counters().frames_fused, 2u);
  }
  {
    // The same input without wall-clock timeouts: only the data releases it.
    config.wall_clock_timeouts = false;
    FusionPipeline pipeline(config);
    pipeline.add_frame(scene().render(50), kMonoNs);
    pipeline.add_scan(Scene::scan(0), kMonoNs);
    EXPECT_TRUE(pipeline.poll(kMonoNs + 100 * timeout_ns).empty());
    EXPECT_EQ(pipeline.finish(kMonoNs).size(), 1u);
  }
}

TEST(FusionPipeline, AFrameArrivingLateIsFusedInItsPlace) {
  // In order: frames 30, 50, 70 ms, scan 0, frames 130, 150, 170, scan 1. Late: the 50 ms frame arrives after
  // the 70 ms one and after scan 0, and the 130 ms one after 170. Their points are still there: the same
  // painted points and temperatures (to rounding: the late frame meets scan 1's points in the normals' fit).
  const auto run = [](bool late) {
    FusionPipeline pipeline(scene().config());
    std::vector<FusedScan> out;
    const auto take = [&](std::vector<FusedScan>&& v) {
      for (FusedScan& f : v) out.push_back(std::move(f));
    };
    pipeline.add_frame(scene().render(30), kMonoNs);
    if (!late) pipeline.add_frame(scene().render(50), kMonoNs);
    pipeline.add_frame(scene().render(70), kMonoNs);
    pipeline.add_scan(Scene::scan(0), kMonoNs);
    take(pipeline.poll(kMonoNs));
    if (late) pipeline.add_frame(scene().render(50), kMonoNs);
    if (!late) pipeline.add_frame(scene().render(130), kMonoNs);
    pipeline.add_frame(scene().render(150), kMonoNs);
    pipeline.add_frame(scene().render(170), kMonoNs);
    if (late) pipeline.add_frame(scene().render(130), kMonoNs);
    pipeline.add_scan(Scene::scan(1), kMonoNs);
    take(pipeline.poll(kMonoNs));
    EXPECT_EQ(out.size(), 1u) << "scan 0 after scan 1 (late " << late << ")";
    take(pipeline.finish(kMonoNs));
    EXPECT_EQ(pipeline.counters().frames_fused, 6u);
    return std::pair(std::move(out), pipeline.map().all_voxels());
  };
  const auto [in_order, in_order_map] = run(false);
  const auto [late, late_map] = run(true);
  ASSERT_EQ(in_order.size(), 2u);
  ASSERT_EQ(late.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    ASSERT_TRUE(late[k].cloud.has_temperature());
    EXPECT_LT(largest_error_c(late[k]), 0.1);
    EXPECT_EQ(late[k].cloud.position_m, in_order[k].cloud.position_m) << "scan " << k;
    ASSERT_EQ(late[k].cloud.temperature_c.size(), in_order[k].cloud.temperature_c.size());
    for (std::size_t i = 0; i < late[k].cloud.size(); ++i) {
      ASSERT_NEAR(late[k].cloud.temperature_c[i], in_order[k].cloud.temperature_c[i], 1e-3) << "scan " << k;
    }
  }
  ASSERT_EQ(late_map.size(), in_order_map.size());
}

TEST(FusionPipeline, AFrameLaterThanItsScansCloudStillGoesToTheMap) {
  FusionPipeline pipeline(scene().config());
  pipeline.add_frame(scene().render(50), kMonoNs);
  pipeline.add_scan(Scene::scan(0), kMonoNs);
  pipeline.add_frame(scene().render(170), kMonoNs);
  pipeline.add_scan(Scene::scan(1), kMonoNs);
  const std::vector<FusedScan> out = pipeline.poll(kMonoNs);
  ASSERT_EQ(out.size(), 1u);  // scan 0 went out with the 50 ms frame only
  const std::size_t painted_before = out[0].cloud.size();
  const uint64_t observations_before = pipeline.counters().observations;
  // The 80 ms frame arrives now: scan 0's points are still retained (the z-buffer needs them), so the map
  // takes its observations; the cloud that went out is not sent again.
  pipeline.add_frame(scene().render(80), kMonoNs);
  EXPECT_TRUE(pipeline.poll(kMonoNs).empty());
  EXPECT_EQ(pipeline.counters().frames_fused, 2u);
  EXPECT_GT(pipeline.counters().observations, observations_before);
  const std::vector<FusedScan> last = pipeline.finish(kMonoNs);
  ASSERT_EQ(last.size(), 1u);
  EXPECT_EQ(last[0].state.stamp_ns, scan_end_ns(1));
  EXPECT_EQ(pipeline.counters().scans_completed, 2u);
  EXPECT_EQ(pipeline.counters().points_painted, painted_before + last[0].cloud.size());
  double worst = 0;
  for (const VoxelRecord& v : pipeline.map().all_voxels()) {
    worst = std::max(worst, std::abs(v.temperature_c - truth_c(v.position_m.cast<double>())));
  }
  EXPECT_LT(worst, 0.1);
}

TEST(FusionPipeline, AReinitialisationStartsANewMapSession) {
  FusionPipeline pipeline(scene().config());
  for (int k = 0; k < 2; ++k) {
    pipeline.add_frame(scene().render(k * 100 + 50, uint64_t(k)), kMonoNs);
    pipeline.add_scan(Scene::scan(k), kMonoNs);
  }
  EXPECT_EQ(pipeline.counters().sessions, 1u);
  const std::size_t voxels_first_session = pipeline.map().voxel_count();
  ASSERT_GT(voxels_first_session, 0u);
  pipeline.add_scan(Scene::scan(2, lio::LioStatus::Initialising), kMonoNs);  // the LIO lost its world frame
  EXPECT_EQ(pipeline.counters().sessions, 2u);
  EXPECT_EQ(pipeline.map().sessions().size(), 2u);
  // A frame of the lost stretch: no pose of the new world frame covers it.
  pipeline.add_frame(scene().render(250), kMonoNs);
  lio::ScanResult again = Scene::scan(3);
  again.map_seeded = true;  // the first scan of the new world frame: not another session (none was used)
  pipeline.add_frame(scene().render(350), kMonoNs);
  pipeline.add_scan(std::move(again), kMonoNs);
  pipeline.add_scan(Scene::scan(4), kMonoNs);
  const std::vector<FusedScan> out = pipeline.finish(kMonoNs);
  EXPECT_EQ(pipeline.counters().sessions, 2u);
  EXPECT_EQ(pipeline.map().sessions().size(), 2u);
  EXPECT_EQ(pipeline.counters().frames_unmatched, 1u);
  EXPECT_EQ(pipeline.counters().frames_fused, 3u);
  std::size_t second = 0;
  pipeline.map().for_each_voxel([&](const VoxelRecord& v) { second += v.session_index == 1; });
  EXPECT_GT(second, 0u) << "the frame after the re-initialisation went into the new session";
  // Every scan goes out, in order; the one the LIO did not track without temperature.
  ASSERT_EQ(out.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(out[k].state.stamp_ns, scan_end_ns(k));
  EXPECT_FALSE(out[2].cloud.has_temperature());
  EXPECT_EQ(out[2].cloud.size(), std::size_t(kWallPoints));
  EXPECT_TRUE(out[3].cloud.has_temperature());
}

TEST(FusionPipeline, ACalibrationSwapIsUsedForEveryFrameFusedAfterIt) {
  // Started with the camera's gain 5 % high; the true calibration arrives after scan 2 (frames up to 250 ms
  // fused, 270 .. 310 held).
  FusionPipelineConfig config = scene().config();
  config.radiometry.gain_k *= 1.05;
  config.calibration_revision = 3;
  FusionPipeline pipeline(config);
  EXPECT_EQ(pipeline.calibration_revision(), 3);
  std::vector<FusedScan> out;
  int64_t next_ms = 10;
  for (int k = 0; k < 6; ++k) {
    for (; next_ms < (k + 1) * 100 + 30 && next_ms < 600; next_ms += 20) {
      pipeline.add_frame(scene().render(next_ms), kMonoNs);
    }
    pipeline.add_scan(Scene::scan(k), kMonoNs);
    for (FusedScan& f : pipeline.poll(kMonoNs)) out.push_back(std::move(f));
    if (k == 2) {
      FusionCalibration other{scene().rig.camera.intrinsics, scene().rig.camera.radiometry,
                              scene().T_cam_body, 5};
      other.intrinsics.width_px = 320;  // another image size: refused, the one in use stays
      EXPECT_THROW(pipeline.set_calibration(other), std::invalid_argument);
      EXPECT_EQ(pipeline.calibration_revision(), 3);
      pipeline.set_calibration(
          {scene().rig.camera.intrinsics, scene().rig.camera.radiometry, scene().T_cam_body, 4});
      EXPECT_EQ(pipeline.calibration_revision(), 4);
    }
  }
  for (FusedScan& f : pipeline.finish(kMonoNs)) out.push_back(std::move(f));
  ASSERT_EQ(out.size(), 6u);
  for (int k = 0; k < 2; ++k) {
    ASSERT_TRUE(out[k].cloud.has_temperature());
    EXPECT_GT(largest_error_c(out[k]), 1.0) << "scan " << k << ": a 5 % gain error must show";
  }
  for (int k = 4; k < 6; ++k) {  // every frame that painted them was fused after the swap
    ASSERT_TRUE(out[k].cloud.has_temperature());
    EXPECT_LT(largest_error_c(out[k]), 0.1) << "scan " << k;
  }
}

TEST(FusionPipeline, RefusesAnInvalidConfigByField) {
  FusionPipelineConfig c = scene().config();
  c.fusion.window_s = -1;
  try {
    FusionPipeline pipeline(c);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("window_s"), std::string::npos) << e.what();
  }
  c = scene().config();
  c.camera_timeout_s = 0;
  EXPECT_THROW(FusionPipeline{c}, std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::fusion
