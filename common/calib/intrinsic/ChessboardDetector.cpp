#include "common/calib/intrinsic/ChessboardDetector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace thermolio::calib {

void validate(const ChessboardDetectorConfig& c, const std::string& where) {
  config::validate_keys(c, where);
  validate(c.preprocess, where.empty() ? "preprocess" : where + ".preprocess");
  if (!c.use_sector_based && !c.use_classic) {
    config::refuse(where, "use_classic", c.use_classic,
                   "must be true when use_sector_based is false (no detector)");
  }
}

namespace {

// Smallest distance between neighbouring corners of the grid (along rows and columns), px.
double min_corner_spacing_px(const std::vector<cv::Point2f>& corners, const ChessboardGeometry& g) {
  double spacing = std::numeric_limits<double>::infinity();
  for (int r = 0; r < g.inner_corners_rows; ++r) {
    for (int c = 0; c < g.inner_corners_cols; ++c) {
      const cv::Point2f& p = corners[static_cast<std::size_t>(r * g.inner_corners_cols + c)];
      if (c + 1 < g.inner_corners_cols)
        spacing = std::min(spacing,
                           cv::norm(p - corners[static_cast<std::size_t>(r * g.inner_corners_cols + c + 1)]));
      if (r + 1 < g.inner_corners_rows)
        spacing = std::min(
            spacing, cv::norm(p - corners[static_cast<std::size_t>((r + 1) * g.inner_corners_cols + c)]));
    }
  }
  return spacing;
}

}  // namespace

ChessboardDetection detect_chessboard(const cv::Mat& image, const ChessboardGeometry& geometry,
                                      const ChessboardDetectorConfig& config) {
  validate(config);
  validate(geometry);
  const cv::Mat normalised = normalize_to_float(image, config.preprocess);
  const cv::Size pattern = geometry.pattern_size();

  ChessboardDetection detection;
  std::vector<bool> polarities{false};
  if (config.try_inverted) polarities.push_back(true);
  // Sector-based first on both polarities (the more accurate and more tolerant detector), then classic.
  for (int pass = 0; pass < 2 && !detection.found; ++pass) {
    const bool sector_based = pass == 0;
    if (sector_based ? !config.use_sector_based : !config.use_classic) continue;
    for (bool invert : polarities) {
      if (!sector_based && invert && !config.classic_try_inverted) continue;
      const cv::Mat input = preprocess_for_detection(image, invert, config.preprocess);
      std::vector<cv::Point2f> corners;
      const bool found =
          sector_based
              // No CALIB_CB_NORMALIZE_IMAGE here: its global histogram equalisation, given a small warm board
              // in a large cold scene, crushes the board (the frame was stretched and equalised already).
              // No CALIB_CB_ACCURACY either: cornerSubPix below refines as well at a quarter of the time.
              ? cv::findChessboardCornersSB(input, pattern, corners, 0)
              // FAST_CHECK: a frame without a board is refused in milliseconds instead of seconds.
              : cv::findChessboardCorners(
                    input, pattern, corners,
                    cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK);
      if (found && corners.size() == static_cast<std::size_t>(geometry.corner_count())) {
        detection.found = true;
        detection.corners = std::move(corners);
        detection.inverted = invert;
        detection.method = sector_based ? "sector-based" : "classic";
        break;
      }
    }
  }
  if (!detection.found) return detection;

  if (config.refine_subpixel) {
    // The window must not reach the next corner: half the smallest corner spacing, less a pixel of guard.
    const double spacing = min_corner_spacing_px(detection.corners, geometry);
    const int half =
        std::clamp(static_cast<int>(std::floor(spacing / 2.0)) - 1, 1, config.subpixel_half_window_px);
    cv::cornerSubPix(normalised, detection.corners, cv::Size(half, half), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                      config.subpixel_max_iterations, config.subpixel_epsilon_px));
  }
  return detection;
}

}  // namespace thermolio::calib
