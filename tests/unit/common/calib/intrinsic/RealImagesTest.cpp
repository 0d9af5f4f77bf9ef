// Ordinary photographs: OpenCV's own calibration sample (tests/data/checkerboard, 13 views of a 9 x 6-corner
// board, 25 mm squares, 640 x 480). Our pipeline against (a) OpenCV's documented pipeline run here on the
// same images (findChessboardCorners, cornerSubPix 11 x 11, calibrateCamera) and (b) OpenCV's published
// result (left_intrinsics.yml, fx = fy = 535.9 px with the aspect ratio fixed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/persistence.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/calib/intrinsic/ChessboardDetector.hpp"
#include "common/calib/intrinsic/IntrinsicCalibrator.hpp"
#include "common/calib/intrinsic/OpenCvCameraModel.hpp"
#include "tests/unit/support/SourceDir.hpp"

namespace thermolio::calib {
namespace {

std::filesystem::path checkerboard_data() { return thermolio::test::source_path("tests/data/checkerboard"); }

std::vector<std::filesystem::path> sample_images() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(checkerboard_data() / "opencv-left"))
    files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(RealImages, MatchesOpenCvOnItsSamplePhotographs) {
  const auto files = sample_images();
  ASSERT_EQ(files.size(), 13u);
  const ChessboardGeometry geometry{9, 6, 0.025};
  std::vector<CalibrationView> views;
  std::vector<std::vector<cv::Point2f>> reference_corners;
  cv::Size size;
  for (const auto& file : files) {
    const cv::Mat image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(image.empty()) << file;
    size = image.size();
    const ChessboardDetection d = detect_chessboard(image, geometry);
    EXPECT_TRUE(d.found) << file.filename();
    if (d.found) views.push_back({file.filename().string(), d.corners});
    // OpenCV's sample pipeline (samples/cpp/calibration.cpp) on the grey image.
    cv::Mat grey = image;
    if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    std::vector<cv::Point2f> corners;
    if (cv::findChessboardCorners(grey, geometry.pattern_size(), corners,
                                  cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      cv::cornerSubPix(grey, corners, {11, 11}, {-1, -1},
                       cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.0001));
      reference_corners.push_back(corners);
    }
  }
  ASSERT_EQ(size, cv::Size(640, 480));
  const IntrinsicCalibrationResult r = calibrate_intrinsics(views, geometry, size);
  ASSERT_TRUE(r.accepted) << r.verdict;

  std::vector<std::vector<cv::Point3f>> object(reference_corners.size(), geometry.object_points());
  cv::Mat K, D;
  std::vector<cv::Mat> rvecs, tvecs;
  const double reference_rms = cv::calibrateCamera(object, reference_corners, size, K, D, rvecs, tvecs);
  const camera::CameraIntrinsics reference = intrinsics_from_opencv(K, D, size);

  cv::FileStorage published((checkerboard_data() / "left_intrinsics.yml").string(), cv::FileStorage::READ);
  ASSERT_TRUE(published.isOpened());
  cv::Mat published_K;
  published["camera_matrix"] >> published_K;
  const double published_f = published_K.at<double>(0, 0);

  const camera::CameraIntrinsics& e = r.intrinsics;
  // Our model must explain OpenCV's own corners as well as OpenCV's model does: each reference view's pose
  // re-fitted (solvePnP) under our intrinsics, then the reprojection RMS over all reference corners. (The
  // pixel-wise model difference is no fair test here: a principal point 1.5 px off trades against the
  // views' rotations, and beyond the corners both models extrapolate.)
  double sum = 0;
  std::size_t count = 0;
  for (const auto& corners : reference_corners) {
    cv::Mat rvec, tvec;
    ASSERT_TRUE(cv::solvePnP(object[0], corners, camera_matrix(e), distortion_vector(e), rvec, tvec));
    std::vector<cv::Point2f> projected;
    cv::projectPoints(object[0], rvec, tvec, camera_matrix(e), distortion_vector(e), projected);
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const cv::Point2f d = projected[i] - corners[i];
      sum += d.dot(d);
      ++count;
    }
  }
  const double ours_on_reference_rms = std::sqrt(sum / static_cast<double>(count));
  std::printf("ours: %d views, RMS %.4f px, fx %.2f fy %.2f cx %.2f cy %.2f k1 %.4f k2 %.4f k3 %.4f\n",
              r.used_views, r.rms_px, e.fx_px, e.fy_px, e.cx_px, e.cy_px, e.k1, e.k2, e.k3);
  std::printf("OpenCV here: %zu views, RMS %.4f px, fx %.2f fy %.2f cx %.2f cy %.2f; published f %.2f\n",
              reference_corners.size(), reference_rms, reference.fx_px, reference.fy_px, reference.cx_px,
              reference.cy_px, published_f);
  std::printf("our model on OpenCV's corners (poses re-fitted): RMS %.4f px (OpenCV's own model: %.4f px)\n",
              ours_on_reference_rms, reference_rms);
  EXPECT_GE(r.used_views, 12);
  EXPECT_LT(r.rms_px, 0.5);
  EXPECT_NEAR(e.fx_px, reference.fx_px, 0.01 * reference.fx_px);
  EXPECT_NEAR(e.fy_px, reference.fy_px, 0.01 * reference.fy_px);
  EXPECT_NEAR(e.cx_px, reference.cx_px, 3.0);
  EXPECT_NEAR(e.cy_px, reference.cy_px, 3.0);
  EXPECT_NEAR(e.fx_px, published_f, 0.015 * published_f);
  EXPECT_NEAR(e.fy_px, published_f, 0.015 * published_f);
  EXPECT_NEAR(e.cx_px, published_K.at<double>(0, 2), 4.0);
  EXPECT_NEAR(e.cy_px, published_K.at<double>(1, 2), 4.0);
  EXPECT_LT(ours_on_reference_rms, 1.1 * reference_rms + 0.02);
}

}  // namespace
}  // namespace thermolio::calib
