// The intrinsic calibration on the simulator's heated checkerboard against the simulator's TRUE camera
// (sim::simulated_thermal_camera_intrinsics, the lens the board was rendered through): the targets of
// issue 6 (fx, fy within 0.5 %, model difference <= 0.3 px over the whole image), the detector's corners
// against the true corner pixels, our calibration against OpenCV's own calibrateCamera on the same corners,
// rejection of a corrupted view and refusal of too few views.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <random>

#include "common/calib/intrinsic/ChessboardDetector.hpp"
#include "common/calib/intrinsic/CoverageMap.hpp"
#include "common/calib/intrinsic/IntrinsicCalibrator.hpp"
#include "common/calib/intrinsic/ModelDifference.hpp"
#include "common/calib/intrinsic/OpenCvCameraModel.hpp"
#include "sim/calib/checkerboard/CheckerboardPoses.hpp"
#include "sim/calib/checkerboard/HeatedCheckerboard.hpp"
#include "sim/thermal/PixelRays.hpp"

namespace thermolio::calib {
namespace {

constexpr int kViews = 36;  // four rounds of the nine image anchors

struct SimulatedSet {
  camera::CameraIntrinsics truth;
  ChessboardGeometry geometry;
  cv::Size size;
  std::vector<CalibrationView> views;
  std::vector<double> corner_error_rms_px;
  int frames = 0;
  cv::Mat first_frame;
  bool first_inverted = false;
};

// Rendering and detection once for all tests of this file (they are the slow part).
const SimulatedSet& simulated_set() {
  static const SimulatedSet set = [] {
    SimulatedSet s;
    s.truth = sim::simulated_thermal_camera_intrinsics();
    s.size = cv::Size(s.truth.width_px, s.truth.height_px);
    sim::HeatedCheckerboardConfig board;  // 9 x 7 squares of 6 cm: 8 x 6 inner corners
    s.geometry = ChessboardGeometry{board.squares_cols - 1, board.squares_rows - 1, board.square_m};
    sim::ThermalImagerConfig imager;  // NETD 35 mK
    imager.seed = 7;
    sim::HeatedCheckerboardRenderer renderer(board, s.truth, imager);
    const auto poses = sim::random_checkerboard_poses(renderer, kViews, 7);
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const sim::CheckerboardFrame frame = renderer.render(poses[k], 1.0 + static_cast<double>(k));
      const cv::Mat image(frame.height_px, frame.width_px, CV_16UC1, const_cast<std::uint16_t*>(frame.dn.data()));
      ++s.frames;
      if (k == 0) s.first_frame = image.clone();
      const ChessboardDetection d = detect_chessboard(image, s.geometry);
      if (!d.found) continue;
      if (k == 0) s.first_inverted = d.inverted;
      // Against the true corner pixels, in whichever of the two orderings the detector chose.
      double best = 1e9;
      for (bool reversed : {false, true}) {
        double sum = 0;
        for (std::size_t i = 0; i < d.corners.size(); ++i) {
          const auto& t = frame.true_corners_px[reversed ? d.corners.size() - 1 - i : i];
          if (!t) return s;  // a true corner outside the image: the pose generator is broken; tests fail below
          sum += std::pow(d.corners[i].x - t->x(), 2) + std::pow(d.corners[i].y - t->y(), 2);
        }
        best = std::min(best, std::sqrt(sum / static_cast<double>(d.corners.size())));
      }
      s.corner_error_rms_px.push_back(best);
      s.views.push_back({"sim-" + std::to_string(k), d.corners});
    }
    return s;
  }();
  return set;
}

TEST(SimulatedIntrinsics, EveryViewIsDetectedWithSubpixelCorners) {
  const SimulatedSet& s = simulated_set();
  EXPECT_EQ(s.frames, kViews);
  // The pose generator keeps boards an operator would record; a few very oblique far ones may still be lost.
  ASSERT_GE(s.views.size(), static_cast<std::size_t>(kViews * 9 / 10));
  double worst = 0;
  for (double e : s.corner_error_rms_px) worst = std::max(worst, e);
  std::printf("corner detection error vs truth: worst view RMS %.4f px\n", worst);
  EXPECT_LT(worst, 0.15);
}

TEST(SimulatedIntrinsics, ViewsCoverTheImage) {
  const SimulatedSet& s = simulated_set();
  std::vector<CoverageView> views;
  for (const CalibrationView& v : s.views) views.push_back({v.corners, false});
  const Coverage coverage = image_coverage(views, s.geometry, s.size);
  std::printf("coverage: area %.3f, cells %.3f, max overlap %d\n", coverage.area_fraction, coverage.cell_fraction,
              coverage.max_overlap);
  // The outlines of the inner corners cannot reach the image border (a square and the frame lie outside
  // them), so the area stays well below 1; nearly every cell of the 10 x 8 grid holds corners.
  EXPECT_GT(coverage.area_fraction, 0.5);
  EXPECT_GT(coverage.cell_fraction, 0.9);
  EXPECT_EQ(coverage.image.size(), s.size);
}

TEST(SimulatedIntrinsics, MeetsTheTargetsAgainstTheTrueCamera) {
  const SimulatedSet& s = simulated_set();
  const IntrinsicCalibrationResult r = calibrate_intrinsics(s.views, s.geometry, s.size);
  ASSERT_TRUE(r.accepted) << r.verdict;
  const camera::CameraIntrinsics& e = r.intrinsics;
  const double fx_error = 100.0 * (e.fx_px - s.truth.fx_px) / s.truth.fx_px;
  const double fy_error = 100.0 * (e.fy_px - s.truth.fy_px) / s.truth.fy_px;
  const ModelDifference d = model_difference(s.truth, e, 2.0);
  std::printf("sim %d views: RMS %.4f px, fx %+.4f %%, fy %+.4f %%, cx %+.3f px, cy %+.3f px, "
              "model difference max %.4f px (at %.0f, %.0f), RMS %.4f px\n",
              r.used_views, r.rms_px, fx_error, fy_error, e.cx_px - s.truth.cx_px, e.cy_px - s.truth.cy_px, d.max_px,
              d.worst_pixel.x(), d.worst_pixel.y(), d.rms_px);
  EXPECT_LT(std::abs(fx_error), 0.5);
  EXPECT_LT(std::abs(fy_error), 0.5);
  EXPECT_EQ(d.failed, 0u);
  EXPECT_LE(d.max_px, 0.3);
  EXPECT_LT(r.rms_px, 0.2);
  EXPECT_EQ(r.rejected_views, 0);
}

TEST(SimulatedIntrinsics, EqualsOpenCvsOwnCalibrationOnTheSameCorners) {
  const SimulatedSet& s = simulated_set();
  std::vector<std::vector<cv::Point3f>> object(s.views.size(), s.geometry.object_points());
  std::vector<std::vector<cv::Point2f>> image;
  for (const CalibrationView& v : s.views) image.push_back(v.corners);
  cv::Mat K, D;
  std::vector<cv::Mat> rvecs, tvecs;
  const double rms = cv::calibrateCamera(object, image, s.size, K, D, rvecs, tvecs);
  const IntrinsicCalibrationResult r = calibrate_intrinsics(s.views, s.geometry, s.size);
  ASSERT_TRUE(r.accepted) << r.verdict;
  const camera::CameraIntrinsics reference = intrinsics_from_opencv(K, D, s.size);
  EXPECT_NEAR(r.rms_px, rms, 1e-3);
  // OpenCV's default termination (30 iterations) against ours (200): the same minimum within a hair.
  EXPECT_NEAR(r.intrinsics.fx_px, reference.fx_px, 1e-3 * reference.fx_px);
  EXPECT_NEAR(r.intrinsics.fy_px, reference.fy_px, 1e-3 * reference.fy_px);
  EXPECT_LT(model_difference(reference, r.intrinsics, 4.0).max_px, 0.05);
}

TEST(SimulatedIntrinsics, RejectsACorruptedViewAndStillMeetsTheTargets) {
  const SimulatedSet& s = simulated_set();
  std::vector<CalibrationView> views = s.views;
  CalibrationView bad = views[3];
  bad.name = "corrupted";
  std::mt19937 random(3);
  std::uniform_real_distribution<float> offset(-4.0f, 4.0f);
  for (cv::Point2f& p : bad.corners) p += cv::Point2f(offset(random), offset(random));
  views.insert(views.begin() + 5, bad);
  const IntrinsicCalibrationResult r = calibrate_intrinsics(views, s.geometry, s.size);
  ASSERT_TRUE(r.accepted) << r.verdict;
  ASSERT_EQ(r.views.size(), views.size());
  EXPECT_TRUE(r.views[5].rejected);
  EXPECT_FALSE(r.views[5].rejection_reason.empty());
  EXPECT_EQ(r.rejected_views, 1);
  EXPECT_LE(model_difference(s.truth, r.intrinsics, 4.0).max_px, 0.3);
}

TEST(SimulatedIntrinsics, RefusesTooFewViews) {
  const SimulatedSet& s = simulated_set();
  const std::vector<CalibrationView> few(s.views.begin(), s.views.begin() + 3);
  const IntrinsicCalibrationResult r = calibrate_intrinsics(few, s.geometry, s.size);
  EXPECT_FALSE(r.accepted);
  EXPECT_NE(r.verdict.find("views"), std::string::npos) << r.verdict;
}

TEST(SimulatedIntrinsics, RefusesAViewOfTheWrongBoard) {
  const SimulatedSet& s = simulated_set();
  std::vector<CalibrationView> views = s.views;
  views[2].corners.pop_back();
  views[2].name = "short";
  try {
    calibrate_intrinsics(views, s.geometry, s.size);
    FAIL() << "accepted a view with a corner missing";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("short"), std::string::npos) << e.what();
  }
}

