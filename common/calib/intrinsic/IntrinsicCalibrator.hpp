#pragma once
// Zhang's method and its nonlinear refinement (paper §3.2b, eq. 3-4) through cv::calibrateCamera: the
// closed-form homography initialisation, then Levenberg-Marquardt over K, (k1, k2, p1, p2, k3) and every
// view's pose, minimising the corner reprojection error. Bad views (a mis-ordered or partly wrong detection,
// a blurred frame) are rejected one at a time, worst first, while a view's RMS stands out from the others,
// and the rest is calibrated again. The result is refused (accepted = false with a verdict) when fewer than
// min_views remain, the RMS is too large, or the estimated distortion folds back inside the image.
#include <array>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "common/calib/intrinsic/ChessboardGeometry.hpp"
#include "common/camera/CameraIntrinsics.hpp"

namespace thermolio::calib {

struct IntrinsicCalibrationConfig {
  int min_views = 6;        // fewer (after rejection): refused
  double max_rms_px = 1.0;  // overall reprojection RMS above this: refused
  // A view is an outlier when its RMS exceeds max(outlier_factor * median view RMS, outlier_floor_px); the
  // floor keeps a set of excellent views (0.05 px) from losing members over differences of 0.1 px.
  double outlier_factor = 3.0;
  double outlier_floor_px = 0.5;
  double max_rejected_fraction = 0.3;  // never reject more than this share of the views
  bool fix_k3 = false;                 // narrow lenses: k3 is poorly observable
  int max_iterations = 200;
  double epsilon = 1e-12;
};

// Throws std::invalid_argument naming the field.
void validate(const IntrinsicCalibrationConfig& config);

struct CalibrationView {
  std::string name;                  // file name, frame stamp, "sim-07": what the report calls it
  std::vector<cv::Point2f> corners;  // geometry.corner_count(), row by row
};

struct ViewResult {
  std::string name;
  double rms_px = 0;  // in the final calibration; for a rejected view, in the round that rejected it
  bool rejected = false;
  std::string rejection_reason;
  cv::Vec3d rvec{0, 0, 0}, tvec{0, 0, 0};  // board -> camera (OpenCV's Rodrigues vector), for used views
};

struct IntrinsicCalibrationResult {
  bool accepted = false;
  std::string verdict;  // why it was refused, or a one-line summary
  camera::CameraIntrinsics intrinsics;
  double rms_px = 0;              // over the corners of the used views
  std::vector<ViewResult> views;  // in input order
  int used_views = 0;
  int rejected_views = 0;
  // One-sigma uncertainties from OpenCV (fx fy cx cy k1 k2 p1 p2 k3), zero when not estimated.
  std::array<double, 9> standard_deviations{};
};

// Throws std::invalid_argument when the image size is not positive, a view's corner count does not match the
// geometry (naming the view), a corner is not finite, or the configuration is invalid.
IntrinsicCalibrationResult calibrate_intrinsics(const std::vector<CalibrationView>& views,
                                                const ChessboardGeometry& geometry, cv::Size image_size,
                                                const IntrinsicCalibrationConfig& config = {});

}  // namespace thermolio::calib
