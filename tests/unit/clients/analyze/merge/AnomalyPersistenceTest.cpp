#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "clients/analyze/merge/AnomalyPersistence.hpp"

namespace thermolio::analyze::merge {
namespace {

anomaly::Anomaly anomaly_at(const Eigen::Vector3d& c, double dt, double confidence) {
  anomaly::Anomaly a;
  a.centroid_m = c;
  a.min_m = c - Eigen::Vector3d::Constant(0.1);
  a.max_m = c + Eigen::Vector3d::Constant(0.1);
  a.delta_temperature_c = dt;
  a.confidence = confidence;
  return a;
}

// A merged anomaly of 9 voxels on a wall at x = 5 around (5, 1, 1) (cold); the views' masks given per test.
struct Scene {
  std::vector<fusion::VoxelRecord> voxels;
  anomaly::Anomaly merged = anomaly_at({5, 1, 1}, -1.5, 0.6);
  Scene() {
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j) {
        fusion::VoxelRecord v;
        v.position_m = {5.0f, 1.0f + 0.05f * i, 1.0f + 0.05f * j};
        merged.voxel_indices.push_back(static_cast<uint32_t>(voxels.size()));
        voxels.push_back(v);
      }
  }
};

TEST(AnomalyPersistence, TwoIndependentDetectionsRaiseTheConfidence) {
  const Scene s;
  const std::vector<uint32_t> both(s.voxels.size(), 3u);
  // Session 0 in the reference frame; session 1's frame turned 90 deg about z and shifted: its own centroid
  // is given in its frame.
  std::vector<SessionDetections> sessions(2);
  sessions[0].anomalies = {anomaly_at({5.02, 1.05, 0.98}, -1.2, 0.5), anomaly_at({5, 3, 1}, -1.0, 0.9)};
  sessions[1].reference_from_session =
      Eigen::Translation3d(1, 2, 0) * Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ());
  sessions[1].anomalies = {
      anomaly_at(sessions[1].reference_from_session.inverse() * Eigen::Vector3d(5.0, 0.9, 1.0), -1.4, 0.7)};
  const auto p = assess_persistence(std::span(&s.merged, 1), s.voxels, both, sessions, MergeConfig{});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].views, 2);
  EXPECT_EQ(p[0].observed_by, 2);
  EXPECT_EQ(p[0].match[0], 0);  // not the one 2 m away
  EXPECT_EQ(p[0].match[1], 0);
  EXPECT_NEAR(p[0].confidence, 1 - (1 - 0.5) * (1 - 0.7), 1e-12);
  EXPECT_NEAR(p[0].best_single_confidence, 0.7, 1e-12);
  EXPECT_GT(p[0].confidence, p[0].best_single_confidence);
}

TEST(AnomalyPersistence, OneViewKeepsItsConfidenceAndTheSignMustAgree) {
  const Scene s;
  std::vector<uint32_t> masks(s.voxels.size(), 1u);
  masks[0] = masks[1] = masks[2] = masks[3] = masks[4] = 3u;  // session 1 saw 5 of 9 voxels: observed
  std::vector<SessionDetections> sessions(2);
  sessions[0].anomalies = {anomaly_at({5, 1, 1}, -1.2, 0.5)};
  sessions[1].anomalies = {anomaly_at({5, 1, 1}, +1.2, 0.9)};  // warm: another thing
  const auto p = assess_persistence(std::span(&s.merged, 1), s.voxels, masks, sessions, MergeConfig{});
  EXPECT_EQ(p[0].views, 1);
  EXPECT_EQ(p[0].detected_mask, 1u);
  EXPECT_EQ(p[0].observed_by, 2);  // session 1 saw it and did not detect it: reported, not folded in
  EXPECT_NEAR(p[0].confidence, 0.5, 1e-12);
}

TEST(AnomalyPersistence, NoSingleViewLeavesTheMergedConfidence) {
  const Scene s;
  const std::vector<uint32_t> masks(s.voxels.size(), 1u);
  std::vector<SessionDetections> sessions(1);
  sessions[0].anomalies = {
      anomaly_at({5, 1.5, 1}, -1.2, 0.5)};  // 0.45 m from the nearest voxel: beyond 0.3 m
  const auto p = assess_persistence(std::span(&s.merged, 1), s.voxels, masks, sessions, MergeConfig{});
  EXPECT_EQ(p[0].views, 0);
  EXPECT_EQ(p[0].match[0], -1);
  EXPECT_NEAR(p[0].confidence, 0.6, 1e-12);
}

}  // namespace
}  // namespace thermolio::analyze::merge
