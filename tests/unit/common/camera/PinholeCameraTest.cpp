// PinholeCamera against OpenCV (the reference implementation of the same distortion model) on random points
// with a strong, realistic wide-angle LWIR distortion, plus the field-of-view factory, the cuts (behind,
// outside, beyond the fold) and validation messages.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/camera/PinholeCamera.hpp"

namespace thermolio::camera {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Barrel distortion of a wide (88.5 x 73.2 deg) LWIR lens; the model stays monotone well past the image
// corners (checked below).
DistortionCoefficients lwir_distortion() { return {-0.30, 0.12, 1e-3, -5e-4, -0.02}; }

CameraIntrinsics paper_camera() {
  return intrinsics_from_field_of_view(640, 512, 88.5, 73.2, lwir_distortion());
}

cv::Mat camera_matrix(const CameraIntrinsics& in) {
  return (cv::Mat_<double>(3, 3) << in.fx_px, 0, in.cx_px, 0, in.fy_px, in.cy_px, 0, 0, 1);
}
cv::Mat distortion_vector(const CameraIntrinsics& in) {
  return (cv::Mat_<double>(1, 5) << in.k1, in.k2, in.p1, in.p2, in.k3);
}

std::string message_of(const CameraIntrinsics& in) {
  try {
    validate(in);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PinholeCamera, ProjectMatchesOpenCvProjectPoints) {
  const CameraIntrinsics in = paper_camera();
  const PinholeCamera camera(in);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), depth(0.3, 80.0);
  std::vector<cv::Point3d> points;
  while (points.size() < 2000) {
    // Directions up to ~55 deg off axis (the image corners), at depths from 0.3 to 80 m.
    const double x = 1.4 * unit(rng), y = 1.1 * unit(rng), z = depth(rng);
    if (x * x + y * y < 0.95 * camera.fold_radius_squared()) points.emplace_back(x * z, y * z, z);
  }
  std::vector<cv::Point2d> reference;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera_matrix(in), distortion_vector(in),
                    reference);
  double worst_px = 0.0;
  int inside = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto ours = camera.project_unbounded({points[i].x, points[i].y, points[i].z});
    ASSERT_TRUE(ours.has_value()) << i;
    worst_px = std::max(worst_px, std::hypot(ours->x() - reference[i].x, ours->y() - reference[i].y));
    const bool opencv_inside =
        reference[i].x >= -0.5 && reference[i].x < 639.5 && reference[i].y >= -0.5 && reference[i].y < 511.5;
    EXPECT_EQ(camera.project({points[i].x, points[i].y, points[i].z}).has_value(), opencv_inside) << i;
    inside += opencv_inside;
  }
  EXPECT_LT(worst_px, 1e-8);
  EXPECT_GT(inside, 500);  // the sample reaches into the image and beyond it
  EXPECT_LT(inside, 1900);
}

TEST(PinholeCamera, UnprojectMatchesOpenCvUndistortPoints) {
  const CameraIntrinsics in = paper_camera();
  const PinholeCamera camera(in);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-0.5, 639.5), v(-0.5, 511.5);
  std::vector<cv::Point2d> pixels;
  for (int i = 0; i < 2000; ++i) pixels.emplace_back(u(rng), v(rng));
  // The four corners: the largest distortion.
  for (double cu : {-0.5, 639.49}) {
    for (double cv_ : {-0.5, 511.49}) pixels.emplace_back(cu, cv_);
  }
  std::vector<cv::Point2d> reference;
  cv::undistortPoints(pixels, reference, camera_matrix(in), distortion_vector(in), cv::noArray(),
                      cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 2000, 1e-13));
  double worst_normalized = 0.0, worst_reprojection_px = 0.0;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const auto ray = camera.unproject({pixels[i].x, pixels[i].y});
    ASSERT_TRUE(ray.has_value()) << pixels[i];
    EXPECT_NEAR(ray->norm(), 1.0, 1e-12);
    worst_normalized = std::max(worst_normalized, std::hypot(ray->x() / ray->z() - reference[i].x,
                                                             ray->y() / ray->z() - reference[i].y));
    const auto back = camera.project_unbounded(*ray * 7.0);
    ASSERT_TRUE(back.has_value());
    worst_reprojection_px =
        std::max(worst_reprojection_px, std::hypot(back->x() - pixels[i].x, back->y() - pixels[i].y));
  }
  // 1e-8 in normalised units is ~3e-6 px; OpenCV's fixed-point iteration is the looser of the two.
  EXPECT_LT(worst_normalized, 1e-8);
  EXPECT_LT(worst_reprojection_px, 1e-6);
}

