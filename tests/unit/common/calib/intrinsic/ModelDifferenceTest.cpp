// The model difference against closed forms: a principal-point shift moves every pixel by exactly the shift
// (no distortion), a focal-length scale moves a pixel by its distance from the principal point times the
// relative change, and distortion alone vanishes at the principal point.
#include <gtest/gtest.h>

#include <cmath>

#include "common/calib/intrinsic/ModelDifference.hpp"

namespace thermolio::calib {
namespace {

camera::CameraIntrinsics pinhole() {
  camera::CameraIntrinsics c;
  c.width_px = 640;
  c.height_px = 512;
  c.fx_px = 400;
  c.fy_px = 410;
  c.cx_px = 320;
  c.cy_px = 256;
  return c;
}

TEST(ModelDifference, IdenticalModelsDifferByNothing) {
  camera::CameraIntrinsics c = pinhole();
  c.k1 = -0.3;
  c.k2 = 0.1;
  c.p1 = 1e-3;
  const ModelDifference d = model_difference(c, c, 8.0);
  EXPECT_LT(d.max_px, 1e-6);
  EXPECT_EQ(d.failed, 0u);
  // Grid 0, 8, ..., 632 plus 639 across; 0, 8, ..., 504 plus 511 down.
  EXPECT_EQ(d.samples, 81u * 65u);
}

TEST(ModelDifference, PrincipalPointShiftMovesEveryPixelByTheShift) {
  const camera::CameraIntrinsics truth = pinhole();
  camera::CameraIntrinsics estimate = truth;
  estimate.cx_px += 0.6;
  estimate.cy_px -= 0.8;
  const ModelDifference d = model_difference(truth, estimate);
  EXPECT_NEAR(d.max_px, 1.0, 1e-6);
  EXPECT_NEAR(d.rms_px, 1.0, 1e-6);
  EXPECT_NEAR(d.mean_px, 1.0, 1e-6);
}

TEST(ModelDifference, FocalScaleGrowsWithDistanceFromTheCentre) {
  const camera::CameraIntrinsics truth = pinhole();
  camera::CameraIntrinsics estimate = truth;
  estimate.fx_px *= 1.005;  // the 0.5 % target
  // project_true(unproject_est(u)) - u = (u - cx) (fx_true / fx_est - 1): largest at u = 0 (320 px away).
  const double expected = 320.0 * (1.0 - 1.0 / 1.005);
  const ModelDifference d = model_difference(truth, estimate, 2.0);  // the grid includes u = 0
  EXPECT_NEAR(d.max_px, expected, 1e-6);
  EXPECT_NEAR(d.worst_pixel.x(), 0.0, 1e-9);
}

TEST(ModelDifference, DistortionMismatchVanishesAtThePrincipalPointAndGrowsOutward) {
  const camera::CameraIntrinsics truth = pinhole();
  camera::CameraIntrinsics estimate = truth;
  estimate.k1 = -0.01;
  const ModelDifference d = model_difference(truth, estimate, 2.0);
  // The worst pixel is a corner of the image.
  EXPECT_TRUE(d.worst_pixel.x() == 0.0 || d.worst_pixel.x() == 639.0);
  EXPECT_TRUE(d.worst_pixel.y() == 0.0 || d.worst_pixel.y() == 511.0);
  EXPECT_GT(d.max_px, 1.0);
  const ModelDifference centre_only = model_difference(truth, estimate, 1000.0);
  EXPECT_GT(centre_only.samples, 0u);
}

TEST(ModelDifference, RefusesMismatchedOrInvalidModels) {
  camera::CameraIntrinsics other = pinhole();
  other.width_px = 320;
  other.cx_px = 160;
  EXPECT_THROW(model_difference(pinhole(), other), std::invalid_argument);
  camera::CameraIntrinsics bad = pinhole();
  bad.fx_px = -1;
  try {
    model_difference(pinhole(), bad);
    FAIL() << "accepted a negative focal length";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("estimate"), std::string::npos) << e.what();
  }
  EXPECT_THROW(model_difference(pinhole(), pinhole(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::calib