TEST(SimulatedIntrinsics, FindsTheBoardInEitherPolarity) {
  const SimulatedSet& s = simulated_set();
  cv::Mat inverted;
  cv::subtract(cv::Scalar(65535), s.first_frame, inverted);
  const ChessboardDetection plain = detect_chessboard(s.first_frame, s.geometry);
  const ChessboardDetection flipped = detect_chessboard(inverted, s.geometry);
  ASSERT_TRUE(plain.found);
  ASSERT_TRUE(flipped.found);
  // The same corners (in either ordering: the 8 x 6 grid reads the same from both ends).
  double forward = 0, backward = 0;
  const std::size_t n = plain.corners.size();
  for (std::size_t i = 0; i < n; ++i) {
    forward = std::max(forward, static_cast<double>(cv::norm(plain.corners[i] - flipped.corners[i])));
    backward = std::max(backward, static_cast<double>(cv::norm(plain.corners[i] - flipped.corners[n - 1 - i])));
  }
  EXPECT_LT(std::min(forward, backward), 0.05);
}

TEST(SimulatedIntrinsics, EmptyFrameHasNoBoard) {
  const SimulatedSet& s = simulated_set();
  cv::Mat flat(s.size, CV_16UC1, cv::Scalar(7000));
  cv::randn(flat, cv::Scalar(7000), cv::Scalar(4));
  EXPECT_FALSE(detect_chessboard(flat, s.geometry).found);
}

}  // namespace
}  // namespace thermolio::calib
