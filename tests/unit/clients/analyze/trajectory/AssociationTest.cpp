// Association: the truth interpolated at the estimate's stamps equals the analytic pose on a trajectory
// where linear position and slerp are exact (constant velocity, constant rate about a fixed axis), at
// epoch stamps; estimates outside the truth or over a gap are skipped and counted.
#include <gtest/gtest.h>

#include <random>

#include "clients/analyze/trajectory/Alignment.hpp"
#include "clients/analyze/trajectory/Association.hpp"
#include "tests/unit/clients/analyze/trajectory/TestTrajectories.hpp"

namespace thermolio::analyze {
namespace {

using test::kEpochNs;

const Eigen::Vector3d kStart(3.0, -7.0, 1.2), kVelocity(1.3, -0.4, 0.25);
const Eigen::Vector3d kAxis = Eigen::Vector3d(0.3, 0.5, 0.8).normalized();
constexpr double kRateRadS = 0.9;   // 4.5 mrad per 200 Hz period
const Eigen::Quaterniond kQ0(Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, -1, 0.5).normalized()));

// Relative to kEpochNs, in seconds from integers: the analytic value is exact at any stamp.
StampedPose constant_rate(int64_t stamp_ns) {
  const double t = static_cast<double>(stamp_ns - kEpochNs) * 1e-9;
  return test::make_pose(stamp_ns, kStart + kVelocity * t, kQ0 * Eigen::Quaterniond(Eigen::AngleAxisd(kRateRadS * t, kAxis)));
}

Trajectory truth_200hz(int64_t duration_ns) {
  return test::sample(constant_rate, kEpochNs, 5'000'000, duration_ns);
}

TEST(Association, InterpolationIsExactOnConstantVelocityAndRate) {
  const Trajectory truth = truth_200hz(10'000'000'000);
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int64_t> stamp(kEpochNs, kEpochNs + 10'000'000'000);
  std::vector<int64_t> stamps;
  for (int i = 0; i < 500; ++i) stamps.push_back(stamp(rng));
  stamps.push_back(kEpochNs);                    // exactly on the first sample
  stamps.push_back(kEpochNs + 10'000'000'000);   // exactly on the last
  stamps.push_back(kEpochNs + 2'500'000'001);    // 1 ns after a sample
  std::sort(stamps.begin(), stamps.end());
  stamps.erase(std::unique(stamps.begin(), stamps.end()), stamps.end());
  Trajectory estimate;
  for (int64_t s : stamps) estimate.push_back(test::make_pose(s, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()));

  const Association a = associate(estimate, truth, AssociationConfig{});
  ASSERT_EQ(a.poses.size(), estimate.size());
  EXPECT_EQ(a.skipped(), 0u);
  double worst_m = 0, worst_deg = 0;
  for (const AssociatedPose& p : a.poses) {
    const Eigen::Isometry3d expected = constant_rate(p.stamp_ns).pose();
    worst_m = std::max(worst_m, (p.T_world_truth.translation() - expected.translation()).norm());
    worst_deg = std::max(worst_deg, rotation_angle_deg(expected.linear().transpose() * p.T_world_truth.linear()));
  }
  EXPECT_LT(worst_m, 1e-12);
  EXPECT_LT(worst_deg, 1e-9);
}

TEST(Association, SlerpTakesTheShortArcWhenTheQuaternionSignFlips) {
  // The same rotations written with opposite quaternion signs (both valid in TUM files).
  StampedPose a = test::make_pose(0, Eigen::Vector3d::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ())));
  StampedPose b = test::make_pose(10, Eigen::Vector3d::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())));
  b.orientation.coeffs() *= -1;
  const Eigen::Isometry3d mid = interpolate_pose(a, b, 5);
  EXPECT_NEAR(Eigen::AngleAxisd(mid.linear()).angle(), 0.2, 1e-12);
}

TEST(Association, OutsideTheTruthAndAcrossGapsIsSkippedAndCounted) {
  Trajectory truth = truth_200hz(2'000'000'000);
  // A 50 ms hole in the truth between 1.000 and 1.050 s.
  truth.erase(std::remove_if(truth.begin(), truth.end(),
                             [](const StampedPose& p) {
                               return p.stamp_ns > kEpochNs + 1'000'000'000 && p.stamp_ns < kEpochNs + 1'050'000'000;
                             }),
              truth.end());
  Trajectory estimate;
  auto add = [&](int64_t offset_ns) {
    estimate.push_back(test::make_pose(kEpochNs + offset_ns, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()));
  };
  add(-1);               // 1 ns before the truth
  add(0);                // on its first sample
  add(500'000'000);
  add(1'000'000'000);    // on the sample before the hole: its own sample, kept
  add(1'010'000'000);    // in the hole
  add(1'049'999'999);    // in the hole
  add(1'050'000'000);    // on the sample after the hole
  add(2'000'000'000);    // on the last sample
  add(2'000'000'001);    // after it
  const Association a = associate(estimate, truth, AssociationConfig{});
  EXPECT_EQ(a.skipped_outside_truth, 2u);
  EXPECT_EQ(a.skipped_truth_gap, 2u);
  ASSERT_EQ(a.poses.size(), 5u);
  EXPECT_EQ(a.poses[2].stamp_ns, kEpochNs + 1'000'000'000);
  EXPECT_EQ(a.poses[3].stamp_ns, kEpochNs + 1'050'000'000);

  // A larger allowed gap bridges the hole.
  const Association wide = associate(estimate, truth, AssociationConfig{.max_time_gap_s = 0.06});
  EXPECT_EQ(wide.skipped_truth_gap, 0u);
  EXPECT_EQ(wide.poses.size(), 7u);
}

TEST(Association, RefusesStampsThatDoNotIncrease) {
  const Trajectory truth = truth_200hz(1'000'000'000);
  Trajectory backwards{constant_rate(kEpochNs + 20'000'000), constant_rate(kEpochNs + 10'000'000)};
  EXPECT_THROW(associate(backwards, truth, AssociationConfig{}), std::invalid_argument);
  EXPECT_THROW(associate(truth, backwards, AssociationConfig{}), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::analyze
