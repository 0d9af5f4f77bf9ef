// LioStage with synthetic input: a rig in a box-shaped room (analytic ray casting, so the truth is exact),
// LiDAR packets and a 200 Hz IMU generated from a known trajectory (static start, then a smooth move with a
// turn), pushed the way the SensorHub's callbacks push them. Checks what the stage adds to the estimator:
// scan assembly on its thread, the trajectory and statistics it keeps, the end-of-stream flush, the drop
// accounting of its bounded queue, and re-initialisation on request and on an IMU gap.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <vector>

#include "common/rig/RigCalibration.hpp"
#include "daemon/lio/LioStage.hpp"
#include "tests/unit/support/ExpectThrow.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::daemon {
namespace {

constexpr int64_t kEpochNs = 1'796'000'000'000'000'000;  // a 2026 host stamp
constexpr double kG = 9.80665;

// The true body (IMU) pose: still for `hold_s`, then x(t) = A (1 - cos w t) and a yaw swing.
struct Motion {
  double hold_s = 1.5;
  double amplitude_m = 0.6, omega_rad_s = 1.2;
  double yaw_amplitude_rad = 0.3;

  double tau(double t) const { return std::max(0.0, t - hold_s); }
  Eigen::Vector3d position(double t) const {
    const double u = tau(t);
    return {amplitude_m * (1 - std::cos(omega_rad_s * u)), 0.3 * amplitude_m * (1 - std::cos(omega_rad_s * u)), 0};
  }
  Eigen::Vector3d acceleration(double t) const {
    const double u = tau(t);
    if (t < hold_s) return Eigen::Vector3d::Zero();
    const double a = amplitude_m * omega_rad_s * omega_rad_s * std::cos(omega_rad_s * u);
    return {a, 0.3 * a, 0};
  }
  double yaw(double t) const { return yaw_amplitude_rad * (1 - std::cos(omega_rad_s * tau(t))); }
  double yaw_rate(double t) const {
    return t < hold_s ? 0.0 : yaw_amplitude_rad * omega_rad_s * std::sin(omega_rad_s * tau(t));
  }
  Eigen::Isometry3d pose(double t) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(yaw(t), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = position(t);
    return T;
  }
};

// Distance along a ray from inside an axis-aligned room with a pillar, so no view is degenerate.
double cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const Eigen::Vector3d lo(-6, -5, -1.6), hi(7, 4.5, 2.4);
  double best = 1e9;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) continue;
    const double t = ((d[a] > 0 ? hi[a] : lo[a]) - o[a]) / d[a];
    if (t > 0) best = std::min(best, t);
  }
  // A box pillar at x in [2.5, 3.5], y in [-2.5, -1.5] (all heights) and a slab on the floor.
  const auto box = [&](const Eigen::Vector3d& blo, const Eigen::Vector3d& bhi) {
    double t0 = 0, t1 = 1e9;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(d[a]) < 1e-12) {
        if (o[a] < blo[a] || o[a] > bhi[a]) return;
        continue;
      }
      double ta = (blo[a] - o[a]) / d[a], tb = (bhi[a] - o[a]) / d[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (t0 <= t1 && t0 > 0) best = std::min(best, t0);
  };
  box({2.5, -2.5, -1.6}, {3.5, -1.5, 2.4});
  box({-3, 1, -1.6}, {-1, 3, -0.8});
  box({4, 2, 0.5}, {6, 4.5, 1.5});
  return best;
}

struct Feed {
  Motion motion;
  Eigen::Isometry3d T_imu_lidar = rig::lidar_only_rig().T_imu_lidar;
  double duration_s = 5.0;
  double packet_period_s = 0.001;  // 100 points a packet at 10 us: a Mid-70's 100 000 points/s
  int points_per_packet = 100;

