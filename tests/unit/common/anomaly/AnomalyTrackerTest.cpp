#include <gtest/gtest.h>

#include "common/anomaly/AnomalyTracker.hpp"

namespace thermolio::anomaly {
namespace {

Anomaly at(double x, double y, double dt) {
  Anomaly a;
  a.centroid_m = {x, y, 0.0};
  a.delta_temperature_c = dt;
  return a;
}

const std::vector<Eigen::AlignedBox3d> kEverywhere{
    Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-100), Eigen::Vector3d::Constant(100))};

TEST(AnomalyTracker, KeepsIdsOfAnomaliesFoundAgainAndCountsThem) {
  AnomalyTracker tracker(0.3);
  const TrackerUpdate first = tracker.update(kEverywhere, {at(0, 0, -1), at(5, 0, 1)}, 10);
  ASSERT_EQ(first.changed.size(), 2u);
  const std::uint32_t cold = first.changed[0], warm = first.changed[1];
  EXPECT_NE(cold, warm);
  // Moved by 10 cm as the map grew: the same anomalies; a new one appears.
  const TrackerUpdate second = tracker.update(kEverywhere, {at(5.1, 0, 1.2), at(0.1, 0, -1.1), at(9, 9, -1)}, 20);
  EXPECT_EQ(second.changed.size(), 3u);
  EXPECT_TRUE(second.dropped.empty());
  ASSERT_NE(tracker.find(cold), nullptr);
  EXPECT_EQ(tracker.find(cold)->observations, 2u);
  EXPECT_EQ(tracker.find(cold)->first_seen_ns, 10);
  EXPECT_EQ(tracker.find(cold)->last_seen_ns, 20);
  EXPECT_NEAR(tracker.find(warm)->anomaly.delta_temperature_c, 1.2, 1e-12);
  EXPECT_EQ(tracker.tracked().size(), 3u);
}

TEST(AnomalyTracker, ASignChangeOrADistantFindIsANewAnomaly) {
  AnomalyTracker tracker(0.3);
  const std::uint32_t id = tracker.update(kEverywhere, {at(0, 0, -1)}, 1).changed.at(0);
  const TrackerUpdate u = tracker.update(kEverywhere, {at(0, 0, 1), at(1, 0, -1)}, 2);
  ASSERT_EQ(u.changed.size(), 2u);
  EXPECT_NE(u.changed[0], id);
  EXPECT_NE(u.changed[1], id);
  ASSERT_EQ(u.dropped.size(), 1u);
  EXPECT_EQ(u.dropped[0], id);
}

TEST(AnomalyTracker, OnlyTheExaminedRegionIsUpdated) {
  AnomalyTracker tracker(0.3);
  tracker.update(kEverywhere, {at(0, 0, -1), at(10, 0, -1)}, 1);
  const std::vector<Eigen::AlignedBox3d> near_origin{
      Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2))};
  // Found nothing near the origin, and something outside it (ignored: another region's business).
  const TrackerUpdate u = tracker.update(near_origin, {at(20, 0, -1)}, 2);
  EXPECT_TRUE(u.changed.empty());
  ASSERT_EQ(u.dropped.size(), 1u);
  ASSERT_EQ(tracker.tracked().size(), 1u);
  EXPECT_NEAR(tracker.tracked()[0].anomaly.centroid_m.x(), 10.0, 1e-12);
}

}  // namespace
}  // namespace thermolio::anomaly
