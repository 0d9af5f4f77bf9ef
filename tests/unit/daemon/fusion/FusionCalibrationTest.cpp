// The fusion stage takes a new calibration while it runs (calib-apply): frames rendered through the TRUE
// camera gain are fused with a stage started from a wrong gain (5 % high). Without a change its temperatures
// are off by degrees; with the true calibration handed over (set_calibration) before the frames arrive, they
// are the wall's analytic temperature within 0.1 degC, and the stage reports the revision it fuses with. A
// calibration for another image size is refused and the one in use stays.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <mutex>
#include <vector>

#include "common/camera/PinholeCamera.hpp"
#include "common/radiometry/RadiometricModel.hpp"
#include "common/rig/RigCalibration.hpp"
#include "daemon/fusion/FusionStage.hpp"
#include "tests/unit/common/dds/LoopbackDomain.hpp"
#include "tests/unit/daemon/fusion/WallFrame.hpp"
#include "tests/unit/support/WallScene.hpp"

namespace thermolio::daemon {
namespace {

using test::kEpochNs;
using test::kMs;
using test::kWallX;
using test::truth_c;

// The wall x = 5 m in front of a rig standing at the origin (body = world).
struct Wall : test::WallScene {
  FusionStageConfig config(double gain_factor) const {
    FusionStageConfig c;
    c.pipeline = pipeline_config("test");
    c.pipeline.radiometry.gain_k *= gain_factor;
    return c;
  }

  // The frame through the rig's true camera and radiometry.
  drivers::ThermalFrame render(int64_t t_ns, uint64_t number) const {
    return test::wall_frame(*this, t_ns, number, Eigen::Isometry3d::Identity());
  }

  static lio::ScanResult scan(int k) {
    lio::ScanResult r;
    const int64_t start = kEpochNs + k * 100 * kMs, end = start + 100 * kMs;
    r.state.stamp_ns = end;
    r.state.status = lio::LioStatus::Tracking;
    r.state.p_world_body_m = Eigen::Vector3d::Zero();
    r.state.R_world_body = Eigen::Quaterniond::Identity();
    r.map_seeded = k == 0;
    const int ny = 21, nz = 15, n = ny * nz;
    for (int i = 0; i < n; ++i) {
      r.world_points_m.emplace_back(float(kWallX), float(-2.0 + 0.2 * (i % ny)),
                                    float(-1.4 + 0.2 * (i / ny)));
      r.intensity.push_back(1.0f);
      const int64_t t = start + int64_t((i + 0.5) / n * 100 * kMs);
      r.point_time_s.push_back(float(double(t - end) * 1e-9));
    }
    for (int64_t t = start; t <= end; t += 5 * kMs) {
      lio::TimedBodyPose p;
      p.stamp_ns = t;
      p.p_world_body_m = Eigen::Vector3d::Zero();
      p.q_world_body = Eigen::Quaterniond::Identity();
      r.body_track.push_back(p);
    }
    return r;
  }
};

// Fuses three scans and their frames; the largest error of the painted points against the wall's truth.
double largest_error_c(FusionStage& stage, const Wall& wall, std::vector<FusedScan>& out, std::mutex& mutex) {
  uint64_t number = 0;
  int64_t next_frame = kEpochNs + 10 * kMs;
  for (int k = 0; k < 3; ++k) {
    for (; next_frame < kEpochNs + (k + 1) * 100 * kMs + 30 * kMs && next_frame < kEpochNs + 300 * kMs;
         next_frame += 20 * kMs) {
      stage.push_frame(wall.render(next_frame, number++));
    }
    stage.push_scan(Wall::scan(k));
  }
  EXPECT_TRUE(stage.drain(30.0, true));
  std::lock_guard lock(mutex);
  EXPECT_EQ(out.size(), 3u);
  double worst = 0;
  std::size_t painted = 0;
  for (const FusedScan& f : out) {
    if (!f.cloud.has_temperature()) continue;
    for (std::size_t i = 0; i < f.cloud.size(); ++i) {
      const auto& p = f.cloud.position_m[i];
      worst =
          std::max(worst, std::abs(f.cloud.temperature_c[i] - truth_c(Eigen::Vector3d(p[0], p[1], p[2]))));
      ++painted;
    }
  }
  EXPECT_GT(painted, 500u);
  return worst;
}

TEST(FusionCalibration, ANewCalibrationIsUsedForTheNextFrames) {
  const Wall wall;
  std::mutex mutex;
  std::vector<FusedScan> stale_out, fixed_out;
  auto collect = [&mutex](std::vector<FusedScan>& into) {
    return [&mutex, &into](FusedScan&& s) {
      std::lock_guard lock(mutex);
      into.push_back(std::move(s));
    };
  };
  {
    FusionStage stale(wall.config(1.05), collect(stale_out));
    EXPECT_EQ(stale.calibration_revision(), 0);
    const double error = largest_error_c(stale, wall, stale_out, mutex);
    std::printf("fusion with the stale gain: largest error %.3f degC\n", error);
    EXPECT_GT(error, 1.0) << "a 5 % gain error must show (else the test below proves nothing)";
  }
  FusionStageConfig config = wall.config(1.05);
  config.pipeline.calibration_revision = 3;
  FusionStage fixed(config, collect(fixed_out));
  EXPECT_EQ(fixed.calibration_revision(), 3);
  FusionCalibration truth{wall.rig.camera.intrinsics, wall.rig.camera.radiometry, wall.T_cam_body, 4};
  fixed.set_calibration(truth);
  ASSERT_TRUE(dds::testing::eventually([&] { return fixed.calibration_revision() == 4; }))
      << "the fusion thread takes it before its next frame";
  // Another image size: refused, revision 4 stays.
  FusionCalibration other = truth;
  other.intrinsics.width_px = 320;
  other.revision = 5;
  EXPECT_THROW(fixed.set_calibration(other), std::invalid_argument);
  const double error = largest_error_c(fixed, wall, fixed_out, mutex);
  std::printf("fusion after set_calibration: largest error %.3f degC\n", error);
  EXPECT_LT(error, 0.1);
  EXPECT_EQ(fixed.calibration_revision(), 4);
}

}  // namespace
}  // namespace thermolio::daemon