  // Pushes everything in time order (IMU and packets interleaved as a driver delivers them); returns the
  // number of items pushed.
  template <class Stage>
  uint64_t run(Stage& stage, double from_s = 0, double gap_at_s = -1, double gap_s = 0) const {
    uint64_t pushed = 0;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    const double imu_period_s = 0.005;
    double next_imu = from_s;
    int64_t index = 0;
    livox::DataPacket packet;
    packet.header.data_type = 0;
    for (double t = from_s; t < duration_s; t += packet_period_s) {
      while (next_imu <= t) {
        if (!(gap_at_s >= 0 && next_imu >= gap_at_s && next_imu < gap_at_s + gap_s)) {
          push_imu(stage, next_imu);
          ++pushed;
        }
        next_imu += imu_period_s;
      }
      if (gap_at_s >= 0 && t >= gap_at_s && t < gap_at_s + gap_s) continue;
      packet.points.clear();
      const int64_t first_ns = kEpochNs + std::llround(t * 1e9);
      packet.timestamp_ns = first_ns;  // device clock = host clock here
      for (int i = 0; i < points_per_packet; ++i, ++index) {
        const double ti = t + i * packet_period_s / points_per_packet;
        // A Livox-like forward cone (70 deg), directions spread by a random draw.
        Eigen::Vector3d d(1.0, 0.7 * u(rng), 0.7 * u(rng));
        d.normalize();
        const Eigen::Isometry3d T_w_l = motion.pose(ti) * T_imu_lidar;
        const Eigen::Vector3d dw = T_w_l.linear() * d;
        const double r = cast(T_w_l.translation(), dw);
        livox::LidarPoint p;
        const Eigen::Vector3d pl = d * r;
        p.x_m = float(pl.x());
        p.y_m = float(pl.y());
        p.z_m = float(pl.z());
        p.reflectivity = uint8_t(index % 200);
        p.timestamp_ns = first_ns + std::llround((ti - t) * 1e9);
        packet.points.push_back(p);
      }
      stage.push_lidar(first_ns, packet);
      ++pushed;
    }
    return pushed;
  }

  template <class Stage>
  void push_imu(Stage& stage, double t) const {
    const Eigen::Matrix3d R = motion.pose(t).linear();
    const Eigen::Vector3d f = R.transpose() * (motion.acceleration(t) + Eigen::Vector3d(0, 0, kG));
    livox::ImuSample s;
    s.gyro_z_rad_s = float(motion.yaw_rate(t));
    s.acc_x_g = float(f.x() / kG);
    s.acc_y_g = float(f.y() / kG);
    s.acc_z_g = float(f.z() / kG);
    stage.push_imu(kEpochNs + std::llround(t * 1e9), s);
  }
};

LioStageConfig stage_config(const Feed& feed) {
  LioStageConfig c;
  c.pipeline.lio = lio::lio_defaults_for("mid70");
  c.pipeline.T_imu_lidar = feed.T_imu_lidar;
  return c;
}

struct Collected {
  std::mutex mutex;
  std::vector<lio::ScanResult> results;
};

