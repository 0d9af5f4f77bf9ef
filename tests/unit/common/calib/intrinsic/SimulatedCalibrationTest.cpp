// The intrinsic calibration on the simulator's heated checkerboard against the simulator's TRUE camera
// (sim::simulated_thermal_camera_intrinsics, the lens the board was rendered through): the targets of
// issue 6 (fx, fy within 0.5 %, model difference <= 0.3 px over the whole image), the detector's corners
// against the true corner pixels, our calibration against OpenCV's own calibrateCamera on the same corners,
// rejection of a corrupted view and refusal of too few views.
#include <gtest/gtest.h>

#include <algorithm>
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
      const cv::Mat image(frame.height_px, frame.width_px, CV_16UC1,
                          const_cast<std::uint16_t*>(frame.dn.data()));
      ++s.frames;
      const ChessboardDetection d = detect_chessboard(image, s.geometry);
      if (!d.found) continue;
      // Against the true corner pixels, in whichever of the two orderings the detector chose.
      double best = 1e9;
      for (bool reversed : {false, true}) {
        double sum = 0;
        for (std::size_t i = 0; i < d.corners.size(); ++i) {
          const auto& t = frame.true_corners_px[reversed ? d.corners.size() - 1 - i : i];
          if (!t)
            return s;  // a true corner outside the image: the pose generator is broken; tests fail below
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

// One test for everything that needs the whole simulated set: ctest runs every test in its own process, so
// the rendering and detection (the slow part) happen once.
TEST(SimulatedIntrinsics, FullSetMeetsTheTargetsAndMatchesOpenCv) {
  const SimulatedSet& s = simulated_set();
  {
    SCOPED_TRACE("detection against the true corner pixels");
    EXPECT_EQ(s.frames, kViews);
    // The pose generator keeps boards an operator would record; a few very oblique far ones may be lost.
    ASSERT_GE(s.views.size(), static_cast<std::size_t>(kViews * 9 / 10));
    std::vector<double> sorted = s.corner_error_rms_px;
    std::sort(sorted.begin(), sorted.end());
    std::printf("corner detection error vs truth: median view RMS %.4f px, worst %.4f px\n",
                sorted[sorted.size() / 2], sorted.back());
    EXPECT_LT(sorted[sorted.size() / 2], 0.06);
  }
  {
    SCOPED_TRACE("coverage");
    std::vector<CoverageView> views;
    for (const CalibrationView& v : s.views) views.push_back({v.corners, false});
    const Coverage coverage = image_coverage(views, s.geometry, s.size);
    std::printf("coverage: area %.3f, cells %.3f, max overlap %d\n", coverage.area_fraction,
                coverage.cell_fraction, coverage.max_overlap);
    // The outlines of the inner corners cannot reach the image border (a square and the frame lie outside
    // them), so the area stays well below 1; nearly every cell of the 10 x 8 grid holds corners.
    EXPECT_GT(coverage.area_fraction, 0.5);
    EXPECT_GT(coverage.cell_fraction, 0.9);
    EXPECT_EQ(coverage.image.size(), s.size);
  }
  const IntrinsicCalibrationResult r = calibrate_intrinsics(s.views, s.geometry, s.size);
  {
    SCOPED_TRACE("targets against the true camera");
    ASSERT_TRUE(r.accepted) << r.verdict;
    const camera::CameraIntrinsics& e = r.intrinsics;
    const double fx_error = 100.0 * (e.fx_px - s.truth.fx_px) / s.truth.fx_px;
    const double fy_error = 100.0 * (e.fy_px - s.truth.fy_px) / s.truth.fy_px;
    const ModelDifference d = model_difference(s.truth, e, 2.0);
    std::printf(
        "sim %d views (%d rejected): RMS %.4f px, fx %+.4f %%, fy %+.4f %%, cx %+.3f px, cy %+.3f px, "
        "model difference max %.4f px (at %.0f, %.0f), RMS %.4f px\n",
        r.used_views, r.rejected_views, r.rms_px, fx_error, fy_error, e.cx_px - s.truth.cx_px,
        e.cy_px - s.truth.cy_px, d.max_px, d.worst_pixel.x(), d.worst_pixel.y(), d.rms_px);
    EXPECT_LT(std::abs(fx_error), 0.5);
    EXPECT_LT(std::abs(fy_error), 0.5);
    EXPECT_EQ(d.failed, 0u);
    EXPECT_LE(d.max_px, 0.3);
    EXPECT_LT(r.rms_px, 0.2);
  }
  {
    SCOPED_TRACE("OpenCV's own calibrateCamera on the same corners");
    std::vector<std::vector<cv::Point3f>> object(s.views.size(), s.geometry.object_points());
    std::vector<std::vector<cv::Point2f>> image;
    std::vector<CalibrationView> used;
    for (std::size_t i = 0; i < s.views.size(); ++i) {
      if (r.views[i].rejected) continue;
      image.push_back(s.views[i].corners);
      used.push_back(s.views[i]);
    }
    object.resize(image.size());
    cv::Mat K, D;
    std::vector<cv::Mat> rvecs, tvecs;
    const double rms = cv::calibrateCamera(object, image, s.size, K, D, rvecs, tvecs);
    const camera::CameraIntrinsics reference = intrinsics_from_opencv(K, D, s.size);
    EXPECT_NEAR(r.rms_px, rms, 1e-3);
    // OpenCV's default termination (30 iterations) against ours (200): the same minimum within a hair.
    EXPECT_NEAR(r.intrinsics.fx_px, reference.fx_px, 1e-3 * reference.fx_px);
    EXPECT_NEAR(r.intrinsics.fy_px, reference.fy_px, 1e-3 * reference.fy_px);
    EXPECT_LT(model_difference(reference, r.intrinsics, 4.0).max_px, 0.05);
  }
  {
    SCOPED_TRACE("a corrupted view is rejected and the rest still meets the targets");
    std::vector<CalibrationView> views = s.views;
    CalibrationView bad = views[3];
    bad.name = "corrupted";
    std::mt19937 random(3);
    std::uniform_real_distribution<float> offset(-4.0f, 4.0f);
    for (cv::Point2f& p : bad.corners) p += cv::Point2f(offset(random), offset(random));
    views.insert(views.begin() + 5, bad);
    const IntrinsicCalibrationResult with_bad = calibrate_intrinsics(views, s.geometry, s.size);
    ASSERT_TRUE(with_bad.accepted) << with_bad.verdict;
    ASSERT_EQ(with_bad.views.size(), views.size());
    EXPECT_TRUE(with_bad.views[5].rejected);
    EXPECT_FALSE(with_bad.views[5].rejection_reason.empty());
    EXPECT_EQ(with_bad.rejected_views, r.rejected_views + 1);
    EXPECT_LE(model_difference(s.truth, with_bad.intrinsics, 4.0).max_px, 0.3);
  }
  {
    SCOPED_TRACE("refusals");
    const std::vector<CalibrationView> few(s.views.begin(), s.views.begin() + 3);
    const IntrinsicCalibrationResult refused = calibrate_intrinsics(few, s.geometry, s.size);
    EXPECT_FALSE(refused.accepted);
    EXPECT_NE(refused.verdict.find("views"), std::string::npos) << refused.verdict;
    // A view with the wrong corner count is an input error naming the view.
    std::vector<CalibrationView> views = s.views;
    views[2].corners.pop_back();
    views[2].name = "short";
    try {
      calibrate_intrinsics(views, s.geometry, s.size);
      ADD_FAILURE() << "accepted a view with a corner missing";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("short"), std::string::npos) << e.what();
    }
  }
}

// A single frame for the detector's own checks (no calibration: cheap).
struct SingleFrame {
  ChessboardGeometry geometry;
  cv::Mat frame;
};

SingleFrame single_frame() {
  sim::HeatedCheckerboardConfig board;
  SingleFrame f;
  f.geometry = ChessboardGeometry{board.squares_cols - 1, board.squares_rows - 1, board.square_m};
  const camera::CameraIntrinsics truth = sim::simulated_thermal_camera_intrinsics();
  sim::HeatedCheckerboardRenderer renderer(board, truth, {});
  const auto poses = sim::random_checkerboard_poses(renderer, 1, 11);
  const sim::CheckerboardFrame frame = renderer.render(poses[0], 1.0);
  f.frame =
      cv::Mat(frame.height_px, frame.width_px, CV_16UC1, const_cast<std::uint16_t*>(frame.dn.data())).clone();
  return f;
}

TEST(SimulatedIntrinsics, FindsTheBoardInEitherPolarity) {
  const SingleFrame s = single_frame();
  cv::Mat inverted;
  cv::subtract(cv::Scalar(65535), s.frame, inverted);
  const ChessboardDetection plain = detect_chessboard(s.frame, s.geometry);
  const ChessboardDetection flipped = detect_chessboard(inverted, s.geometry);
  ASSERT_TRUE(plain.found);
  ASSERT_TRUE(flipped.found);
  // The same corners (in either ordering: the 8 x 6 grid reads the same from both ends).
  double forward = 0, backward = 0;
  const std::size_t n = plain.corners.size();
  for (std::size_t i = 0; i < n; ++i) {
    forward = std::max(forward, static_cast<double>(cv::norm(plain.corners[i] - flipped.corners[i])));
    backward =
        std::max(backward, static_cast<double>(cv::norm(plain.corners[i] - flipped.corners[n - 1 - i])));
  }
  EXPECT_LT(std::min(forward, backward), 0.05);
}

TEST(SimulatedIntrinsics, FrameWithoutABoardHasNone) {
  const SingleFrame s = single_frame();
  cv::Mat flat(s.frame.size(), CV_16UC1);
  cv::randn(flat, cv::Scalar(7000), cv::Scalar(4));
  EXPECT_FALSE(detect_chessboard(flat, s.geometry).found);
  // A board of another size is not mistaken for this one.
  EXPECT_FALSE(detect_chessboard(s.frame, ChessboardGeometry{7, 6, 0.06}).found);
}

}  // namespace
}  // namespace thermolio::calib
