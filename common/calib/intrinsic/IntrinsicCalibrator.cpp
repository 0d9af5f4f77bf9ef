#include "common/calib/intrinsic/IntrinsicCalibrator.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <sstream>
#include <stdexcept>

#include "common/calib/intrinsic/OpenCvCameraModel.hpp"
#include "common/camera/PinholeCamera.hpp"

namespace thermolio::calib {

void validate(const IntrinsicCalibrationConfig& c, const std::string& where) {
  config::validate_keys(c, where);
}

namespace {

struct Round {
  double rms_px = 0;
  cv::Mat K, D;
  std::vector<cv::Mat> rvecs, tvecs;
  std::vector<double> view_rms_px;  // per active view
  cv::Mat std_intrinsics;
};

Round calibrate_once(const std::vector<const CalibrationView*>& active, const ChessboardGeometry& geometry,
                     cv::Size image_size, const IntrinsicCalibrationConfig& config) {
  const std::vector<cv::Point3f> board = geometry.object_points();
  std::vector<std::vector<cv::Point3f>> object_points(active.size(), board);
  std::vector<std::vector<cv::Point2f>> image_points;
  image_points.reserve(active.size());
  for (const CalibrationView* view : active) image_points.push_back(view->corners);
  Round fit;
  cv::Mat std_extrinsics, per_view;
  int flags = 0;
  if (config.fix_k3) flags |= cv::CALIB_FIX_K3;
  fit.rms_px = cv::calibrateCamera(object_points, image_points, image_size, fit.K, fit.D, fit.rvecs,
                                   fit.tvecs, fit.std_intrinsics, std_extrinsics, per_view, flags,
                                   cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                                    config.max_iterations, config.epsilon));
  fit.view_rms_px.assign(per_view.begin<double>(), per_view.end<double>());
  return fit;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

cv::Vec3d to_vec3(const cv::Mat& m) {
  cv::Mat d;
  m.convertTo(d, CV_64F);
  return {d.at<double>(0), d.at<double>(1), d.at<double>(2)};
}

std::string format_px(double value) {
  std::ostringstream text;
  text.precision(3);
  text << value << " px";
  return text.str();
}

}  // namespace

IntrinsicCalibrationResult calibrate_intrinsics(const std::vector<CalibrationView>& views,
                                                const ChessboardGeometry& geometry, cv::Size image_size,
                                                const IntrinsicCalibrationConfig& config) {
  validate(config);
  validate(geometry);
  if (image_size.width <= 0 || image_size.height <= 0) {
    throw std::invalid_argument("calibrate_intrinsics: image size " + std::to_string(image_size.width) +
                                " x " + std::to_string(image_size.height) + " is not positive");
  }
  for (const CalibrationView& view : views) {
    if (view.corners.size() != static_cast<std::size_t>(geometry.corner_count())) {
      throw std::invalid_argument("calibrate_intrinsics: view '" + view.name + "' has " +
                                  std::to_string(view.corners.size()) + " corners, the " +
                                  geometry.pattern_text() + " board has " +
                                  std::to_string(geometry.corner_count()));
    }
    for (const cv::Point2f& p : view.corners) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
        throw std::invalid_argument("calibrate_intrinsics: view '" + view.name + "' has a non-finite corner");
      }
    }
  }

  IntrinsicCalibrationResult result;
  result.views.resize(views.size());
  for (std::size_t i = 0; i < views.size(); ++i) result.views[i].name = views[i].name;
  if (static_cast<int>(views.size()) < config.min_views) {
    result.verdict = "refused: " + std::to_string(views.size()) + " views with a detected board, at least " +
                     std::to_string(config.min_views) + " needed";
    return result;
  }

  std::vector<std::size_t> active(views.size());
  for (std::size_t i = 0; i < views.size(); ++i) active[i] = i;
  const auto max_rejected = static_cast<std::size_t>(std::floor(config.max_rejected_fraction * views.size()));
  Round fit;
  for (;;) {
    std::vector<const CalibrationView*> input;
    for (std::size_t i : active) input.push_back(&views[i]);
    fit = calibrate_once(input, geometry, image_size, config);
    const double threshold =
        std::max(config.outlier_factor * median(fit.view_rms_px), config.outlier_floor_px);
    const auto worst = std::max_element(fit.view_rms_px.begin(), fit.view_rms_px.end());
    const std::size_t rejected = views.size() - active.size();
    if (*worst <= threshold || rejected >= max_rejected ||
        static_cast<int>(active.size()) <= config.min_views)
      break;
    const std::size_t k = static_cast<std::size_t>(worst - fit.view_rms_px.begin());
    ViewResult& view = result.views[active[k]];
    view.rejected = true;
    view.rms_px = *worst;
    view.rejection_reason =
        "view RMS " + format_px(*worst) + " above the outlier threshold " + format_px(threshold);
    active.erase(active.begin() + static_cast<std::ptrdiff_t>(k));
  }

  for (std::size_t k = 0; k < active.size(); ++k) {
    ViewResult& view = result.views[active[k]];
    view.rms_px = fit.view_rms_px[k];
    view.rvec = to_vec3(fit.rvecs[k]);
    view.tvec = to_vec3(fit.tvecs[k]);
  }
  result.used_views = static_cast<int>(active.size());
  result.rejected_views = static_cast<int>(views.size() - active.size());
  result.rms_px = fit.rms_px;
  result.intrinsics = intrinsics_from_opencv(fit.K, fit.D, image_size);
  for (int i = 0; i < std::min(9, fit.std_intrinsics.rows); ++i) {
    // OpenCV's order: fx fy cx cy k1 k2 p1 p2 k3 (then the thin-prism and tilt terms we do not estimate).
    result.standard_deviations[static_cast<std::size_t>(i)] = fit.std_intrinsics.at<double>(i, 0);
  }

  if (!std::isfinite(fit.rms_px) || fit.rms_px > config.max_rms_px) {
    result.verdict = "refused: reprojection RMS " + format_px(fit.rms_px) + " above the limit " +
                     format_px(config.max_rms_px) +
                     " (wrong board size, bad detections or a lens model mismatch)";
    return result;
  }
  try {
    camera::validate(result.intrinsics);
  } catch (const std::invalid_argument& e) {
    result.verdict = std::string("refused: the estimated model is not usable: ") + e.what() +
                     " (too little coverage of the image edges?)";
    return result;
  }
  if (static_cast<int>(active.size()) < config.min_views) {
    result.verdict = "refused: " + std::to_string(active.size()) + " views left after rejection, at least " +
                     std::to_string(config.min_views) + " needed";
    return result;
  }
  result.accepted = true;
  result.verdict = "accepted: " + std::to_string(result.used_views) + " views (" +
                   std::to_string(result.rejected_views) + " rejected), RMS " + format_px(result.rms_px);
  return result;
}

}  // namespace thermolio::calib
