// OnlineExtrinsicRefiner end to end on the extrinsic tests' synthetic scene (boxes turning corners to the
// sensor, tests/unit/common/calib/extrinsic/SyntheticEdgeScene): scans of the scene's cloud from a rig at
// rest (world = LiDAR frame), a thermal frame rendered at the true T_cam_lidar every 100 ms. From a rig 1 deg
// off, the refiner proposes a T_cam_lidar within 0.1 deg of the truth; from the truth it proposes nothing.
// Also: the keyframe schedule, a frame of the wrong size, and views only while the LIO is well constrained.
#include <gtest/gtest.h>

#include "common/calib/extrinsic/ExtrinsicSolver.hpp"
#include "common/calib/online/OnlineExtrinsicRefiner.hpp"
#include "tests/unit/common/calib/extrinsic/SyntheticEdgeScene.hpp"

namespace thermolio::calib {
namespace {

constexpr int64_t kNsPerMs = 1'000'000;

struct Data {
  std::vector<Eigen::Vector3f> cloud;  // LiDAR frame = world (the rig at rest at the origin)
};
const Data& data() {
  static const Data d{test::scene_cloud(test::default_view().scene, 0.12)};
  return d;
}

// A scan ending at end_ns: a 1/10 share of the cloud (the pattern fills in over a second), poses at 5 ms.
lio::ScanResult scan(int i, lio::LioStatus status = lio::LioStatus::Tracking) {
  lio::ScanResult r;
  r.state.stamp_ns = int64_t(i) * 100 * kNsPerMs;
  r.state.status = status;
  for (int64_t t = r.state.stamp_ns - 100 * kNsPerMs; t <= r.state.stamp_ns; t += 5 * kNsPerMs) {
    lio::TimedBodyPose p;
    p.stamp_ns = t;
    r.body_track.push_back(p);
  }
  const auto& cloud = data().cloud;
  for (std::size_t k = std::size_t(i % 10); k < cloud.size(); k += 10) r.world_points_m.push_back(cloud[k]);
  return r;
}

OnlineRefinementConfig test_config() {
  OnlineRefinementConfig c;
  c.keyframe_interval_s = 0.5;
  c.cloud_window_s = 1.0;
  c.min_keyframe_motion_m = 0;  // the rig stands still: every view shows the same scene
  c.min_keyframe_rotation_deg = 0;
  c.min_views = 2;
  c.confirmations = 2;
  return c;
}

// Runs `seconds` of data through a refiner starting from `start`; the proposals it made.
std::vector<RefinementProposal> run(OnlineExtrinsicRefiner& r, double seconds,
                                    lio::LioStatus status = lio::LioStatus::Tracking) {
  std::vector<RefinementProposal> out;
  const test::DefaultView& v = test::default_view();
  for (int i = 1; i <= int(seconds * 10); ++i) {
    const int64_t frame_ns = int64_t(i) * 100 * kNsPerMs - 50 * kNsPerMs;
    if (r.wants_frame(frame_ns)) r.add_frame(frame_ns, v.temperature_c.clone());
    r.add_scan(scan(i, status));
    if (auto p = r.step()) {
      out.push_back(*p);
      r.set_in_force(v.intrinsics, p->T_cam_lidar);  // as calibration.online.mode apply does
    }
  }
  return out;
}

TEST(OnlineExtrinsicRefiner, ARigOneDegreeOffIsCorrectedAndARightOneIsLeftAlone) {
  const test::DefaultView& v = test::default_view();
  const Eigen::Isometry3d truth = v.T_cam_lidar;
  Eigen::Isometry3d off = truth;
  off.linear() =
      Eigen::AngleAxisd(1.0 * M_PI / 180, Eigen::Vector3d(0.6, -0.48, 0.64).normalized()).toRotationMatrix() *
      truth.linear();
  {
    OnlineExtrinsicRefiner r(test_config(), v.intrinsics, Eigen::Isometry3d::Identity(), off);
    const auto proposals = run(r, 6.0);
    ASSERT_FALSE(proposals.empty()) << r.status().last_view_verdict << " / " << r.status().last_solve_verdict
                                    << " / " << r.status().last_decision;
    const PoseError e = pose_error(r.in_force(), truth);
    EXPECT_LT(e.rotation_deg, 0.1) << "after " << proposals.size() << " proposals";
    EXPECT_NEAR(proposals.front().correction.correction.rotation_deg, 1.0, 0.1);
    EXPECT_NE(proposals.front().summary.find("online refinement from"), std::string::npos);
    EXPECT_GE(r.status().views_built, 2u);
  }
  {
    OnlineExtrinsicRefiner r(test_config(), v.intrinsics, Eigen::Isometry3d::Identity(), truth);
    EXPECT_TRUE(run(r, 6.0).empty()) << r.status().last_decision;
    EXPECT_GT(r.status().solves_converged, 2u) << "it solved, and found nothing worth changing";
  }
}

TEST(OnlineExtrinsicRefiner, ViewsOnlyWhileTheLioIsWellConstrained) {
  const test::DefaultView& v = test::default_view();
  OnlineExtrinsicRefiner r(test_config(), v.intrinsics, Eigen::Isometry3d::Identity(), v.T_cam_lidar);
  EXPECT_TRUE(run(r, 3.0, lio::LioStatus::Degenerate).empty());
  EXPECT_EQ(r.status().views_built, 0u);
  EXPECT_GT(r.status().frames_degenerate, 3u);
}

TEST(OnlineExtrinsicRefiner, TakesAFrameEveryIntervalOfTheCamerasSize) {
  const test::DefaultView& v = test::default_view();
  OnlineExtrinsicRefiner r(test_config(), v.intrinsics, Eigen::Isometry3d::Identity(), v.T_cam_lidar);
  EXPECT_TRUE(r.wants_frame(1000 * kNsPerMs));
  r.add_frame(1000 * kNsPerMs, v.temperature_c.clone());
  EXPECT_FALSE(r.wants_frame(1400 * kNsPerMs)) << "keyframe_interval_s is 0.5";
  EXPECT_TRUE(r.wants_frame(1500 * kNsPerMs));
  EXPECT_EQ(r.status().frames_taken, 1u);
  EXPECT_THROW(r.add_frame(2000 * kNsPerMs, cv::Mat1f(100, 100, 20.0f)), std::invalid_argument);
  OnlineRefinementConfig bad = test_config();
  bad.window_views = 1;
  EXPECT_THROW(OnlineExtrinsicRefiner(bad, v.intrinsics, Eigen::Isometry3d::Identity(), v.T_cam_lidar),
               std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::calib
