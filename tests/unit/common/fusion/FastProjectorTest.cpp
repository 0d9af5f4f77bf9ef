// The fusion's inlined projection equals camera::PinholeCamera::project (and project_unbounded) to 1e-6 px,
// with and without distortion, including the refusals (behind, beyond the fold, off the image).
#include <gtest/gtest.h>

#include <random>

#include "common/fusion/FastProjector.hpp"

namespace thermolio::fusion {
namespace {

void check(const camera::PinholeCamera& camera) {
  const FastProjector fast(camera);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> lateral(-8.0, 8.0), depth(-2.0, 12.0);
  int inside = 0;
  for (int i = 0; i < 200000; ++i) {
    const Eigen::Vector3d p(lateral(rng), lateral(rng), depth(rng));
    double u = 0, v = 0;
    const auto expected = camera.project(p);
    const bool ok = fast.project(p.x(), p.y(), p.z(), u, v);
    ASSERT_EQ(ok, expected.has_value()) << p.transpose();
    if (ok) {
      ++inside;
      ASSERT_NEAR(u, expected->x(), 1e-6);
      ASSERT_NEAR(v, expected->y(), 1e-6);
    }
    const auto unbounded = camera.project_unbounded(p);
    ASSERT_EQ(fast.project_unbounded(p.x(), p.y(), p.z(), u, v), unbounded.has_value());
    if (unbounded) {
      ASSERT_NEAR(u, unbounded->x(), 1e-6);
      ASSERT_NEAR(v, unbounded->y(), 1e-6);
    }
  }
  EXPECT_GT(inside, 1000);
  double u = 0, v = 0;
  EXPECT_FALSE(fast.project(std::nan(""), 0, 1, u, v));
  EXPECT_FALSE(fast.project(0, 0, 0, u, v));
}

TEST(FastProjector, EqualsPinholeCameraWithoutDistortion) {
  check(camera::PinholeCamera(camera::intrinsics_from_field_of_view(640, 512, 32.0, 26.0)));
}

TEST(FastProjector, EqualsPinholeCameraWithDistortion) {
  auto in =
      camera::intrinsics_from_field_of_view(640, 512, 50.0, 40.0, {-0.25, 0.08, 0.0012, -0.0009, -0.01});
  in.cx_px += 3.7;
  in.cy_px -= 2.2;
  check(camera::PinholeCamera(in));
}

TEST(FastProjector, RefusesBeyondTheFold) {
  // Strong barrel distortion folds at a finite radius: points beyond it must be refused by both.
  const auto in = camera::intrinsics_from_field_of_view(640, 512, 40.0, 32.0, {-0.4, 0.0, 0, 0, 0});
  const camera::PinholeCamera camera(in);
  ASSERT_TRUE(std::isfinite(camera.fold_radius_squared()));
  const FastProjector fast(camera);
  const double r = std::sqrt(camera.fold_radius_squared()) * 1.01;
  double u = 0, v = 0;
  EXPECT_FALSE(camera.project_unbounded(Eigen::Vector3d(r, 0, 1)));
  EXPECT_FALSE(fast.project_unbounded(r, 0, 1, u, v));
  EXPECT_TRUE(fast.project_unbounded(r * 0.9, 0, 1, u, v));
}

}  // namespace
}  // namespace thermolio::fusion
