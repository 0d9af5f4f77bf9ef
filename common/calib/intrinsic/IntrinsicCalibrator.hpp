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
#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib {

struct IntrinsicCalibrationConfig {
  // Zhang's closed form needs 3 views for 5 unknowns of K (2 constraints per view); 3 is the floor.
  int min_views = config::key(&min_views, "min_views", 6, config::at_least(3),
                              "Fewer usable views (after rejection): refused");
  double max_rms_px = config::key(&max_rms_px, "max_rms_px", 1.0, config::positive,
                                  "An overall reprojection RMS above this is refused, pixels");
  // A view is an outlier when its RMS exceeds max(outlier_factor * median view RMS, outlier_floor_px); the
  // floor keeps a set of excellent views (0.05 px) from losing members over differences of 0.1 px.
  double outlier_factor = config::key(&outlier_factor, "outlier_factor", 3.0, config::positive,
                                      "A view is an outlier when its RMS exceeds this times the median view "
                                      "RMS (and outlier_floor_px)");
  double outlier_floor_px = config::key(&outlier_floor_px, "outlier_floor_px", 0.5, config::positive,
                                        "A view whose RMS is below this is never an outlier, pixels");
  double max_rejected_fraction =
      config::key(&max_rejected_fraction, "max_rejected_fraction", 0.3, config::interval(0, true, 1, false),
                  "Never reject more than this share of the views");
  bool fix_k3 = config::key(&fix_k3, "fix_k3", false, "Keep k3 = 0 (narrow lenses: k3 is poorly observable)");
  int max_iterations = config::key(&max_iterations, "max_iterations", 200, config::at_least(1),
                                   "Levenberg-Marquardt iterations of cv::calibrateCamera at most");
  double epsilon = config::key(&epsilon, "epsilon", 1e-12, config::positive,
                               "cv::calibrateCamera stops when a step changes the parameters less than this");
};

// The keys' own checks; throws config::KeyRefused (an std::invalid_argument) naming `where`.<key>.
void validate(const IntrinsicCalibrationConfig& config, const std::string& where = "intrinsic.calibration");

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
