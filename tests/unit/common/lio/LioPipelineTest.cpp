// lio::LioPipeline fed the analytic box room of the estimator's tests (SyntheticRig: exact IMU of a known
// trajectory, scans cast from it) in arrival order, as a driver delivers them: what the pipeline adds to the
// estimator (which scans come back and when, world frames, re-initialisation), against the known trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "SyntheticRig.hpp"
#include "common/lio/Estimator.hpp"
#include "common/lio/LioPipeline.hpp"

namespace thermolio::lio {
namespace {

using test::kImuPeriodNs;
constexpr int64_t kS = 1'000'000'000;

// The runs' wander (SyntheticRig), turning about z and y only.
Eigen::Isometry3d wander(double t) {
  const auto bump = [t](double a, double w) { return test::wander_bump(t, a, w); };
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = test::wander_position(t);
  T.linear() = (Eigen::AngleAxisd(bump(0.4, 0.5), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(bump(0.05, 0.7), Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  return T;
}

Eigen::Isometry3d still(double) { return wander(0); }

LioPipelineConfig test_config() {
  LioPipelineConfig c;
  c.lio = lio_defaults_for("avia");
  c.lio.downsample_leaf_m = 0.3;
  c.T_imu_lidar = test::run_T_imu_lidar();
  return c;
}

const std::vector<test::ScenePlane>& room() {
  static const auto planes = test::box_room({-5, -4, 0}, {6, 5, 3.5});
  return planes;
}

struct Feed {
  test::PoseFunction pose = wander;
  double duration_s = 6.0;
  // Neither stream delivers in [gap_from_s, gap_from_s + gap_s) (sensors stopped and started).
  double gap_from_s = -1, gap_s = 0;
  std::function<void(ImuSample&)> fault;
  bool poll_after_every_item = false;  // else after each scan only, as the Livox side does after a packet
  // Called before each IMU sample with its time: a test's own action (a reset request).
  std::function<void(LioPipeline&, double)> before_imu;

  bool in_gap(int64_t ns) const {
    const double t = double(ns) * 1e-9;
    return gap_from_s >= 0 && t >= gap_from_s && t < gap_from_s + gap_s;
  }

  // Feeds IMU samples and scans in time order (a scan once the IMU passed its end); returns every result.
  std::vector<LioPipelineScan> feed(LioPipeline& p, uint64_t* scans_fed = nullptr) const {
    const std::vector<Scan> scans =
        test::simulate_scans(room(), pose, 0.0, duration_s, test::run_lidar(0.01));
    std::vector<LioPipelineScan> out;
    const auto take = [&] {
      for (LioPipelineScan& s : p.poll()) out.push_back(std::move(s));
    };
    std::size_t next = 0;
    uint64_t fed = 0;
    for (int64_t t = 0; t <= int64_t(duration_s * 1e9) + 50'000'000; t += kImuPeriodNs) {
      if (before_imu) before_imu(p, double(t) * 1e-9);
      if (!in_gap(t)) {
        ImuSample s = test::exact_imu(pose, double(t) * 1e-9, t);
        if (fault) fault(s);
        p.add_imu(s);
        if (poll_after_every_item) take();
      }
      while (next < scans.size() && scans[next].end_ns <= t) {
        Scan scan = scans[next++];
        if (in_gap(scan.start_ns) || in_gap(scan.end_ns - 1)) continue;
        p.add_scan(std::move(scan));
        ++fed;
        take();
      }
    }
    take();
    if (scans_fed) *scans_fed = fed;
    return out;
  }
};

// The estimator's world: gravity-aligned at initialisation with the body's heading then (yaw 0 here) and its
// origin at the body then (the truth at rest: wander(0)).
Eigen::Vector3d truth_position(double t) { return wander(t).translation() - wander(0).translation(); }

TEST(LioPipeline, HandsOutEveryScanOnceInOrderWithPosesOnTheTruth) {
  LioPipeline p(test_config());
  uint64_t fed = 0;
  const std::vector<LioPipelineScan> out = Feed{}.feed(p, &fed);
  ASSERT_EQ(out.size(), fed) << "every scan comes back exactly once";
  EXPECT_EQ(p.counters().scans_added, fed);
  EXPECT_EQ(p.counters().scans_processed, fed);
  EXPECT_EQ(p.counters().resets, 0u);
  EXPECT_EQ(p.counters().imu_samples, 1211u);  // 0 .. 6.05 s at 200 Hz
  int poses = 0;
  double worst_m = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    // Scan ends on the 100 ms grid, in order.
    EXPECT_EQ(out[i].result.state.stamp_ns, int64_t(i + 1) * kS / 10);
    EXPECT_EQ(out[i].world_frame, 0u);
    if (!out[i].has_pose()) {
      EXPECT_EQ(out[i].result.state.status, LioStatus::Initialising);
      EXPECT_EQ(poses, 0) << "untracked after tracking began, at " << i;
      continue;
    }
    ++poses;
    EXPECT_GT(out[i].map_points, 500u);  // the map the scans were registered against
    const double t = double(out[i].result.state.stamp_ns) * 1e-9;
    worst_m = std::max(worst_m, (out[i].result.state.p_world_body_m - truth_position(t)).norm());
  }
  // Initialisation takes the first second of the static 1.5 s.
  EXPECT_GE(poses, 45);
  EXPECT_LT(worst_m, 0.03);
  // The latest state is the IMU-propagated one at the newest sample.
  EXPECT_EQ(p.latest().stamp_ns, 6'050'000'000);
  EXPECT_EQ(p.latest().status, LioStatus::Tracking);
}

TEST(LioPipeline, ResultsDoNotDependOnWhenTheyArePolled) {
  LioPipeline a(test_config()), b(test_config());
  Feed sparse, eager;
  eager.poll_after_every_item = true;
  const std::vector<LioPipelineScan> ra = sparse.feed(a), rb = eager.feed(b);
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_EQ(ra[i].result.state.stamp_ns, rb[i].result.state.stamp_ns);
    EXPECT_EQ(ra[i].result.state.status, rb[i].result.state.status);
    EXPECT_EQ(ra[i].result.state.p_world_body_m, rb[i].result.state.p_world_body_m) << i;
    EXPECT_EQ(ra[i].map_points, rb[i].map_points);
  }
}

TEST(LioPipeline, AnImuGapReinitialisesInANewWorldFrame) {
  LioPipeline p(test_config());
  Feed run;
  run.pose = still;  // it initialises again after the gap
  run.duration_s = 6.0;
  run.gap_from_s = 2.5;
  run.gap_s = 1.0;  // twice reset_after_gap_s
  const std::vector<LioPipelineScan> out = run.feed(p);
  EXPECT_EQ(p.counters().resets, 1u);
  EXPECT_EQ(p.world_frame(), 1u);
  bool before = false, after = false;
  for (const LioPipelineScan& s : out) {
    if (!s.has_pose()) continue;
    const double t = double(s.result.state.stamp_ns) * 1e-9;
    EXPECT_EQ(s.world_frame, t < 2.5 ? 0u : 1u) << t;
    before |= t < 2.5;
    after |= t > 3.5;
    // Re-initialised where the rig stands: the new world's origin is the same place.
    EXPECT_LT(s.result.state.p_world_body_m.norm(), 0.03) << t;
  }
  EXPECT_TRUE(before);
  EXPECT_TRUE(after) << "tracking again a static second after the restart";
}

TEST(LioPipeline, AGapBelowTheLimitIsBridged) {
  LioPipelineConfig c = test_config();
  c.reset_after_gap_s = 0.5;
  LioPipeline p(c);
  Feed run;
  run.pose = still;
  run.gap_from_s = 2.5;
  run.gap_s = 0.3;
  run.feed(p);
  EXPECT_EQ(p.counters().resets, 0u);
  EXPECT_EQ(p.world_frame(), 0u);
  EXPECT_EQ(p.latest().status, LioStatus::Tracking);
}

TEST(LioPipeline, AStepBackOfTheClockReinitialises) {
  LioPipeline p(test_config());
  Feed run;
  run.pose = still;
  run.duration_s = 2.0;
  run.feed(p);
  ASSERT_EQ(p.latest().status, LioStatus::Tracking);
  p.add_imu(test::exact_imu(still, 1.0, 1 * kS));  // 1 s before the newest sample
  EXPECT_EQ(p.counters().resets, 1u);
  EXPECT_EQ(p.latest().status, LioStatus::Initialising);
}

TEST(LioPipeline, AResetRequestStartsOverInANewWorldFrame) {
  LioPipeline p(test_config());
  Feed run;
  run.pose = still;
  run.duration_s = 5.0;
  bool done = false;
  run.before_imu = [&](LioPipeline& pipeline, double t) {
    if (done || t < 2.5) return;
    done = true;
    pipeline.reset("test");
    EXPECT_EQ(pipeline.latest().status, LioStatus::Initialising);
    EXPECT_NE(pipeline.latest().detail.find("test"), std::string::npos) << pipeline.latest().detail;
  };
  const std::vector<LioPipelineScan> out = run.feed(p);
  EXPECT_EQ(p.counters().resets, 1u);
  ASSERT_FALSE(out.empty());
  EXPECT_TRUE(out.back().has_pose());
  EXPECT_EQ(out.back().world_frame, 1u);
}

// A broken accelerometer for 0.3 s at t = 3 s: 300 m/s^2 drives the speed far past any hand-held motion.
void broken_accelerometer(ImuSample& s) {
  if (s.stamp_ns >= 3 * kS && s.stamp_ns < 3 * kS + 300'000'000) s.acc_m_s2.x() += 300;
}

std::vector<LioPipelineScan> diverging_run(LioPipeline& p) {
  Feed run;
  run.pose = still;
  run.duration_s = 7.0;
  run.fault = broken_accelerometer;
  return run.feed(p);
}

TEST(LioPipeline, ADivergedScanEndsTheWorldFrame) {
  LioPipelineConfig c = test_config();
  c.reset_after_diverged_scans = 1000;  // the estimator's own re-initialisation only
  LioPipeline p(c);
  const std::vector<LioPipelineScan> out = diverging_run(p);
  int diverged = 0;
  uint32_t frame_before = 0;
  for (const LioPipelineScan& s : out) {
    if (s.result.state.status == LioStatus::Diverged) {
      EXPECT_FALSE(s.has_pose()) << "a diverged pose is not one";
      ++diverged;
    } else if (s.has_pose()) {
      if (diverged == 0) frame_before = s.world_frame;
      if (diverged > 0) {
        EXPECT_GT(s.world_frame, frame_before) << "a pose after the divergence in the old frame";
      }
    }
  }
  ASSERT_GE(diverged, 1) << "no divergence: the test proves nothing";
  EXPECT_EQ(p.counters().resets, 0u);
  EXPECT_GE(p.estimator().stats().resets, 1u) << "the estimator re-initialised itself";
  EXPECT_TRUE(out.back().has_pose()) << "tracking again";
}

TEST(LioPipeline, RepeatedDivergenceResetsTheEstimator) {
  LioPipelineConfig c = test_config();
  c.reset_after_diverged_scans = 1;
  LioPipeline p(c);
  const std::vector<LioPipelineScan> out = diverging_run(p);
  int diverged = 0;
  for (const LioPipelineScan& s : out) diverged += s.result.state.status == LioStatus::Diverged;
  ASSERT_GE(diverged, 1);
  EXPECT_EQ(p.counters().resets, uint64_t(diverged));
  EXPECT_TRUE(out.back().has_pose()) << "tracking again";
}

TEST(LioPipeline, RefusesAnInvalidConfigurationByName) {
  LioPipelineConfig c = test_config();
  c.lio.map.voxel_size_m = -1;
  try {
    LioPipeline p(c);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lio.map.voxel_size_m"), std::string::npos) << e.what();
  }
  c = test_config();
  c.reset_after_diverged_scans = 0;
  EXPECT_THROW(LioPipeline{c}, std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::lio