TEST(LioStage, TracksASyntheticRunAndKeepsTheTrajectoryInTheRawTimeBase) {
  Feed feed;
  const thermolio::test::ScratchDir dir("thermolio-lio-stage-run");
  LioStageConfig config = stage_config(feed);
  config.stats_file = dir / "stats.csv";
  Collected got;
  LioStage stage(config, [&](lio::ScanResult&& r) {
    std::lock_guard lock(got.mutex);
    got.results.push_back(std::move(r));
  });
  const uint64_t pushed = feed.run(stage);
  ASSERT_TRUE(stage.drain(60.0, true));

  const LioStageCounters c = stage.counters();
  EXPECT_EQ(c.lidar_packets + c.imu_samples, pushed);
  EXPECT_NEAR(double(c.imu_samples), 1000, 1);
  EXPECT_EQ(stage.queue_health().dropped, 0u);
  EXPECT_EQ(c.resets, 0u);
  // 5 s of 10 Hz scans; the last one (flushed at the end of the stream) may lack IMU to its end.
  EXPECT_GE(c.scans_added, 50u);
  EXPECT_LE(c.scans_added, 51u);
  EXPECT_GE(c.scans_processed, 49u);

  const std::vector<TrajectoryPose> poses = stage.trajectory().poses();
  // Tracking starts after the 1 s static initialisation.
  ASSERT_GE(poses.size(), 35u);
  EXPECT_LE(poses.front().stamp_ns, kEpochNs + 1'600'000'000);
  EXPECT_GE(poses.back().stamp_ns, kEpochNs + 4'800'000'000);
  // Scan ends are on the 100 ms grid of the host clock.
  for (const auto& p : poses) EXPECT_EQ((p.stamp_ns - kEpochNs) % 100'000'000, 0) << p.stamp_ns;

  // The world frame is the body at initialisation (static: the body at t = 0, yaw 0): poses compare to the
  // truth directly.
  double worst_m = 0, worst_rad = 0;
  for (const auto& p : poses) {
    const double t = double(p.stamp_ns - kEpochNs) * 1e-9;
    const Eigen::Isometry3d truth = feed.motion.pose(t);
    worst_m = std::max(worst_m, (p.p_world_body_m - truth.translation()).norm());
    worst_rad = std::max(worst_rad, Eigen::AngleAxisd(Eigen::Quaterniond(truth.linear()).inverse() * p.R_world_body).angle());
  }
  EXPECT_LT(worst_m, 0.05);
  EXPECT_LT(worst_rad, 0.02);

  // The latest state is IMU-propagated to the newest sample.
  const LioSnapshot snap = stage.latest();
  ASSERT_TRUE(snap.valid);
  EXPECT_EQ(snap.state.status, lio::LioStatus::Tracking);
  EXPECT_GE(snap.state.stamp_ns, kEpochNs + 4'990'000'000);
  EXPECT_EQ(stage.status(), lio::LioStatus::Tracking);

  {
    std::lock_guard lock(got.mutex);
    ASSERT_EQ(got.results.size(), c.scans_processed);
    const lio::ScanResult& last = got.results.back();
    EXPECT_GT(last.world_points_m.size(), 1000u);
    EXPECT_EQ(last.intensity.size(), last.world_points_m.size());
    // Deskewed world points lie on the room's surfaces: cast from the true pose along the point's bearing.
    const Eigen::Isometry3d T = feed.motion.pose(double(last.state.stamp_ns - kEpochNs) * 1e-9);
    int on_surface = 0;
    for (std::size_t i = 0; i < last.world_points_m.size(); i += 50) {
      const Eigen::Vector3d w = last.world_points_m[i].cast<double>();
      const Eigen::Vector3d o = T.translation();
      const double r = cast(o, (w - o).normalized());
      on_surface += std::abs(r - (w - o).norm()) < 0.1;
    }
    EXPECT_GT(on_surface * 50, int(last.world_points_m.size()) * 8 / 10);
  }

  stage.stop();
  std::ifstream csv(dir / "stats.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header, kLioStatsHeader);
  int rows = 0, tracking = 0;
  while (std::getline(csv, line)) {
    ++rows;
    tracking += line.find(",tracking,") != std::string::npos;
  }
  EXPECT_EQ(uint64_t(rows), c.scans_processed);
  EXPECT_GE(tracking, 35);
}

TEST(LioStage, ResetOnRequestAndOnAnImuGapStartsANewSegment) {
  Feed feed;
  feed.motion.hold_s = 100;  // static throughout: it initialises again after each reset
  feed.duration_s = 6.0;
  LioStage stage(stage_config(feed));
  // A 1 s hole in both streams at t = 2.5 s (sensors stopped and started).
  feed.run(stage, 0.0, 2.5, 1.0);
  ASSERT_TRUE(stage.drain(60.0, true));
  EXPECT_EQ(stage.counters().resets, 1u);
  stage.request_reset("test");
  ASSERT_TRUE(stage.drain(10.0));
  // The request is taken before the next item; give the thread a moment to take it.
  for (int i = 0; i < 200 && stage.counters().resets < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(stage.counters().resets, 2u);
  EXPECT_EQ(stage.status(), lio::LioStatus::Initialising);

  const auto poses = stage.trajectory().poses();
  ASSERT_FALSE(poses.empty());
  // Before the gap: segment 0; after it (initialised again 1 s after the restart at 3.5 s): segment 1.
  bool saw_second = false;
  for (const auto& p : poses) {
    const double t = double(p.stamp_ns - kEpochNs) * 1e-9;
    if (t < 2.5) {
      EXPECT_EQ(p.segment, 0u);
    }
    if (t > 3.5) {
      EXPECT_EQ(p.segment, 1u);
      saw_second = true;
    }
    EXPECT_LT(p.p_world_body_m.norm(), 0.02);
  }
  EXPECT_TRUE(saw_second);
}

TEST(LioStage, AFullQueueDropsTheOldestAndCountsEveryItem) {
  Feed feed;
  feed.duration_s = 3.0;
  LioStageConfig config = stage_config(feed);
  config.queue_capacity = 16;
  LioStage stage(config);
  const uint64_t pushed = feed.run(stage);  // ~3600 items as fast as a loop can push them into 16 places
  // Whatever was dropped is accounted for: the stage drains (nothing waits for a lost item) ...
  ASSERT_TRUE(stage.drain(60.0, true));
  const status::QueueStatus q = stage.queue_health();
  const LioStageCounters c = stage.counters();
  EXPECT_EQ(q.name, "lio");
  EXPECT_EQ(q.capacity, 16u);
  EXPECT_EQ(q.depth, 0u);
  // ... and every item pushed was either handled or dropped.
  EXPECT_EQ(c.lidar_packets + c.imu_samples + q.dropped, pushed);
  EXPECT_FALSE(stage.backlogged());
}

TEST(LioStage, RefusesAnInvalidConfigurationByName) {
  LioStageConfig c;
  c.pipeline.lio.map.voxel_size_m = -1;
  test::expect_throw_naming([&] { LioStage stage(c); }, "lio.map.voxel_size_m");
}

}  // namespace
}  // namespace thermolio::daemon
