// Surface normals of known geometry: noisy planes in several orientations (normal within 2 deg, oriented
// towards the viewpoint), and no normal where there is no plane (a corner, a line, too few points, NaN).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "common/fusion/SurfaceNormals.hpp"
#include "common/util/Angles.hpp"

namespace thermolio::fusion {
namespace {

using util::kRadPerDeg;

// Points on the plane through `origin` spanned by a, b (unit), within [0, extent]^2, with normal noise.
void add_plane(std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& origin, const Eigen::Vector3d& a,
               const Eigen::Vector3d& b, double extent, int count, double noise_m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> s(0.0, extent);
  std::normal_distribution<double> e(0.0, noise_m);
  const Eigen::Vector3d n = a.cross(b).normalized();
  for (int i = 0; i < count; ++i) {
    // One draw a statement: the order of operands' evaluation differs between compilers (GCC, Clang).
    const double u = s(rng);
    const double v = s(rng);
    const double w = e(rng);
    points.push_back((origin + u * a + v * b + w * n).cast<float>());
  }
}

TEST(SurfaceNormals, NoisyPlanesGiveTheirNormalTowardsTheViewpoint) {
  std::mt19937_64 rng(11);
  for (const Eigen::Vector3d& axis :
       {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.3, -0.5, 0.8).normalized()}) {
    const Eigen::Vector3d a = axis.unitOrthogonal(), b = axis.cross(a);
    std::vector<Eigen::Vector3f> points;
    // 4 m x 4 m far from the origin (float coordinates ~1 km: the accumulators must stay well conditioned).
    const Eigen::Vector3d origin(1000.3, -700.1, 40.2);
    add_plane(points, origin, a, b, 4.0, 20000, 0.01, rng);
    const Eigen::Vector3f viewpoint =
        (origin + 2.0 * a + 2.0 * b - 5.0 * a.cross(b).normalized()).cast<float>();
    std::vector<Eigen::Vector3f> normals;
    estimate_normals(points, 0.25, viewpoint, normals);
    ASSERT_EQ(normals.size(), points.size());
    const Eigen::Vector3f expected = -a.cross(b).normalized().cast<float>();  // towards the viewpoint
    // Per-voxel fit of ~80 points with 1 cm noise over a 7 cm spread: ~1 deg standard error; voxels the plane
    // only clips hold fewer points and err more.
    std::vector<double> error_deg;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (normals[i].isZero()) continue;
      ASSERT_NEAR(normals[i].norm(), 1.0f, 1e-5f);
      error_deg.push_back(std::acos(std::min(1.0, double(normals[i].dot(expected)))) / kRadPerDeg);
    }
    const std::size_t with_normal = error_deg.size();
    std::sort(error_deg.begin(), error_deg.end());
    EXPECT_LT(error_deg[with_normal / 2], 1.5);
    EXPECT_LT(error_deg[with_normal * 90 / 100], 4.0);
    // A few voxels the plane only clips fit a handful of points and err by tens of degrees (the tilted plane's
    // worst is 27 deg); a normal flipped away from the viewpoint would err by more than 90.
    EXPECT_LT(error_deg[with_normal * 99 / 100], 15.0);
    EXPECT_LT(error_deg.back(), 90.0);  // oriented towards the viewpoint, never flipped
    // Voxels cut by the plane at a corner hold few points; most points get a normal.
    EXPECT_GT(with_normal, 0.9 * static_cast<double>(points.size()));
  }
}

TEST(SurfaceNormals, NoPlaneNoNormal) {
  std::mt19937_64 rng(12);
  // A corner of two perpendicular planes filling one voxel half and half.
  std::vector<Eigen::Vector3f> corner;
  add_plane(corner, {0.0, 0.0, 0.0}, {1, 0, 0}, {0, 0, 1}, 0.24, 200, 0.0, rng);  // y = 0
  add_plane(corner, {0.0, 0.0, 0.0}, {0, 1, 0}, {0, 0, 1}, 0.24, 200, 0.0, rng);  // x = 0
  for (auto& p : corner) p += Eigen::Vector3f(0.005f, 0.005f, 0.005f);            // inside voxel (0, 0, 0)
  std::vector<Eigen::Vector3f> normals;
  estimate_normals(corner, 0.25, Eigen::Vector3f(2, 2, 2), normals);
  for (const auto& n : normals) EXPECT_TRUE(n.isZero());
  // A line.
  std::vector<Eigen::Vector3f> line;
  for (int i = 0; i < 50; ++i) line.emplace_back(0.01f + 0.004f * i, 0.1f, 0.1f);
  estimate_normals(line, 0.25, Eigen::Vector3f(2, 2, 2), normals);
  for (const auto& n : normals) EXPECT_TRUE(n.isZero());
  // Too few points (4 < min_points 5) on a perfect plane.
  std::vector<Eigen::Vector3f> few{
      {0.01f, 0.01f, 0.1f}, {0.2f, 0.01f, 0.1f}, {0.01f, 0.2f, 0.1f}, {0.2f, 0.2f, 0.1f}};
  estimate_normals(few, 0.25, Eigen::Vector3f(0, 0, 5), normals);
  for (const auto& n : normals) EXPECT_TRUE(n.isZero());
  few.emplace_back(0.1f, 0.1f, 0.1f);
  estimate_normals(few, 0.25, Eigen::Vector3f(0, 0, 5), normals);
  for (const auto& n : normals) EXPECT_NEAR(n.z(), 1.0f, 1e-6f);
  // Non-finite points: zero, and they do not disturb the others.
  few.emplace_back(std::nanf(""), 0.1f, 0.1f);
  estimate_normals(few, 0.25, Eigen::Vector3f(0, 0, -5), normals);
  ASSERT_EQ(normals.size(), 6u);
  EXPECT_TRUE(normals[5].isZero());
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(normals[static_cast<std::size_t>(i)].z(), -1.0f, 1e-6f);
  // Empty input.
  estimate_normals({}, 0.25, Eigen::Vector3f::Zero(), normals);
  EXPECT_TRUE(normals.empty());
}

TEST(SurfaceNormals, RejectsBadVoxelSize) {
  std::vector<Eigen::Vector3f> normals;
  EXPECT_THROW(estimate_normals({}, 0.0, Eigen::Vector3f::Zero(), normals), std::invalid_argument);
  EXPECT_THROW(estimate_normals({}, std::nan(""), Eigen::Vector3f::Zero(), normals), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::fusion
