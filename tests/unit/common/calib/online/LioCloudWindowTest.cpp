// LioCloudWindow: scans with known body poses; the points about a stamp come back in the frame asked for
// (a point placed in the world from a known body pose returns to its body coordinates), coverage needs scans
// on both sides of the window, a degenerate scan in the window is reported, and a new LIO map or an
// untracked scan empties the window.
#include <gtest/gtest.h>

#include "common/calib/online/LioCloudWindow.hpp"

namespace thermolio::calib {
namespace {

constexpr int64_t kMs = 1'000'000;

// The rig at 1 m/s along world x, turning 10 deg/s about z; a scan every 100 ms with poses every 5 ms.
Eigen::Isometry3d pose_at(int64_t t_ns) {
  const double t = double(t_ns) * 1e-9;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(t * 10.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(t, 0.5, 1.6);
  return T;
}

// Body-frame point p_body seen at the scan's end, in the world.
lio::ScanResult scan_ending(int64_t end_ns, const Eigen::Vector3f& p_body,
                            lio::LioStatus status = lio::LioStatus::Tracking) {
  lio::ScanResult r;
  r.state.stamp_ns = end_ns;
  r.state.status = status;
  for (int64_t t = end_ns - 100 * kMs; t <= end_ns; t += 5 * kMs) {
    const Eigen::Isometry3d T = pose_at(t);
    lio::TimedBodyPose p;
    p.stamp_ns = t;
    p.q_world_body = Eigen::Quaterniond(T.linear());
    p.p_world_body_m = T.translation();
    r.body_track.push_back(p);
  }
  r.world_points_m.push_back((pose_at(end_ns) * p_body.cast<double>()).cast<float>());
  r.world_points_m.push_back(Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  return r;
}

TEST(LioCloudWindow, PointsComeBackInTheFrameAtTheStamp) {
  LioCloudWindow w(5.0);
  const Eigen::Vector3f p(4, -1, 0.5);
  for (int i = 1; i <= 30; ++i) ASSERT_TRUE(w.add_scan(scan_ending(i * 100 * kMs, p)));
  const int64_t t = 1500 * kMs;  // a scan ends here: its point is p in the body frame at t
  ASSERT_TRUE(w.covers(t, 0.04));
  const std::optional<Eigen::Isometry3d> T = w.T_world_body(t);
  ASSERT_TRUE(T.has_value());
  EXPECT_TRUE(T->isApprox(pose_at(t), 1e-9));
  const std::vector<Eigen::Vector3f> near = w.points_in(T->inverse(), t, 0.04);
  ASSERT_EQ(near.size(), 2u) << "the scans ending at t and t+100 ms overlap +-40 ms; NaN points are dropped";
  EXPECT_LT((near[0] - p).norm(), 1e-5);
  // Within +-1 s: the 22 scans that overlap 0.5 .. 2.5 s (ending at 0.5 .. 2.6 s), two points each, one NaN.
  EXPECT_EQ(w.points_in(T->inverse(), t, 1.0).size(), 22u);
  EXPECT_TRUE(w.well_constrained(t, 1.0));
  EXPECT_FALSE(w.covers(3000 * kMs, 0.5)) << "no scan after the window yet";
  EXPECT_FALSE(w.covers(100 * kMs, 0.5)) << "nothing before the first scan";
}

TEST(LioCloudWindow, DegenerateScansNewMapsAndLostTracking) {
  LioCloudWindow w(5.0);
  const Eigen::Vector3f p(4, -1, 0.5);
  for (int i = 1; i <= 10; ++i) w.add_scan(scan_ending(i * 100 * kMs, p));
  w.add_scan(scan_ending(1100 * kMs, p, lio::LioStatus::Degenerate));
  for (int i = 12; i <= 20; ++i) w.add_scan(scan_ending(i * 100 * kMs, p));
  EXPECT_FALSE(w.well_constrained(1200 * kMs, 0.3));
  EXPECT_TRUE(w.well_constrained(1700 * kMs, 0.3));
  EXPECT_TRUE(w.well_constrained(500 * kMs, 0.3));

  lio::ScanResult lost;
  lost.state.stamp_ns = 2100 * kMs;
  lost.state.status = lio::LioStatus::Diverged;
  EXPECT_FALSE(w.add_scan(lost));
  EXPECT_EQ(w.scans(), 0u);
  EXPECT_FALSE(w.covers(1700 * kMs, 0.1));

  for (int i = 22; i <= 25; ++i) w.add_scan(scan_ending(i * 100 * kMs, p));
  lio::ScanResult seeded = scan_ending(2600 * kMs, p);
  seeded.map_seeded = true;
  EXPECT_TRUE(w.add_scan(seeded));
  EXPECT_EQ(w.scans(), 1u) << "a new LIO map: only the scan that seeded it";
  EXPECT_THROW(LioCloudWindow(0.0), std::invalid_argument);
}

TEST(LioCloudWindow, KeepsOnlyTheNewestSeconds) {
  LioCloudWindow w(1.0);
  for (int i = 1; i <= 50; ++i) w.add_scan(scan_ending(i * 100 * kMs, Eigen::Vector3f(3, 0, 0)));
  EXPECT_EQ(w.scans(), 11u);
  EXPECT_EQ(w.newest_end_ns(), 5000 * kMs);
}

}  // namespace
}  // namespace thermolio::calib