TEST(PinholeCamera, DistortionIsMonotoneOverTheWholeImage) {
  const PinholeCamera camera(paper_camera());
  // Along the diagonal to the farthest corner (and 10 % beyond), the distorted radius keeps increasing.
  const Eigen::Vector3d corner_ray = *camera.unproject({-0.5, -0.5});
  const double corner_r = std::hypot(corner_ray.x(), corner_ray.y()) / corner_ray.z();
  EXPECT_GT(camera.fold_radius_squared(), 1.1 * 1.1 * corner_r * corner_r);
  double previous = -1.0;
  for (double r = 0.0; r <= 1.1 * corner_r; r += 1e-3) {
    const double distorted = camera.distort_normalized({r / std::sqrt(2.0), r / std::sqrt(2.0)}).norm();
    EXPECT_GT(distorted, previous) << r;
    previous = distorted;
  }
}

TEST(PinholeCamera, FieldOfViewFactoryPutsTheEdgeRaysOnTheImageEdges) {
  const CameraIntrinsics plain = intrinsics_from_field_of_view(640, 512, 88.5, 73.2);
  EXPECT_NEAR(plain.fx_px, 320.0 / std::tan(44.25 * kDeg), 1e-9);
  EXPECT_NEAR(plain.fy_px, 256.0 / std::tan(36.6 * kDeg), 1e-9);
  EXPECT_DOUBLE_EQ(plain.cx_px, 319.5);
  EXPECT_DOUBLE_EQ(plain.cy_px, 255.5);

  DistortionCoefficients radial_only = lwir_distortion();
  radial_only.p1 = radial_only.p2 = 0.0;
  for (const auto& d : {DistortionCoefficients{}, radial_only}) {
    const PinholeCamera camera(intrinsics_from_field_of_view(640, 512, 88.5, 73.2, d));
    const auto angle_deg = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) / kDeg;
    };
    EXPECT_NEAR(angle_deg(*camera.unproject({-0.5, 255.5}), *camera.unproject({639.5, 255.5})), 88.5, 1e-6);
    EXPECT_NEAR(angle_deg(*camera.unproject({319.5, -0.5}), *camera.unproject({319.5, 511.5})), 73.2, 1e-6);
  }
  // The distorted lens has a longer focal length than the plain pinhole of the same field of view.
  EXPECT_GT(paper_camera().fx_px, plain.fx_px * 1.2);
}

TEST(PinholeCamera, CutsBehindOutsideAndBeyondTheFold) {
  const PinholeCamera camera(paper_camera());
  EXPECT_FALSE(camera.project({0.0, 0.0, -1.0}).has_value());
  EXPECT_FALSE(camera.project_unbounded({0.1, 0.0, 0.0}).has_value());
  EXPECT_FALSE(camera.project_unbounded({0.0, 0.0, std::nan("")}).has_value());
  // Just outside the right edge: unbounded gives the pixel, project cuts it.
  const Eigen::Vector3d right_edge = *camera.unproject({639.5, 255.5});
  const Eigen::Vector3d beyond = right_edge + Eigen::Vector3d(0.02, 0.0, 0.0);
  ASSERT_TRUE(camera.project_unbounded(beyond).has_value());
  EXPECT_GT(camera.project_unbounded(beyond)->x(), 639.5);
  EXPECT_FALSE(camera.project(beyond).has_value());
  // 80 deg off axis is beyond the fold of this polynomial: it would wrap back into the image, so refused.
  EXPECT_FALSE(camera.project_unbounded({std::tan(80 * kDeg), 0.0, 1.0}).has_value());
  EXPECT_FALSE(camera.unproject({std::nan(""), 0.0}).has_value());
  // The principal point looks straight ahead.
  EXPECT_LT((*camera.unproject({319.5, 255.5}) - Eigen::Vector3d::UnitZ()).norm(), 1e-3);
}

TEST(PinholeCamera, ValidationNamesTheField) {
  CameraIntrinsics in = paper_camera();
  EXPECT_EQ(message_of(in), "");
  auto broken = in;
  broken.fx_px = 0.0;
  EXPECT_NE(message_of(broken).find("fx_px"), std::string::npos);
  broken = in;
  broken.height_px = -2;
  EXPECT_NE(message_of(broken).find("height_px"), std::string::npos);
  broken = in;
  broken.cx_px = 900.0;
  EXPECT_NE(message_of(broken).find("cx_px"), std::string::npos);
  broken = in;
  broken.p2 = std::numeric_limits<double>::infinity();
  EXPECT_NE(message_of(broken).find("p2"), std::string::npos);
  broken = in;
  broken.k1 = -0.6;  // folds inside the image
  EXPECT_NE(message_of(broken).find("not monotone"), std::string::npos);
  EXPECT_THROW(PinholeCamera{broken}, std::invalid_argument);
  EXPECT_THROW(intrinsics_from_field_of_view(640, 512, 180.0, 73.2), std::invalid_argument);
  EXPECT_THROW(intrinsics_from_field_of_view(0, 512, 88.5, 73.2), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::camera
