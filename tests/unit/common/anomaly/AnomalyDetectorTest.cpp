// The detector against analytic truth: a 6 m x 3 m wall (x = 0, facing -x) of 2 cm voxels at 20 degC with
// 30 mK of noise, standing on a floor at 15 degC; on the wall a cold round patch, a warm round patch (soft
// edges of 15 cm, as heat spreads in a material), a
// crack (a narrow cold line) and a sharp-edged cold rectangle (a window mirroring the sky). Each defect's
// contrast is full up to r - edge/2 and falls smoothly to 0 at r + edge/2, as the simulator draws them, so
// its half-maximum contour is the circle of radius r.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/anomaly/AnomalyDetector.hpp"

namespace thermolio::anomaly {
namespace {

constexpr double kVoxel = 0.02;

double smoothstep_weight(double distance, double half_width, double edge) {
  if (edge <= 0) return distance <= half_width ? 1.0 : 0.0;
  const double t = std::clamp((half_width + edge / 2 - distance) / edge, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

struct Scene {
  std::vector<SurfaceVoxel> voxels;
  // On the wall (y, z).
  Eigen::Vector2d cold_centre{1.0, 1.2}, warm_centre{3.0, 2.0}, crack_from{4.3, 0.6}, crack_to{4.6, 1.8};
  double cold_radius = 0.35, warm_radius = 0.3, crack_width = 0.04;
  Eigen::Vector2d window_lo{1.9, 0.4}, window_hi{2.9, 1.6};
};

Scene make_scene(bool with_window) {
  Scene s;
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 0.03f);
  for (double y = 0.01; y < 6.0; y += kVoxel) {
    for (double z = 0.01; z < 3.0; z += kVoxel) {
      const Eigen::Vector2d p(y, z);
      double t = 20.0;
      t += -1.2 * smoothstep_weight((p - s.cold_centre).norm(), s.cold_radius, 0.15);
      t += 1.0 * smoothstep_weight((p - s.warm_centre).norm(), s.warm_radius, 0.15);
      t += -0.8 * smoothstep_weight(distance_to_segment(p, s.crack_from, s.crack_to), s.crack_width / 2, 0.0);
      if (with_window && (p.array() >= s.window_lo.array()).all() && (p.array() <= s.window_hi.array()).all())
        t = 17.0;
      const float e = noise(rng);
      s.voxels.push_back({Eigen::Vector3f(0.0f, float(y), float(z)), float(t) + e, 0.02f, 3});
    }
  }
  // The floor in front of the wall (x < 0), a cooler surface meeting it at z = 0.
  for (double x = -2.99; x < -0.01; x += kVoxel)
    for (double y = 0.01; y < 6.0; y += kVoxel) {
      const float e = noise(rng);
      s.voxels.push_back({Eigen::Vector3f(float(x), float(y), 0.0f), 15.0f + e, 0.02f, 3});
    }
  return s;
}

const Anomaly* nearest(const DetectionResult& r, const Eigen::Vector3d& p) {
  const Anomaly* best = nullptr;
  for (const Anomaly& a : r.anomalies)
    if (!best || (a.centroid_m - p).norm() < (best->centroid_m - p).norm()) best = &a;
  return best;
}

TEST(AnomalyDetector, FindsMeasuresAndClassifiesThePatchesAndTheCrack) {
  const Scene s = make_scene(false);
  const DetectionResult r = AnomalyDetector(AnomalyConfig{}, kVoxel).detect(s.voxels);
  ASSERT_EQ(r.anomalies.size(), 3u) << "a cold patch, a warm patch, a crack; nothing at the wall's foot";

  const Anomaly* cold = nearest(r, {0, s.cold_centre.x(), s.cold_centre.y()});
  ASSERT_NE(cold, nullptr);
  EXPECT_EQ(cold->kind, AnomalyKind::kMoisture);
  EXPECT_LT((cold->centroid_m - Eigen::Vector3d(0, s.cold_centre.x(), s.cold_centre.y())).norm(), 0.02);
  const double cold_area = M_PI * s.cold_radius * s.cold_radius;
  EXPECT_NEAR(cold->area_m2, cold_area, 0.1 * cold_area);
  EXPECT_NEAR(cold->peak_delta_temperature_c, -1.2, 0.1);
  EXPECT_LT(cold->delta_temperature_c, -0.8);
  EXPECT_GT(cold->confidence, 0.9);

  const Anomaly* warm = nearest(r, {0, s.warm_centre.x(), s.warm_centre.y()});
  ASSERT_NE(warm, nullptr);
  EXPECT_EQ(warm->kind, AnomalyKind::kDelamination);
  EXPECT_LT((warm->centroid_m - Eigen::Vector3d(0, s.warm_centre.x(), s.warm_centre.y())).norm(), 0.02);
  const double warm_area = M_PI * s.warm_radius * s.warm_radius;
  EXPECT_NEAR(warm->area_m2, warm_area, 0.1 * warm_area);

  const Eigen::Vector2d mid = (s.crack_from + s.crack_to) / 2;
  const Anomaly* crack = nearest(r, {0, mid.x(), mid.y()});
  ASSERT_NE(crack, nullptr);
  EXPECT_EQ(crack->kind, AnomalyKind::kCrack);
  EXPECT_LT((crack->centroid_m - Eigen::Vector3d(0, mid.x(), mid.y())).norm(), 0.03);
  EXPECT_NEAR(crack->length_m, (s.crack_to - s.crack_from).norm(), 0.1);
  EXPECT_LT(crack->width_m, 0.08);

  // The floor and the wall meet at an edge: neither background nor anomaly there.
  EXPECT_GT(r.edge_voxels, 0u);
  EXPECT_NEAR(r.examined_area_m2, 6.0 * 3.0 + 6.0 * 3.0, 0.15 * 36.0);
}

TEST(AnomalyDetector, SetsASharpEdgedLargeRegionAsideAsAReflection) {
  const Scene s = make_scene(true);
  const DetectionResult r = AnomalyDetector(AnomalyConfig{}, kVoxel).detect(s.voxels);
  ASSERT_EQ(r.set_aside.size(), 1u);
  const Eigen::Vector2d window_centre = (s.window_lo + s.window_hi) / 2;
  EXPECT_LT((r.set_aside[0].centroid_m - Eigen::Vector3d(0, window_centre.x(), window_centre.y())).norm(), 0.05);
  EXPECT_NEAR(r.set_aside[0].area_m2, 1.2, 0.1);
  // The defects are still found beside it, with the window out of their backgrounds.
  EXPECT_EQ(r.anomalies.size(), 3u);
  for (const Anomaly& a : r.anomalies) EXPECT_GT((a.centroid_m.tail<2>() - window_centre).norm(), 0.6);
}

TEST(AnomalyDetector, AUniformNoisySurfaceHasNoAnomaly) {
  std::vector<SurfaceVoxel> voxels;
  std::mt19937 rng(3);
  std::normal_distribution<float> noise(0.0f, 0.05f);
  for (double y = 0.01; y < 5.0; y += kVoxel)
    for (double z = 0.01; z < 3.0; z += kVoxel) {
      const float e = noise(rng);
      voxels.push_back({Eigen::Vector3f(0.0f, float(y), float(z)), 20.0f + e, 0.05f, 2});
    }
  const DetectionResult r = AnomalyDetector(AnomalyConfig{}, kVoxel).detect(voxels);
  EXPECT_TRUE(r.anomalies.empty()) << r.anomalies.size() << " false alarms, the first at "
                                   << (r.anomalies.empty() ? Eigen::Vector3d::Zero() : r.anomalies[0].centroid_m).transpose();
  EXPECT_TRUE(r.set_aside.empty());
  EXPECT_EQ(r.examined_voxels, voxels.size());
}

TEST(AnomalyDetector, RejectsANonPositiveVoxelSize) {
  EXPECT_THROW(AnomalyDetector(AnomalyConfig{}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::anomaly
